"""Bags in, model files, report and plots out: the Gaussian table and the
neural network fitted to the control steps of system-identification runs."""
import argparse
import itertools
import os
import sys

import numpy as np
import rospy

from prismbot.fitting import fit_plots
from prismbot.bags.bag_steps import BagError, StepExtractor, read_bags
from prismbot.fitting.gaussian_fit import (compare_to_reference, default_thesis_table, fit_gaussian_table,
                                   format_table, interpolate_table, read_reference,
                                   reproduction_summary, table_model)
from prismbot.fitting.gp_fit import GpSettings, fit_gp, gp_model
from prismbot.fitting.mlp_fit import MlpSettings, fit_mlp, mlp_model
from prismbot.bags.model_file import grid_levels, write_model


def table_predictor(cells):
    """Bilinear interpolation of the fitted cells over the PWM plane, for plots
    (NaN where a corner has no cell)."""
    levels = sorted(set(c.left for c in cells) | set(c.right for c in cells))
    means = {(float(c.left), float(c.right)): c.mean for c in cells}

    def predict(left, right):
        out = np.full((len(left), 3), np.nan)
        for k, (l, r) in enumerate(zip(left, right)):
            m = interpolate_table(levels, means, l, r)
            if m is not None:
                out[k] = m
        return out
    return predict


def missing_pairs(cells, too_few):
    """The commands of the measured levels' grid that the table lacks, [(pwm...)]
    ((left, right) for two motors): every motor at each level any motor was at."""
    have = {tuple(int(v) for v in c.command) for c in cells}
    seen = have | {tuple(int(v) for v in t[:-1]) for t in too_few}
    motors = len(next(iter(seen)))
    levels = [sorted({p[m] for p in seen}) for m in range(motors)]
    return [p for p in itertools.product(*levels) if p not in have]


