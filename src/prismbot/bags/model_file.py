"""The learned-model file (format prismbot-model/1, see docs/ARCHITECTURE.md):
written atomically, so an interrupted fit never leaves half a file."""
import datetime
import math
import os
import tempfile

import yaml

FORMAT = "prismbot-model/1"


class _FlowList(list):
    """A list written on one line: [a, b, c]."""


yaml.SafeDumper.add_representer(
    _FlowList, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", v, flow_style=True))


def _flow(value):
    if isinstance(value, dict):
        return {k: _flow(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        items = [_flow(v) for v in value]
        if all(not isinstance(v, (dict, list)) for v in items):
            return _FlowList(items)
        return items
    if hasattr(value, "tolist"):
        return _flow(value.tolist())
    return value


def _check_finite(value, where):
    if isinstance(value, dict):
        for k, v in value.items():
            _check_finite(v, "%s.%s" % (where, k) if where else k)
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            _check_finite(v, "%s[%d]" % (where, i))
    elif isinstance(value, float) and not math.isfinite(value):
        raise ValueError("model field %s is not finite (%r)" % (where, value))


def robot_of(sources):
    """The robot the bags recorded: the namespace of their command topics
    ("/prismbot/cmd" -> "prismbot"); several robots are joined with "+"."""
    names = sorted({s["command_topic"].strip("/").rsplit("/", 1)[0].rsplit("/", 1)[-1]
                    for s in sources if "/" in s["command_topic"].strip("/")})
    return "+".join(names)


def new_model(kind, dt, sources, samples, motors=2):
    return {
        "format": FORMAT,
        "kind": kind,
        "dt": float(dt),
        "outputs": ["dx", "dy", "dyaw"],
        "robot": {"name": robot_of(sources), "motors": int(motors)},
        "source": {"bags": [s["bag"] for s in sources],
                   "command_topic": sources[0]["command_topic"] if sources else "",
                   "pose_topic": sources[0]["pose_topic"] if sources else "",
                   "samples": int(samples),
                   "fitted_at": datetime.datetime.now(datetime.timezone.utc).isoformat(
                       timespec="seconds")},
    }


# More distinct PWM values than this over the training commands: a scattered design, not a grid.
GRID_LEVELS_MAX = 8


def grid_levels(pwm):
    """The PWM levels of the grid the training commands (rows, a PWM per motor)
    lie on: every value any motor took, sorted; None for a scattered design.
    A network has seen only those commands, so a planner told `levels: []`
    plans over their grid (control/mdp_strategy.h)."""
    values = sorted({int(v) for row in pwm for v in row})
    return values if len(values) <= GRID_LEVELS_MAX else None


def write_model(path, model):
    """Writes the model YAML to path atomically (a temporary file, then a rename)."""
    _check_finite(model, "")
    text = yaml.safe_dump(_flow(model), sort_keys=False, default_flow_style=False, width=120)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".%s." % os.path.basename(path), dir=folder)
    try:
        with os.fdopen(fd, "w") as f:
            f.write("# prismbot learned motion model: deltas per step in the robot frame, SI units\n")
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes the file 0600; a model is shared like any file the user writes.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def read_model(path):
    with open(path) as f:
        model = yaml.safe_load(f)
    if not isinstance(model, dict) or model.get("format") != FORMAT:
        raise ValueError("%s: format is not %s" % (path, FORMAT))
    return model
