"""The main job's results in the layout of the thesis' Table 5.2 (figure-8,
RMS cross-track and orientation error per method), with the thesis' numbers
(read from data/thesis/README.md) beside ours (from prismbot_eval --json), and,
given family runs (prismbot_eval --plant-family ... --json), the mean and the
worst member of the plant family beside the nominal robot's."""
import argparse
import json
import re
import sys

# Row order and the thesis' names for our controllers.
METHODS = [("diff_drive", "differential drive (tuned P controller)"),
           ("mdp_gaussian", "MDP, Gaussian model"),
           ("mdp_network", "MDP, neural network model")]


def read_thesis_table(readme):
    """{method name: (cross-track mm, orientation rad)} from the Table 5.2 block."""
    rows = {}
    with open(readme) as f:
        text = f.read()
    block = text[text.index("Table 5.2"):]
    for line in block.splitlines():
        m = re.match(r"\|\s*([^|]+?)\s*\|\s*([0-9.]+)\s*\|\s*([0-9.]+)\s*\|", line)
        if m:
            rows[m.group(1)] = (float(m.group(2)), float(m.group(3)))
    missing = [name for _, name in METHODS if name not in rows]
    if missing:
        raise ValueError("%s: Table 5.2 lacks %s" % (readme, ", ".join(missing)))
    return rows


def ours_from_eval(path):
    """(cross-track mm, heading rad, speed mm/s, seeds, planner): the mean of one
    prismbot_eval --json file; planner: its solves' figures, or None (no planner)."""
    with open(path) as f:
        run = json.load(f)["runs"][0]
    m = run["mean"]
    return (1e3 * m["rms_cross_track_m"], m["rms_heading_rad"], 1e3 * m["mean_speed_mps"],
            len(run["per_seed"]), run.get("planner"))


def family_from_eval(path):
    """(mean of members, worst member) cross-track mm and orientation rad, members
    counted, from one prismbot_eval --plant-family --json file."""
    with open(path) as f:
        runs = json.load(f)["runs"]
    by = {}
    for r in runs:
        kind = "mean" if r["label"].endswith("mean of members") else (
            "worst" if " worst member" in r["label"] else None)
        if kind:
            by[kind] = (1e3 * r["mean"]["rms_cross_track_m"], r["mean"]["rms_heading_rad"])
    if set(by) != {"mean", "worst"}:
        raise ValueError("%s: not a --plant-family run (no mean and worst member rows)" % path)
    members = sum(1 for r in runs if " member " in r["label"] and "worst" not in r["label"]
                  and not r["label"].endswith("mean of members"))
    return by["mean"], by["worst"], members


def render(thesis, ours, regime, family=None):
    head = ("Figure-8, %s. Ours: simulated Prism bot, mean over %d seeds "
            "(prismbot_eval); thesis: the real robot, Table 5.2." % (regime, ours["diff_drive"][3]))
    cols = "| method | RMS cross-track error (mm) | RMS orientation error (rad) | mean speed (mm/s) "
    rule = "|---|---|---|---|"
    if family:
        members = family["diff_drive"][2]
        head += (" Family: %d members of config/plant_family.yaml, each the mean over its seeds; "
                 "worst = the member with the largest cross-track error." % members)
        cols += "| family mean: cross-track (mm) | family worst: cross-track (mm) | family worst: orientation (rad) "
        rule += "---|---|---|"
    cols += "| thesis: cross-track (mm) | thesis: orientation (rad) |"
    rule += "---|---|"
    lines = [head, "", cols, rule]
    for key, name in METHODS:
        cte, hdg, speed = ours[key][:3]
        t_cte, t_hdg = thesis[name]
        row = "| %s | %.2f | %.3f | %.1f " % (name, cte, hdg, speed)
        if family:
            (m_cte, _), (w_cte, w_hdg), _ = family[key]
            row += "| %.2f | %.2f | %.3f " % (m_cte, w_cte, w_hdg)
        lines.append(row + "| %.2f | %.2f |" % (t_cte, t_hdg))
    base = ours["diff_drive"]
    lines.append("")
    for key, name in METHODS[1:]:
        cte, _, speed = ours[key][:3]
        lines.append("%s: %.0f %% %s cross-track error than the baseline at %.0f %% %s speed." %
                     (name, abs(100 * (1 - cte / base[0])), "less" if cte < base[0] else "more",
                      abs(100 * (speed / base[2] - 1)), "more" if speed >= base[2] else "less"))
    for key, name in METHODS:
        planner = ours[key][4]
        if planner:
            lines.append("%s, the planner (time charged: %s): %d solves, median %.2f ms, p95 %.2f "
                         "ms, max %.2f ms; %d overruns (poses during a solve)."
                         % (name, planner["time_charged"], planner["solves"],
                            1e3 * planner["solve_median_s"], 1e3 * planner["solve_p95_s"],
                            1e3 * planner["solve_max_s"], planner["overruns"]))
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--thesis", required=True, help="data/thesis/README.md")
    p.add_argument("--diff-drive", required=True, help="prismbot_eval --json of the baseline")
    p.add_argument("--mdp-gaussian", required=True, help="... of the MDP on the Gaussian table")
    p.add_argument("--mdp-network", required=True, help="... of the MDP on the network")
    p.add_argument("--regime", default="one command per 0.5 s model step")
    p.add_argument("--family", nargs=3, metavar=("DIFF_DRIVE", "MDP_GAUSSIAN", "MDP_NETWORK"),
                   help="prismbot_eval --plant-family --json of the three, for the family columns")
    args = p.parse_args(argv)
    try:
        thesis = read_thesis_table(args.thesis)
        ours = {"diff_drive": ours_from_eval(args.diff_drive),
                "mdp_gaussian": ours_from_eval(args.mdp_gaussian),
                "mdp_network": ours_from_eval(args.mdp_network)}
        family = None
        if args.family:
            family = {key: family_from_eval(f) for (key, _), f in zip(METHODS, args.family)}
    except (OSError, ValueError, KeyError) as e:
        sys.exit("thesis_table: %s" % e)
    print(render(thesis, ours, args.regime, family))


if __name__ == "__main__":
    sys.exit(main())
