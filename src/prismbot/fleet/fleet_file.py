"""The fleet file (format prismbot-fleet/1, config/fleet.yaml): every robot of a
fleet, its namespace, robot description, radio URI, rigid body, path and
offset, controller, model and machine, in one file.

load_fleet() validates the file as a whole and returns it resolved: every
robot with every field (defaults applied, files made absolute, its sim start
pose, its dongle and the send rate its dongle can carry). Errors are
FleetError and name the robot (both robots, for a clash) and the field.
"""
import difflib
import functools
import math
import os
import re
import sys

import numpy as np
import yaml

from prismbot.bags import robot_description
from prismbot import share

FORMAT = "prismbot-fleet/1"
CONFIG = share.config()

# What a robot entry may say; `defaults:` may say the same except the robot's own
# identity (name, uri, rigid_body, path_offset, seed, start).
ROBOT_DEFAULTS = {
    "robot_file": "",            # config/robots/*.yaml; "": the thesis robot
    "plant_file": "plant_default.yaml",  # the simulated robot (sim only)
    "controller": "mdp",         # diff_drive or mdp
    "params_file": "mdp_step.yaml",  # the strategy's parameters
    "model_file": "models/recovered_table_5_1_gaussian_table.yaml",  # mdp's learned model
    "path": "figure8",           # figure8 (0.6 m x 0.3 m), or a path file (CSV/YAML, m)
    "command_period": 0.5,       # s each command is held (0: a new one at every pose)
    "footprint_radius": 0.03,    # m, the robot as a disc (a Crazyflie 2.0 board's half-diagonal)
    "machine": "local",          # which entry of machines: runs its controller
    "send_rate": 100.0,          # Hz: the radio's target packets per second to the robot
    "controller_params": {},     # the controller nodelet's own (config/controller.yaml) to set
}
ROBOT_OWN = {"name", "uri", "rigid_body", "path_offset", "seed", "start"}
TOP = {"format", "defaults", "radio", "clearance", "shared_floor", "machines", "robots"}
RADIO_DEFAULTS = {
    # Exchanges per second one Crazyradio PA carries for robots on different
    # addresses: each one is a USB control transfer (the address) plus a bulk
    # OUT and IN at full speed (1 ms frames). See docs/fleet.md, "Radio capacity".
    "dongle_capacity": 500.0,
    "command_timeout": 0.2,  # s: the radio's deadman; a robot needs two sends within it
    # Which entry of machines: the dongles are plugged into; it runs the radio
    # managers and the motion capture (sim:=false).
    "machine": "local",
}
MACHINE_KEYS = {"address", "user", "env_loader", "ssh_port", "timeout"}
CONTROLLERS = ("diff_drive", "mdp")
URI = re.compile(r"^radio://(\d+)/(\d+)/(250K|1M|2M)(?:/([0-9A-Fa-f]{10}))?$")
NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
# The figure-8 the controller makes when it has no path file
# (control/path.h, Path::figureEight: the lemniscate of Gerono, a = b = 0.3 m).
FIGURE8_A, FIGURE8_B = 0.3, 0.3


class FleetError(ValueError):
    pass


def _nearest(key, known):
    close = difflib.get_close_matches(key, sorted(known), n=1)
    return " (did you mean %s?)" % close[0] if close else ""


def parse_uri(uri):
    """(dongle index, channel, rate, address) of radio://index/channel/rate[/address]."""
    m = URI.match(uri) if isinstance(uri, str) else None
    if not m or int(m.group(2)) > 125:
        raise ValueError("'%s' is not radio://<dongle>/<channel 0-125>/<250K|1M|2M>[/<10 hex "
                         "digits>]" % (uri,))
    return int(m.group(1)), int(m.group(2)), m.group(3), (m.group(4) or "E7E7E7E7E7").upper()


def path_points(path):
    """The path's points (n x 2, m) before its offset: figure8, or a CSV/YAML file."""
    if path == "figure8":
        t = np.linspace(0, 2 * math.pi, 721)
        return np.column_stack([FIGURE8_A * np.cos(t), FIGURE8_B * np.sin(t) * np.cos(t)])
    if path.endswith((".yaml", ".yml")):
        with open(path) as f:
            doc = yaml.safe_load(f)
        pts = doc.get("points", doc) if isinstance(doc, dict) else doc
        return np.array([[float(p[0]), float(p[1])] for p in pts])
    rows = []
    with open(path) as f:
        for line in f:
            parts = line.strip().split(",")
            try:
                rows.append([float(parts[0]), float(parts[1])])
            except (ValueError, IndexError):
                continue  # comments and the header
    if len(rows) < 2:
        raise ValueError("fewer than two points")
    return np.array(rows)


