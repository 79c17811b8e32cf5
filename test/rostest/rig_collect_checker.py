#!/usr/bin/env python3
"""rostest node: collect.launch sim:=false, unchanged, against the simulated
rig (prismbot.rig), then the collection fitted as scripts/fit_models fits it:
the Gaussian table must reproduce the rig's plant table
(config/plant_default.yaml, the table its robot was solved to give back), as
the simulated collection of the same plant does, by the project's fidelity
criterion (prismbot.fitting.gaussian_fit.reproduction: every mean within 4
standard errors or 0.1 mm / 0.003 rad, every spread within 4 standard errors).

The still command (0/0) is the figure that shows the command's timing: it
follows a moving step 15 times in 16, and the table has it at 0.000 mm, so
any delay between a step's stamp and the motors carries the moving command
into it (docs/rig.md: the driver's send grid, 0-10 ms, left it 0.12 mm a
step forward, 13 standard errors off).

On a busy machine the rig itself (its emulated dongle and bodies share the
cores with the driver) can be late to take a packet: each step's delay is
measured from its stamp to the packet with its command reaching the
robot, off the emulated air (Crazyradio.packets). The table is checked on
the steps whose command arrived within ON_TIME, and at least 3 in 4 of the
steps must have: the send grid's 0-10 ms leaves about a quarter on time.
"""
import bisect
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import rospy
import rostest

from prismbot import share
from prismbot.bags.bag_steps import StepExtractor, Steps, read_bags
from prismbot.bench.bench_radio import free_port
from prismbot.fitting.gaussian_fit import fit_gaussian_table, read_reference, reproduction
from prismbot.rig.crazyradio import setpoint
from prismbot.rig.rig import Rig
from prismbot_test_tools import port as test_port

REPEATS = 12
GRID = 16  # the default levels' pairs: 0, 10000, 20000, 30000 on each motor
ON_TIME = 0.003  # s from a step's stamp to its command on the air


def arrival_delays(steps, packets):
    """Per step, s from its stamp to the first packet after it that carries
    its command (left on M4, right on M1: the thesis robot's setpoint)."""
    times = [p.time for p in packets]
    commands = [setpoint(p.data) for p in packets]
    delays = []
    for t0, pwm in zip(steps.t0, steps.pwm):
        want = (int(pwm[0]), int(pwm[1]))
        k = bisect.bisect_left(times, t0 - 0.001)
        while k < len(times) and commands[k] != want:
            k += 1
        delays.append(times[k] - t0 if k < len(times) else float("inf"))
    return np.array(delays)


class RigCollection(unittest.TestCase):
    def test_a_collection_on_the_rig_gives_back_its_plant_table(self):
        port = test_port(90)
        plant = share.config("plant_default.yaml")
        rig = Rig(plant, body="collect", command_port=port, data_port=port + 1)
        work = tempfile.mkdtemp(prefix="rig_collect_")
        bag = os.path.join(work, "collect.bag")
        log = os.path.join(work, "launch.log")
        env = dict(rig.env(), ROS_MASTER_URI="http://127.0.0.1:%d" % free_port())
        try:
            with open(log, "w") as out:
                # exit_when_done: the launch ends when the schedule is complete.
                done = subprocess.run(
                    ["roslaunch", "prismbot", "collect.launch", "sim:=false", "robot:=collect",
                     "repeats:=%d" % REPEATS, "bag:=" + bag, "mocap_server:=127.0.0.1",
                     "local_address:=127.0.0.1", "command_port:=%d" % port,
                     "data_port:=%d" % (port + 1)],
                    stdout=out, stderr=subprocess.STDOUT, env=env, timeout=600)
        finally:
            rig.stop()
        self.assertEqual(done.returncode, 0, open(log).read()[-3000:])
        extractor = StepExtractor(0.5)
        steps = extractor.extract(read_bags([bag]))
        print("rig collection: %d steps measured (%s), %d packets reached the robot"
              % (len(steps.t0), extractor.report() or "none dropped", rig.robot.packets))
        self.assertGreaterEqual(len(steps.t0), 0.95 * REPEATS * GRID, extractor.report())
        delays = arrival_delays(steps, rig.radio.packets())
        on_time = delays <= ON_TIME
        print("rig collection: each step's command on the air %.1f ms after its stamp (median; "
              "90th percentile %.1f ms); %d of %d within %.0f ms"
              % (1e3 * np.median(delays), 1e3 * np.percentile(delays, 90), on_time.sum(),
                 len(delays), 1e3 * ON_TIME))
        self.assertGreaterEqual(on_time.mean(), 0.75)
        steps = Steps(*(np.asarray(f)[on_time] for f in steps))
        cells, too_few = fit_gaussian_table(steps)
        self.assertEqual(too_few, [])
        off, checked, worst = reproduction(cells, read_reference(plant))
        dx = steps.delta[~steps.pwm.any(axis=1), 0]
        print("rig collection: the still command's forward step %.3f mm (sd %.3f, n %d); "
              "%d of %d figures off; the closest, %s, at %.2f of its limit"
              % (1e3 * dx.mean(), 1e3 * dx.std(ddof=1), len(dx), len(off), checked, worst[1],
                 worst[0]))
        self.assertEqual(checked, 6 * GRID)
        self.assertEqual(off, [])
        self.assertEqual(rig.bed.handler.errors, [])


if __name__ == "__main__":
    rospy.init_node("rig_collect_checker")
    rostest.rosrun("prismbot", "rig_collect", RigCollection, sys.argv)
