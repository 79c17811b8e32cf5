"""The shared floor: a fleet whose paths cross (config/fleet_crossing.yaml:
ten robots on overlapping figure-8s), run together on one simulated clock
(prismbot_fleet_run --charged: every solve charged, faster than real time)
for each seed, with the robots giving way to each other (control/yielding.h)
and without, against each robot alone on the same seed. The simulated robots
push each other on contact (sim/contacts.h, pushApart).

Prints per seed the contacts with and without giving way, then per robot its
RMS cross-track and mean speed on the three floors (alone, together giving
way, together not), over the seeds: what sharing the floor costs each robot.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import yaml

from prismbot.fleet import fleet_file
from prismbot.fleet.fleet_experiment import run_file, tool

SEED_STRIDE = 1000  # seed s gives robot k the fleet file's seed + s * SEED_STRIDE


def floor_run(doc, mode, work, tag):
    """One prismbot_fleet_run: mode "alone" (each robot by itself) or "together"."""
    path = os.path.join(work, "run_%s.yaml" % tag)
    with open(path, "w") as f:
        yaml.safe_dump(doc, f)
    cmd = [tool("prismbot_fleet_run"), path, "--alone" if mode == "alone" else "--charged"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("crossing_experiment: %s failed:\n%s" % (" ".join(cmd), p.stderr))
    out = json.loads(p.stdout)
    return out["alone"] if mode == "alone" else out


def seeded(doc, seed):
    return dict(doc, robots=[dict(r, seed=int(r["seed"]) + SEED_STRIDE * seed)
                             for r in doc["robots"]])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fleet", default=os.path.join(fleet_file.CONFIG, "fleet_crossing.yaml"),
                        help="the fleet file [config/fleet_crossing.yaml]")
    parser.add_argument("--seeds", type=int, default=10, help="seeds to run [10]")
    parser.add_argument("--duration", type=float, default=60.0, help="s per run [60]")
    parser.add_argument("--json", help="also write every run's numbers to this file")
    args = parser.parse_args(argv)
    fleet = fleet_file.load_fleet_or_say(args.fleet, "crossing_experiment")
    if fleet is None:
        return 1
    base = run_file(fleet["robots"], args.duration, None, 0.025)
    names = [r["name"] for r in base["robots"]]
    giving = dict(base, shared_floor={"give_way": True})
    blind = dict(base, shared_floor={"give_way": False})
    runs = []
    with tempfile.TemporaryDirectory(prefix="crossing_experiment_") as work:
        for s in range(args.seeds):
            print("seed %d: alone, together giving way, together not ..." % s, flush=True)
            alone = floor_run(seeded(base, s), "alone", work, "alone_%d" % s)
            gw = floor_run(seeded(giving, s), "together", work, "give_way_%d" % s)
            nb = floor_run(seeded(blind, s), "together", work, "blind_%d" % s)
            runs.append({"alone": alone, "give_way": gw, "blind": nb})
            print("  contacts: %d giving way (closest clearance %.1f mm), %d without"
                  % (len(gw["contacts"]), 1e3 * gw["closest"]["clearance"], len(nb["contacts"])),
                  flush=True)

    def by_robot(kind, key):  # (seeds x robots)
        return np.array([[m[key] for m in (r[kind] if kind == "alone" else r[kind]["members"])]
                         for r in runs])

    print("\nper robot over %d seeds of %.0f s (%s): RMS cross-track mm, mean speed mm/s"
          % (args.seeds, args.duration, os.path.basename(args.fleet)))
    print("%-8s %9s %9s %9s   %9s %9s %9s   %7s" % (
        "robot", "alone", "give way", "blind", "alone", "give way", "blind", "yields"))
    cte = {k: 1e3 * by_robot(k, "rms_cross_track") for k in ("alone", "give_way", "blind")}
    speed = {k: 1e3 * by_robot(k, "mean_speed") for k in ("alone", "give_way", "blind")}
    yields = by_robot("give_way", "yields")
    for i, n in enumerate(names):
        print("%-8s %9.2f %9.2f %9.2f   %9.1f %9.1f %9.1f   %7.0f" % (
            n, cte["alone"][:, i].mean(), cte["give_way"][:, i].mean(), cte["blind"][:, i].mean(),
            speed["alone"][:, i].mean(), speed["give_way"][:, i].mean(),
            speed["blind"][:, i].mean(), yields[:, i].mean()))
    contacts_gw = [len(r["give_way"]["contacts"]) for r in runs]
    contacts_nb = [len(r["blind"]["contacts"]) for r in runs]
    print("fleet: contacts %d giving way (per seed %s), %d without (per seed %s)" % (
        sum(contacts_gw), contacts_gw, sum(contacts_nb), contacts_nb))
    print("fleet: RMS cross-track %.2f mm giving way against %.2f alone (x%.2f), %.2f without; "
          "mean speed %.1f mm/s giving way against %.1f alone (x%.2f)" % (
              cte["give_way"].mean(), cte["alone"].mean(),
              cte["give_way"].mean() / cte["alone"].mean(), cte["blind"].mean(),
              speed["give_way"].mean(), speed["alone"].mean(),
              speed["give_way"].mean() / speed["alone"].mean()))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(runs, f, indent=1)
    return 0 if sum(contacts_gw) == 0 else 3