def start_pose(points):
    """Where a simulated robot starts: the path's first point, facing along it."""
    d = points[1] - points[0]
    return [float(points[0][0]), float(points[0][1]), math.atan2(d[1], d[0])]


def share_rates(targets, packets_per_send, capacity):
    """Each robot's send rate on one dongle: its target, or less, evenly (water
    filling: every robot below its target gets the same rate, and the packets
    of all of them fill the capacity)."""
    n = len(targets)
    order = sorted(range(n), key=lambda i: targets[i])
    rates = [0.0] * n
    left, remaining = capacity, list(order)
    while remaining:
        weight = sum(packets_per_send[i] for i in remaining)
        even = left / weight
        i = remaining[0]
        if targets[i] <= even:
            rates[i] = float(targets[i])
            left -= targets[i] * packets_per_send[i]
            remaining.pop(0)
        else:
            for j in remaining:
                rates[j] = even
            break
    return rates


def _resolve_file(base, value, what, name):
    if value in ("", "figure8") and what in ("robot_file", "path"):
        return value
    for root in (base, CONFIG):
        p = value if os.path.isabs(value) else os.path.join(root, value)
        if os.path.exists(p):
            return os.path.realpath(p)
    raise FleetError("robot %s: %s: no such file '%s' (relative names are looked up beside "
                     "the fleet file, then in the package's config/)" % (name, what, value))


def _finite_list(value, n):
    """Whether value is a list of n finite numbers."""
    return isinstance(value, list) and len(value) == n and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
        for v in value)


def _check_number(name, key, value, low, high):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or not low <= value <= high:
        raise FleetError("robot %s: %s: must be a number in [%g, %g], not %r"
                         % (name, key, low, high, value))


@functools.lru_cache(maxsize=None)
def _controller_keys():
    """The controller nodelet's parameters (config/controller.yaml), read once."""
    with open(os.path.join(CONFIG, "controller.yaml")) as f:
        return frozenset(yaml.safe_load(f))


# Set by the fleet file's own fields, not through controller_params.
OWN_CONTROLLER_KEYS = {"controller", "robot_file", "path_file", "path_offset", "command_period"}


def _check_controller_params(name, params):
    if not isinstance(params, dict):
        raise FleetError("robot %s: controller_params: must be a mapping of the controller's "
                         "parameters (config/controller.yaml)" % name)
    known = _controller_keys() - OWN_CONTROLLER_KEYS
    for key in params:
        if key in OWN_CONTROLLER_KEYS:
            raise FleetError("robot %s: controller_params: %s is the fleet file's own field"
                             % (name, key))
        if key not in known:
            raise FleetError("robot %s: controller_params: unknown parameter '%s'%s (known: "
                             "config/controller.yaml)" % (name, key, _nearest(key, known)))


