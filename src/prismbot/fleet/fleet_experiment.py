"""The fleet experiment: the first N robots of a fleet file, simulated together
in one process in real time on this machine (prismbot_fleet_run), each driven
for a fixed time; and each of them alone, its planner's solve times charged
on the simulated clock as the evaluator does. Prints, per robot and overall,
the RMS cross-track error together and alone, the solve times, overruns,
commands per second, contacts and closest approach, and the CPU used, for
each N asked (default 1, 5, 10, 20, 50).

Real time holds when the simulated clock never falls behind the wall clock by
more than --max-lag, no planner overruns its step and no action is late. A
planner that solves ahead on a thread of its own (the MDP reusing its
solves, mdp/replan_period) has no pose wait for it; one that solves ahead on
its decisions' thread has a pose that comes meanwhile wait for that solve:
counted apart, and late only if the wait makes it miss its deadline. Where
the simulator's own clock stalls by more than 2 ms (its thread held off a
core, or the host stalled), the world pauses as long, instead of catching
up with a burst of frames no motion capture would send; the pauses are
reported beside the lag. The fleet's robots
start their command grids staggered over one command period (at every pose,
over one 0.5 s planning step), as a fleet's controllers would, so that their
solves do not all fall on one instant.

Every action reaches its robot a fixed deadline after its solve was asked
for (--deadline: 25 ms with one command per step, where a command is held
0.5 s and a solve's tail on this machine reaches 10-15 ms; one 120 Hz frame
at every pose, where the next pose comes then), alone and together; an action not ready
by then is late (counted, and sent when it comes). So each robot's run in the
fleet is its run alone exactly when the fleet keeps every deadline: a ratio
of 1.000 is a measurement that nothing was late, not a copy.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import yaml

from prismbot import built
from prismbot.fleet import fleet_file


# s: the start stagger at every pose. Robots started within one frame of each
# other plan in lockstep: each re-solves after the same time or the same
# travel since its start (mdp/replan_period, replan_cells) and closes its
# session model's window at the same instant, so every solve of the fleet
# falls on one moment. A lab's robots are not started within 8 ms of each
# other; a spread over one planning step (0.5 s) is what they would have.
STAGGER_EVERY_POSE = 0.5


def tool(name):
    """A built program of this package."""
    return built.program(name, "fleet_experiment")


def run_file(robots, duration, command_period=None, deadline=1 / 120.0):
    """The run file prismbot_fleet_run reads (prismbot-fleet-run/1) for these robots."""
    out = {"format": "prismbot-fleet-run/1", "duration": float(duration),
           "deadline": float(deadline), "robots": []}
    for k, r in enumerate(robots):
        period = r["command_period"] if command_period is None else command_period
        params = r["params_file"]
        if command_period == 0 and os.path.basename(params).startswith("mdp_step"):
            # A new command at every pose: the every-pose parameters of the same robot.
            params = os.path.join(fleet_file.CONFIG, "mdp.yaml" if r["motors"] == 2
                                  else "mdp_any_robot.yaml")
        elif command_period == 0 and os.path.basename(params) == "diff_drive_step.yaml":
            params = os.path.join(fleet_file.CONFIG, "diff_drive.yaml")
        # Staggered over one command period (at every pose: over one planning
        # step, STAGGER_EVERY_POSE) by the golden-ratio sequence: well spread
        # for any N, and the same delay for robot k at every N, so its run alone
        # is its run in every fleet.
        stagger = (period if period > 0 else STAGGER_EVERY_POSE) * (
            (k * 0.6180339887498949) % 1.0)
        out["robots"].append({
            "name": r["name"], "plant_file": r["plant_file"], "controller": r["controller"],
            "params_file": params, "model_file": r["model_file"], "path": r["path"],
            "path_offset": r["path_offset"], "start": r["start"], "seed": int(r["seed"]),
            "command_period": float(period), "footprint_radius": float(r["footprint_radius"]),
            "start_delay": stagger})
    return out


def run(doc, alone, workdir):
    path = os.path.join(workdir, "run_%d%s.yaml" % (len(doc["robots"]), "_alone" if alone else ""))
    with open(path, "w") as f:
        yaml.safe_dump(doc, f)
    cmd = [tool("prismbot_fleet_run"), path] + (["--alone"] if alone else [])
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit("fleet_experiment: %s failed:\n%s" % (" ".join(cmd), p.stderr))
    return json.loads(p.stdout)


def planner_per_pose(doc, alone, work):
    """Where the first robot's planner reuses its solves (mdp/replan_period):
    its planner time per pose alone, amortised over every decision and solve
    ahead, against the same robot alone with a full solve at every decision
    (replan_period 0), in this run; None otherwise."""
    first = doc["robots"][0]
    with open(first["params_file"]) as f:
        params = yaml.safe_load(f)
    if first["controller"] != "mdp" or not params.get("mdp", {}).get("replan_period", 0):
        return None
    params["mdp"]["replan_period"] = 0
    full_params = os.path.join(work, "full_solve.yaml")
    with open(full_params, "w") as f:
        yaml.safe_dump(params, f)
    full = run(dict(doc, robots=[dict(first, params_file=full_params)]), True, work)["alone"][0]
    reused = alone["alone"][0]

    def per_pose(m):
        return m["planner_s"] / max(m["solves"], 1)

    return ("planner per pose (%s alone): %.3f ms reusing its solves, %.3f ms with a full solve "
            "at every pose: %.1f x less (RMS cross-track %.2f against %.2f mm)" % (
                first["name"], 1e3 * per_pose(reused), 1e3 * per_pose(full),
                per_pose(full) / max(per_pose(reused), 1e-12), 1e3 * reused["rms_cross_track"],
                1e3 * full["rms_cross_track"]))


def summarise(n, together, alone, max_lag, tolerance):
    """The verdict of one N: rows per robot and the overall line."""
    members = together["members"]
    solo = {m["name"]: m for m in alone["alone"]}
    overruns = sum(m["overruns"] for m in members)
    waits = sum(m["waits"] for m in members)
    late = sum(m["late_actions"] for m in members)

    def ratio(m, key):  # together over alone (0 when alone it was exact)
        a = solo[m["name"]][key]
        return m[key] / a if a > 0 else 0

    def worst(key):  # the ratio farthest from 1, and whose
        return max(((ratio(m, key), m["name"]) for m in members),
                   key=lambda r: abs(r[0] - 1))

    worst_ratio, worst_name = worst("rms_cross_track")
    worst_heading = worst("rms_heading")[0]
    rows = []
    for m in members:
        a = solo[m["name"]]
        rows.append("  %-8s %7.2f %7.2f %6.3f %6.1f %8.1f %8.1f %6d %5d %5d %7.1f" % (
            m["name"], 1e3 * m["rms_cross_track"], 1e3 * a["rms_cross_track"],
            ratio(m, "rms_cross_track"),
            1e3 * m["mean_speed"], 1e3 * m["median_solve_s"], 1e3 * m["max_solve_s"],
            m["solves"], m["overruns"], m["late_actions"], m["command_rate"]))
    cores = os.cpu_count() or 1
    cpu_share = together["cpu_time"] / together["wall_time"]
    ok_rt = together["max_lag_s"] <= max_lag and overruns == 0 and late == 0
    ok_err = abs(worst_ratio - 1) <= tolerance and abs(worst_heading - 1) <= tolerance
    closest = together.get("closest")
    overall = (
        "N=%d: wall %.1f s for %.1f s simulated, CPU %.1f s (%.2f of %d cores), sim clock at "
        "most %.1f ms behind (the world paused %d times, %.0f ms in all), %d overruns, %d late "
        "actions (%d poses waited for a solve ahead), %d contacts%s; worst RMS heading "
        "ratio together/alone %.3f, worst RMS cross-track ratio "
        "%.3f (%s): real time %s, errors %s" % (
            n, together["wall_time"], together["sim_time"], together["cpu_time"], cpu_share,
            cores, 1e3 * together["max_lag_s"], together["stalls"],
            1e3 * together["stalled_s"], overruns, late, waits,
            len(together["contacts"]),
            (", closest pair %s-%s %.3f m (clearance %.3f m)" % (
                closest["a"], closest["b"], closest["distance"], closest["clearance"])
             if closest else ""), worst_heading,
            worst_ratio, worst_name, "holds" if ok_rt else "FAILS",
            "within %d %%" % round(100 * tolerance) if ok_err else "NOT within %d %%"
            % round(100 * tolerance)))
    return rows, overall, ok_rt and ok_err


HEADER = ("  robot    RMS mm  alone   ratio  mm/s  median   max ms  solves overr  late  cmd/s\n"
          "                                        solve ms")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fleet", default=os.path.join(fleet_file.CONFIG, "fleet.yaml"),
                        help="the fleet file [config/fleet.yaml]")
    parser.add_argument("--sizes", default="1,5,10,20,50", help="the N to run [1,5,10,20,50]")
    parser.add_argument("--duration", type=float, default=60.0,
                        help="s each robot is driven [60]")
    parser.add_argument("--command-period", type=float, default=None,
                        help="s per command for every robot (0: a new one at every pose, with "
                             "the every-pose MDP parameters) [the fleet file's]")
    parser.add_argument("--max-lag", type=float, default=0.05,
                        help="s the simulated clock may fall behind the wall clock [0.05]")
    parser.add_argument("--tolerance", type=float, default=0.10,
                        help="relative RMS difference together/alone allowed [0.10]")
    parser.add_argument("--deadline", type=float, default=None,
                        help="s from a solve's request to its action at the robot, alone and "
                             "together [0.025 (three 120 Hz frames) with a command period; "
                             "1/120 (one frame, before the next pose) at every pose]")
    parser.add_argument("--json", help="also write every run's numbers to this file")
    parser.add_argument("--quiet", action="store_true", help="no per-robot rows")
    args = parser.parse_args(argv)
    fleet = fleet_file.load_fleet_or_say(args.fleet, "fleet_experiment")
    if fleet is None:
        return 1
    sizes = [int(s) for s in args.sizes.split(",")]
    if args.deadline is None:
        args.deadline = 1 / 120.0 if args.command_period == 0 else 0.025
    if max(sizes) > len(fleet["robots"]):
        print("fleet_experiment: N=%d but %s has %d robots" % (
            max(sizes), args.fleet, len(fleet["robots"])), file=sys.stderr)
        return 1
    everything, verdicts = [], []
    with tempfile.TemporaryDirectory(prefix="fleet_experiment_") as work:
        # Alone: every robot of the largest N once (each is the same robot at every N).
        biggest = run_file(fleet["robots"][:max(sizes)], args.duration, args.command_period,
                           args.deadline)
        print("alone: %d robots, %.0f s each, solves charged ..." % (max(sizes), args.duration),
              flush=True)
        alone = run(biggest, True, work)
        amortised = planner_per_pose(biggest, alone, work)
        if amortised:
            print(amortised, flush=True)
        for n in sizes:
            print("together: N=%d in real time (%.0f s) ..." % (n, args.duration + 1), flush=True)
            # The first n robots of the same run file: robot k's start delay
            # depends on k only, so each is its run alone.
            together = run(dict(biggest, robots=biggest["robots"][:n]), False, work)
            rows, overall, ok = summarise(n, together, alone, args.max_lag, args.tolerance)
            if not args.quiet:
                print(HEADER)
                print("\n".join(rows))
            print(overall, flush=True)
            verdicts.append((n, ok, overall))
            everything.append({"n": n, "together": together})
    print("\nsummary (%s, %.0f s per robot, deadline %.1f ms, command period %s):" % (
        os.path.basename(args.fleet), args.duration, 1e3 * args.deadline,
        "the fleet file's" if args.command_period is None else "%g s" % args.command_period))
    if amortised:
        print("  " + amortised)
    for n, ok, overall in verdicts:
        print("  " + overall)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"alone": alone, "runs": everything}, f, indent=1)
    return 0 if all(ok for _, ok, _ in verdicts) else 3
