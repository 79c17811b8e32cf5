"""Bags in, model files, report and plots out: the Gaussian table and the
neural network fitted to the control steps of system-identification runs."""
import os

import numpy as np

from prismbot import fit_plots
from prismbot.bag_steps import StepExtractor, read_bags
from prismbot.gaussian_fit import (compare_to_reference, default_thesis_table, fit_gaussian_table,
                                   format_table, interpolate_table, read_thesis_table,
                                   table_model)
from prismbot.mlp_fit import MlpSettings, fit_mlp, mlp_model
from prismbot.model_file import write_model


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


def fit_models(bags, out, dt=0.5, command_topic="cmd", pose_topic="pose", min_samples=5,
               mlp_settings=None, plots=True, reference=None, log=print):
    os.makedirs(out, exist_ok=True)
    run = read_bags(bags, command_topic, pose_topic)
    extractor = StepExtractor(dt)
    steps = extractor.extract(run)
    log("%d steps from %s; dropped: %s" % (len(steps.t0), ", ".join(bags),
                                           extractor.report() or "none"))
    if len(steps.t0) == 0:
        raise ValueError("no usable steps in %s" % ", ".join(bags))
    report = ["prismbot fit of %s" % ", ".join(bags),
              "%d usable steps (dt %.3f s), %.1f min of robot time; dropped: %s" % (
                  len(steps.t0), dt, (run.commands.t.max() - run.commands.t.min()) / 60.0,
                  extractor.report() or "none")]

    cells, too_few = fit_gaussian_table(steps, min_samples)
    for left, right, n in too_few:
        msg = "pair %d/%d has only %d steps (fewer than %d): left out of the table" % (
            left, right, n, min_samples)
        log(msg)
        report.append(msg)
    if not cells:
        raise ValueError("no PWM pair has %d usable steps" % min_samples)
    table_path = os.path.join(out, "gaussian_table.yaml")
    write_model(table_path, table_model(cells, dt, run.sources))
    reference = reference or default_thesis_table()
    ref = read_thesis_table(reference) if reference else None
    report += ["", "Gaussian table (mm, rad per step, robot frame)" +
               (" beside thesis Table 5.1" if ref else ""), format_table(cells, ref)]
    if ref:
        report.append(compare_to_reference(cells, ref))

    settings = mlp_settings or MlpSettings()
    fit = fit_mlp(steps, settings)
    mlp_path = os.path.join(out, "mlp.yaml")
    write_model(mlp_path, mlp_model(fit, dt, run.sources, len(steps.t0), settings))
    mm = np.array([1e3, 1e3, 1.0])
    report += ["", "Network %s tanh, %d epochs, Adam lr %g, batch %d: %d training, %d held-out steps" % (
        "x".join(map(str, settings.hidden)), settings.epochs, settings.learning_rate, settings.batch,
        fit.n_train, fit.n_validation),
        "  held-out RMS error (dx mm, dy mm, dyaw rad): network %s, table %s" % (
            np.round(fit.validation_rms * mm, 3).tolist(), np.round(fit.table_validation_rms * mm, 3).tolist()),
        "  residual spread written for the planner: %s" % np.round(fit.residual_std * mm, 3).tolist()]

    written = [table_path, mlp_path]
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
