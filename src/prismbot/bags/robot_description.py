"""A robot description (config/robots/*.yaml, format prismbot-robot/1): a Prism
bot's motors in command order, the Crazyflie output each is wired to, the
firmware and the learned PWM range. The C++ side reads the same file with the
same rules (src/common/robot_description.cpp)."""
import math

import yaml
from prismbot import share

THESIS_ROBOT = share.config("robots", "prism_thesis.yaml")
OUTPUTS = ("M1", "M2", "M3", "M4")


class RobotError(ValueError):
    pass


def load_robot(path):
    """The validated robot description: {name, firmware, pwm_max, motors: [...]}. Raises
    RobotError naming the file and the field."""
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise RobotError("%s: %s" % (path, e))

    def fail(field, why):
        raise RobotError("%s: %s: %s" % (path, field, why))

    if not isinstance(doc, dict) or doc.get("format") != "prismbot-robot/1":
        fail("format", "must be prismbot-robot/1")
    known = {"format", "name", "firmware", "pwm_max", "motors", "notes", "logging"}
    if not isinstance(doc.get("name"), str) or not doc["name"]:
        fail("name", "must be the robot's name")
    for key in doc:
        if key not in known:
            fail(key, "unknown field (known: %s)" % ", ".join(sorted(known)))
    if doc.get("firmware", "prism") not in ("prism", "stock"):
        fail("firmware", "must be prism or stock")
    motors = doc.get("motors")
    if not isinstance(motors, list) or not 2 <= len(motors) <= 4:
        fail("motors", "must list 2 to 4 motors")
    seen = set()
    for i, m in enumerate(motors):
        where = "motors[%d]" % i
        for key in m:
            if key not in ("name", "output", "position", "axis", "like"):
                fail("%s.%s" % (where, key), "unknown field")
        if m.get("output") not in OUTPUTS:
            fail(where + ".output", "must be one of %s" % ", ".join(OUTPUTS))
        if m["output"] in seen:
            fail(where + ".output", "%s is wired twice" % m["output"])
        seen.add(m["output"])
        for key in ("position", "axis"):
            v = m.get(key)
            if not (isinstance(v, list) and len(v) == 2 and all(
                    isinstance(x, (int, float)) and math.isfinite(x) for x in v)):
                fail("%s.%s" % (where, key), "must be [x, y] (finite numbers)")
        if math.hypot(*m["axis"]) < 1e-9:
            fail(where + ".axis", "must not be zero")
        if m.get("like") not in ("left", "right"):
            fail(where + ".like", "must be left or right (the thesis motor it is built like)")
    if doc.get("firmware", "prism") == "prism" and sorted(m["output"] for m in motors) != ["M1", "M4"]:
        fail("firmware", "the Prism firmware's packet drives exactly M4 and M1; use stock for "
             "other wiring or more motors")
    check_logging(doc.get("logging", []), fail)
    pwm_max = doc.get("pwm_max", 30000)
    if not (isinstance(pwm_max, (int, float)) and 0 < pwm_max <= 65535):
        fail("pwm_max", "must be in (0, 65535]")
    return doc


def check_logging(blocks, fail):
    """The robot's log blocks (the C++ reader's rules: src/common/robot_description.cpp)."""
    if not isinstance(blocks, list):
        fail("logging", "must list log blocks ([] for none)")
    names = set()
    for i, b in enumerate(blocks):
        where = "logging[%d]" % i
        if not isinstance(b, dict):
            fail(where, "must be {name, period_ms, variables}")
        for key in b:
            if key not in ("name", "period_ms", "variables"):
                fail("%s.%s" % (where, key), "unknown field")
        if not isinstance(b.get("name"), str) or not b["name"] or b["name"] in names:
            fail(where + ".name", "must be a name of its own")
        names.add(b["name"])
        period = b.get("period_ms")
        if not (isinstance(period, int) and 10 <= period <= 2540 and period % 10 == 0):
            fail(where + ".period_ms", "must be a multiple of 10 ms from 10 to 2540")
        variables = b.get("variables")
        if not isinstance(variables, list) or not variables:
            fail(where + ".variables", "must list group.name variables")
        for v in variables:
            group, _, name = str(v).partition(".")
            if not (isinstance(v, str) and group and name):
                fail(where + ".variables", "%r must be group.name (e.g. gyro.z)" % (v,))


def motor_count(path):
    """The number of motors of the robot file at path."""
    return len(load_robot(path)["motors"])
