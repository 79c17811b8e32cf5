"""Calibrate the rig at the start of a session: from a short recording of known
commands (a collection whose commands file is prismbot_calibrate_body's
design), the rigid body's heading offset against the learned model's frame,
with its uncertainty, written to the body map as that body's yaw_offset.

  rosrun prismbot prismbot_calibrate_body --model MODEL --print-design > calibration.txt
  roslaunch prismbot collect.launch sim:=false commands_file:=$PWD/calibration.txt \\
      repeats:=5 record:=true bag:=$PWD/calibration.bag
  rosrun prismbot calibrate_body calibration.bag --model MODEL
  roslaunch prismbot experiment.launch ... yaw_offset:=OFFSET

(--bodies config/mocap_bodies.yaml --body NAME writes it into a body map instead.)

The steps are read offline (no master) as fit_models reads them; the estimate
is prismbot_calibrate_body's (planner/body_calibration.h: one estimator for
this, the evaluator and the controller's session model). Poses recorded with
an offset already in the body map are corrected by it, so the new offset is
the old one plus what the recording shows."""
import argparse
import os
import re
import subprocess
import sys
import tempfile

import yaml

from prismbot import built
from prismbot.bags.bag_steps import BagError, StepExtractor, read_bags


def write_steps(steps, file):
    """The steps as prismbot_calibrate_body --steps reads them."""
    with open(file, "w") as f:
        f.write("pwm,dx,dy,dyaw\n")
        for pwm, d in zip(steps.pwm, steps.delta):
            f.write("%s,%.9g,%.9g,%.9g\n" % ("/".join(str(int(v)) for v in pwm), d[0], d[1], d[2]))


def calibrate(bag, model, program, dt=0.5, command_topic="cmd", pose_topic="pose"):
    """The calibration's fields (yaw_offset, yaw_offset_sd, ...) from a bag."""
    steps = StepExtractor(dt).extract(read_bags([bag], command_topic, pose_topic))
    if len(steps.t0) < 3:
        raise ValueError("%s: %d usable steps; a calibration needs at least 3" % (
            bag, len(steps.t0)))
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "steps.csv")
        write_steps(steps, csv)
        run = subprocess.run([program, "--model", model, "--steps", csv],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             universal_newlines=True)
    if run.returncode != 0:
        raise ValueError(run.stderr.strip() or "prismbot_calibrate_body failed")
    return yaml.safe_load(run.stdout)


def body_offset(bodies, body):
    """The yaw_offset the body map holds for `body` (a rigid-body name or a robot namespace)."""
    with open(bodies) as f:
        doc = yaml.safe_load(f) or {}
    for entry in doc.get("bodies") or []:
        if body in (entry.get("name"), entry.get("robot")):
            return float(entry.get("yaw_offset", 0.0))
    raise KeyError("%s has no rigid body or robot named %r" % (bodies, body))


def set_body_offset(bodies, body, offset, note):
    """Writes `offset` as the body's yaw_offset, keeping the file's other lines and comments."""
    with open(bodies) as f:
        lines = f.read().split("\n")
    start = None
    for i, line in enumerate(lines):
        m = re.match(r"^(\s*)-\s*(name|robot|id):\s*(\S+)", line)
        if m and m.group(3).strip("'\"") == body:
            start = i
            break
        m = re.match(r"^(\s*)-?\s*(name|robot):\s*(\S+)", line)
        if m and m.group(3).strip("'\"") == body:
            # A key on a later line of the entry: go back to the entry's dash.
            start = next(k for k in range(i, -1, -1) if lines[k].lstrip().startswith("-"))
            break
    if start is None or "{" in lines[start]:
        raise KeyError("%s: no block entry for %r to write yaw_offset into (a one-line {...} "
                       "entry: write it by hand)" % (bodies, body))
    indent = " " * (len(lines[start]) - len(lines[start].lstrip()) + 2)
    end = start + 1
    while end < len(lines) and lines[end].startswith(indent) and not lines[end].lstrip() \
            .startswith("-"):
        end += 1
    new = "%syaw_offset: %.4f  # %s" % (indent, offset, note)
    for k in range(start + 1, end):
        if lines[k].lstrip().startswith("yaw_offset:"):
            lines[k] = new
            break
    else:
        lines.insert(end, new)
    with open(bodies + ".part", "w") as f:
        f.write("\n".join(lines))
    os.replace(bodies + ".part", bodies)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("bag", help="the calibration run (collect.launch with the design's commands)")
    p.add_argument("--model", required=True, help="the model the session's controllers plan on")
    p.add_argument("--bodies", help="the body map to write the offset into "
                                    "(config/mocap_bodies.yaml); without it, only print")
    p.add_argument("--body", help="the rigid body (or robot) in --bodies [the bag's robot]")
    p.add_argument("--program", help="prismbot_calibrate_body [the built one]")
    p.add_argument("--dt", type=float, default=0.5, help="s each command was held")
    p.add_argument("--command-topic", default="cmd")
    p.add_argument("--pose-topic", default="pose")
    a = p.parse_args(argv)
    try:
        c = calibrate(a.bag, a.model, a.program or built.program("prismbot_calibrate_body", "calibrate_body"), a.dt, a.command_topic,
                      a.pose_topic)
    except (BagError, ValueError, OSError) as e:
        print("calibrate_body: %s" % e, file=sys.stderr)
        return 2
    print("calibrate_body: the recording's heading offset %.4f +- %.4f rad (1 sd) from %d "
          "steps (%d rejected) in %.0f s; walking %.3f rad off the tracked x axis; speed %.2f "
          "of the model's" % (c["yaw_offset"], c["yaw_offset_sd"], c["steps"],
                               c["rejected"], c["robot_time"], c["walking_direction"],
                               c["scale"]))
    if not a.bodies:
        print("calibrate_body: give it to the launch: yaw_offset:=%.4f (plus any offset the "
              "recording was made with)" % c["yaw_offset"])
        return 0
    body = a.body or "prismbot"
    try:
        old = body_offset(a.bodies, body)
        total = old + c["yaw_offset"]
        set_body_offset(a.bodies, body, total, "rad, calibrate_body of %s: +- %.4f (1 sd)" % (
            os.path.basename(a.bag), c["yaw_offset_sd"]))
    except (KeyError, OSError) as e:
        print("calibrate_body: %s" % e, file=sys.stderr)
        return 2
    print("calibrate_body: %s: %s yaw_offset %.4f -> %.4f rad" % (a.bodies, body, old, total))
    return 0
