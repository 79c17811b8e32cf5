"""The baseline for prismbot_bench_mdp: the same finite-horizon backup in plain
numpy, on a problem the C++ benchmark exported. Prints JSON with its timings and
the largest difference from the C++ values (relative, for values above 1)."""
import argparse
import json
import os
import sys
import time

import numpy as np


def load(folder):
    with open(os.path.join(folder, "meta.json")) as f:
        meta = json.load(f)
    s, a, k = meta["states"], meta["actions"], meta["entries"]
    idx = np.fromfile(os.path.join(folder, "successors.int32"), dtype=np.int32).reshape(a, s, k)
    prob = np.fromfile(os.path.join(folder, "probabilities.float64")).reshape(a, s, k)
    state_cost = np.fromfile(os.path.join(folder, "state_cost.float64"))
    action_cost = np.fromfile(os.path.join(folder, "action_cost.float64"))
    expected = np.fromfile(os.path.join(folder, "value_cpp.float64"))
    return meta, idx, prob, state_cost, action_cost, expected


def solve(idx, prob, state_cost, action_cost, discount, horizon):
    value = np.zeros(len(state_cost))
    for _ in range(horizon):
        q = action_cost[:, None] + discount * (prob * value[idx]).sum(axis=2)  # actions x states
        value = state_cost + q.min(axis=0)
    return value


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("folder", help="the problem prismbot_bench_mdp exported")
    p.add_argument("repeats", type=int, help="solves to time")
    args = p.parse_args(argv)
    folder, repeats = args.folder, args.repeats
    meta, idx, prob, state_cost, action_cost, expected = load(folder)
    times, value = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        value = solve(idx, prob, state_cost, action_cost, meta["discount"], meta["horizon"])
        times.append(time.perf_counter() - t0)
    times.sort()
    print(json.dumps({"median_s": times[len(times) // 2],
                      "p95_s": times[min(len(times) - 1, int(0.95 * len(times)))],
                      "max_rel_diff": float((np.abs(value - expected) / np.maximum(1.0, np.abs(value))).max())}))


if __name__ == "__main__":
    sys.exit(main())
