"""The Gaussian table: per PWM pair, mean and standard deviation of one step's
(dx, dy, dyaw) in the robot frame, by the method of moments (thesis 4.4.1)."""
import collections
import csv
import os

import numpy as np

from prismbot.bags.model_file import new_model
from prismbot import share

class Cell(collections.namedtuple("Cell", "left right n mean std pwm", defaults=(None,))):
    """One command's fitted step. left, right: its first two motors' PWM (the
    thesis robot's pair); pwm: every motor's, for a robot of more (None: two)."""

    @property
    def command(self):
        return tuple(self.pwm) if self.pwm is not None else (self.left, self.right)


def fit_gaussian_table(steps, min_samples=5):
    """Returns (cells, too_few): fitted cells, and the commands left out as
    (pwm..., n) tuples ((left, right, n) for two motors)."""
    cells, too_few = [], []
    commands = sorted(set(map(tuple, steps.pwm.tolist())))
    for command in commands:
        d = steps.delta[(steps.pwm == command).all(axis=1)]
        if len(d) < min_samples:
            too_few.append(command + (len(d),))
            continue
        # dyaw is already wrapped per step; steps never turn near pi, so plain moments hold.
        cells.append(Cell(command[0], command[1], len(d), d.mean(axis=0), d.std(axis=0),
                          None if len(command) == 2 else command))
    return cells, too_few


def interpolate_table(levels, means, left, right, missing=None):
    """Bilinear interpolation of a table's cell means at (left, right) PWM, clamped to
    the levels' range. means: {(left, right): mean} keyed by floats. A corner without
    a cell counts as `missing`; with missing None such a pair gives None."""
    lv = np.asarray(levels, dtype=float)
    left, right = np.clip(left, lv[0], lv[-1]), np.clip(right, lv[0], lv[-1])
    i = int(np.clip(np.searchsorted(lv, left) - 1, 0, len(lv) - 2))
    j = int(np.clip(np.searchsorted(lv, right) - 1, 0, len(lv) - 2))
    fl = (left - lv[i]) / (lv[i + 1] - lv[i])
    fr = (right - lv[j]) / (lv[j + 1] - lv[j])
    corners = [means.get((lv[a], lv[b]), missing)
               for a, b in ((i, j), (i, j + 1), (i + 1, j), (i + 1, j + 1))]
    if any(c is None for c in corners):
        return None
    return (1 - fl) * ((1 - fr) * corners[0] + fr * corners[1]) + fl * ((1 - fr) * corners[2] + fr * corners[3])


def table_model(cells, dt, sources):
    motors = len(cells[0].command)
    levels = sorted({v for c in cells for v in c.command})
    model = new_model("gaussian_table", dt, sources, sum(c.n for c in cells), motors)
    model["pwm_levels"] = [int(v) for v in levels]
    # Two motors: the thesis table's left:/right: cells; more: every motor's pwm:.
    model["cells"] = [dict({"left": int(c.left), "right": int(c.right)} if motors == 2
                           else {"pwm": [int(v) for v in c.command]},
                           n=int(c.n), mean=[float(v) for v in c.mean],
                           std=[float(v) for v in c.std])
                      for c in cells]
    return model


REFERENCE_COLUMNS = ("left_pwm", "right_pwm", "dx_mean_mm", "dx_std_mm", "dy_mean_mm",
                     "dy_std_mm", "dyaw_mean_rad", "dyaw_std_rad")


