"""Joint identification of a plant from its collection bags: indirect
inference (Gourieroux, Monfort and Renault 1993) with a local linear
synthetic likelihood (the simulate-and-match idea of BayesSim, Ramos et al.
2019; Wood 2010).

fit_plant's closed-form estimators are statistics of the bag, each biased by
the other effects (a lurch drags the correlation time down, a draining
battery slows the table) and by their own construction (the stop statistic
weighs the spin-down at about a third). Here they are the summary statistics. Around a
centre (first the closed-form values), candidate plants are drawn in a box,
each collected by prismbot_sim_collect with the bag's own command design (its
levels, its steps per pair, its step length) on a few seeds and identified by
the same code. A linear model of every statistic on every parameter, fitted
to those collections, is solved for the parameters whose statistics are the
bag's: the effects' cross-talk is in the model, so none is counted twice or
left biased. A second round, centred on that answer in a narrower box,
refines it. The standard errors are the statistics' scatter about the model
(what one bag scatters by, had it come from the twin) carried through the
model's inverse. A parameter whose 2-SE interval spans its whole plausible
range (PLAUSIBLE), or whose statistic does not move with it, is written as
unknown with the reason.

The table is the bag's, as the plant solver makes a plant give its table
back whatever its effects, save one: the battery. The file's table means the
robot at the charge the collection started with (the plant's battery drains
from there, and the solver solves without it). So where a drain is
identified, the twin is collected on the same seeds with its battery on and
off, and the difference (the drain's share of a collection's table, nearly
free of the noise both share) is added to the bag's table: the twin,
collected the same way, gives the bag's average table back, the drain
counted once."""
import copy
import math
import os
import tempfile
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import yaml

from prismbot.plant import sim_collect as sim_collect_run
from prismbot.plant.fit_plant import (DRIFT_PER_DRAIN, Estimate, drain_limit, identify,
                                      set_battery, set_delays)

SEEDS_FROM = 1001  # the simulations' seeds: SEEDS_FROM .. SEEDS_FROM + n - 1

# Plausible ranges (the parameter's own units): an interval wider than the
# range is no identification. Delays: a radio hop and motor spin-up, up to a
# few tens of ms on any rig; drain: a full charge in 2 minutes at the most.
PLAUSIBLE = {"noise_tau": (0.01, 5.0), "onset": (0.0, 0.05), "stop": (0.0, 0.05),
             "drain": (0.0, 0.5), "lurch_period": (0.2, 2.0), "lurch_depth": (0.0, 1.0)}


class Parameter:
    """One identified parameter: its statistic in fit_plant's estimates, the
    transform it is matched in (log for a time scale), and its design step
    (the half-width of the first round's box, in that space)."""

    def __init__(self, name, statistic, step, log=False, sign=1.0, start=1.0, high=None):
        self.name, self.statistic, self.step, self.log, self.sign = (
            name, statistic, step, log, sign)
        self.start = start  # the first centre: the statistic times this
        self.lo, self.hi = PLAUSIBLE[name]
        if high is not None:
            self.hi = min(self.hi, high)

    def stat(self, found):
        """The statistic in the matched space, or nan where the collection cannot tell."""
        e = found[self.statistic]
        if not e.known():
            return float("nan")
        v = self.sign * e.value
        if self.log:
            return math.log(v) if v > 0 else float("nan")
        return float(v)

    def to_value(self, x):
        return math.exp(x) if self.log else x

    def to_space(self, v):
        return math.log(v) if self.log else v


def apply(doc, values):
    """A plant document with the parameters' values (their own units) set."""
    doc = copy.deepcopy(doc)
    if "noise_tau" in values:
        doc.setdefault("noise", {}).update(enabled=True, tau=float(values["noise_tau"]))
    if "onset" in values or "stop" in values:
        set_delays(doc, values["onset"], values["stop"])
    if "drain" in values:
        set_battery(doc, values["drain"])
    if "lurch_period" in values:
        doc.setdefault("lurch", {}).update(enabled=True, period=float(values["lurch_period"]),
                                           depth=float(np.clip(values["lurch_depth"], 0.0, 1.0)))
    return doc


