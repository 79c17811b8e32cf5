"""The Gaussian-process motion model (the thesis' own word for its model): a
command (one PWM per motor) in, one step's (dx, dy, dyaw) in the robot frame
out, fitted to scattered steps, with a spread that depends on the command.

Per output axis, two Gaussian processes with the kernel
    k(a, b) = c exp(-1/2 sum_m ((a_m - b_m) / l_m)^2) + w [a = b]
on the PWM scaled by input_scale, their hyperparameters (c, l_m, w) fitted by
scikit-learn's marginal-likelihood optimiser:
  1. the mean: on the standardised steps;
  2. the spread: on the log of each step's squared leave-one-out residual of
     the first (computed in closed form, r_i = alpha_i / (K^-1)_ii), less its
     bias for a Gaussian residual (E log chi^2_1 = -1.2704): exp of its mean is
     the step's variance at that command ("most likely heteroscedastic" GP,
     Kersting et al. 2007, one pass).
The model file holds the training inputs and targets and the hyperparameters;
the C++ side (planner/motion_model.cpp) builds the kernel matrices and their
Cholesky factors itself, so a file stays small. A step's predicted spread is
sqrt(variance + the mean's own posterior variance)."""
import warnings

import numpy as np

from prismbot.bags.model_file import new_model

LOG_CHI2_BIAS = -1.2703628454614782  # E[log z^2] for z ~ N(0, 1)
# The shortest length scale (scaled PWM: 0.1 = 1000 PWM) of the mean and of the
# log-variance: the variance is seen through one squared residual a step, so
# it is held smoother (3000 PWM) than the mean, or it fits the noise.
MEAN_SHORTEST, SPREAD_SHORTEST = 0.1, 0.3


class GpSettings:
    def __init__(self, input_scale=1e-4, max_points=600, restarts=2, seed=0):
        if not input_scale > 0 or max_points < 10 or restarts < 0:
            raise ValueError("input_scale must be > 0, max_points >= 10, restarts >= 0")
        self.input_scale, self.max_points = input_scale, int(max_points)
        self.restarts, self.seed = int(restarts), seed


def _kernel(motors, shortest):
    from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

    return (ConstantKernel(1.0, (1e-3, 1e3)) * RBF([1.0] * motors, (shortest, 1e2))
            + WhiteKernel(0.1, (1e-6, 1e1)))


def _fit_one(x, t, settings, shortest):
    """One GP on targets t: (parameters for the file, leave-one-out residuals of t)."""
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.gaussian_process import GaussianProcessRegressor

    offset, scale = float(t.mean()), float(t.std()) or 1.0
    z = (t - offset) / scale
    gp = GaussianProcessRegressor(_kernel(x.shape[1], shortest), n_restarts_optimizer=settings.restarts,
                                  random_state=settings.seed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        gp.fit(x, z)
    k = gp.kernel_
    c, lengths, w = k.k1.k1.constant_value, np.atleast_1d(k.k1.k2.length_scale), k.k2.noise_level
    K = k(x)  # with the white noise on the diagonal
    K_inv = np.linalg.inv(K)
    alpha = K_inv @ z
    loo = scale * alpha / np.diag(K_inv)
    params = {"constant": float(c), "length_scales": [float(v) for v in lengths],
              "noise": float(w), "offset": offset, "scale": scale,
              "targets": [float(v) for v in t]}
    return params, loo


class GpFit:
    """The fitted processes per axis: for each, the mean's and the log-variance's parameters."""

    def __init__(self, inputs, axes, input_scale):
        self.inputs, self.axes, self.input_scale = inputs, axes, input_scale

    @property
    def motors(self):
        return self.inputs.shape[1]

    def predict(self, pwm):
        """(mean, stddev) of the step at each command (n x motors PWM): as the C++ side does."""
        x = np.asarray(pwm, dtype=float) * self.input_scale
        mean, std = np.zeros((len(x), 3)), np.zeros((len(x), 3))
        for a, (m, v) in enumerate(self.axes):
            mu, var_mu = posterior(self.inputs, m, x)
            mean[:, a] = mu
            std[:, a] = np.sqrt(np.exp(posterior(self.inputs, v, x, variance=False)) + var_mu)
        return mean, std

    def aleatoric_std(self, pwm):
        """The step's own spread at each command, without the mean's posterior variance."""
        x = np.asarray(pwm, dtype=float) * self.input_scale
        return np.column_stack([np.sqrt(np.exp(posterior(self.inputs, v, x, variance=False)))
                                for _, v in self.axes])


def rbf(p, a, b):
    """A process's kernel without its white noise, between the rows of a and of b."""
    d = (a[:, None, :] - b[None, :, :]) / np.asarray(p["length_scales"])
    return p["constant"] * np.exp(-0.5 * (d ** 2).sum(axis=2))


def posterior(inputs, p, x, variance=True):
    """A process's posterior mean at x and, with variance, the variance of that mean."""
    L = np.linalg.cholesky(rbf(p, inputs, inputs) + p["noise"] * np.eye(len(inputs)))
    z = (np.asarray(p["targets"]) - p["offset"]) / p["scale"]
    alpha = np.linalg.solve(L.T, np.linalg.solve(L, z))
    ks = rbf(p, x, inputs)
    mean = p["offset"] + p["scale"] * ks @ alpha
    if not variance:
        return mean
    v = np.linalg.solve(L, ks.T)
    return mean, p["scale"] ** 2 * np.maximum(p["constant"] - (v ** 2).sum(axis=0), 0.0)


def fit_gp(steps, settings=None):
    """Fits the model to Steps (bag_steps): every step, or max_points of them at random."""
    settings = settings or GpSettings()
    n = len(steps.t0)
    if n < 10:
        raise ValueError("only %d steps: too few for a Gaussian process" % n)
    rng = np.random.default_rng(settings.seed)
    keep = np.sort(rng.permutation(n)[:settings.max_points])
    x = steps.pwm[keep] * settings.input_scale
    axes = []
    for a in range(3):
        mean, loo = _fit_one(x, steps.delta[keep, a], settings, MEAN_SHORTEST)
        log_var = np.log(loo ** 2 + 1e-30) - LOG_CHI2_BIAS
        variance, _ = _fit_one(x, log_var, settings, SPREAD_SHORTEST)
        axes.append((mean, variance))
    return GpFit(x, axes, settings.input_scale)


def gp_model(fit, dt, sources, samples):
    model = new_model("gaussian_process", dt, sources, samples, fit.motors)
    model["input_scale"] = float(fit.input_scale)
    model["inputs"] = [[float(v) for v in row] for row in fit.inputs]
    model["axes"] = [{"mean": m, "log_variance": v} for m, v in fit.axes]
    return model
