"""The plant generator from motor placements (scripts/plant_from_placement)
against expectations that do not come from it: the thesis placement gives
thesis Table 5.1 (data/thesis's CSV) back; crossing the thesis robot's wires
swaps its table's arguments; turning every motor of a robot about its centre
turns every step (beyond the robot's own at rest) by the same angle and keeps
its turn; a four-motor robot with
two motors off is the two-motor robot of the others; two motors built alike
share the thesis pair's ratio of spreads (worked by hand); and a bad robot file is
refused with the file and the field named."""
import csv
import itertools
import math
import os

import numpy as np
import pytest
import yaml

from prismbot.plant.plant_from_placement import PlacementModel, ThesisTable, plant_document
from prismbot.bags.robot_description import RobotError, load_robot

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIG = os.path.join(REPO, "config")
CSV = os.path.join(REPO, "data", "thesis", "prism_bot_gaussian_table_5_1.csv")
LEVELS = [0, 10000, 20000, 30000]


def base():
    with open(os.path.join(CONFIG, "plant_default.yaml")) as f:
        return yaml.safe_load(f)


def thesis():
    return load_robot(os.path.join(CONFIG, "robots", "prism_thesis.yaml"))


def model_of(robot):
    return PlacementModel(ThesisTable(base()), thesis(), robot)