def collection_design(steps, dt, run=None):
    """The bag's command design as prismbot_sim_collect's options: its PWM
    levels, its usable steps per pair (the fewest any pair has), its step and
    its delay probes (their full-speed steps)."""
    levels = sorted({float(v) for v in steps.left} | {float(v) for v in steps.right})
    pairs = {}
    for l, r in zip(steps.left, steps.right):
        pairs[(l, r)] = pairs.get((l, r), 0) + 1
    probes = 0
    if run is not None and run.excitation is not None and len(run.excitation.t):
        v = run.excitation.values
        probes = int(np.sum((v[:, -1] > 0) & (v[:, :-3].sum(axis=1) > 0)))
    return ["--levels", ",".join("%d" % v for v in levels), "--repeats",
            str(min(pairs.values())), "--step", "%g" % dt, "--delay-probes", str(probes)]


def collect_and_identify(job):
    """One simulated collection of a plant file, identified by fit_plant's
    estimators: (cells, estimates, robot seconds). The bag is removed."""
    sim_collect, design, dt, sharpness, lurch_periods, plant, seed, bag = job
    sim_collect_run.collect(sim_collect, plant, bag, seed, design)
    try:
        cells, found, _, run = identify([bag], dt, lurch_sharpness=sharpness,
                                        lurch_periods=lurch_periods)
    finally:
        os.remove(bag)
    return cells, found, run.command_seconds()


class Simulator:
    """Collects candidate plants with prismbot_sim_collect, with the bag's
    design, and identifies each collection with fit_plant's estimators."""

    def __init__(self, sim_collect, design, dt, runs, sharpness, lurch_periods, folder,
                 workers=None):
        self.sim_collect, self.design, self.dt, self.runs = sim_collect, design, dt, runs
        self.sharpness, self.lurch_periods, self.folder = sharpness, lurch_periods, folder
        self.workers = workers or max(1, os.cpu_count() or 1)
        self.count = 0
        self.seconds = 0.0  # robot time simulated

    def collect_many(self, docs, tag, first_seed=SEEDS_FROM, paired=False, runs=None):
        """Per plant document, its collections (fit_plant's cells and
        estimates of each): `runs` of them [the simulator's], each plant on
        its own seeds from first_seed on (paired: every plant on the same
        seeds). The first of each (which solves and caches its plant) run in
        parallel, then the rest."""
        runs = runs or self.runs
        plants = []
        for i, d in enumerate(docs):
            plants.append(os.path.join(self.folder, "%s_%d.yaml" % (tag, i)))
            with open(plants[-1], "w") as f:
                yaml.safe_dump(d, f)
        jobs = [[(self.sim_collect, self.design, self.dt, self.sharpness, self.lurch_periods,
                  plant, seed, os.path.join(self.folder, "%s_%d_%d.bag" % (tag, i, seed)))
                 for seed in range(first_seed + (0 if paired else i) * runs,
                                   first_seed + ((0 if paired else i) + 1) * runs)]
                for i, plant in enumerate(plants)]
        with ProcessPoolExecutor(self.workers) as pool:
            first = list(pool.map(collect_and_identify, [j[0] for j in jobs]))
            rest = list(pool.map(collect_and_identify, [x for j in jobs for x in j[1:]]))
        out = []
        for i in range(len(plants)):
            res = [first[i]] + rest[i * (runs - 1):(i + 1) * (runs - 1)]
            self.count += len(res)
            self.seconds += sum(r[2] for r in res)
            out.append([(r[0], r[1]) for r in res])
        return out


def table_of(cells):
    return {(c.left, c.right): (np.asarray(c.mean, float), np.asarray(c.std, float), c.n)
            for c in cells}


def set_table(doc, table):
    doc = copy.deepcopy(doc)
    for c in doc["table"]["cells"]:
        mean, std = table[(c["left"], c["right"])]
        c["mean"] = [float(v) for v in mean]
        c["std"] = [float(v) for v in std]
    return doc


