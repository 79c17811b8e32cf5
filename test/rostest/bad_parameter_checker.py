#!/usr/bin/env python3
"""rostest node: starts controller_node, sim_bot_node and radio_node with bad parameters and
checks each exits non-zero with a message naming the parameter."""
import os
import subprocess
import sys
import tempfile
import unittest

import roslib.packages
import rospy
import rostest

HERE = os.path.dirname(os.path.realpath(__file__))
CONFIG = os.path.join(HERE, "..", "..", "config")
BODIES = os.path.join(CONFIG, "mocap_bodies.yaml")


def run_node(node, *args, **private):
    """Runs a node with its own name, so private parameters of one run don't leak into the
    next; `private` are set on the parameter server first (for lists, which the command
    line cannot give)."""
    run_node.count += 1
    found = roslib.packages.find_node("prismbot", node)
    assert found, "no %s in the prismbot package" % node
    for key, value in private.items():
        rospy.set_param("/badparam/%s_%d/%s" % (node, run_node.count, key), value)
    name = "__name:=%s_%d" % (node, run_node.count)
    proc = subprocess.run([found[0], "__ns:=/badparam", name] + list(args),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60,
                          universal_newlines=True)
    return proc.returncode, proc.stdout


run_node.count = 0


class BadParameter(unittest.TestCase):
    def test_negative_gain(self):
        code, out = run_node("controller_node", "_diff_drive/gain:=-5.0")
        self.assertNotEqual(code, 0, out)
        self.assertIn("diff_drive/gain", out)

    def test_unknown_controller(self):
        code, out = run_node("controller_node", "_controller:=pid")
        self.assertNotEqual(code, 0, out)
        self.assertIn("unknown strategy 'pid'", out)

    def test_missing_path_file(self):
        code, out = run_node("controller_node", "_path_file:=/nonexistent/path.csv")
        self.assertNotEqual(code, 0, out)
        self.assertIn("/nonexistent/path.csv", out)

    def test_a_misspelt_parameter_is_named_with_the_known_one(self):
        # The typo alone would start the node on defaults; a bad path stops it after the warning.
        code, out = run_node("controller_node", "_comand_period:=0.5",
                             "_path_file:=/nonexistent/path.csv")
        self.assertNotEqual(code, 0, out)
        self.assertIn("unknown parameter 'comand_period' (did you mean 'command_period'?)", out)
        code, out = run_node("radio_node", "_comand_timeout:=5", "_uri:=radio://0/200/2M")
        self.assertNotEqual(code, 0, out)
        self.assertIn("unknown parameter 'comand_timeout' (did you mean 'command_timeout'?)", out)

    def test_the_old_robot_parameter_stops_the_node_naming_its_new_name(self):
        # A robot file under the parameter's old name must not be ignored (the
        # thesis robot driven in its place): each nodelet that takes one stops.
        four = os.path.join(CONFIG, "robots", "prism_four.yaml")
        for node in ("controller_node", "radio_node", "collector_node"):
            code, out = run_node(node, "_robot:=" + four)
            self.assertNotEqual(code, 0, out)
            self.assertIn("/robot is now /badparam/%s_%d/robot_file" % (node, run_node.count), out)

    def test_radio_bad_uri(self):
        code, out = run_node("radio_node", "_uri:=radio://0/200/2M")
        self.assertNotEqual(code, 0, out)
        self.assertIn("uri", out)
        self.assertIn("channel must be 0..125", out)

    def test_radio_bad_data_rate(self):
        code, out = run_node("radio_node", "_uri:=radio://0/80/5M")
        self.assertNotEqual(code, 0, out)
        self.assertIn("data rate '5M'", out)

    def test_radio_bad_power(self):
        code, out = run_node("radio_node", "_power_dbm:=-10")
        self.assertNotEqual(code, 0, out)
        self.assertIn("power_dbm", out)

    def test_radio_unknown_firmware(self):
        code, out = run_node("radio_node", "_firmware:=betaflight")
        self.assertNotEqual(code, 0, out)
        self.assertIn("firmware", out)
        self.assertIn("'betaflight' is not '' (the robot file's), 'prism' or 'stock'", out)

    def test_radio_timeout_too_long(self):
        code, out = run_node("radio_node", "_command_timeout:=5.0")
        self.assertNotEqual(code, 0, out)
        self.assertIn("command_timeout", out)

    def test_mocap_without_bodies_file(self):
        code, out = run_node("mocap_node")
        self.assertNotEqual(code, 0, out)
        self.assertIn("bodies_file: is needed (or rigid_body", out)

    def test_mocap_unknown_stream(self):
        code, out = run_node("mocap_node", "_stream:=vicon", "_bodies_file:=" + BODIES)
        self.assertNotEqual(code, 0, out)
        self.assertIn("'vicon' is not 'natnet' or 'vrpn'", out)

    def test_mocap_bad_up_axis(self):
        code, out = run_node("mocap_node", "_up_axis:=x", "_bodies_file:=" + BODIES)
        self.assertNotEqual(code, 0, out)
        self.assertIn("up_axis", out)

    def test_mocap_unsupported_natnet_version(self):
        code, out = run_node("mocap_node", "_bodies_file:=" + BODIES, natnet_version="2.4")
        self.assertNotEqual(code, 0, out)
        self.assertIn("natnet_version", out)
        self.assertIn("not supported", out)

    def test_mocap_two_bodies_for_one_robot(self):
        bad = os.path.join(tempfile.gettempdir(), "prismbot_bad_bodies_%d.yaml" % os.getpid())
        with open(bad, "w") as f:
            f.write("bodies:\n  - {name: a, robot: r}\n  - {name: b, robot: r}\n")
        try:
            code, out = run_node("mocap_node", "_bodies_file:=" + bad)
        finally:
            os.unlink(bad)
        self.assertNotEqual(code, 0, out)
        self.assertIn("robot 'r' is given two rigid bodies", out)

    def test_mocap_body_without_name_or_id(self):
        bad = os.path.join(tempfile.gettempdir(), "prismbot_bad_bodies2_%d.yaml" % os.getpid())
        with open(bad, "w") as f:
            f.write("bodies:\n  - {robot: r}\n")
        try:
            code, out = run_node("mocap_node", "_bodies_file:=" + bad)
        finally:
            os.unlink(bad)
        self.assertNotEqual(code, 0, out)
        self.assertIn("bodies[0]", out)

    def test_sim_without_plant_file(self):
        code, out = run_node("sim_bot_node")
        self.assertNotEqual(code, 0, out)
        self.assertIn("plant_file", out)

    def test_sim_bad_plant_field(self):
        bad = os.path.join(tempfile.gettempdir(), "prismbot_bad_plant_%d.yaml" % os.getpid())
        with open(os.path.join(CONFIG, "plant_default.yaml")) as f:
            text = f.read().replace("  tau: 0.0015 ", "  tau: -1 ")
        with open(bad, "w") as f:
            f.write(text)
        try:
            code, out = run_node("sim_bot_node", "_plant_file:=" + bad)
        finally:
            os.unlink(bad)
        self.assertNotEqual(code, 0, out)
        self.assertIn("spin_up.tau", out)

    def mdp_with_model(self, edit, *args, **private):
        """Runs the MDP controller on a copy of the shipped network model changed by `edit`."""
        with open(os.path.join(CONFIG, "models", "recovered_table_5_1_mlp.yaml")) as f:
            text = edit(f.read())
        bad = os.path.join(tempfile.gettempdir(), "prismbot_bad_model_%d.yaml" % os.getpid())
        with open(bad, "w") as f:
            f.write(text)
        try:
            return run_node("controller_node", "_controller:=mdp", "_mdp/model_file:=" + bad,
                            *args, **private) + (bad,)
        finally:
            os.unlink(bad)

    def test_mdp_model_of_wrong_format(self):
        code, out, bad = self.mdp_with_model(
            lambda t: t.replace("format: prismbot-model/1", "format: prismbot-model/9"))
        self.assertNotEqual(code, 0, out)
        self.assertIn(bad, out)
        self.assertIn("format", out)

    def test_mdp_model_of_wrong_dt(self):
        code, out, bad = self.mdp_with_model(lambda t: t.replace("dt: 0.5", "dt: 0.25"))
        self.assertNotEqual(code, 0, out)
        self.assertIn(bad, out)
        self.assertIn("dt", out)

    def test_mdp_model_with_non_finite_weight(self):
        def poison(text):
            head, tail = text.split("weights:\n  - [", 1)
            return head + "weights:\n  - [.nan, " + tail.split(", ", 1)[1]
        code, out, bad = self.mdp_with_model(poison)
        self.assertNotEqual(code, 0, out)
        self.assertIn(bad, out)
        self.assertIn("layers", out)

    def test_mdp_empty_levels_and_a_network_that_records_none(self):
        # levels: [] plans over the grid the network's file records; this one records none.
        code, out, bad = self.mdp_with_model(lambda t: t, **{"mdp/levels": []})
        self.assertNotEqual(code, 0, out)
        self.assertIn("mdp/levels", out)
        self.assertIn("pwm_levels", out)
        self.assertIn(bad, out)

    def test_mdp_command_period_not_the_model_step(self):
        code, out, _ = self.mdp_with_model(lambda t: t, "_command_period:=0.3")
        self.assertNotEqual(code, 0, out)
        self.assertIn("command_period", out)


if __name__ == "__main__":
    rospy.init_node("bad_parameter_checker")
    rostest.rosrun("prismbot", "bad_parameter_stops_node", BadParameter, sys.argv)