def write_robot(tmp_path, doc, name="robot.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(doc))
    return str(path)


def test_the_thesis_placement_gives_table_5_1_back():
    m = model_of(thesis())
    with open(CSV) as f:
        for row in csv.DictReader(f):
            mean, std = m.step([int(row["left_pwm"]), int(row["right_pwm"])])
            # The CSV's mm and rad, to its printed digits.
            assert mean[0] * 1e3 == pytest.approx(float(row["dx_mean_mm"]), abs=6e-4)
            assert mean[1] * 1e3 == pytest.approx(float(row["dy_mean_mm"]), abs=6e-4)
            assert mean[2] == pytest.approx(float(row["dyaw_mean_rad"]), abs=6e-4)
            assert std[0] * 1e3 == pytest.approx(float(row["dx_std_mm"]), abs=6e-4)
            assert std[1] * 1e3 == pytest.approx(float(row["dy_std_mm"]), abs=6e-4)
            assert std[2] == pytest.approx(float(row["dyaw_std_rad"]), abs=6e-4)


def test_crossed_wires_swap_the_tables_arguments():
    t, x = model_of(thesis()), model_of(load_robot(os.path.join(CONFIG, "robots",
                                                               "prism_mirrored.yaml")))
    for a, b in itertools.product(LEVELS, repeat=2):
        (tm, ts), (xm, xs) = t.step([b, a]), x.step([a, b])
        np.testing.assert_allclose(xm, tm, atol=1e-12)
        np.testing.assert_allclose(xs, ts, atol=1e-12)


@pytest.mark.parametrize("angle", [0.3, -1.1, math.pi])
def test_turning_every_motor_turns_every_step(angle, tmp_path):
    c, s = math.cos(angle), math.sin(angle)
    robot = load_robot(os.path.join(CONFIG, "robots", "prism_staggered.yaml"))
    turned = dict(robot, motors=[dict(m, position=[c * m["position"][0] - s * m["position"][1],
                                                   s * m["position"][0] + c * m["position"][1]],
                                      axis=[c * m["axis"][0] - s * m["axis"][1],
                                            s * m["axis"][0] + c * m["axis"][1]])
                                 for m in robot["motors"]])
    a, b = model_of(robot), model_of(load_robot(write_robot(tmp_path, turned)))
    rest = a.step([0, 0])[0]  # the body's own step at rest does not turn with its motors
    for pwm in itertools.product(LEVELS, repeat=2):
        (am, asd), (bm, bsd) = a.step(list(pwm)), b.step(list(pwm))
        d = am - rest
        expected = [c * d[0] - s * d[1], s * d[0] + c * d[1]]
        np.testing.assert_allclose(bm[:2] - rest[:2], expected, atol=1e-12)
        assert bm[2] == pytest.approx(am[2], abs=1e-12)
        # The spread turns with it: its trace in the plane and the turn's stay.
        assert bsd[0] ** 2 + bsd[1] ** 2 == pytest.approx(asd[0] ** 2 + asd[1] ** 2, rel=1e-9,
                                                          abs=1e-15)
        assert bsd[2] == pytest.approx(asd[2], abs=1e-12)


def test_two_motors_built_alike_share_the_thesis_pairs_ratio_of_spreads():
    # The staggered robot's motors are both built like the thesis' right one. At 20000
    # and 20000 its turn's variance is the rest's plus the thesis pair's ratio there times
    # its two motors' own extras, by hand from Table 5.1's turn spreads (rad): rest 0.002,
    # left alone 0.042, right alone 0.013, both 0.014:
    #   ratio = (0.014^2 - 0.002^2) / ((0.042^2 - 0.002^2) + (0.013^2 - 0.002^2)) = 0.09974
    #   variance = 0.002^2 + 0.09974 * 2 * (0.013^2 - 0.002^2) = 3.691e-5: 0.006076 rad.
    # Adding the pair's extra as the first rule did gave 0.002 (the rest's: a floor).
    staggered = model_of(load_robot(os.path.join(CONFIG, "robots", "prism_staggered.yaml")))
    assert staggered.step([20000, 20000])[1][2] == pytest.approx(0.006076, abs=2e-6)
    # One motor alone is its thesis motor alone, whatever the other could do.
    assert staggered.step([0, 20000])[1][2] == pytest.approx(0.013, abs=1e-9)
    # No command of the four-motor robot is steadier in the turn than the robot at rest,
    # and every one with a motor running fast shakes more than it.
    four = model_of(load_robot(os.path.join(CONFIG, "robots", "prism_four.yaml")))
    for pwm, _, std in four.table():
        assert std[2] >= 0.002 - 1e-12, pwm
        if max(pwm) >= 20000:
            assert std[2] > 0.005, pwm


def test_four_motors_with_two_off_are_the_other_two(tmp_path):
    doc = dict(thesis(), firmware="stock", name="four")
    doc["motors"] = doc["motors"] + [
        {"name": "front", "output": "M2", "position": [0.02, 0.0], "axis": [1.0, 0.0],
         "like": "left"},
        {"name": "back", "output": "M3", "position": [-0.02, 0.0], "axis": [-1.0, 0.0],
         "like": "right"}]
    four, two = model_of(load_robot(write_robot(tmp_path, doc))), model_of(thesis())
    assert len(four.table()) == 4 ** 4
    for a, b in itertools.product(LEVELS, repeat=2):
        (fm, fs), (tm, ts) = four.step([a, b, 0, 0]), two.step([a, b])
        np.testing.assert_allclose(fm, tm, atol=1e-12)
        np.testing.assert_allclose(fs, ts, atol=1e-12)
    plant = plant_document(base(), four, doc, "four.yaml")
    assert plant["table"]["motors"] == 4 and len(plant["table"]["cells"]) == 4 ** 4
    assert {tuple(c["pwm"]) for c in plant["table"]["cells"]} == set(
        itertools.product(LEVELS, repeat=4))
    assert plant["legs"] == {"gains": [1.0] * 4}


@pytest.mark.parametrize("change, field", [
    ({"format": "prismbot-robot/2"}, "format"),
    ({"colour": "red"}, "colour"),
    ({"firmware": "betaflight"}, "firmware"),
    ({"motors": []}, "motors"),
    ({"motors": "m1"}, "motors"),
])
def test_a_bad_robot_file_names_the_field(change, field, tmp_path):
    doc = dict(thesis(), **change)
    with pytest.raises(RobotError, match=r"robot\.yaml: %s" % field):
        load_robot(write_robot(tmp_path, doc))


@pytest.mark.parametrize("motor, field", [
    ({"output": "M5"}, "motors[1].output"),
    ({"output": "M4"}, "motors[1].output"),  # wired twice
    ({"position": [0.0]}, "motors[1].position"),
    ({"axis": [0.0, 0.0]}, "motors[1].axis"),
    ({"like": "middle"}, "motors[1].like"),
    ({"spin": 1}, "motors[1].spin"),
])
def test_a_bad_motor_names_the_motor_and_its_field(motor, field, tmp_path):
    doc = thesis()
    doc["motors"][1] = dict(doc["motors"][1], **motor)
    with pytest.raises(RobotError) as e:
        load_robot(write_robot(tmp_path, doc))
    assert field in str(e.value)


def test_three_motors_need_the_stock_firmware(tmp_path):
    doc = thesis()
    doc["motors"].append({"name": "third", "output": "M2", "position": [0.02, 0.0],
                          "axis": [1.0, 0.0], "like": "left"})
    with pytest.raises(RobotError, match="firmware"):
        load_robot(write_robot(tmp_path, doc))
    doc["firmware"] = "stock"
    assert len(model_of(load_robot(write_robot(tmp_path, doc))).table()) == 64


def test_the_assumptions_factors_act_on_their_own_terms():
    # Each factor against the thesis table itself (the thesis placement, where
    # every term is the table's): no pair term leaves the single-motor rows'
    # sum; twice the spread doubles a single motor's extra variance; the turn
    # per moment scales the moment's share of a single motor's turn only.
    t = ThesisTable(base())
    rest_mean, rest_var = t.rest()
    nominal = PlacementModel(t, thesis(), thesis())
    no_pairs = PlacementModel(t, thesis(), thesis(), {"pair_interaction": 0.0})
    wide = PlacementModel(t, thesis(), thesis(), {"spread": 2.0})
    for ul, ur in itertools.product(LEVELS, LEVELS):
        mean, _ = no_pairs.step([ul, ur])
        np.testing.assert_allclose(mean, t.mean[(ul, 0)] + t.mean[(0, ur)] - rest_mean,
                                   atol=1e-12)
        np.testing.assert_allclose(nominal.step([ul, ur])[0], t.mean[(ul, ur)], atol=1e-12)
    for u in LEVELS[1:]:
        _, std = wide.step([u, 0])
        np.testing.assert_allclose(std ** 2, rest_var + 2 * np.maximum(t.var[(u, 0)] - rest_var, 0),
                                   rtol=1e-9, atol=1e-15)
    turn = PlacementModel(t, thesis(), thesis(), {"turn_per_moment": 1.5})
    left = thesis()["motors"][0]
    for u in LEVELS[1:]:
        push = t.mean[(u, 0)] - rest_mean
        moment = left["position"][0] * push[1] - left["position"][1] * push[0]
        assert turn.step([u, 0])[0][2] - t.mean[(u, 0)][2] == pytest.approx(
            0.5 * nominal.k * moment, abs=1e-12)
    with pytest.raises(ValueError, match="unknown assumption grip"):
        PlacementModel(t, thesis(), thesis(), {"grip": 1.0})