# The stop statistic (the distance a robot still covers after a stop command,
# over its speed before) weighs the command latency about STOP_WEIGHTS[0] and
# the spin-down about STOP_WEIGHTS[1]: the motors' speed decays with tau_down,
# but the step length is convex in the PWM (Table 5.1: 10000 barely moves), so
# the robot stands still well before its motors do. So the stop steps pin that
# weighted carry-over, not latency + spin-down, and the split is not in the
# frames: the sum is written as the range the carry-over leaves. Measured on
# the nominal table (test/pytest/test_delay_identifiability.py checks them);
# another table weighs them otherwise, so the range allows each weight
# STOP_WEIGHT_SPREAD either way (over the test's robots: 0.77-0.81 and 0.32-0.36).
STOP_WEIGHTS = (0.8, 0.35)
STOP_WEIGHT_SPREAD = 0.15


def stop_sum_range(stop, onset):
    """The stop estimate (the twin's latency + spin-down, matched with the
    latency set_delays takes) as unknown, with the range of sums that give the
    same carry-over for any latency from 0 to the command-to-motion delay
    (its upper 2-SE end; unknown: any latency the carry-over allows). Both in
    s."""
    w_lat, w_down = STOP_WEIGHTS
    on = max(onset.value, 0.0) if onset.known() else math.inf

    def carry_over(s):  # set_delays' latency: half the shorter sum
        lat = 0.5 * min(on, max(s, 0.0))
        return w_lat * lat + w_down * max(s - lat, 0.0)
    c_lo, c_hi = carry_over(stop.value - 2 * stop.se), carry_over(stop.value + 2 * stop.se)
    # The shortest sum: the most latency the carry-over allows, both weights
    # at their highest; the longest: no latency, the spin-down's at its lowest.
    w_lat_hi, w_down_hi = (w * (1 + STOP_WEIGHT_SPREAD) for w in STOP_WEIGHTS)
    lat_max = c_lo / w_lat_hi
    if onset.known():
        lat_max = min(max(onset.value + 2 * onset.se, 0.0), lat_max)
    lo = lat_max + (c_lo - w_lat_hi * lat_max) / w_down_hi
    hi = c_hi / (w_down * (1 - STOP_WEIGHT_SPREAD))
    why = ("the stop steps pin a carry-over of %.2f-%.2f ms (the twin's, matched to the bag), "
           "about %.2f x latency + %.2f x spin-down, not their sum: the robot stands still "
           "before its motors do, and the split is unknown. With the latency anywhere from 0 "
           "to the command-to-motion delay, latency + spin-down lies in %.1f-%.1f ms"
           % (1e3 * c_lo, 1e3 * c_hi, w_lat, w_down, 1e3 * lo, 1e3 * hi))
    return Estimate(None, None, why, stop.n, bounds=(lo, hi))


def parameters_to_match(found, run_seconds=None):
    """The parameters this bag's statistics can move: the correlation time
    always, the delays where the bag has still-to-moving and stop steps, the
    drain where the step length drifts down beyond twice its standard error,
    the lurch where one was found. Returns (parameters, {name: why not})."""
    params = [Parameter("noise_tau", "noise_tau", 0.4, log=True)]
    left = {}
    if found["onset"].known() and found["stop"].known():
        params += [Parameter("onset", "onset", 0.005), Parameter("stop", "stop", 0.003)]
    else:
        left["onset"] = left["stop"] = found["onset"].how if not found["onset"].known() \
            else found["stop"].how
    d = found["drift"]
    if d.known() and d.value < -2 * d.se:
        # Drains that empty the battery before the collection ends make the
        # drift stop following them (a battery runs down to its end factor and
        # stays there): the box stays below (fit_plant.drain_limit).
        start = abs(d.value) / DRIFT_PER_DRAIN
        params.append(Parameter("drain", "drift", max(0.5 * start, 3 * d.se), sign=-1.0,
                                start=1.0 / DRIFT_PER_DRAIN,
                                high=drain_limit(run_seconds) if run_seconds else None))
    elif d.known():
        left["drain"] = ("no drift of the step length: %.4f +- %.4f per min, within twice its "
                         "standard error of none; the battery is off" % (d.value, d.se))
    else:
        left["drain"] = d.how
    if found["lurch_period"].known() and found["lurch_depth"].known():
        params += [Parameter("lurch_period", "lurch_period",
                             max(3 * found["lurch_period"].se, 0.02 * found["lurch_period"].value)),
                   Parameter("lurch_depth", "lurch_depth", 0.05)]
    else:
        left["lurch_period"] = left["lurch_depth"] = found["lurch_period"].how
    return params, left


