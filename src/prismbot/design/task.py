"""A design task (format prismbot-task/1): what the robot must do and the
space its motors may be placed in. config/design/*.yaml are the shipped ones;
every field is documented there. A missing field takes the default below; an
unknown one is named."""
import math
import os

import yaml

from prismbot.plant.plant_from_placement import ASSUMPTIONS

FORMAT = "prismbot-task/1"
DEFAULTS = {
    "name": None,
    "regime": 0.5,       # s each command is held (the MDP's step); 0: a new one at every pose
    "seeds": 3,          # evaluation seeds per path and member
    "min_speed": 0.015,  # m/s: a design slower than this on average is penalised
    "paths": None,       # [{name, figure8: [a, b]} or {name, path: FILE}]
    "design": None,
    "assumptions": None,
}
DESIGN_DEFAULTS = {
    "motors": [2, 4],       # the counts searched, inclusive
    "half_length": 0.015,   # m: the body's outline, a rectangle about its centre (x forward)
    "half_width": 0.018,    # m (y left)
    "kinds": ["left", "right"],  # the thesis motors a motor may be built like
    "min_spacing": 0.008,   # m between two motors' centres (a 7 mm coin motor and a margin)
    "motor_radius": 0.0,    # m: each motor's disc kept inside the outline by this (0: its centre)
}
ASSUMPTION_DEFAULTS = {
    "members": 3,  # predicted plants per design: the nominal one and members - 1 drawn
    "seed": 7,     # the draws' seed: every design is scored on the same members
    "turn_per_moment": [0.7, 1.3],
    "pair_interaction": [0.5, 1.5],
    "spread": [0.8, 1.25],
}


class TaskError(ValueError):
    pass


def _fill(doc, defaults, where):
    if not isinstance(doc, dict):
        raise TaskError("%s: must be a mapping" % where)
    unknown = sorted(set(doc) - set(defaults))
    if unknown:
        raise TaskError("%s: unknown key %s (known: %s)" % (where, ", ".join(unknown),
                                                            ", ".join(sorted(defaults))))
    return dict(defaults, **doc)


def _range(value, where, lo=0.0):
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, (int, float)) for v in value) or value[0] > value[1]
            or value[0] < lo):
        raise TaskError("%s: must be [low, high] with %g <= low <= high" % (where, lo))
    return [float(value[0]), float(value[1])]


def load_task(path):
    """The task as a dict, every field filled; TaskError names the field."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise TaskError("%s: %s" % (path, e))
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise TaskError("%s: not a task file (format: %s)" % (path, FORMAT))
    doc = dict(doc)
    doc.pop("format")
    t = _fill(doc, DEFAULTS, path)
    t["name"] = t["name"] or os.path.splitext(os.path.basename(path))[0]
    if not (isinstance(t["regime"], (int, float)) and t["regime"] >= 0):
        raise TaskError("%s: regime: must be >= 0 s" % path)
    if not (isinstance(t["seeds"], int) and 1 <= t["seeds"] <= 100):
        raise TaskError("%s: seeds: must be a whole number from 1 to 100" % path)
    if not (isinstance(t["min_speed"], (int, float)) and t["min_speed"] >= 0):
        raise TaskError("%s: min_speed: must be >= 0 m/s" % path)
    if not isinstance(t["paths"], list) or not t["paths"]:
        raise TaskError("%s: paths: must list at least one path" % path)
    here = os.path.dirname(os.path.abspath(path))
    paths = []
    for i, p in enumerate(t["paths"]):
        where = "%s: paths[%d]" % (path, i)
        p = _fill(p, {"name": None, "figure8": None, "path": None}, where)
        if (p["figure8"] is None) == (p["path"] is None):
            raise TaskError("%s: give one of figure8: [a, b] (m) or path: FILE" % where)
        if p["figure8"] is not None:
            if (not isinstance(p["figure8"], list) or len(p["figure8"]) != 2
                    or not all(isinstance(v, (int, float)) and v > 0 for v in p["figure8"])):
                raise TaskError("%s.figure8: must be [half-width, height] in m, both > 0" % where)
        else:
            f = p["path"] if os.path.isabs(p["path"]) else os.path.join(here, p["path"])
            if not os.path.exists(f):
                raise TaskError("%s.path: no such file %s" % (where, f))
            p["path"] = f
        p["name"] = p["name"] or "path %d" % i
        paths.append(p)
    t["paths"] = paths
    d = _fill(t["design"] or {}, DESIGN_DEFAULTS, path + ": design")
    lo, hi = _range(d["motors"], path + ": design.motors", 2)
    if hi > 4 or lo != int(lo) or hi != int(hi):
        raise TaskError("%s: design.motors: whole counts from 2 to 4" % path)
    d["motors"] = [int(lo), int(hi)]
    for key in ("half_length", "half_width"):
        if not (isinstance(d[key], (int, float)) and 0 < d[key] < 0.2):
            raise TaskError("%s: design.%s: must be in (0, 0.2) m" % (path, key))
    if not (isinstance(d["min_spacing"], (int, float)) and 0 <= d["min_spacing"] < 0.1):
        raise TaskError("%s: design.min_spacing: must be in [0, 0.1) m" % path)
    if not (isinstance(d["motor_radius"], (int, float)) and
            0 <= d["motor_radius"] < min(d["half_length"], d["half_width"])):
        raise TaskError("%s: design.motor_radius: must be in [0, the smaller half-size) m"
                        % path)
    if not d["kinds"] or any(k not in ("left", "right") for k in d["kinds"]):
        raise TaskError("%s: design.kinds: left and/or right (the thesis motors)" % path)
    t["design"] = d
    a = _fill(t["assumptions"] or {}, ASSUMPTION_DEFAULTS, path + ": assumptions")
    if not (isinstance(a["members"], int) and 1 <= a["members"] <= 50):
        raise TaskError("%s: assumptions.members: a whole number from 1 to 50" % path)
    for name in ASSUMPTIONS:
        a[name] = _range(a[name], "%s: assumptions.%s" % (path, name))
    t["assumptions"] = a
    return t


def axis_of(angle):
    """A spin axis (unit vector in the body's plane) at `angle` rad from x."""
    return [round(math.cos(angle), 9), round(math.sin(angle), 9)]


def too_close(motors, spacing):
    """The first pair of motors (indices) nearer than `spacing` m, or None."""
    for i in range(len(motors)):
        for j in range(i + 1, len(motors)):
            a, b = motors[i]["position"], motors[j]["position"]
            if math.hypot(a[0] - b[0], a[1] - b[1]) < spacing:
                return i, j
    return None