def _robot(entry, index, defaults, base, machines):
    if not isinstance(entry, dict):
        raise FleetError("robots[%d]: must be a mapping" % index)
    name = entry.get("name")
    if not isinstance(name, str) or not NAME.match(name):
        raise FleetError("robots[%d]: name: must be a ROS name (a letter, then letters, digits "
                         "or _), not %r" % (index, name))
    for key in entry:
        if key not in ROBOT_DEFAULTS and key not in ROBOT_OWN:
            raise FleetError("robot %s: unknown field '%s'%s" % (
                name, key, _nearest(key, set(ROBOT_DEFAULTS) | ROBOT_OWN)))
    r = dict(defaults)
    r.update(entry)
    r["index"] = index
    if "uri" not in entry:
        raise FleetError("robot %s: uri: missing (radio://<dongle>/<channel>/<rate>/<address>)"
                         % name)
    try:
        r["dongle"], r["channel"], r["datarate"], r["address"] = parse_uri(entry["uri"])
    except ValueError as e:
        raise FleetError("robot %s: uri: %s" % (name, e))
    r.setdefault("rigid_body", name)
    r.setdefault("seed", index + 1)
    off = r.get("path_offset", [0.0, 0.0])
    if not _finite_list(off, 2):
        raise FleetError("robot %s: path_offset: must be [x, y] in m, not %r" % (name, off))
    r["path_offset"] = [float(v) for v in off]
    if r["controller"] not in CONTROLLERS:
        raise FleetError("robot %s: controller: '%s' is not one of %s"
                         % (name, r["controller"], ", ".join(CONTROLLERS)))
    if r["machine"] not in machines:
        raise FleetError("robot %s: machine: '%s' is not in machines: (%s)"
                         % (name, r["machine"], ", ".join(sorted(machines))))
    _check_number(name, "command_period", r["command_period"], 0, 10)
    _check_number(name, "footprint_radius", r["footprint_radius"], 1e-3, 1)
    _check_number(name, "send_rate", r["send_rate"], 10, 1000)
    _check_controller_params(name, r["controller_params"])
    for key in ("robot_file", "plant_file", "params_file", "model_file", "path"):
        if not isinstance(r[key], str):
            raise FleetError("robot %s: %s: must be a file name" % (name, key))
        r[key] = _resolve_file(base, r[key], key, name)
    try:
        robot = robot_description.load_robot(r["robot_file"] or robot_description.THESIS_ROBOT)
    except robot_description.RobotError as e:
        raise FleetError("robot %s: robot_file: %s" % (name, e))
    r["motors"] = len(robot["motors"])
    # One packet per send on the Prism firmware; one per motor through motorPowerSet.
    r["packets_per_send"] = 1 if robot.get("firmware", "prism") == "prism" else r["motors"]
    try:
        r["points"] = path_points(r["path"]) + np.array(r["path_offset"])
    except (OSError, ValueError, yaml.YAMLError) as e:
        raise FleetError("robot %s: path: %s: %s" % (name, r["path"], e))
    if "start" in entry:
        s = entry["start"]
        if not _finite_list(s, 3):
            raise FleetError("robot %s: start: must be [x, y, yaw] (m, m, rad), not %r"
                             % (name, s))
        r["start"] = [float(v) for v in s]
    else:
        r["start"] = start_pose(r["points"])
    return r


def _check_unique(robots, key, what):
    seen = {}
    for r in robots:
        value = r[key] if not callable(key) else key(r)
        if value in seen:
            raise FleetError("robots %s and %s: %s" % (seen[value]["name"], r["name"], what(value)))
        seen[value] = r


def _check_paths(robots, clearance):
    from scipy.spatial import cKDTree
    boxes = [(r["points"].min(axis=0), r["points"].max(axis=0)) for r in robots]
    trees = {}  # robot index -> the k-d tree of its path, built once when first needed
    for i, a in enumerate(robots):
        for j in range(i + 1, len(robots)):
            b = robots[j]
            need = a["footprint_radius"] + b["footprint_radius"] + clearance
            gap = np.maximum(boxes[j][0] - boxes[i][1], boxes[i][0] - boxes[j][1])
            if np.hypot(*np.maximum(gap, 0)) >= need:
                continue
            if i not in trees:
                trees[i] = cKDTree(a["points"])
            d = float(trees[i].query(b["points"], k=1)[0].min())
            if d < need:
                raise FleetError(
                    "robots %s and %s: their paths come %.3f m apart, less than their "
                    "footprints and the clearance (%.3f m): move one (path_offset)"
                    % (a["name"], b["name"], d, need))


def _share_dongles(robots, radio):
    by_dongle = {}
    for r in robots:
        by_dongle.setdefault(r["dongle"], []).append(r)
    need = 2.0 / radio["command_timeout"]
    for dongle, rs in sorted(by_dongle.items()):
        rates = share_rates([r["send_rate"] for r in rs], [r["packets_per_send"] for r in rs],
                            radio["dongle_capacity"])
        for r, rate in zip(rs, rates):
            r["dongle_robots"] = len(rs)
            r["granted_rate"] = rate
        if min(rates) < need:
            raise FleetError(
                "dongle %d carries %d robots (%s .. %s): %.1f Hz each at %g packets/s, below the "
                "%.0f Hz the %.1f s deadman needs (two sends within it): spread them over more "
                "dongles (the uri's first number)" % (
                    dongle, len(rs), rs[0]["name"], rs[-1]["name"], min(rates),
                    radio["dongle_capacity"], need, radio["command_timeout"]))
    return by_dongle


