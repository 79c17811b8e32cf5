"""Identifies a simulated Prism bot from collection bags (real or simulated):
writes a plant file (the format of config/plant_default.yaml) whose observed
table is the bags' Gaussian table, and whose effects are what the motion at
the motion-capture rate tells: the command-to-motion delay and the stop delay,
the motion-capture jitter, the disturbance's correlation time, a periodic
lurch, and the drift over the run, each with its standard error. What the data
cannot tell is taken from a base plant file and said so. Reads bags offline:
no ROS master."""
import argparse
import functools
import math
import os
import sys

import numpy as np
import scipy.stats
import yaml

from prismbot.bags.bag_steps import BagError, StepExtractor, read_bags, wrap_angle
from prismbot.fitting.gaussian_fit import fit_gaussian_table
from prismbot import share

MOVING = 0.010  # m/s: a pair moving faster than this carries the delay estimates


class Estimate:
    """A value with its standard error (None: the data cannot tell) and how it
    was found; an unknown one may carry the range (lo, hi) the data leave."""

    def __init__(self, value, se, how, n=0, bounds=None):
        self.value, self.se, self.how, self.n, self.bounds = value, se, how, n, bounds

    def known(self):
        return self.value is not None and self.se is not None and np.isfinite(self.se)

    def text(self, unit, scale=1.0):
        if not self.known():
            return "not identifiable: %s" % self.how
        return "%.4g +- %.2g %s (%s, n %d)" % (self.value * scale, self.se * scale, unit, self.how,
                                                self.n)


def frames_of(run, t0, t1):
    """Pose stamps and values in [t0, t1]."""
    t = run.poses.t
    a, b = np.searchsorted(t, t0), np.searchsorted(t, t1, side="right")
    return t[a:b], run.poses.values[a:b]


def along(values, yaw0, origin):
    """Positions in the robot frame of the step's start (x forward, y left)."""
    d = values[:, :2] - origin[:2]
    c, s = math.cos(yaw0), math.sin(yaw0)
    return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)


def step_sequence(run, dt, probes=False):
    """Every commanded step in order: (t0, left, right, usable), with the one before it.
    A two-motor robot's: a plant of more motors comes from its placement
    (plant_from_placement), not from a fit."""
    if run.commands.values.shape[1] != 2:
        raise ValueError("fit_plant identifies two-motor robots; these commands are for %d"
                         % run.commands.values.shape[1])
    ex = StepExtractor(dt)
    return [(t0, pwm[0], pwm[1], usable)
            for t0, pwm, usable in ex.candidate_steps(run, probes=probes)]


def speed_of(cells, dt):
    return {(c.left, c.right): float(np.hypot(c.mean[0], c.mean[1]) / dt) for c in cells}


def mocap_jitter(run, seq, dt):
    """Frame-to-frame jitter from still steps (0/0, from 0.15 s on, when the
    previous command's carry-over is over): the residual of a straight line
    through each step's frames, per axis and in yaw."""
    pos, yaw, n = [], [], 0
    for t0, l, r, _ in seq:
        if l or r:
            continue
        # After the previous command's carry-over has died out.
        t, v = frames_of(run, t0 + 0.15, t0 + dt - 0.01)
        if len(t) < 8:
            continue
        for axis in (0, 1):
            fit = np.polyfit(t - t0, v[:, axis], 1)
            pos.append(v[:, axis] - np.polyval(fit, t - t0))
        fit = np.polyfit(t - t0, np.unwrap(v[:, 2]), 1)
        yaw.append(np.unwrap(v[:, 2]) - np.polyval(fit, t - t0))
        n += 1
    if n < 2:
        none = Estimate(None, None, "no 0/0 step in the bags")
        return none, none
    p, y = np.concatenate(pos), np.concatenate(yaw)
    # Two fitted parameters per line: correct the variance for them.
    dof_p = len(p) - 2 * len(pos)
    dof_y = len(y) - 2 * len(yaw)
    sp, sy = math.sqrt(np.sum(p * p) / dof_p), math.sqrt(np.sum(y * y) / dof_y)
    how = "straight-line residual of still steps"
    return (Estimate(sp, sp / math.sqrt(2 * dof_p), how, n),
            Estimate(sy, sy / math.sqrt(2 * dof_y), how, n))


