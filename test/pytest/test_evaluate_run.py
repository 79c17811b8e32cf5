"""evaluate_run on bags written here with known tracking errors: the RMS,
speed and spread it reports are computed independently below."""
import math
import os

import pytest
import rosbag
import rospy
from nav_msgs.msg import Path
from geometry_msgs.msg import PoseStamped

from prismbot.bags.bag_steps import BagError
from prismbot.bags.evaluate_run import plot_runs, read_run, spread, table
from prismbot.msg import Tracking


def write_run(path, cte_of_t, heading, speed, seconds=10.0, rate=50.0):
    with rosbag.Bag(path, "w") as bag:
        ref = Path()
        ref.header.frame_id = "world"
        for k in range(20):
            p = PoseStamped()
            p.pose.position.x = 0.3 * math.cos(2 * math.pi * k / 20)
            p.pose.position.y = 0.3 * math.sin(2 * math.pi * k / 20)
            ref.poses.append(p)
        bag.write("/prismbot/reference_path", ref, rospy.Time.from_sec(1.0))
        n = int(seconds * rate)
        for k in range(n + 1):
            t = 1.0 + k / rate
            m = Tracking()
            m.header.stamp = rospy.Time.from_sec(t)
            m.cross_track_error = cte_of_t(k / rate)
            m.heading_error = heading
            m.progress = speed * k / rate
            bag.write("/prismbot/tracking", m, m.header.stamp)
            p = PoseStamped()
            p.header.stamp = m.header.stamp
            p.pose.orientation.w = 1.0
            bag.write("/prismbot/pose", p, m.header.stamp)


def test_rms_speed_and_spread(tmp_path):
    a, b = str(tmp_path / "a.bag"), str(tmp_path / "b.bag")
    # A square wave of +-3 mm has RMS 3 mm; a constant 5 mm has RMS 5 mm.
    write_run(a, lambda t: 0.003 if int(t * 10) % 2 else -0.003, 0.1, 0.02)
    write_run(b, lambda t: 0.005, -0.2, 0.03)
    ra, rb = read_run(a, "same"), read_run(b, "same")
    assert ra.summary.rms_cross_track == pytest.approx(0.003, rel=1e-9)
    assert rb.summary.rms_cross_track == pytest.approx(0.005, rel=1e-9)
    assert ra.summary.rms_heading == pytest.approx(0.1)
    assert rb.summary.rms_heading == pytest.approx(0.2)
    assert ra.summary.mean_speed == pytest.approx(0.02)
    assert len(ra.path_x) == 20 and len(ra.x) == ra.summary.count
    mean, std = spread([3.0, 5.0])
    assert (mean, std) == (4.0, pytest.approx(math.sqrt(2)))
    text = table([ra, rb])
    assert "same: 2 runs" in text and "4.00+-1.41" in text
    assert "runs" not in table([read_run(a, "a"), read_run(b, "b")])
    written = plot_runs([ra, rb], str(tmp_path / "plots"))
    assert all(os.path.getsize(p) > 1000 for p in written)
    assert len(written) == 5  # all runs, then a trajectory and errors per run


def test_missing_tracking_is_named(tmp_path):
    path = str(tmp_path / "poses_only.bag")
    with rosbag.Bag(path, "w") as bag:
        p = PoseStamped()
        p.header.stamp = rospy.Time.from_sec(1)
        bag.write("/prismbot/pose", p, p.header.stamp)
    with pytest.raises(BagError, match="no 'tracking' topic"):
        read_run(path)


def test_corrupt_bag_is_reported(tmp_path):
    good = str(tmp_path / "good.bag")
    write_run(good, lambda t: 0.001, 0.0, 0.02)
    cut = str(tmp_path / "cut.bag")
    with open(good, "rb") as f:
        data = f.read()
    with open(cut, "wb") as f:
        f.write(data[: len(data) // 2])
    with pytest.raises(BagError, match="cut.bag"):
        read_run(cut)
    junk = str(tmp_path / "junk.bag")
    with open(junk, "wb") as f:
        f.write(b"not a bag at all")
    with pytest.raises(BagError, match="not a bag"):
        read_run(junk)


def test_the_robots_senses_are_read_and_plotted_beside_the_errors(tmp_path):
    from sensor_msgs.msg import BatteryState, Imu
    from prismbot.bags.evaluate_run import senses_line

    path = str(tmp_path / "senses.bag")
    write_run(path, lambda t: 0.002, 0.0, 0.02)
    with rosbag.Bag(path, "a") as bag:
        for k in range(100):  # a yaw rate of +-0.5 rad/s: RMS 0.5
            m = Imu()
            m.header.stamp = rospy.Time.from_sec(1.0 + 0.1 * k)
            m.angular_velocity.z = 0.5 if k % 2 else -0.5
            bag.write("/prismbot/imu", m, m.header.stamp)
        gyroless = Imu()  # REP 145: no gyro in this sample
        gyroless.header.stamp = rospy.Time.from_sec(1.05)
        gyroless.angular_velocity_covariance[0] = -1
        gyroless.angular_velocity.z = 100.0
        bag.write("/prismbot/imu", gyroless, gyroless.header.stamp)
        for k, v in enumerate((4.10, 4.05, 4.00)):
            b = BatteryState()
            b.header.stamp = rospy.Time.from_sec(1.0 + 4 * k)
            b.voltage = v
            bag.write("/prismbot/battery", b, b.header.stamp)
    r = read_run(path, "senses")
    assert len(r.yaw_rate) == 100 and max(r.yaw_rate) == 0.5
    assert r.voltage == pytest.approx([4.10, 4.05, 4.00])
    assert senses_line(r) == ("senses: gyro: 100 samples, yaw rate RMS 0.500 rad/s; "
                              "battery: 4.100 V to 4.000 V")
    written = plot_runs([r], str(tmp_path / "plots"))
    import matplotlib.image
    errors = matplotlib.image.imread([p for p in written if p.endswith("_errors.png")][0])
    plain = plot_runs([read_run(str(tmp_path / "senses.bag"), "plain", imu_topic="none",
                                battery_topic="none")], str(tmp_path / "plain"))
    without = matplotlib.image.imread([p for p in plain if p.endswith("_errors.png")][0])
    assert errors.shape[0] > 1.7 * without.shape[0]  # four panels against two
    assert senses_line(read_run(path, "x", imu_topic="none", battery_topic="none")) is None