def start_values(params, found):
    return {p.name: clip(p, p.start * p.sign * found[p.statistic].value) for p in params}


def clip(p, value):
    return float(np.clip(value, max(p.lo, 1e-4), p.hi))


def start_charge_table(doc, bag_table, simulator, log):
    """The table at the collection's starting charge: the bag's plus the
    drain's share of a collection's table, from the twin (doc, whose table is
    the bag's) collected on the same seeds with its battery on and off.
    Returns (table, its standard errors)."""
    off = copy.deepcopy(doc)
    off["battery"]["enabled"] = False
    res_on, res_off = simulator.collect_many([doc, off], "battery", paired=True,
                                             runs=max(simulator.runs, 6))
    diffs = {}
    for (c_on, _), (c_off, _) in zip(res_on, res_off):
        t_on, t_off = table_of(c_on), table_of(c_off)
        for k in bag_table:
            diffs.setdefault(k, []).append(
                np.concatenate([t_off[k][0] - t_on[k][0], t_off[k][1] - t_on[k][1]]))
    table, se = {}, {}
    for k, (mean, std, n) in bag_table.items():
        d = np.array(diffs[k])
        table[k] = (mean + d[:, :3].mean(axis=0), std + d[:, 3:].mean(axis=0))
        se[k] = np.sqrt(std ** 2 / max(n, 1) + d[:, :3].var(axis=0, ddof=1) / len(d))
    moving = [np.hypot(*bag_table[k][0][:2]) for k in bag_table]
    k_fast = list(bag_table)[int(np.argmax(moving))]
    log("  the drain's share of the table: %+.2f %% of the fastest pair's step"
        % (100 * np.hypot(*(table[k_fast][0][:2])) / np.hypot(*bag_table[k_fast][0][:2]) - 100))
    return table, se


class Round:
    """One round of the design: candidates in a box about a centre, their
    collections' statistics, and the linear model of each statistic on the
    parameters (in their matched spaces)."""

    def __init__(self, params, centre, scale, candidates, rng):
        self.params = params
        p = len(params)
        centre = np.array(centre, float)
        for j, q in enumerate(params):  # the box inside the plausible range
            lo, hi = (q.to_space(max(v, 1e-4)) if q.log else v for v in (q.lo, q.hi))
            half = scale * q.step
            centre[j] = min(max(centre[j], lo + half), hi - half) if hi - lo > 2 * half \
                else 0.5 * (lo + hi)
        self.centre = centre
        # A Latin hypercube in [-1, 1]^p (each parameter's range cut evenly),
        # the centre itself the first candidate.
        z = np.zeros((candidates, p))
        for j in range(p):
            z[1:, j] = (rng.permutation(candidates - 1) + 0.5) / (candidates - 1) * 2 - 1
        self.x = np.array([[centre[j] + scale * params[j].step * z[i, j] for j in range(p)]
                           for i in range(candidates)])

    def values(self, i):
        return {q.name: q.to_value(self.x[i, j]) for j, q in enumerate(self.params)}


# The binding's prior, in design steps: a statistic follows its own parameter
# with a slope of 1 +- PRIOR_OWN_SD (the stop delay's is about a third: the
# collections must be able to say so), another's with 0 +- PRIOR_CROSS_SD.
PRIOR_OWN_SD = 1.0
PRIOR_CROSS_SD = 0.5