def onset_and_stop(run, seq, cells, dt):
    """Delay from a command to motion (still -> moving steps: where the straight
    line through the step's motion crosses zero) and from a stop command to
    standing still (moving -> 0/0 steps: the distance still covered over the
    speed before), in s."""
    speed = speed_of(cells, dt)
    onsets, stops = [], []
    for k in range(1, len(seq) - 1):
        t0, l, r, usable = seq[k]
        _, pl, pr, _ = seq[k - 1]
        if not usable:
            continue
        if pl == 0 and pr == 0 and speed.get((l, r), 0.0) > MOVING:
            t, v = frames_of(run, t0 - 0.05, t0 + dt)
            if len(t) < 10:
                continue
            i0 = np.searchsorted(t, t0)
            x = along(v, v[i0, 2], v[i0])
            dist = np.hypot(x[:, 0], x[:, 1])
            late = (t > t0 + 0.1) & (t < t0 + dt - 0.02)
            if late.sum() < 5:
                continue
            slope, icpt = np.polyfit(t[late] - t0, dist[late], 1)
            if slope > MOVING / 2:
                onsets.append(-icpt / slope)
        if l == 0 and r == 0 and speed.get((pl, pr), 0.0) > MOVING:
            t_prev, v_prev = frames_of(run, t0 - dt + 0.1, t0)
            t, v = frames_of(run, t0, t0 + dt)
            if len(t_prev) < 5 or len(t) < 10:
                continue
            x_prev = along(v_prev, v[0, 2], v[0])
            slope = np.polyfit(t_prev - t0, x_prev[:, 0], 1)[0]  # m/s along the robot's x
            x = along(v, v[0, 2], v[0])
            if slope > MOVING / 2:
                stops.append(np.median(x[len(x) // 2:, 0]) / slope)
    out = []
    for vals, how in ((onsets, "line through still-to-moving steps"),
                      (stops, "distance covered after a stop command / speed before")):
        vals = np.array(vals)
        if len(vals) < 3:
            out.append(Estimate(None, None, "fewer than 3 such steps"))
            continue
        # A robust centre: the steps' own noise has heavy tails.
        med = float(np.median(vals))
        mad = float(scipy.stats.median_abs_deviation(vals, scale="normal"))
        out.append(Estimate(med, 1.25 * max(mad, 1e-4) / math.sqrt(len(vals)), how, len(vals)))
    return out[0], out[1]


def velocity_residuals(run, seq, cells, dt, rate):
    """Forward velocity inside moving steps (after their first 0.1 s), less the
    step's own mean: (list of residual series, frame period)."""
    speed = speed_of(cells, dt)
    series = []
    for t0, l, r, usable in seq:
        if not usable or speed.get((l, r), 0.0) <= 2 * MOVING:
            continue
        t, v = frames_of(run, t0 + 0.1, t0 + dt)
        if len(t) < 20 or np.diff(t).max() > 1.5 / rate:
            continue
        x = along(v, v[0, 2], v[0])[:, 0]
        vel = np.diff(x) / np.diff(t)
        series.append(vel - vel.mean())
    return series


def lagged_products(t, y, seg, lags, frame):
    """Per step segment, the sums of y[i] y[i + lag] and their counts for each
    lag (in frames), over frames evenly spaced within the segment."""
    n_seg = int(seg.max()) + 1 if len(seg) else 0
    sums, counts = np.zeros((n_seg, len(lags))), np.zeros((n_seg, len(lags)))
    bounds = np.flatnonzero(np.diff(seg)) + 1
    for k, (a, b) in enumerate(zip(np.r_[0, bounds], np.r_[bounds, len(seg)])):
        ys, ts = y[a:b], t[a:b]
        if len(ys) < 2 or np.diff(ts).max() > 1.5 * frame:
            continue
        for j, lag in enumerate(lags):
            if lag < len(ys):
                sums[k, j] = float(ys[:-lag] @ ys[lag:])
                counts[k, j] = len(ys) - lag
    return sums, counts


def fit_exponential(lag_s, cov):
    """The tau of cov = A exp(-lag / tau) (A free: least squares at each tau of a grid)."""
    grid = np.exp(np.linspace(np.log(0.01), np.log(5.0), 300))
    best, best_err = None, float("inf")
    for tau in grid:
        e = np.exp(-lag_s / tau)
        a = float(e @ cov) / float(e @ e)
        err = float(np.sum((cov - a * e) ** 2))
        if a > 0 and err < best_err:
            best, best_err = float(tau), err
    return best


def velocity_correlation_time(run, seq, cells, dt, rate, lurch_ratio=None, rng_seed=0):
    """The disturbance's correlation time from the autocovariance of the
    forward speed ratio inside moving steps (speed_ratio_series: each pair's
    run-long mean taken off, not the step's own, which would shorten it), at
    lags of 3 frames to 0.3 s: the velocity disturbance's exp(-lag / tau);
    the jitter's differentiated noise reaches 2 frames only. A found lurch's
    own speed ratio (lurch_ratio(t)) comes off first. Standard error by
    resampling the steps."""
    t, y, seg = speed_ratio_series(run, seq, cells, dt, segments=True)
    if len(t) < 200:
        return Estimate(None, None, "fewer than 200 frames inside moving steps")
    if lurch_ratio is not None:
        y = y - lurch_ratio(t)
    frame = 1.0 / rate
    lags = np.arange(3, max(4, int(round(0.3 * rate))) + 1)
    sums, counts = lagged_products(t, y, seg, lags, frame)
    keep = counts[:, 0] > 0
    sums, counts = sums[keep], counts[keep]
    if len(sums) < 10:
        return Estimate(None, None, "fewer than 10 moving steps with unbroken frames")

    def tau_of(weights):
        cov = (weights @ sums) / np.maximum(weights @ counts, 1)
        return fit_exponential(lags * frame, cov)
    tau = tau_of(np.ones(len(sums)))
    rng = np.random.default_rng(rng_seed)
    boot = [tau_of(np.bincount(rng.integers(0, len(sums), len(sums)), minlength=len(sums))
                   .astype(float)) for _ in range(50)]
    boot = [b for b in boot if b is not None]
    how = "autocovariance of the speed inside steps, lags 3 frames to 0.3 s"
    if lurch_ratio is not None:
        how += ", the identified lurch taken off"
    return Estimate(tau, float(np.std(boot)) if boot else None, how, len(sums))


LURCH_PERIODS = (0.2, 2.0)  # s: the search, wider than the plant family's 0.2-0.4 s


def pulse(theta, sharpness):
    """The plant's lurch pulse at phase theta (src/sim/prism_plant.cpp)."""
    return (0.5 + 0.5 * np.cos(theta)) ** sharpness


def pulse_mean(sharpness):
    theta = (np.arange(4096) + 0.5) * 2 * np.pi / 4096
    return float(np.mean(pulse(theta, sharpness)))


def pulse_fundamental(sharpness):
    """The fundamental's amplitude of the lurch pulse over its mean: a lurch
    of depth d moves the speed by d times this at the lurch's frequency."""
    theta = (np.arange(4096) + 0.5) * 2 * np.pi / 4096
    return float(2 * np.mean(pulse(theta, sharpness) * np.cos(theta)) / pulse_mean(sharpness))


def speed_ratio_series(run, seq, cells, dt, segments=False):
    """The robot's forward speed over its command's mean speed, frame by frame,
    inside moving steps (after their first 0.1 s), on the run's own clock:
    (times, ratio - 1). The lurch's phase runs on that clock through every
    step, so the whole run is one (gappy) record of it; dividing by the
    command's mean over the run, not the step's own, keeps a lurch slower
    than a step in it."""
    speed = speed_of(cells, dt)
    ts, vs, keys = [], [], []
    for t0, l, r, usable in seq:
        if not usable or speed.get((l, r), 0.0) <= 2 * MOVING:
            continue
        t, v = frames_of(run, t0 + 0.1, t0 + dt)
        if len(t) < 10:
            continue
        x = along(v, v[0, 2], v[0])[:, 0]
        # Central differences over two frames: the jitter's noise stays moderate
        # below a tenth of the frame rate, where the search looks.
        vel = (x[2:] - x[:-2]) / (t[2:] - t[:-2])
        ts.append(t[1:-1])
        vs.append(vel)
        keys.append((l, r))
    if not ts:
        return (np.array([]), np.array([])) + ((np.array([], int),) if segments else ())
    mean = {}
    for k, v in zip(keys, vs):
        mean.setdefault(k, []).append(v)
    mean = {k: float(np.mean(np.concatenate(v))) for k, v in mean.items()}
    t = np.concatenate(ts)
    ratio = np.concatenate([v / mean[k] - 1.0 for k, v in zip(keys, vs)])
    # The battery's slow drift is no lurch: a cubic in time over the run comes off.
    ratio = ratio - np.polyval(np.polyfit(t - t[0], ratio, 3), t - t[0])
    if segments:
        return t, ratio, np.concatenate([np.full(len(v), k) for k, v in enumerate(vs)])
    return t, ratio


def sinusoid(t, y, f):
    """Least-squares amplitude of y at frequency f, and its standard error from
    the residuals (as if independent: the caller keeps its own margin)."""
    X = np.stack([np.cos(2 * np.pi * f * t), np.sin(2 * np.pi * f * t)], axis=1)
    coef, *_ = np.linalg.lstsq(X, y, rcond=None)
    resid = y - X @ coef
    s2 = float(resid @ resid) / max(len(y) - 2, 1)
    cov = s2 * np.linalg.inv(X.T @ X)
    amp = float(np.hypot(*coef))
    se = float(np.sqrt(max((coef @ cov @ coef) / max(amp * amp, 1e-300), 0.0)))
    return amp, se, float(math.atan2(coef[1], coef[0]))


LURCH_PEAK = 40.0  # the peak's power over the median of its neighbours' for a lurch


def lurch(run, seq, cells, dt, sharpness, periods=LURCH_PERIODS):
    """A periodic lurch from the whole run's speed ratio (speed_ratio_series):
    the Lomb-Scargle periodogram over periods of 0.2 to 2 s, its strongest
    peak refined and a sinusoid fitted there. The disturbance is coloured, so
    the peak is measured against its neighbours (within 20 % of its frequency,
    outside its own width): found when it stands LURCH_PEAK times above their
    median (noise alone reached 14 here); the amplitude's standard error from
    the neighbours' power. Otherwise not identifiable, with the smallest depth
    this bag would have shown: never a confident zero. Returns (period,
    depth) estimates."""
    import scipy.signal
    t, y = speed_ratio_series(run, seq, cells, dt)
    if len(t) < 200:
        none = Estimate(None, None, "fewer than 200 frames inside moving steps")
        return none, none, None
    t0 = float(t[0])
    t = t - t0
    span = float(t[-1])
    f_lo, f_hi = 1.0 / periods[1], 1.0 / periods[0]
    # Frequency steps of a tenth of the run's resolution (1 / span).
    f = np.arange(f_lo, f_hi, 0.1 / span)
    power = scipy.signal.lombscargle(t, y, 2 * np.pi * f, precenter=True)
    i = int(np.argmax(power))
    fine = np.linspace(f[max(i - 1, 0)], f[min(i + 1, len(f) - 1)], 41)
    fine_power = scipy.signal.lombscargle(t, y, 2 * np.pi * fine, precenter=True)
    k = int(np.argmax(fine_power))
    f_peak, p_peak = float(fine[k]), float(fine_power[k])
    near = (np.abs(f - f_peak) < 0.2 * f_peak) & (np.abs(f - f_peak) > 10.0 / span)
    noise = power[near] if near.sum() >= 20 else np.delete(power, i)
    amp, _, phase = sinusoid(t, y, f_peak)
    to_amp2 = amp * amp / max(p_peak, 1e-300)  # periodogram power -> squared amplitude
    se = math.sqrt(to_amp2 * float(np.mean(noise)) / 2)
    fundamental = pulse_fundamental(sharpness)
    ratio = p_peak / float(np.median(noise))
    searched = "periods %.2f-%.2f s over %.0f s of moving frames" % (periods[0], periods[1], span)
    if ratio < LURCH_PEAK:
        limit = math.sqrt(LURCH_PEAK * float(np.median(noise)) * to_amp2) / fundamental
        why = ("no peak among %s (best %.2f s, %.0f x its neighbours' median); a lurch "
               "deeper than %.3f would have shown"
               % (searched, 1.0 / f_peak, ratio, limit))
        return Estimate(None, None, why, len(t)), Estimate(None, None, why, len(t)), None
    period = 1.0 / f_peak
    # The fundamental peaks where the pulse does: the run's clock of one peak.
    peak_time = t0 + phase / (2 * np.pi * f_peak)
    # The peak's frequency to within a tenth of the run's resolution, or its
    # width over the amplitude's signal to noise, whichever is larger.
    se_f = max(0.1 / span, (1.0 / span) * se / amp)
    return (Estimate(period, period ** 2 * se_f, "Lomb-Scargle peak, " + searched, len(t)),
            Estimate(amp / fundamental, se / fundamental,
                     "speed amplitude at the peak / the pulse's fundamental (sharpness %g)"
                     % sharpness, len(t)), peak_time)


def lurch_speed_ratio(period, depth, peak_time, sharpness):
    """The speed ratio a lurch makes, less 1, at run times t: (1 - depth) +
    depth pulse / its mean, as the plant makes it (src/sim/prism_plant.cpp)."""
    mean = pulse_mean(sharpness)

    def ratio(t):
        return depth * (pulse(2 * np.pi * (t - peak_time) / period, sharpness) / mean - 1.0)
    return ratio


def relative_step_lengths(steps, cells, dt):
    """Each moving step's start (s) and its length over its pair's mean, less 1."""
    mean = {(c.left, c.right): c.mean for c in cells}
    t, rel = [], []
    for t0, l, r, d in zip(steps.t0, steps.left, steps.right, steps.delta):
        m = mean.get((l, r))
        if m is None or np.hypot(m[0], m[1]) / dt <= 2 * MOVING:
            continue
        t.append(t0)
        rel.append(np.hypot(d[0], d[1]) / np.hypot(m[0], m[1]) - 1.0)
    return np.array(t), np.array(rel)


def drift(steps, cells, dt):
    """Relative change of the step length per minute over the run (a draining
    battery): each moving step's length over its pair's mean, against time."""
    t, rel = relative_step_lengths(steps, cells, dt)
    if len(t) < 20:
        return Estimate(None, None, "fewer than 20 moving steps")
    slope, se = line_fit((t - np.min(t)) / 60.0, rel)
    return Estimate(slope, se, "step length over its pair's mean against time (per min)", len(t))


def line_fit(x, y):
    """Slope of y on x by least squares, and its standard error."""
    a = np.vstack([x, np.ones_like(x)]).T
    coef, _, _, _ = np.linalg.lstsq(a, y, rcond=None)
    resid = y - a @ coef
    s2 = np.sum(resid ** 2) / max(len(x) - 2, 1)
    return float(coef[0]), math.sqrt(s2 / max(np.sum((x - x.mean()) ** 2), 1e-300))


def battery_voltage(run, steps, cells, dt):
    """The robot's own battery voltage (pm.vbat, a bag's battery topic):
    its fall per minute over the run, and the step length against it (each
    moving step's length over its pair's mean, against the voltage at its
    start: relative per V). The drift identified against the voltage rather
    than the clock: a battery that sags under load and recovers at rest reads
    so. (None, None) without a battery topic."""
    b = run.battery
    if b is None or len(b.t) < 10:
        why = "the bags have no battery topic (sensor_msgs/BatteryState)"
        return Estimate(None, None, why), Estimate(None, None, why)
    t, v = b.t, b.values[:, 0]
    slope, se = line_fit((t - t[0]) / 60.0, v)
    fall = Estimate(slope, se, "battery voltage against time (V per min)", len(t))
    t0, rel = relative_step_lengths(steps, cells, dt)
    inside = (t0 >= t[0]) & (t0 <= t[-1])
    at, rel = np.interp(t0[inside], t, v), rel[inside]
    if len(at) < 20 or np.ptp(at) < 1e-3:
        per_volt = Estimate(None, None, "the voltage hardly changed over the moving steps "
                            "(%d of them): nothing to set the step length against" % len(at))
    else:
        k, k_se = line_fit(at, rel)
        per_volt = Estimate(k, k_se, "step length over its pair's mean against the battery "
                            "voltage (relative per V)", len(at))
    return fall, per_volt


@functools.lru_cache(maxsize=1)
def default_physics_dt():
    """s: the simulator's integration step (config/plant_default.yaml's)."""
    with open(share.config("plant_default.yaml")) as f:
        return float(yaml.safe_load(f)["physics_dt"])


def identify(bags, dt=0.5, command_topic="cmd", pose_topic="pose", lurch_sharpness=4.0,
             lurch_periods=LURCH_PERIODS, physics_dt=None):
    """Everything fit_plant finds in the bags: a dict of Estimates plus the table
    cells. lurch_sharpness: the pulse's shape, which the bags do not tell (the
    base plant's); lurch_periods: the search's range (s), None for no search;
    physics_dt: the twin's integration step (s) [the default plant's]."""
    run = read_bags(bags, command_topic, pose_topic)
    extractor = StepExtractor(dt)
    steps = extractor.extract(run)
    if len(steps.t0) == 0:
        raise ValueError("no usable steps in %s" % ", ".join(bags))
    cells, too_few = fit_gaussian_table(steps)
    if too_few:
        raise ValueError("pairs with fewer than 5 steps: %s; a plant needs every pair" %
                         ", ".join("%d/%d (%d)" % p for p in too_few))
    rate = 1.0 / float(np.median(np.diff(run.poses.t)))
    seq = step_sequence(run, dt)
    jit_pos, jit_yaw = mocap_jitter(run, seq, dt)
    # The delays from every command change, a delay probe's too.
    onset, stop = onset_and_stop(run, step_sequence(run, dt, probes=True), cells, dt)
    if lurch_periods is None:
        none = Estimate(None, None, "not searched")
        period, depth, peak_time = none, none, None
    else:
        period, depth, peak_time = lurch(run, seq, cells, dt, lurch_sharpness, lurch_periods)
    # A lurch found is deterministic motion: its own speed comes off before the
    # disturbance's autocovariance is read (it would add its period's cosine).
    lurch_ratio = (lurch_speed_ratio(period.value, depth.value, peak_time, lurch_sharpness)
                   if period.known() and depth.known() else None)
    tau = velocity_correlation_time(run, seq, cells, dt, rate, lurch_ratio)
    found = {"rate": rate, "onset": onset, "stop": stop, "jitter_position": jit_pos,
             "jitter_yaw": jit_yaw, "noise_tau": tau, "lurch_period": period,
             "lurch_depth": depth, "drift": drift(steps, cells, dt),
             "mocap_latency": mocap_latency(run, physics_dt if physics_dt is not None
                                            else default_physics_dt())}
    found["voltage_fall"], found["step_per_volt"] = battery_voltage(run, steps, cells, dt)
    return cells, found, steps, run


def mocap_latency(run, physics_dt):
    """s: the motion capture's latency as a twin should have it: each pose's
    arrival in the bag less its exposure stamp (what a controller waits for
    it), averaged, less half the twin's physics step (a simulated pose
    arrives on the first step after its latency: half a step later on
    average). The standard error adds that rounding's own spread
    (physics_dt / sqrt 12) to the mean's. Unknown when the bag's times are
    its stamps (a bag written with the stamps as its times says nothing)."""
    lag = run.pose_lag[np.isfinite(run.pose_lag)] if run.pose_lag is not None else np.array([])
    if len(lag) < 2 or float(np.max(np.abs(lag))) < 1e-6:
        return Estimate(None, None, "the bag's poses were written at their own stamps: no "
                        "arrival time to read a latency from")
    # A pose held up (a stalled recorder, a ROS hiccup) is not the latency: the median's
    # neighbourhood, within 4 of the spread's robust scale of it.
    med = float(np.median(lag))
    scale = max(1.4826 * float(np.median(np.abs(lag - med))), physics_dt)
    usual = lag[np.abs(lag - med) <= 4 * scale]
    value = max(float(np.mean(usual)) - 0.5 * physics_dt, 0.0)
    se = float(np.hypot(np.std(usual) / np.sqrt(len(usual)), physics_dt / np.sqrt(12.0)))
    return Estimate(value, se, "pose arrival less exposure, mean of %d less half the %.3g ms "
                    "physics step (%d held-up poses left out)"
                    % (len(usual), 1e3 * physics_dt, len(lag) - len(usual)), len(usual))


def plant_document(cells, found, base, name, dt, sources):
    """The plant file as a dict: the base plant's fields, overwritten by what was found."""
    doc = dict(base)
    doc["name"] = name
    levels = sorted({float(c.left) for c in cells} | {float(c.right) for c in cells})
    doc["table"] = {"dt": dt, "pwm_levels": levels, "cells": [
        {"left": float(c.left), "right": float(c.right),
         "mean": [float(v) for v in c.mean], "std": [float(v) for v in c.std]} for c in cells]}
    doc["mocap"] = dict(base.get("mocap", {}))
    doc["mocap"]["rate"] = float(round(found["rate"], 3))
    if found["jitter_position"].known():
        doc["mocap"]["position_noise"] = float(found["jitter_position"].value)
        doc["mocap"]["yaw_noise"] = float(found["jitter_yaw"].value)
    onset, stop = found["onset"], found["stop"]
    doc["latency"] = dict(base.get("latency", {}))
    if found.get("mocap_latency") is not None and found["mocap_latency"].known():
        doc["latency"].update(enabled=True, mocap=float(found["mocap_latency"].value))
    doc["spin_up"] = dict(base.get("spin_up", {}))
    if onset.known() and stop.known():
        set_delays(doc, onset.value, stop.value)
    if found["noise_tau"].known() and np.isfinite(found["noise_tau"].value):
        doc["noise"] = dict(base.get("noise", {}))
        doc["noise"].update(enabled=True, tau=float(np.clip(found["noise_tau"].value, 0.01, 5.0)))
    doc["lurch"] = dict(base.get("lurch", {}))
    p, a = found["lurch_period"], found["lurch_depth"]
    if p.known() and a.known():
        doc["lurch"].update(enabled=True, period=float(p.value),
                            depth=float(np.clip(a.value, 0.0, 1.0)))
    else:
        doc["lurch"]["enabled"] = False
    doc["battery"] = dict(base.get("battery", {}))
    d = found["drift"]
    significant = d.known() and d.value < 0 and abs(d.value) > 3 * d.se
    set_battery(doc, abs(d.value) / DRIFT_PER_DRAIN if significant else 0.0)
    doc["identified"] = {"from": list(sources), "estimates": {
        k: estimate_entry(v) for k, v in found.items() if isinstance(v, Estimate)}}
    return doc


def estimate_entry(e):
    """An Estimate as the plant file's `identified` holds it."""
    if not e.known():
        entry = {"value": None, "why": e.how}
        if e.bounds is not None:
            entry["range"] = [float(e.bounds[0]), float(e.bounds[1])]
        return entry
    return {"value": float(e.value), "standard_error": float(e.se), "how": e.how, "n": int(e.n)}


def set_delays(doc, onset, stop):
    """Latency and spin-up from the two sums the frames give (latency +
    spin-up, latency + spin-down, s); the split is not in the frames: the
    latency is taken as half the shorter sum."""
    on, off = max(onset, 0.0), max(stop, 0.0)
    lat = 0.5 * min(on, off)
    doc.setdefault("latency", {}).update(enabled=True, command=float(lat))
    doc.setdefault("spin_up", {}).update(enabled=True, tau=float(max(on - lat, 1e-4)),
                                         tau_down=float(max(off - lat, 1e-4)))


# A collection's mean PWM over the battery's full duty: the grid's levels
# (0 to the top) average about half of it.
COLLECTION_DUTY = 0.5


def set_battery(doc, drain):
    """The battery that slows the step length by `drain` (relative, per
    minute) from the run's start: it starts full (the table is the robot at
    that charge) and its PWM factor falls by (1 - end) * duty / capacity per
    s, the step length about as fast. drain 0 (or below 1e-5): no battery."""
    b = doc.setdefault("battery", {})
    if drain <= 1e-5:
        b["enabled"] = False
        return
    b.update(enabled=True, initial_used=0.0,
             capacity=float((1 - b.get("end_pwm_factor", 0.8)) * COLLECTION_DUTY * 60.0 / drain))


# The step length falls about twice as fast as the PWM factor (Table 5.1 is
# convex in the PWM), so the drift of the step length is about twice the
# battery's drain (set_battery's): the closed-form drain and the joint fit's
# first centre.
DRIFT_PER_DRAIN = 2.0


def drain_limit(seconds, end_pwm_factor=0.8):
    """The drain (set_battery's) at which a full battery reaches its end
    factor just as a collection of `seconds` at COLLECTION_DUTY ends: above it,
    the step length stops falling before the run does."""
    return 60.0 * (1.0 - end_pwm_factor) / seconds


def drain_of(battery):
    """set_battery's drain of a plant's battery (any starting charge: its PWM
    factor is relative to the run's start), or None when it is off."""
    if not battery.get("enabled"):
        return None
    k = 1.0 - battery.get("end_pwm_factor", 0.8)
    return 60.0 * k * COLLECTION_DUTY / (battery["capacity"] *
                                         (1.0 - k * battery.get("initial_used", 0.0)))


def write_plant(doc, path, base_file):
    joint = doc["identified"].get("method") == "joint"
    lines = ["A plant identified by scripts/fit_plant from %s."
             % ", ".join(doc["identified"]["from"]),
             "table: what the bags measured (collection + Gaussian fit)%s."
             % (", at the collection's starting charge" if joint else ""),
             "The effects below are %s;" % (
                 "the joint fit's (simulated collections matched to the bags' statistics)"
                 if joint else "what the motion at the motion-capture rate told"),
             "estimates and standard errors under `identified`; every field the data",
             "cannot tell is %s's." % base_file,
             "Field meanings: config/plant_default.yaml."]
    header = "".join("# %s\n" % line for line in lines)
    with open(path, "w") as f:
        f.write(header)
        yaml.safe_dump(doc, f, sort_keys=False, default_flow_style=None, width=100)


def summary(found):
    f = found
    return "\n".join([
        "motion capture: %.1f Hz; jitter %s, yaw %s" % (
            f["rate"], f["jitter_position"].text("mm", 1e3), f["jitter_yaw"].text("mrad", 1e3)),
        "command to motion (latency + spin-up): %s" % f["onset"].text("ms", 1e3),
        "stop command to still (latency + spin-down): %s" % f["stop"].text("ms", 1e3),
        "motion capture's latency (exposure to the bag): %s" % f["mocap_latency"].text("ms", 1e3),
        "disturbance correlation time: %s" % f["noise_tau"].text("s"),
        "lurch period: %s; depth %s" % (f["lurch_period"].text("s"),
                                         f["lurch_depth"].text("")),
        "drift of the step length: %s" % f["drift"].text("per min", 1.0),
        "battery voltage: %s; the step length against it: %s" % (
            f["voltage_fall"].text("V per min"), f["step_per_volt"].text("per V")),
    ])


def joint_document(doc, estimates, table_se, simulations, posterior=None):
    """The closed-form document with the joint fit's parameters and table: the
    joint estimates replace the closed-form ones they were matched from (kept
    under `closed_form`), the table's standard errors beside it."""
    closed = doc["identified"]["estimates"]
    out = dict(doc)
    est = dict(closed)
    for name, e in estimates.items():
        est[name] = estimate_entry(e)
    est["latency_split"] = {"value": None, "why": "the frames give latency + spin-up and "
                            "latency + spin-down only; the latency is taken as half the shorter"}
    out["identified"] = {"from": doc["identified"]["from"], "method": "joint",
                         "simulated_collections": int(simulations), "estimates": est,
                         "closed_form": closed,
                         "table_standard_error": [
                             {"left": float(l), "right": float(r),
                              "mean": [float(v) for v in se]}
                             for (l, r), se in sorted(table_se.items())]}
    if posterior:
        # The parameters' joint uncertainty, in the space each is matched in
        # (log: the parameter's logarithm): what a posterior draw of twins needs.
        out["identified"]["posterior"] = posterior
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("bags", nargs="+", help="collection bags (collect.launch or prismbot_sim_collect)")
    p.add_argument("--out", required=True, help="plant file to write (YAML)")
    p.add_argument("--base", help="plant file for what the data cannot tell "
                   "[config/plant_default.yaml]")
    p.add_argument("--name", help="the plant's name [the output file's name]")
    p.add_argument("--dt", type=float, default=0.5, help="seconds per step [0.5]")
    p.add_argument("--command-topic", default="cmd")
    p.add_argument("--pose-topic", default="pose")
    p.add_argument("--closed-form", action="store_true",
                   help="the closed-form estimators alone, no joint fit (each effect from its "
                   "own statistic: biased where effects interact; seconds, not minutes)")
    p.add_argument("--candidates", type=int, default=8,
                   help="candidate plants per round of the joint fit [8]")
    p.add_argument("--simulations", type=int, default=3,
                   help="simulated collections of each candidate [3]")
    p.add_argument("--rounds", type=int, default=2,
                   help="rounds of the joint fit, each about the last's answer [2]")
    p.add_argument("--sim-collect", help="prismbot_sim_collect to simulate with [the built one]")
    args = p.parse_args(argv)
    if args.simulations < 1 or args.rounds < 1 or args.candidates < 4:
        p.error("the joint fit needs --simulations >= 1, --rounds >= 1 and --candidates >= 4")
    base_file = args.base or share.config("plant_default.yaml")
    try:
        with open(base_file) as f:
            base = yaml.safe_load(f)
        sharpness = float((base.get("lurch") or {}).get("sharpness", 4.0))
        cells, found, steps, run = identify(args.bags, args.dt, args.command_topic,
                                            args.pose_topic, sharpness,
                                            physics_dt=base.get("physics_dt"))
    except (BagError, ValueError, OSError, yaml.YAMLError) as e:
        sys.exit("fit_plant: %s" % e)
    name = args.name or os.path.splitext(os.path.basename(args.out))[0]
    doc = plant_document(cells, found, base, name, args.dt, args.bags)
    print(summary(found))
    if not args.closed_form:
        from prismbot import built
        from prismbot.plant import joint_fit
        sim_collect = args.sim_collect or built.program("prismbot_sim_collect", "fit_plant")
        doc, estimates, table_se, count, posterior = joint_fit.run_match(
            doc, found, cells, steps, args.dt, sim_collect, args.simulations, args.rounds,
            args.candidates, sharpness, log=lambda m: print(m, file=sys.stderr), run=run)
        doc = joint_document(doc, estimates, table_se, count, posterior)
        print(joint_summary(estimates))
    write_plant(doc, args.out, base_file)
    print("wrote %s (%d pairs)" % (args.out, len(cells)))
    return 0


def joint_summary(estimates):
    units = {"noise_tau": ("s", 1.0), "onset": ("ms", 1e3), "stop": ("ms", 1e3),
             "drain": ("per min", 1.0), "lurch_period": ("s", 1.0), "lurch_depth": ("", 1.0)}
    return "joint fit:\n" + "\n".join("  %s: %s" % (k, estimates[k].text(*units[k]))
                                      for k in units if k in estimates)


if __name__ == "__main__":
    sys.exit(main())
