"""fit_plant reads the robot's own battery voltage when a bag has it
(sensor_msgs/BatteryState on battery, as collect.launch records it): the
voltage's fall per minute and the step length against the voltage, each within
3 of its standard errors of the bag's own making (the step length relative
to its pair's mean); a bag without it says so.
The bag is written here: a robot stepping forward every other 0.5 s step at a
speed proportional to (1 + k (V - 4.0)), its voltage falling linearly."""
import math
import os
import subprocess
import sys

import numpy as np
import rosbag
import rospy
import yaml
from bag_fixtures import write_bag
from sensor_msgs.msg import BatteryState

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
K = 0.8           # relative step length per V
FALL = -0.05      # V per min
SPEED = 0.03      # m/s at 4.0 V (fit_plant counts a step as moving above 2 x 10 mm/s)
SECONDS = 240.0


def voltage(t):
    return 4.0 + FALL * (t - 1.0) / 60.0


def make_bag(path, with_battery=True):
    rng = np.random.default_rng(3)
    steps = int(SECONDS / 0.5)
    commands = [(1.0 + 0.5 * i, 30000 if i % 2 == 0 else 0, 30000 if i % 2 == 0 else 0)
                for i in range(steps)]
    # Forward position at each time: moving half-steps at the voltage's speed,
    # each step's own small scatter (the table's spread).
    scatter = 1 + 0.01 * rng.standard_normal(steps)

    def x_at(t):
        i = min(int((t - 1.0) / 0.5), steps - 1)
        done = sum(0.5 * SPEED * (1 + K * (voltage(1.0 + 0.5 * j) - 4.0)) * scatter[j]
                   for j in range(0, i, 2))
        if i % 2 == 0:
            done += (t - 1.0 - 0.5 * i) * SPEED * (1 + K * (voltage(1.0 + 0.5 * i) - 4.0)) \
                * scatter[i]
        return done

    xs = {}

    def motion(t):
        key = round(t, 4)
        if key not in xs:
            xs[key] = x_at(t)
        return xs[key], 0.0, 0.0
    write_bag(path, commands, motion, SECONDS, rate=120.0)
    if with_battery:
        with rosbag.Bag(path, "a") as bag:
            for k in range(int(SECONDS * 10)):
                t = 1.0 + 0.1 * k
                m = BatteryState()
                m.header.stamp = rospy.Time.from_sec(t)
                m.voltage = voltage(t) + 0.002 * rng.standard_normal()
                bag.write("/prismbot/battery", m, rospy.Time.from_sec(t))


def fit(tmp_path, bag):
    out = str(tmp_path / "twin.yaml")
    subprocess.run([sys.executable, os.path.join(REPO, "scripts", "fit_plant"), bag, "--out", out,
                    "--closed-form"], check=True, stdout=subprocess.PIPE)
    return yaml.safe_load(open(out))["identified"]["estimates"]


def test_the_voltage_and_the_step_length_against_it(tmp_path):
    bag = str(tmp_path / "c.bag")
    make_bag(bag)
    est = fit(tmp_path, bag)
    fall, per_volt = est["voltage_fall"], est["step_per_volt"]
    assert abs(fall["value"] - FALL) <= 3 * fall["standard_error"] + 1e-4, fall
    # Relative to the pair's mean step, which is the robot at the run's mean
    # voltage: K / (1 + K (mean V - 4.0)).
    mean_v = 4.0 + FALL * (SECONDS / 2) / 60.0
    expected = K / (1 + K * (mean_v - 4.0))
    assert abs(per_volt["value"] - expected) <= 3 * per_volt["standard_error"], per_volt
    assert per_volt["standard_error"] < 0.2 * K, per_volt


def test_a_bag_without_the_battery_says_so(tmp_path):
    bag = str(tmp_path / "c.bag")
    make_bag(bag, with_battery=False)
    est = fit(tmp_path, bag)
    assert est["voltage_fall"]["value"] is None
    assert "no battery topic" in est["voltage_fall"]["why"]
    assert est["drift"]["value"] is not None and not math.isnan(est["drift"]["value"])
