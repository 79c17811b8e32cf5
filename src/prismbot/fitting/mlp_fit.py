"""The neural-network motion model (thesis 4.4.2): PWM pair in, one step's
(dx, dy, dyaw) in the robot frame out; two tanh hidden layers trained by Adam.
Trained on standardised outputs; the scaling is folded into the last layer, so
the file holds a plain network the C++ side evaluates with Eigen."""
import sys
import warnings

import numpy as np

from prismbot.bags.model_file import new_model


class MlpSettings:
    def __init__(self, hidden=(32, 32), epochs=75, batch=1000, learning_rate=1e-3,
                 input_scale=1e-4, validation=0.2, seed=0):
        if len(hidden) < 1 or min(hidden) < 1:
            raise ValueError("hidden layers must have at least one unit each, got %r" % (hidden,))
        if epochs < 1 or batch < 1 or not 0 < validation < 1 or not learning_rate > 0:
            raise ValueError("epochs and batch must be >= 1, validation in (0, 1), learning rate > 0")
        self.hidden, self.epochs, self.batch = tuple(hidden), int(epochs), int(batch)
        self.learning_rate, self.input_scale = learning_rate, input_scale
        self.validation, self.seed = validation, seed


class MlpFit:
    """The trained network as layers, its losses per epoch and held-out errors."""

    def __init__(self, layers, input_scale, train_loss, validation_loss, residual_std,
                 validation_rms, table_validation_rms, n_train, n_validation):
        self.layers = layers
        self.input_scale = input_scale
        self.train_loss = train_loss
        self.validation_loss = validation_loss
        self.residual_std = residual_std
        self.validation_rms = validation_rms
        self.table_validation_rms = table_validation_rms
        self.n_train, self.n_validation = n_train, n_validation

    @property
    def motors(self):
        return len(self.layers[0]["weights"][0])

    def predict(self, *pwm):
        """The mean step at each command: one array per motor (left, right, ...)."""
        return evaluate_layers(self.layers, np.column_stack(pwm) * self.input_scale)


def evaluate_layers(layers, x):
    for layer in layers:
        x = x @ np.asarray(layer["weights"]).T + np.asarray(layer["bias"])
        if layer["activation"] == "tanh":
            x = np.tanh(x)
    return x


def _progress(epoch, total, loss):
    width = 30
    filled = int(width * epoch / total)
    sys.stderr.write("\r  network [%s%s] epoch %d/%d, validation loss %.4f" % (
        "#" * filled, "." * (width - filled), epoch, total, loss))
    if epoch == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def fit_mlp(steps, settings, progress=True):
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.neural_network import MLPRegressor

    x = steps.pwm * settings.input_scale
    y = steps.delta
    n = len(y)
    if n < 10:
        raise ValueError("only %d steps: too few to train and validate a network" % n)
    rng = np.random.default_rng(settings.seed)
    order = rng.permutation(n)
    n_val = max(1, int(round(settings.validation * n)))
    val, train = order[:n_val], order[n_val:]
    mu, sd = y[train].mean(axis=0), y[train].std(axis=0)
    sd[sd == 0] = 1.0
    yt = (y - mu) / sd

    net = MLPRegressor(hidden_layer_sizes=settings.hidden, activation="tanh", solver="adam",
                       learning_rate_init=settings.learning_rate,
                       batch_size=min(settings.batch, len(train)), alpha=0.0,
                       random_state=settings.seed, shuffle=True)
    train_loss, val_loss = [], []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)
        for epoch in range(1, settings.epochs + 1):
            net.partial_fit(x[train], yt[train])
            train_loss.append(float(np.mean((net.predict(x[train]) - yt[train]) ** 2)))
            val_loss.append(float(np.mean((net.predict(x[val]) - yt[val]) ** 2)))
            if progress and (epoch % max(1, settings.epochs // 100) == 0 or epoch == settings.epochs):
                _progress(epoch, settings.epochs, val_loss[-1])

    layers = []
    for i, (w, b) in enumerate(zip(net.coefs_, net.intercepts_)):
        last = i == len(net.coefs_) - 1
        w, b = w.T.copy(), b.copy()  # rows: output units
        if last:  # undo the output standardisation inside the last layer
            w, b = w * sd[:, None], b * sd + mu
        layers.append({"activation": "linear" if last else "tanh",
                       "weights": w.tolist(), "bias": b.tolist()})

    residual = y[val] - evaluate_layers(layers, x[val])
    # The table's error on the held-out steps whose command the training split
    # holds (a scattered design may hold none: then there is no table to compare).
    table_pred = _table_prediction(steps, train, val)
    known = np.isfinite(table_pred).all(axis=1)
    table_rms = (np.sqrt(((y[val][known] - table_pred[known]) ** 2).mean(axis=0)) if known.any()
                 else None)
    return MlpFit(layers, settings.input_scale, train_loss, val_loss,
                  residual.std(axis=0), np.sqrt((residual ** 2).mean(axis=0)),
                  table_rms, len(train), n_val)


def _table_prediction(steps, train, val):
    """The Gaussian table's mean, fitted on the training split, at each held-out step."""
    pred = np.zeros((len(val), 3))
    for k, i in enumerate(val):
        same = train[(steps.pwm[train] == steps.pwm[i]).all(axis=1)]
        pred[k] = steps.delta[same].mean(axis=0) if len(same) else np.nan
    return pred


def mlp_model(fit, dt, sources, samples, settings):
    model = new_model("mlp", dt, sources, samples, fit.motors)
    model["input_scale"] = float(fit.input_scale)
    model["layers"] = fit.layers
    model["residual_std"] = [float(v) for v in fit.residual_std]
    model["training"] = {"hidden": list(settings.hidden), "epochs": settings.epochs,
                         "batch": settings.batch, "learning_rate": settings.learning_rate,
                         "validation_fraction": settings.validation, "seed": settings.seed,
                         "validation_rms": [float(v) for v in fit.validation_rms]}
    if fit.table_validation_rms is not None:
        model["training"]["table_validation_rms"] = [float(v) for v in fit.table_validation_rms]
    return model