def fit_models(bags, out, dt=0.5, command_topic="cmd", pose_topic="pose", min_samples=5,
               mlp_settings=None, plots=True, reference=None, log=print, gp_settings=None,
               run=None):
    """Checks every input first, fits both models, and only then writes the
    folder's files, so a bad input leaves no half-written folder. run: the
    bags already read (read_bags), for a caller that needs them too."""
    default_reference = default_thesis_table()
    reference = reference or default_reference
    ref = read_reference(reference) if reference else None
    ref_name = ("thesis Table 5.1" if reference and default_reference and
                os.path.realpath(reference) == os.path.realpath(default_reference)
                else ("the table of " if reference.endswith((".yaml", ".yml")) else "")
                + os.path.basename(reference or ""))
    run = run or read_bags(bags, command_topic, pose_topic)
    extractor = StepExtractor(dt)
    steps = extractor.extract(run)
    log("%d steps from %s; dropped: %s" % (len(steps.t0), ", ".join(bags),
                                           extractor.report() or "none"))
    if len(steps.t0) == 0:
        raise ValueError("no usable steps in %s" % ", ".join(bags))
    if ref and len(next(iter(ref))) != steps.motors:
        if reference != default_reference:
            raise ValueError("--reference %s is a table of %d motors; %s recorded %d" % (
                reference, len(next(iter(ref))), ", ".join(bags), steps.motors))
        ref = None  # Table 5.1 is the thesis robot's, two motors: no reference for this robot
    if steps.motors != 2:
        plots = False  # the PWM-plane plots are a two-motor robot's
    report = ["prismbot fit of %s" % ", ".join(bags),
              "%d usable steps (dt %.3f s), %.1f min of robot time; dropped: %s" % (
                  len(steps.t0), dt, run.command_seconds() / 60.0,
                  extractor.report() or "none")]

    cells, too_few = fit_gaussian_table(steps, min_samples)
    for *command, n in too_few:
        msg = "%s %s has only %d steps (fewer than %d): left out of the table" % (
            "pair" if len(command) == 2 else "command", "/".join("%d" % v for v in command), n,
            min_samples)
        log(msg)
        report.append(msg)
    if not cells:
        raise ValueError("no PWM pair has %d usable steps" % min_samples)
    missing = missing_pairs(cells, too_few)
    if missing:
        msg = ("the table has %d of the %d %s of its levels; the planner plans over those "
               "only (missing: %s)" % (len(cells), len(cells) + len(missing),
                                       "pairs" if steps.motors == 2 else "commands",
                                       ", ".join("/".join("%d" % v for v in p) for p in missing)))
        log("warning: " + msg)
        report.append("WARNING: " + msg)
    report += ["", "Gaussian table (mm, rad per step, robot frame)" +
               (" beside " + ref_name if ref else ""), format_table(cells, ref, ref_name)]
    if ref:
        report.append(compare_to_reference(cells, ref))
        report.append(reproduction_summary(cells, ref, ref_name))

    settings = mlp_settings or MlpSettings()
    fit = fit_mlp(steps, settings)
    mm = np.array([1e3, 1e3, 1.0])
    report += ["", "Network %s tanh, %d epochs, Adam lr %g, batch %d: %d training, %d held-out steps" % (
        "x".join(map(str, settings.hidden)), settings.epochs, settings.learning_rate, settings.batch,
        fit.n_train, fit.n_validation),
        "  held-out RMS error (dx mm, dy mm, dyaw rad): network %s, table %s" % (
            np.round(fit.validation_rms * mm, 3).tolist(), "n/a (no held-out command in the training split)" if fit.table_validation_rms is None
            else np.round(fit.table_validation_rms * mm, 3).tolist()),
        "  residual spread written for the planner: %s" % np.round(fit.residual_std * mm, 3).tolist()]

    gp = None
    if gp_settings is not None:
        gp = fit_gp(steps, gp_settings)
        report += ["", "Gaussian process: %d of the %d steps, command-dependent spread" % (
            len(gp.inputs), len(steps.t0))]

    # Everything is fitted: now the folder's files, together.
    os.makedirs(out, exist_ok=True)
    table_path = os.path.join(out, "gaussian_table.yaml")
    mlp_path = os.path.join(out, "mlp.yaml")
    write_model(table_path, table_model(cells, dt, run.sources))
    # The continuous models say which grid they were trained on, when it was one.
    continuous = [(mlp_path, mlp_model(fit, dt, run.sources, len(steps.t0), settings))]
    if gp is not None:
        continuous.append((os.path.join(out, "gaussian_process.yaml"),
                           gp_model(gp, dt, run.sources, len(steps.t0))))
    levels = grid_levels(steps.pwm)
    written = [table_path]
    for path, model in continuous:
        if levels:
            model["pwm_levels"] = levels
        write_model(path, model)
        written.append(path)
    if plots:
        measured = np.array([(c.left, c.right) for c in cells], dtype=float)
        written += [fit_plots.histograms(steps, cells, out, "world"),
                    fit_plots.histograms(steps, cells, out, "robot"),
                    fit_plots.model_over_pwm_plane(table_predictor(cells), out, "gaussian table", measured),
                    fit_plots.model_over_pwm_plane(fit.predict, out, "network", measured),
                    fit_plots.losses(fit, out)]
    report_path = os.path.join(out, "fit_report.txt")
    with open(report_path, "w") as f:
        f.write("\n".join(report) + "\n")
    written.append(report_path)
    log("\n".join(report))
    log("wrote " + ", ".join(written))
    return cells, fit, written


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("bags", nargs="+", help="bags recorded by collect.launch or prismbot_sim_collect")
    p.add_argument("--out", required=True, help="folder for models, report and plots")
    p.add_argument("--dt", type=float, default=0.5, help="s per control step [0.5]")
    p.add_argument("--command-topic", default="cmd", help="MotorCommand topic [cmd: any */cmd]")
    p.add_argument("--pose-topic", default="pose", help="PoseStamped topic [pose: any */pose]")
    p.add_argument("--min-samples", type=int, default=5, help="fewest steps a pair needs [5]")
    p.add_argument("--hidden", default="32,32", help="hidden layer sizes [32,32]")
    p.add_argument("--epochs", type=int, default=5000,
                   help="training epochs [5000; the thesis' 75 leave the network far from "
                        "converged on minutes of data]")
    p.add_argument("--batch", type=int, default=1000, help="batch size [1000, the thesis']")
    p.add_argument("--learning-rate", type=float, default=1e-3, help="Adam step [1e-3, the thesis']")
    p.add_argument("--validation", type=float, default=0.2, help="held-out fraction [0.2]")
    p.add_argument("--seed", type=int, default=0, help="split and initialisation seed [0]")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--gp", action="store_true",
                   help="also fit the Gaussian process (gaussian_process.yaml; a minute or so)")
    p.add_argument("--gp-points", type=int, default=600,
                   help="steps the Gaussian process is fitted on, at most [600]")
    p.add_argument("--reference", help="the table to print beside the fit and check it against: a CSV of Table 5.1's "
                   "columns, or a plant file (config/plant_*.yaml) whose observed table the "
                   "robot's collection should give back [data/thesis's Table 5.1]")
    args = p.parse_args(rospy.myargv(sys.argv if argv is None else argv)[1:])
    try:
        settings = MlpSettings(hidden=[int(h) for h in args.hidden.split(",")], epochs=args.epochs,
                               batch=args.batch, learning_rate=args.learning_rate,
                               validation=args.validation, seed=args.seed)
        gp = GpSettings(max_points=args.gp_points, seed=args.seed) if args.gp else None
        fit_models(args.bags, args.out, args.dt, args.command_topic, args.pose_topic,
                   args.min_samples, settings, not args.no_plots, args.reference,
                   gp_settings=gp)
    except (BagError, ValueError, OSError) as e:
        sys.exit("fit_models: %s" % e)


if __name__ == "__main__":
    sys.exit(main())
