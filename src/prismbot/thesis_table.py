"""The main job's results in the layout of the thesis' Table 5.2 (figure-8,
RMS cross-track and orientation error per method), with the thesis' numbers
(read from shared/data/README.md) beside ours (from prismbot_eval --json)."""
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
    """(cross-track mm, heading rad, speed mm/s, seeds): the mean of one prismbot_eval --json file."""
    with open(path) as f:
        run = json.load(f)["runs"][0]
    m = run["mean"]
    return (1e3 * m["rms_cross_track_m"], m["rms_heading_rad"], 1e3 * m["mean_speed_mps"],
            len(run["per_seed"]))


def render(thesis, ours, regime):
    lines = ["Figure-8, %s. Ours: simulated Prism bot, mean over %d seeds "
             "(prismbot_eval); thesis: the real robot, Table 5.2." % (regime, ours["diff_drive"][3]),
             "",
             "| method | RMS cross-track error (mm) | RMS orientation error (rad) | mean speed (mm/s) "
             "| thesis: cross-track (mm) | thesis: orientation (rad) |",
             "|---|---|---|---|---|---|"]
    for key, name in METHODS:
        cte, hdg, speed, _ = ours[key]
        t_cte, t_hdg = thesis[name]
        lines.append("| %s | %.2f | %.3f | %.1f | %.2f | %.2f |" % (name, cte, hdg, speed, t_cte, t_hdg))
    base = ours["diff_drive"]
    lines.append("")
    for key, name in METHODS[1:]:
        cte, _, speed, _ = ours[key]
        lines.append("%s: %.0f %% %s cross-track error than the baseline at %.0f %% %s speed." %
                     (name, abs(100 * (1 - cte / base[0])), "less" if cte < base[0] else "more",
                      abs(100 * (speed / base[2] - 1)), "more" if speed >= base[2] else "less"))
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--thesis", required=True, help="shared/data/README.md")
    p.add_argument("--diff-drive", required=True, help="prismbot_eval --json of the baseline")
    p.add_argument("--mdp-gaussian", required=True, help="... of the MDP on the Gaussian table")
    p.add_argument("--mdp-network", required=True, help="... of the MDP on the network")
    p.add_argument("--regime", default="one command per 0.5 s model step")
    args = p.parse_args(argv)
    try:
        thesis = read_thesis_table(args.thesis)
        ours = {"diff_drive": ours_from_eval(args.diff_drive),
                "mdp_gaussian": ours_from_eval(args.mdp_gaussian),
                "mdp_network": ours_from_eval(args.mdp_network)}
    except (OSError, ValueError, KeyError) as e:
        sys.exit("thesis_table: %s" % e)
    print(render(thesis, ours, args.regime))


if __name__ == "__main__":
    sys.exit(main())
