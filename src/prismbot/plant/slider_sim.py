"""The slider simulator (thesis figure 4.2): a slider per motor (0 to 35000 PWM)
drives a robot under a model file, drawing its path; or it plays a command
sequence back open loop. The model's mean step is integrated over its dt."""
import argparse
import math
import sys

import numpy as np
import rospy

from prismbot.fitting.gaussian_fit import interpolate_table
from prismbot.fitting.mlp_fit import evaluate_layers
from prismbot.bags.model_file import read_model


class ModelStep:
    """A model file's mean step (dx, dy, dyaw) for any PWM pair."""

    def __init__(self, path):
        self.model = read_model(path)
        self.dt = float(self.model["dt"])
        self.kind = self.model["kind"]
        if self.kind == "gaussian_table":
            self.levels = np.array(self.model["pwm_levels"], dtype=float)
            self.cells = {(float(c["left"]), float(c["right"])): np.array(c["mean"])
                          for c in self.model["cells"]}
        elif self.kind != "mlp":
            raise ValueError("%s: unknown model kind %r" % (path, self.kind))

    def mean(self, left, right):
        if self.kind == "mlp":
            x = np.array([[left, right]], dtype=float) * self.model["input_scale"]
            return evaluate_layers(self.model["layers"], x)[0]
        # A pair the table left out (too few samples) moves the robot nowhere.
        return interpolate_table(self.levels, self.cells, left, right, missing=np.zeros(3))


def advance(pose, delta):
    """Applies a robot-frame step (dx, dy, dyaw) to a world pose (x, y, yaw)."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    return (x + c * delta[0] - s * delta[1], y + s * delta[0] + c * delta[1],
            math.remainder(yaw + delta[2], 2 * math.pi))


def play(model, commands, start=(0.0, 0.0, 0.0)):
    """Open-loop playback: commands is [(left, right)] one per model step; returns the poses."""
    poses = [start]
    for left, right in commands:
        poses.append(advance(poses[-1], model.mean(left, right)))
    return poses


def read_commands(path):
    """A CSV of left,right PWM per line (one per model step; '#' comments, optional header)."""
    out = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.split("#")[0].strip()
            if not line:
                continue
            parts = line.replace(",", " ").split()
            try:
                out.append((float(parts[0]), float(parts[1])))
            except (ValueError, IndexError):
                if number == 1:
                    continue
                raise ValueError("%s:%d: expected left,right PWM" % (path, number))
    return out


def run_window(model, commands=None, seconds_per_step=0.1):
    """The interactive window: sliders for the two motors, the path drawn as it goes."""
    import matplotlib.pyplot as plt
    from matplotlib.widgets import Button, Slider

    fig = plt.figure(figsize=(8, 7))
    ax = fig.add_axes([0.1, 0.28, 0.85, 0.65])
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("%s model: drag the sliders (PWM) to drive" % model.kind)
    left = Slider(fig.add_axes([0.15, 0.15, 0.7, 0.03]), "left", 0, 35000, valinit=0, valstep=500)
    right = Slider(fig.add_axes([0.15, 0.10, 0.7, 0.03]), "right", 0, 35000, valinit=0, valstep=500)
    reset = Button(fig.add_axes([0.8, 0.02, 0.15, 0.05]), "reset")
    state = {"poses": [(0.0, 0.0, 0.0)], "queue": list(commands or [])}
    (line,) = ax.plot([0], [0], "-", color="#f07820")
    (robot,) = ax.plot([0], [0], marker=(3, 0, -90), ms=14, color="#2060c0")

    def step(_frame):
        if state["queue"]:
            l, r = state["queue"].pop(0)
            left.set_val(l)
            right.set_val(r)
        state["poses"].append(advance(state["poses"][-1], model.mean(left.val, right.val)))
        xs, ys, yaws = zip(*state["poses"])
        line.set_data(xs, ys)
        robot.set_data([xs[-1]], [ys[-1]])
        robot.set_marker((3, 0, math.degrees(yaws[-1]) - 90))
        span = max(0.1, max(max(xs) - min(xs), max(ys) - min(ys)) * 0.6)
        cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
        ax.set_xlim(cx - span, cx + span)
        ax.set_ylim(cy - span, cy + span)
        return line, robot

    reset.on_clicked(lambda _e: state.update(poses=[(0.0, 0.0, 0.0)]))
    from matplotlib.animation import FuncAnimation
    animation = FuncAnimation(fig, step, interval=seconds_per_step * 1000, blit=False,
                              cache_frame_data=False)
    return fig, animation

def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("model", help="a model file (gaussian_table or mlp)")
    p.add_argument("--play", help="command sequence to play back")
    p.add_argument("--print", action="store_true", help="with --play: print the poses, no window")
    args = p.parse_args(rospy.myargv(sys.argv if argv is None else argv)[1:])
    try:
        model = ModelStep(args.model)
        commands = read_commands(args.play) if args.play else None
    except (OSError, ValueError) as e:
        sys.exit("slider_sim: %s" % e)
    if args.print:
        for x, y, yaw in play(model, commands or []):
            print("%.5f %.5f %.4f" % (x, y, yaw))
        return
    import matplotlib.pyplot as plt
    fig, animation = run_window(model, commands)  # keep the animation alive while shown
    plt.show()


if __name__ == "__main__":
    sys.exit(main())