def load_fleet_or_say(path, tool):
    """load_fleet, or None after printing the error as `tool: ...` on stderr (the
    command-line tools' way out, exit status 1)."""
    try:
        return load_fleet(path)
    except FleetError as e:
        print("%s: %s" % (tool, e), file=sys.stderr)
        return None


def load_fleet(path):
    """The validated, resolved fleet: {robots: [...], machines, radio, clearance, dongles}."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise FleetError("%s: %s" % (path, e))
    try:
        return _load(doc, os.path.dirname(os.path.realpath(path)))
    except FleetError as e:
        raise FleetError("%s: %s" % (path, e))


def _load(doc, base):
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise FleetError("format: must be %s" % FORMAT)
    for key in doc:
        if key not in TOP:
            raise FleetError("unknown field '%s'%s" % (key, _nearest(key, TOP)))
    defaults = dict(ROBOT_DEFAULTS)
    for key, value in (doc.get("defaults") or {}).items():
        if key not in ROBOT_DEFAULTS:
            raise FleetError("defaults: unknown field '%s'%s%s" % (
                key, _nearest(key, ROBOT_DEFAULTS),
                " (a robot's own: set it per robot)" if key in ROBOT_OWN else ""))
        defaults[key] = value
    radio = dict(RADIO_DEFAULTS)
    for key, value in (doc.get("radio") or {}).items():
        if key not in RADIO_DEFAULTS:
            raise FleetError("radio: unknown field '%s'%s" % (key, _nearest(key, RADIO_DEFAULTS)))
        if key == "machine":
            radio[key] = value
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value <= 0:
            raise FleetError("radio: %s: must be a positive number" % key)
        radio[key] = float(value)
    machines = doc.get("machines") or {"local": {"address": "localhost"}}
    if radio["machine"] != "local" and radio["machine"] not in machines:
        raise FleetError("radio: machine: '%s' is not in machines: (%s)"
                         % (radio["machine"], ", ".join(sorted(machines))))
    for m, spec in machines.items():
        if not isinstance(spec, dict) or "address" not in spec:
            raise FleetError("machines: %s: must say its address" % m)
        for key in spec:
            if key not in MACHINE_KEYS:
                raise FleetError("machines: %s: unknown field '%s'%s"
                                 % (m, key, _nearest(key, MACHINE_KEYS)))
    clearance = doc.get("clearance", 0.02)
    if isinstance(clearance, bool) or not isinstance(clearance, (int, float)) or clearance < 0:
        raise FleetError("clearance: must be a distance in m (>= 0)")
    entries = doc.get("robots")
    if not isinstance(entries, list) or not entries:
        raise FleetError("robots: must list at least one robot")
    robots = [_robot(e, i, defaults, base, machines) for i, e in enumerate(entries)]
    _check_unique(robots, "name", lambda v: "both are named '%s'" % v)
    _check_unique(robots, "rigid_body", lambda v: "both track rigid body '%s'" % v)
    _check_unique(
        robots, lambda r: (r["channel"], r["datarate"], r["address"]),
        lambda v: "both listen on channel %d at %s, address %s: each would take the other's "
                  "commands (on any dongle)" % v)
    shared = doc.get("shared_floor", False)
    if not isinstance(shared, bool):
        raise FleetError("shared_floor: must be true or false")
    if not shared:
        # Each robot its own floor: paths that come close are a mistake.
        _check_paths(robots, float(clearance))
    dongles = _share_dongles(robots, radio)
    return {"robots": robots, "machines": machines, "radio": radio,
            "clearance": float(clearance), "shared_floor": shared, "dongles": dongles}


def describe(fleet):
    """One line per dongle and per robot: what the launch will make of the file."""
    out = []
    for dongle, rs in sorted(fleet["dongles"].items()):
        out.append("dongle %d: %d robots, %s Hz each (%g exchanges/s)" % (
            dongle, len(rs), "/".join(sorted({"%.1f" % r["granted_rate"] for r in rs})),
            fleet["radio"]["dongle_capacity"]))
    for r in fleet["robots"]:
        out.append("  %-10s %-28s %d motors  %-10s %-9s %s  on %s" % (
            r["name"], r["uri"], r["motors"], r["controller"],
            "%.1f Hz" % r["granted_rate"], os.path.basename(r["path"]), r["machine"]))
    return "\n".join(out)