def binding(params, rows_x, rows_s, centre):
    """The binding function, linear about `centre`: each statistic on every
    parameter, fitted to the simulated collections with a Gaussian prior on
    the slopes (in units of the parameters' design steps: its own parameter
    1 +- PRIOR_OWN_SD, another's 0 +- PRIOR_CROSS_SD), so that cross-talk
    the collections do not resolve stays near none. Returns (statistics at
    the centre, slopes (statistic x parameter), the collections' residual
    covariance, the slopes' posterior standard deviations, rows used, and the
    intercept's variance factor)."""
    steps = np.array([q.step if q.step > 0 else 1.0 for q in params])
    z = (rows_x - centre) / steps
    ok = np.isfinite(rows_s).all(axis=1)
    X = np.hstack([np.ones((ok.sum(), 1)), z[ok]])
    S = rows_s[ok]
    p = len(params)
    coef_ols, *_ = np.linalg.lstsq(X, S, rcond=None)
    resid = S - X @ coef_ols
    var = np.maximum(np.sum(resid ** 2, axis=0) / max(len(S) - p - 1, 1), 1e-30)
    b, A, sd_a = np.zeros(p), np.zeros((p, p)), np.zeros((p, p))
    for i in range(p):
        # Prior in the statistic's own step units: slope mean step_i on its own parameter.
        mean = np.zeros(p + 1)
        mean[1 + i] = steps[i]
        prec = np.zeros(p + 1)
        prec[1:] = 1.0 / (PRIOR_CROSS_SD * steps[i]) ** 2
        prec[1 + i] = 1.0 / (PRIOR_OWN_SD * steps[i]) ** 2
        post_prec = X.T @ X / var[i] + np.diag(prec)
        post_cov = np.linalg.inv(post_prec)
        coef = post_cov @ (X.T @ S[:, i] / var[i] + prec * mean)
        b[i] = coef[0]
        A[i] = coef[1:] / steps
        sd_a[i] = np.sqrt(np.diag(post_cov)[1:]) / steps
    resid = S - b - z[ok] @ (A * steps).T
    cov = resid.T @ resid / max(len(S) - p - 1, 1)
    xtx_inv = np.linalg.inv(X.T @ X + 1e-9 * np.eye(p + 1))
    return b, A, cov, sd_a, int(ok.sum()), float(xtx_inv[0, 0])


