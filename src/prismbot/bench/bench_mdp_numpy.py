"""The numpy baselines of prismbot_bench_mdp: the planner's finite-horizon
backup of every state, on a problem the C++ benchmark exported (its separable
kernels: a turn mix per action, then a plane kernel per heading and action,
with the edge clamp), written the fastest ways numpy and scipy allow, all in
float32 and without padding every state-action to the longest stencil:

  slices   shifted slices of the edge-padded value volume, one multiply-add
           per distinct kernel offset and action over all headings at once
  csr      per action, two sparse products: the turn mix, then the plane kernel
  stacked  one sparse product per step with every action's merged kernel
           stacked (the fewest numpy calls; the most memory)

Prints JSON: per variant its median and p95 over the timed solves and the
largest difference from the C++ values (relative, for values above 1)."""
import argparse
import json
import os
import sys
import time

import numpy as np
import scipy.sparse as sp


def load(folder):
    with open(os.path.join(folder, "meta.json")) as f:
        meta = json.load(f)

    def raw(name, dtype):
        return np.fromfile(os.path.join(folder, name), dtype=dtype)

    counts = raw("plane_count.int32", np.int32)
    plane = np.split(np.stack([raw("plane_dx.int32", np.int32), raw("plane_dy.int32", np.int32),
                               raw("plane_p.float64", np.float64)], axis=1), np.cumsum(counts)[:-1])
    hcounts = raw("head_count.int32", np.int32)
    heading = np.split(np.stack([raw("head_dh.int32", np.int32), raw("head_p.float64", np.float64)],
                                axis=1), np.cumsum(hcounts)[:-1])
    problem = dict(meta, plane=plane, heading=heading,
                   state_cost=raw("state_cost.float64", np.float64),
                   action_cost=raw("action_cost.float64", np.float64),
                   expected=raw("value_cpp.float64", np.float64))
    return problem


class Slices:
    """Shifted slices: the value volume (headings, rows, cells) padded by the
    edge value, each distinct (dx, dy) of an action's kernels one slice."""

    def __init__(self, p):
        nh, ny, nx, a = p["nh"], p["ny"], p["nx"], p["actions"]
        self.shape = (nh, ny, nx)
        self.m = max(1, max(int(np.abs(k[:, :2]).max()) for k in p["plane"]))
        self.cost = p["state_cost"].reshape(self.shape).astype(np.float32)
        self.action_cost = p["action_cost"].astype(np.float32)
        self.discount = np.float32(p["discount"])
        self.horizon = p["horizon"]
        self.turns, self.offsets = [], []
        for act in range(a):
            self.turns.append([(int(dh), np.float32(w)) for dh, w in p["heading"][act]])
            by_offset = {}
            for ih in range(nh):
                for dx, dy, w in p["plane"][ih * a + act]:
                    weights = by_offset.setdefault((int(dx), int(dy)), np.zeros((nh, 1, 1), np.float32))
                    weights[ih] += w
            self.offsets.append([(dx, dy, w * self.discount) for (dx, dy), w in by_offset.items()])

    def solve(self):
        nh, ny, nx = self.shape
        m = self.m
        v = np.zeros(self.shape, np.float32)
        for _ in range(self.horizon):
            padded = np.pad(v, ((0, 0), (m, m), (m, m)), mode="edge")
            best = np.full(self.shape, np.inf, np.float32)
            for act, (turn, offsets) in enumerate(zip(self.turns, self.offsets)):
                mixed = sum(w * np.roll(padded, -dh, axis=0) for dh, w in turn)
                q = np.full(self.shape, self.action_cost[act], np.float32)
                for dx, dy, w in offsets:
                    q += w * mixed[:, m + dy:m + dy + ny, m + dx:m + dx + nx]
                np.minimum(best, q, out=best)
            v = self.cost + best
        return v.ravel()


def kernel_matrices(p):
    """Per action the turn mix T and the plane kernel P as sparse S x S matrices (edge clamp)."""
    nh, ny, nx, a = p["nh"], p["ny"], p["nx"], p["actions"]
    s = nh * ny * nx
    ih, iy, ix = np.meshgrid(np.arange(nh), np.arange(ny), np.arange(nx), indexing="ij")
    ih, iy, ix = ih.ravel(), iy.ravel(), ix.ravel()
    index = lambda h, y, x: (h * ny + y) * nx + x
    turn, plane = [], []
    for act in range(a):
        rows, cols, vals = [], [], []
        for dh, w in p["heading"][act]:
            rows.append(np.arange(s)), cols.append(index((ih + int(dh)) % nh, iy, ix))
            vals.append(np.full(s, w))
        turn.append(sp.csr_matrix((np.concatenate(vals).astype(np.float32),
                                   (np.concatenate(rows), np.concatenate(cols))), shape=(s, s)))
        rows, cols, vals = [], [], []
        for h in range(nh):
            here = np.flatnonzero(ih == h)
            for dx, dy, w in p["plane"][h * a + act]:
                rows.append(here)
                cols.append(index(h, np.clip(iy[here] + int(dy), 0, ny - 1),
                                  np.clip(ix[here] + int(dx), 0, nx - 1)))
                vals.append(np.full(len(here), w))
        plane.append(sp.csr_matrix((np.concatenate(vals).astype(np.float32),
                                    (np.concatenate(rows), np.concatenate(cols))), shape=(s, s)))
    return turn, plane


class Csr:
    def __init__(self, p, turn, plane):
        self.turn, self.plane = turn, plane
        self.cost = p["state_cost"].astype(np.float32)
        self.action_cost = p["action_cost"].astype(np.float32)
        self.discount, self.horizon = np.float32(p["discount"]), p["horizon"]

    def solve(self):
        v = np.zeros(len(self.cost), np.float32)
        for _ in range(self.horizon):
            best = np.full(len(v), np.inf, np.float32)
            for c, t, k in zip(self.action_cost, self.turn, self.plane):
                np.minimum(best, c + self.discount * (k @ (t @ v)), out=best)
            v = self.cost + best
        return v


class Stacked:
    def __init__(self, p, turn, plane):
        self.matrix = sp.vstack([(k @ t).astype(np.float32) for t, k in zip(turn, plane)]).tocsr()
        self.matrix *= np.float32(p["discount"])
        self.cost = p["state_cost"].astype(np.float32)
        self.action_cost = p["action_cost"].astype(np.float32)[:, None]
        self.horizon, self.actions = p["horizon"], p["actions"]

    def solve(self):
        v = np.zeros(len(self.cost), np.float32)
        for _ in range(self.horizon):
            q = (self.matrix @ v).reshape(self.actions, -1) + self.action_cost
            v = self.cost + q.min(axis=0)
        return v


def time_solves(solver, repeats):
    times, value = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        value = solver.solve()
        times.append(time.perf_counter() - t0)
    times.sort()
    return times, value


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", help="the problem prismbot_bench_mdp exported")
    parser.add_argument("repeats", type=int, help="solves to time per variant")
    args = parser.parse_args(argv)
    p = load(args.folder)
    turn, plane = kernel_matrices(p)
    out = {}
    for name, solver in (("slices", Slices(p)), ("csr", Csr(p, turn, plane)),
                         ("stacked", Stacked(p, turn, plane))):
        times, value = time_solves(solver, args.repeats)
        expected = p["expected"]
        diff = np.abs(value.astype(np.float64) - expected) / np.maximum(1.0, np.abs(expected))
        out[name] = {"median_s": times[len(times) // 2],
                     "p95_s": times[min(len(times) - 1, int(0.95 * len(times)))],
                     "max_rel_diff": float(diff.max())}
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