def read_thesis_table(path):
    """Table 5.1 (or a table of its columns) as {(left, right): (mean, std)} in SI
    units (the CSV is in mm). Raises ValueError naming the file and what is wrong."""
    table = {}
    with open(path) as f:
        reader = csv.DictReader(f)
        missing = [c for c in REFERENCE_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError("%s: a reference table needs the columns %s; it lacks %s (it has %s)"
                             % (path, ", ".join(REFERENCE_COLUMNS), ", ".join(missing),
                                ", ".join(reader.fieldnames or []) or "none"))
        for line, row in enumerate(reader, start=2):
            try:
                mm = np.array([1e-3, 1e-3, 1.0])
                mean = np.array([float(row[k]) for k in ("dx_mean_mm", "dy_mean_mm",
                                                         "dyaw_mean_rad")])
                std = np.array([float(row[k]) for k in ("dx_std_mm", "dy_std_mm", "dyaw_std_rad")])
                table[(int(row["left_pwm"]), int(row["right_pwm"]))] = (mean * mm, std * mm)
            except (TypeError, ValueError) as e:
                raise ValueError("%s line %d: %s" % (path, line, e))
    if not table:
        raise ValueError("%s: no rows" % path)
    return table


def read_plant_table(path):
    """A plant file's observed table (config/plant_*.yaml: what its collection
    should give back) as {command tuple: (mean, std)} in SI units, for a fit of
    a robot that is not the thesis'. Raises ValueError naming the file."""
    import yaml

    try:
        with open(path) as f:
            t = yaml.safe_load(f)["table"]
        table = {}
        for c in t["cells"]:
            pwm = c["pwm"] if "pwm" in c else [c["left"], c["right"]]
            table[tuple(int(v) for v in pwm)] = (np.array(c["mean"], float),
                                                 np.array(c["std"], float))
    except (OSError, KeyError, TypeError, yaml.YAMLError) as e:
        raise ValueError("%s: not a plant file with a table of cells (%s)" % (path, e))
    if not table:
        raise ValueError("%s: the table has no cells" % path)
    return table


def read_reference(path):
    """Table 5.1's CSV (read_thesis_table) or a plant file's table (read_plant_table)."""
    return read_plant_table(path) if path.endswith((".yaml", ".yml")) else read_thesis_table(path)


def _key(cell):
    return tuple(int(v) for v in cell.command)


def _name(key):
    return "/".join("%d" % v for v in key)


def default_thesis_table():
    path = share.data("thesis", "prism_bot_gaussian_table_5_1.csv")
    return path if os.path.exists(path) else None


def format_table(cells, reference=None, reference_name="Table 5.1"):
    """The fit in the thesis' units (mm, rad), beside the reference table when given."""
    motors = len(cells[0].command) if cells else 2
    pwm_head = ("left   right" if motors == 2
                else " ".join("%6s" % ("pwm%d" % m) for m in range(motors)))
    lines = [pwm_head + "    n |   dx mean    std |   dy mean    std | dyaw mean    std"
             + ("  || %s: dx mean  std  dy mean  std  dyaw mean  std" % reference_name
                if reference else "")]
    for c in cells:
        m, s = c.mean * [1e3, 1e3, 1], c.std * [1e3, 1e3, 1]
        pwm = ("%5d %6d" % (c.left, c.right) if motors == 2
               else " ".join("%6d" % v for v in c.command))
        line = "%s %4d | %9.3f %6.3f | %9.3f %6.3f | %9.3f %6.3f" % (
            pwm, c.n, m[0], s[0], m[1], s[1], m[2], s[2])
        if reference and _key(c) in reference:
            rm, rs = reference[_key(c)]
            rm, rs = rm * [1e3, 1e3, 1], rs * [1e3, 1e3, 1]
            line += "  || %16.3f %5.3f %8.3f %5.3f %10.3f %5.3f" % (
                rm[0], rs[0], rm[1], rs[1], rm[2], rs[2])
        lines.append(line)
    return "\n".join(lines)


def compare_to_reference(cells, reference):
    """How far a fit is from a reference table: the largest mean difference per
    axis (SI, and in standard errors of the fit) and the range of spread ratios."""
    worst, worst_se, ratios = np.zeros(3), np.zeros(3), []
    for c in cells:
        key = _key(c)
        if key not in reference:
            continue
        mean, std = reference[key]
        diff = np.abs(c.mean - mean)
        worst = np.maximum(worst, diff)
        worst_se = np.maximum(worst_se, diff / np.maximum(std / np.sqrt(c.n), 1e-12))
        ratios.append(c.std / np.maximum(std, 1e-12))
    if not ratios:
        return "the reference has none of the fitted pairs"
    ratios = np.array(ratios)
    return ("largest mean difference from the reference: dx %.3f mm, dy %.3f mm, dyaw %.3f rad "
            "(%.1f, %.1f, %.1f standard errors); spread / reference spread from %.2f to %.2f"
            % (worst[0] * 1e3, worst[1] * 1e3, worst[2], *worst_se, ratios.min(), ratios.max()))


# What "reproduces the reference" means (the fidelity issue's test, the same as
# an outside tool, plant_vs_table51): each mean within 4 standard errors of the fit
# (sigma / sqrt(n)) or 0.1 mm / 0.003 rad where that is larger; each spread
# within 4 standard errors of a spread (sigma / sqrt(2 (n - 1))), plus half the
# reference's last printed digit.
MEAN_FLOOR = np.array([1e-4, 1e-4, 0.003])
SPREAD_ROUNDING = np.array([5e-6, 5e-6, 2e-4])
AXES = ("dx", "dy", "dyaw")


def reproduction(cells, reference):
    """(figures off, figures checked, worst figure) of a fit against a reference
    table; a reference pair on the fit's levels that the fit lacks counts as
    off, one off them is not checked (a collection on fewer levels: the
    four-motor grid without 10000). The worst figure is the largest difference
    of a mean or a spread over what the criterion allows it (1 is at the
    limit), with its pair and axis."""
    fitted = {_key(c): c for c in cells}
    levels = {v for key in fitted for v in key}
    checked = {key: v for key, v in reference.items() if set(key) <= levels}
    off, worst = [], (0.0, "")
    for key, (mean, std) in sorted(checked.items()):
        c = fitted.get(key)
        if c is None:
            off.append("%s missing" % _name(key))
            continue
        n = max(int(c.n), 1)
        se = std / np.sqrt(n)
        for i, axis in enumerate(AXES):
            scale, unit = (1e3, "mm") if i < 2 else (1.0, "rad")
            mean_limit = max(4 * se[i], MEAN_FLOOR[i])
            spread_limit = 4 * std[i] / np.sqrt(2 * max(n - 1, 1)) + SPREAD_ROUNDING[i]
            for what, ratio in (("mean", abs(c.mean[i] - mean[i]) / mean_limit),
                                ("spread", abs(c.std[i] - std[i]) / spread_limit)):
                if ratio > worst[0]:
                    worst = (float(ratio), "%s %s %s" % (_name(key), axis, what))
            if abs(c.mean[i] - mean[i]) > mean_limit:
                off.append("%s %s mean %.3f vs %.3f %s" % (_name(key), axis, c.mean[i] * scale,
                                                            mean[i] * scale, unit))
            if abs(c.std[i] - std[i]) > spread_limit:
                off.append("%s %s spread %.3f vs %.3f %s" % (_name(key), axis, c.std[i] * scale,
                                                              std[i] * scale, unit))
    return off, 6 * len(checked), worst


def reproduction_summary(cells, reference, name):
    """The fit report's verdict line: whether the fit reproduces the reference."""
    off, checked, worst = reproduction(cells, reference)
    if not off:
        return ("REPRODUCES %s on its %d commands on the fit's levels: every mean within 4 "
                "standard errors (or 0.1 mm / 0.003 rad) and every spread within 4 standard "
                "errors; the closest, %s, at %.2f of its limit"
                % (name, checked // 6, worst[1], worst[0]))
    return ("DOES NOT REPRODUCE %s: %d of %d figures off (the worst, %s, at %.1f times its "
            "limit), e.g. %s" % (name, len(off), checked, worst[1], worst[0], "; ".join(off[:3])))