def match(base_doc, found, cells, simulator, rounds=2, candidates=8, log=print,
          run_seconds=None):
    """The joint fit: the plant document matched, per parameter an Estimate
    (value and standard error in its own units, or unknown and why), the
    table's standard errors per pair, and the Gaussian posterior of the
    parameters the bag moves (their names, the space each is matched in,
    mean and covariance there), or None."""
    params, left = parameters_to_match(found, run_seconds)
    names = [p.name for p in params]
    target = np.array([p.stat(found) for p in params])
    bag_table = table_of(cells)
    values = start_values(params, found)
    centre = np.array([p.to_space(values[p.name]) for p in params])
    rng = np.random.default_rng(20)
    all_x, all_s = [], []  # every round's candidates and statistics: one binding
    log("joint fit: %s; %d rounds of %d candidates x %d simulated collections"
        % (", ".join(names), rounds, candidates, simulator.runs))
    for r in range(rounds):
        design = Round(params, centre, 1.0 / (1 + r), candidates, rng)
        centre = design.centre
        docs = [apply(base_doc, design.values(i)) for i in range(candidates)]
        results = simulator.collect_many(docs, "round%d" % r,
                                         SEEDS_FROM + r * candidates * simulator.runs)
        for i, res in enumerate(results):
            for _, found_i in res:
                all_x.append(design.x[i])
                all_s.append([p.stat(found_i) for p in params])
        b, A, cov, sd_a, n, b_var = binding(params, np.array(all_x), np.array(all_s), centre)
        # A parameter whose own statistic does not move with it (its slope
        # within twice its posterior spread of none) stays where it is.
        moving = [j for j in range(len(params)) if abs(A[j, j]) > 2 * sd_a[j, j]]
        x = centre.copy()
        if moving:
            Am = A[np.ix_(moving, moving)]
            x[moving] = centre[moving] + np.linalg.solve(Am, (target - b)[moving])
        for j, q in enumerate(params):
            x[j] = q.to_space(clip(q, q.to_value(x[j])))
        log("  round %d (%d collections): %s" % (r, n, ", ".join(
            "%s %.4g" % (q.name, q.to_value(x[j])) for j, q in enumerate(params))))
        centre = x
    # Uncertainty: one bag's scatter about the binding (cov) and the binding's
    # own at the answer (b_var, in collections), through its inverse.
    estimates = {}
    if moving:
        Ainv = np.linalg.inv(A[np.ix_(moving, moving)])
        cov_x = Ainv @ (cov[np.ix_(moving, moving)] * (1.0 + b_var)) @ Ainv.T
    for j, q in enumerate(params):
        lo_hi = (q.lo, q.hi)
        if j not in moving:
            estimates[q.name] = Estimate(None, None, "its statistic %s does not move with it "
                                         "(slope %.2g +- %.2g over %d simulated collections)"
                                         % (q.statistic, A[j, j], sd_a[j, j], n))
            continue
        se_space = math.sqrt(max(cov_x[moving.index(j), moving.index(j)], 0.0))
        value = q.to_value(x[j])
        low, high = q.to_value(x[j] - 2 * se_space), q.to_value(x[j] + 2 * se_space)
        se = (high - low) / 4.0
        if low <= lo_hi[0] and high >= lo_hi[1]:
            estimates[q.name] = Estimate(None, None, "%.4g +- %.2g spans the whole plausible "
                                         "range %g-%g" % (value, se, lo_hi[0], lo_hi[1]))
            continue
        estimates[q.name] = Estimate(value, se, "joint: linear synthetic likelihood over %d "
                                     "simulated collections (statistic %s, slope %.2f +- %.2f)"
                                     % (n, q.statistic, A[j, j], sd_a[j, j]), n)
    for name, why in left.items():
        estimates[name] = Estimate(None, None, why)
    final = {q.name: q.to_value(x[j]) for j, q in enumerate(params)}
    # A parameter said unknown goes back to the base plant's value; the stop
    # sum is unknown only as a sum: the twin keeps the carry-over it matched.
    unknown = [nm for nm in final if not estimates[nm].known()]
    if estimates.get("stop") is not None and estimates["stop"].known():
        estimates["stop"] = stop_sum_range(estimates["stop"], estimates["onset"])
    table = {k: (v[0], v[1]) for k, v in bag_table.items()}
    table_se = {k: v[1] / math.sqrt(max(v[2], 1)) for k, v in bag_table.items()}
    if "drain" in final and estimates["drain"].known():
        table, table_se = start_charge_table(apply(base_doc, final), bag_table, simulator, log)
    doc = apply(set_table(base_doc, table), final)
    if "onset" in unknown or "stop" in unknown:
        for key in ("latency", "spin_up"):
            doc[key] = dict(base_doc.get(key, {}))
    if "drain" in unknown or "drain" not in final:
        doc["battery"] = dict(base_doc.get("battery", {}), enabled=False)
    if "lurch_period" in unknown or "lurch_depth" in unknown or "lurch_period" not in final:
        doc["lurch"] = dict(base_doc.get("lurch", {}), enabled=False)
    if "noise_tau" in unknown:
        doc["noise"] = dict(base_doc.get("noise", {}))
    posterior = None
    if moving:
        posterior = {"parameters": [params[j].name for j in moving],
                     "space": ["log" if params[j].log else "value" for j in moving],
                     "mean": [float(x[j]) for j in moving],
                     "covariance": [[float(v) for v in row] for row in cov_x]}
    return doc, estimates, table_se, posterior


def run_match(base_doc, found, cells, steps, dt, sim_collect, runs=3, rounds=2, candidates=8,
              sharpness=4.0, log=print, run=None):
    """match() with a simulator built from the bag's design (run: the bag's
    recorded run, for its delay probes), in a temporary folder."""
    design = collection_design(steps, dt, run)
    if found["lurch_period"].known():
        p = found["lurch_period"].value
        periods = (max(0.8 * p, 0.1), 1.25 * p)
    else:
        periods = None  # no lurch in the bag: none is simulated or searched
    with tempfile.TemporaryDirectory(prefix="fit_plant_joint_") as folder:
        sim = Simulator(sim_collect, design, dt, runs, sharpness, periods, folder)
        doc, estimates, table_se, posterior = match(
            base_doc, found, cells, sim, rounds, candidates, log,
            run.command_seconds() if run is not None else None)
    log("joint fit: %d simulated collections, %.0f min of simulated robot time"
        % (sim.count, sim.seconds / 60.0))
    return doc, estimates, table_se, sim.count, posterior
