"""The fleet file (src/prismbot/fleet_file.py) against expectations worked out by
hand: each error names both robots (or the robot and the field); two figure-8s
of 0.6 m width side by side touch at 0.6 m apart and clear at 0.7 m (0.1 m >
two 0.03 m footprints and 0.02 m clearance); ten robots of 100 Hz on a dongle
of 500 exchanges/s get 50 Hz each, and a four-motor robot on stock firmware
(four packets per send) among nine thesis robots leaves 500/13 Hz to each."""
import os

import pytest
import yaml

from prismbot.fleet import fleet_check
from prismbot.fleet.fleet_file import FleetError, load_fleet, share_rates

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def robot(i, **kw):
    r = {"name": "r%d" % i, "uri": "radio://0/80/2M/E7E7E7E7%02X" % i,
         "path_offset": [1.0 * i, 0.0]}
    r.update(kw)
    return r


def write(tmp_path, robots, **top):
    doc = {"format": "prismbot-fleet/1", "robots": robots}
    doc.update(top)
    p = tmp_path / "fleet.yaml"
    p.write_text(yaml.safe_dump(doc))
    return str(p)


def error(tmp_path, robots, **top):
    with pytest.raises(FleetError) as e:
        load_fleet(write(tmp_path, robots, **top))
    return str(e.value)


def test_the_example_fleet_is_fifty_robots_on_five_dongles():
    fleet = load_fleet(os.path.join(REPO, "config", "fleet.yaml"))
    assert len(fleet["robots"]) == 50
    assert sorted(fleet["dongles"]) == [0, 1, 2, 3, 4]
    assert all(len(rs) == 10 for rs in fleet["dongles"].values())
    four = [r for r in fleet["robots"] if r["motors"] == 4]
    assert four and all(r["packets_per_send"] == 4 for r in four)


def test_duplicate_names_name_the_name(tmp_path):
    msg = error(tmp_path, [robot(1), robot(2, name="r1")])
    assert "robots r1 and r1" in msg and "named 'r1'" in msg


def test_the_same_address_on_one_channel_is_a_clash_across_dongles(tmp_path):
    msg = error(tmp_path, [robot(1), robot(2, uri="radio://1/80/2M/E7E7E7E701")])
    assert "robots r1 and r2" in msg and "E7E7E7E701" in msg


def test_the_same_address_on_another_channel_is_not(tmp_path):
    load_fleet(write(tmp_path, [robot(1), robot(2, uri="radio://0/81/2M/E7E7E7E701")]))


def test_duplicate_rigid_bodies(tmp_path):
    msg = error(tmp_path, [robot(1, rigid_body="cf"), robot(2, rigid_body="cf")])
    assert "robots r1 and r2" in msg and "rigid body 'cf'" in msg


def test_touching_figure8s_overlap_and_separated_ones_do_not(tmp_path):
    msg = error(tmp_path, [robot(1, path_offset=[0, 0]), robot(2, path_offset=[0.6, 0])])
    assert "robots r1 and r2" in msg and "0.000 m apart" in msg and "0.080 m" in msg
    fleet = load_fleet(write(tmp_path, [robot(1, path_offset=[0, 0]),
                                        robot(2, path_offset=[0.7, 0])]))
    assert len(fleet["robots"]) == 2


def test_unknown_fields_are_named_with_the_nearest(tmp_path):
    assert "unknown field 'path_ofset' (did you mean path_offset?)" in error(
        tmp_path, [robot(1, path_ofset=[0, 0])])
    assert "defaults: unknown field 'controler' (did you mean controller?)" in error(
        tmp_path, [robot(1)], defaults={"controler": "mdp"})
    assert "unknown field 'robot'" in error(tmp_path, [robot(1)], robot=[])


def test_bad_values_name_robot_and_field(tmp_path):
    assert "robot r1: uri:" in error(tmp_path, [robot(1, uri="radio://0/200/2M")])
    assert "robot r1: machine: 'lab'" in error(tmp_path, [robot(1, machine="lab")])
    assert "robot r1: controller: 'pid'" in error(tmp_path, [robot(1, controller="pid")])
    assert "robot r1: model_file: no such file 'nope.yaml'" in error(
        tmp_path, [robot(1, model_file="nope.yaml")])
    assert "robot r1: footprint_radius" in error(tmp_path, [robot(1, footprint_radius=-1)])
    assert "robots[1]: name" in error(tmp_path, [robot(1), robot(2, name="2bad")])
    assert "controller_params: unknown parameter 'trail_lenght' (did you mean trail_length?)" \
        in error(tmp_path, [robot(1, controller_params={"trail_lenght": 5})])
    assert "controller_params: path_file is the fleet file's own field" in error(
        tmp_path, [robot(1, controller_params={"path_file": "x.csv"})])


def test_an_overloaded_dongle_is_refused(tmp_path):
    # 60 robots of one packet on 500 exchanges/s: 8.3 Hz, below the 10 Hz the
    # 0.2 s deadman needs.
    robots = [robot(i, uri="radio://0/80/2M/E7E7E7E7%02X" % i) for i in range(60)]
    msg = error(tmp_path, robots)
    assert "dongle 0 carries 60 robots" in msg and "8.3 Hz" in msg


def test_shares_fill_the_dongle_evenly():
    assert share_rates([100] * 10, [1] * 10, 500) == [50.0] * 10
    assert share_rates([100] * 4, [1] * 4, 500) == [100.0] * 4
    rates = share_rates([100] * 9 + [100], [1] * 9 + [4], 500)
    assert rates == pytest.approx([500 / 13] * 10)
    # A robot that wants less than the even share keeps its own; the rest share what is left.
    rates = share_rates([20, 100, 100], [1, 1, 1], 100)
    assert rates == pytest.approx([20, 40, 40])


def test_the_sim_start_is_on_the_path_facing_along_it(tmp_path):
    fleet = load_fleet(write(tmp_path, [robot(1, path_offset=[2.0, 1.0])]))
    x, y, yaw = fleet["robots"][0]["start"]
    # Gerono's lemniscate starts at (a, 0) heading +y.
    assert (x, y) == pytest.approx((2.3, 1.0))
    assert yaw == pytest.approx(1.5708, abs=0.01)


def test_fleet_check_says_the_error_and_fails(tmp_path, capsys):
    assert fleet_check.main([write(tmp_path, [robot(1), robot(2, name="r1")])]) == 1
    assert "robots r1 and r1" in capsys.readouterr().err


def test_the_radio_machine_must_be_a_machine(tmp_path):
    assert "radio: machine: 'lab9' is not in machines: (local)" in error(
        tmp_path, [robot(1)], radio={"machine": "lab9"})
