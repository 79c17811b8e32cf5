"""Bag processing: alignment, the robot frame, angle wrap, and what gets dropped."""
import math
import os

import numpy as np
import pytest
import rosbag

from bag_fixtures import write_bag
from prismbot.bags.bag_steps import BagError, StepExtractor, quaternion_to_yaw, read_bags, wrap_angle

# A robot turning at a constant body twist: vx 20 mm/s, vy 4 mm/s, wz 0.5 rad/s, from yaw 3.0,
# so its yaw crosses +-pi. Its exact pose at any time, by the SE(2) exponential:
VX, VY, WZ, YAW0 = 0.02, 0.004, 0.5, 3.0


def arc(t):
    s = t - 1.0
    th = WZ * s
    # displacement in the start frame of holding (VX, VY, WZ) for s seconds
    dx = (math.sin(th) * VX - (1 - math.cos(th)) * VY) / WZ
    dy = ((1 - math.cos(th)) * VX + math.sin(th) * VY) / WZ
    c, si = math.cos(YAW0), math.sin(YAW0)
    return (0.1 + c * dx - si * dy, 0.2 + si * dx + c * dy, float(wrap_angle(YAW0 + th)))


def expected_step(dt):
    th = WZ * dt
    return np.array([(math.sin(th) * VX - (1 - math.cos(th)) * VY) / WZ,
                     ((1 - math.cos(th)) * VX + math.sin(th) * VY) / WZ, th])


def test_wrap_and_quaternion():
    assert wrap_angle(math.pi) == pytest.approx(-math.pi)
    assert wrap_angle(-math.pi - 0.1) == pytest.approx(math.pi - 0.1)
    yaw = 2.5
    assert quaternion_to_yaw(0, 0, math.sin(yaw / 2), math.cos(yaw / 2)) == pytest.approx(yaw)


def test_steps_in_the_robot_frame_across_the_yaw_wrap(tmp_path):
    bag = str(tmp_path / "arc.bag")
    write_bag(bag, [(1.0, 20000, 30000)], arc, 10.0)
    steps = StepExtractor(0.5).extract(read_bags([bag]))
    # One held command, cut into 0.5 s steps; each the same in the robot frame.
    assert len(steps.t0) == 20
    for d in steps.delta:
        np.testing.assert_allclose(d, expected_step(0.5), atol=2e-6)
    assert set(steps.left) == {20000} and set(steps.right) == {30000}


def test_interpolates_between_poses(tmp_path):
    bag = str(tmp_path / "coarse.bag")
    # Commands off the pose grid: poses at 100 Hz from 1 s to 4 s, steps from 1.0037 s.
    write_bag(bag, [(1.0037, 10000, 10000)], arc, 3.0)
    steps = StepExtractor(0.5).extract(read_bags([bag]))
    assert len(steps.t0) == 5
    np.testing.assert_allclose(steps.delta[0], expected_step(0.5), atol=5e-6)


def test_drops_are_counted_by_reason(tmp_path):
    bag = str(tmp_path / "faults.bag")
    commands = [(1.0, 20000, 20000), (3.0, 30000, 0), (3.7, 0, 30000), (6.0, 0, 0)]
    # Poses 1.0-7.0 s. 1.0-3.0: 4 steps; an occlusion inside one (1.62-1.80 s), and a gap
    # (2.44-2.56 s) at the end of one and the start of the next;
    # 3.0-3.7: one step and a cut-off remainder;
    # 3.7: 3 steps, then the clock jumps 100 s ahead at 5.45 s, cutting the run;
    # 6.0 (106.0 on the new clock): 2 steps to the end of the recording.
    write_bag(bag, commands, arc, 6.0, gaps=[(1.62, 1.80), (2.44, 2.56)], jump_at=5.45)
    ex = StepExtractor(0.5)
    steps = ex.extract(read_bags([bag]))
    assert ex.dropped["occluded inside the step"] == 1
    assert ex.dropped["missing pose at an end"] == 2
    assert ex.dropped["time jump"] == 1
    assert len(steps.t0) == 1 + 1 + 3 + 2
    for d in steps.delta:  # every step kept is a true 0.5 s step
        np.testing.assert_allclose(d, expected_step(0.5), atol=2e-6)


