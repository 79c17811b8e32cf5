"""The plots a roboticist looks at to trust a model (thesis figures 5.3 to 5.8),
written as PNG files next to the model."""
import os

import numpy as np

LABELS = ("dx (mm)", "dy (mm)", "dyaw (rad)")
UNITS = np.array([1e3, 1e3, 1.0])


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def histograms(steps, cells, folder, frame):
    """One row per PWM pair, one column per output; robot frame with the fitted Gaussians."""
    plt = _pyplot()
    data = steps.delta if frame == "robot" else steps.world_delta
    pairs = [(c.left, c.right) for c in cells]
    fig, axes = plt.subplots(len(pairs), 3, figsize=(10, 1.6 * len(pairs) + 1), squeeze=False)
    for row, (cell, (left, right)) in enumerate(zip(cells, pairs)):
        d = data[(steps.left == left) & (steps.right == right)] * UNITS
        for col in range(3):
            ax = axes[row][col]
            ax.hist(d[:, col], bins=20, density=True, color="#4a7fb5", alpha=0.8)
            if frame == "robot":
                m, s = cell.mean[col] * UNITS[col], max(cell.std[col] * UNITS[col], 1e-12)
                xs = np.linspace(min(d[:, col].min(), m - 3 * s), max(d[:, col].max(), m + 3 * s), 200)
                ax.plot(xs, np.exp(-0.5 * ((xs - m) / s) ** 2) / (s * np.sqrt(2 * np.pi)), "r-", lw=1.2)
                ax.set_title("L %g, R %g: mean %.3g, std %.3g" % (left / 1e4, right / 1e4, m, s),
                             fontsize=7)
            else:
                ax.set_title("L %g, R %g" % (left / 1e4, right / 1e4), fontsize=7)
            ax.tick_params(labelsize=6)
            if row == len(pairs) - 1:
                ax.set_xlabel(("world " if frame == "world" else "robot ") + LABELS[col], fontsize=8)
    height = 1.6 * len(pairs) + 1
    fig.suptitle("One control step's displacement per PWM pair (L, R x 1e4), %s frame" % frame)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.5 / height))
    path = os.path.join(folder, "histograms_%s_frame.png" % frame)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def model_over_pwm_plane(predict, folder, name, measured=None, span=35000):
    """Each output as a map over the (left, right) PWM plane (thesis figure 5.6)."""
    plt = _pyplot()
    grid = np.linspace(0, span, 71)
    left, right = np.meshgrid(grid, grid, indexing="ij")
    values = predict(left.ravel(), right.ravel()).reshape(left.shape + (3,)) * UNITS
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for col, ax in enumerate(axes):
        im = ax.pcolormesh(right, left, values[..., col], shading="auto", cmap="viridis")
        fig.colorbar(im, ax=ax, label=LABELS[col])
        if measured is not None:
            ax.plot(measured[:, 1], measured[:, 0], "w+", ms=6)
        ax.set_xlabel("right PWM")
        ax.set_ylabel("left PWM")
    fig.suptitle("%s: one step's mean displacement in the robot frame (+: measured pairs)" % name)
    fig.tight_layout()
    path = os.path.join(folder, "model_%s.png" % name.replace(" ", "_"))
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def losses(fit, folder):
    """Training and validation loss per epoch (thesis figure 5.8)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogy(fit.train_loss, label="training")
    ax.semilogy(fit.validation_loss, label="validation (held out)")
    ax.set_xlabel("epoch")
    ax.set_ylabel("mean squared error (standardised outputs)")
    ax.legend()
    ax.set_title("Network loss")
    fig.tight_layout()
    path = os.path.join(folder, "network_loss.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