def test_excitation_marks_steps_and_command_changes_inside(tmp_path):
    bag = str(tmp_path / "excitation.bag")
    excitation = [(1.0, 20000, 20000, True), (1.5, 0, 30000, False), (2.0, 30000, 30000, True)]
    commands = [(1.0, 20000, 20000), (1.5, 0, 30000), (2.0, 30000, 30000), (2.2, 0, 0)]
    write_bag(bag, commands, arc, 3.0, excitation=excitation)
    ex = StepExtractor(0.5)
    steps = ex.extract(read_bags([bag]))
    assert ex.dropped["not for fitting"] == 1
    assert ex.dropped["command change inside the step"] == 1  # 2.2 s inside the step from 2.0
    assert steps.left.tolist() == [20000]


def test_bag_without_the_topics_names_what_it_has(tmp_path):
    bag = str(tmp_path / "other.bag")
    write_bag(bag, [(1.0, 1, 1)], arc, 1.0, ns="/elsewhere/")
    with pytest.raises(BagError) as e:
        read_bags([bag], command_topic="/prismbot/cmd")
    assert "/elsewhere/cmd" in str(e.value) and "/elsewhere/pose" in str(e.value)
    assert "prismbot/MotorCommand" in str(e.value)


def test_truncated_and_unindexed_bags_say_so(tmp_path):
    good = str(tmp_path / "good.bag")
    write_bag(good, [(1.0, 20000, 20000)], arc, 5.0)
    data = open(good, "rb").read()
    cut = str(tmp_path / "cut.bag")
    with open(cut, "wb") as f:
        f.write(data[:len(data) // 2])
    with pytest.raises(BagError, match="cut.bag.*(not indexed|truncated|damaged)"):
        read_bags([cut])
    garbage = str(tmp_path / "garbage.bag")
    with open(garbage, "wb") as f:
        f.write(b"not a bag at all")
    with pytest.raises(BagError, match="garbage.bag"):
        read_bags([garbage])


OLD_BAG = os.path.join(os.path.dirname(__file__), "data", "two_motor_collect_2026-12.bag")


def test_a_bag_of_the_two_field_message_still_loads():
    # Recorded on 2026-12-15 by the main job's collection, before MotorCommand and
    # ExcitationStep carried uint16[] pwm: their definitions in the bag have left and right.
    with rosbag.Bag(OLD_BAG) as bag:
        defs = {c.topic: c.msg_def for c in bag._connections.values()}
        assert "uint16 left" in defs["/prismbot/cmd"] and "pwm" not in defs["/prismbot/cmd"]
        sent = [(m.header.stamp.to_sec(), m.left, m.right)
                for _, m, _ in bag.read_messages(topics=["/prismbot/cmd"])]
        announced = [(m.left, m.right, m.usable)
                     for _, m, _ in bag.read_messages(topics=["/prismbot/excitation"])]
    run = read_bags([OLD_BAG])
    assert run.commands.values.shape == (len(sent), 2)
    np.testing.assert_array_equal(run.commands.t, [t for t, _, _ in sent])
    np.testing.assert_array_equal(run.commands.values, [(l, r) for _, l, r in sent])
    steps = StepExtractor(0.5).extract(run)
    assert steps.motors == 2 and len(steps.t0) >= 10
    usable = {(l, r) for l, r, u in announced if u}
    assert {tuple(p) for p in steps.pwm.astype(int)} <= usable
    np.testing.assert_array_equal(steps.left, steps.pwm[:, 0])


def test_commands_of_three_motors_make_steps_of_three(tmp_path):
    path = str(tmp_path / "three.bag")
    # The robot drifts forward 10 mm/s whatever the command: the steps' pwm is what matters.
    write_bag(path, [(1.0, 10000, 0, 30000), (2.0, 0, 20000, 5000)],
              lambda t: (0.01 * (t - 1.0), 0.0, 0.0), 2.2)
    steps = StepExtractor(0.5).extract(read_bags([path]))
    assert steps.motors == 3
    np.testing.assert_array_equal(steps.pwm, [(10000, 0, 30000)] * 2 + [(0, 20000, 5000)] * 2)
    np.testing.assert_allclose(steps.delta[:, 0], 0.005, atol=1e-9)


def test_bags_of_robots_of_other_motor_counts_are_not_mixed(tmp_path):
    two, three = str(tmp_path / "two.bag"), str(tmp_path / "three.bag")
    write_bag(two, [(1.0, 10000, 0)], lambda t: (0.0, 0.0, 0.0), 1.0)
    write_bag(three, [(1.0, 10000, 0, 3)], lambda t: (0.0, 0.0, 0.0), 1.0)
    with pytest.raises(BagError, match="2 and 3 motors mixed"):
        read_bags([two, three])


def test_bags_on_overlapping_clocks_give_each_bags_own_steps(tmp_path):
    # Two simulated collections both start at 1 s: one drives the arc, the other stands still.
    # Read together, each bag's steps are its own (20 and 6), never a step between the two.
    arc_bag, still_bag = str(tmp_path / "arc.bag"), str(tmp_path / "still.bag")
    write_bag(arc_bag, [(1.0, 20000, 30000)], arc, 10.0)
    write_bag(still_bag, [(1.0, 0, 0)], lambda t: (0.3, -0.2, 1.0), 3.0)
    run = read_bags([arc_bag, still_bag])
    steps = StepExtractor(0.5).extract(run)
    assert len(steps.t0) == 26
    moving = steps.pwm[:, 0] == 20000
    assert moving.sum() == 20
    for d in steps.delta[moving]:
        np.testing.assert_allclose(d, expected_step(0.5), atol=2e-6)
    np.testing.assert_allclose(steps.delta[~moving], 0.0, atol=1e-9)
    assert run.sources[0]["time_shift_s"] == 0.0
    # The second moved to start 10 s after the first ends (its poses run to 11 s).
    assert run.sources[1]["time_shift_s"] == pytest.approx(11.0 + 10.0 - 1.0)
    # Robot time is each bag's own commands' span, summed: two bags commanded 1 s to 3 s
    # each make 4 s, not their span together.
    two = [str(tmp_path / ("twice%d.bag" % k)) for k in range(2)]
    for bag in two:
        write_bag(bag, [(1.0, 0, 0), (3.0, 10000, 0)], lambda t: (0.0, 0.0, 0.0), 3.0)
    assert read_bags(two).command_seconds() == pytest.approx(4.0)
    # Bags that do not overlap keep their stamps, in whatever order they are given.
    late = str(tmp_path / "late.bag")
    write_bag(late, [(1.0, 10000, 0)], lambda t: (0.0, 0.0, 0.0), 3.0, jump_at=0.0)  # 101 s to 104 s
    run = read_bags([late, still_bag])
    assert [s["time_shift_s"] for s in run.sources] == [0.0, 0.0]
    assert len(StepExtractor(0.5).extract(run).t0) == 12
    # The same when both hold the same command: each bag's 6 steps, none lost at the gap.
    late_still = str(tmp_path / "late_still.bag")
    write_bag(late_still, [(1.0, 0, 0)], lambda t: (0.0, 0.0, 0.0), 3.0, jump_at=0.0)
    extractor = StepExtractor(0.5)
    assert len(extractor.extract(read_bags([still_bag, late_still])).t0) == 12
    assert extractor.dropped == {}
