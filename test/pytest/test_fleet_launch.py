"""The generated fleet launch (scripts/fleet_launch) against the fleet file it
comes from, read back by roslaunch itself: with sim:=true, one manager per
machine loading its robots' controllers, and one simulated fleet of every
robot; with
sim:=false, the controllers, one radio manager per dongle loading one radio
per robot at the rate the fleet file gives its dongle, and one mocap nodelet
with a body for every robot."""
import os

import roslaunch.config
import yaml

from prismbot.fleet import fleet_file
from prismbot.fleet import fleet_launch

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
FLEET = os.path.join(REPO, "config", "fleet.yaml")


def graph(launch, *args):
    """(nodes by full name, parameters by name) of the launch with these args."""
    config = roslaunch.config.load_config_default([(launch, list(args))], None)
    nodes = {n.namespace.rstrip("/") + "/" + n.name: n for n in config.nodes}
    return nodes, {k: p.value for k, p in config.params.items()}, config


def loaded(params, manager):
    return sorted((e["name"], e["type"]) for e in params[manager + "/nodelets"])


def test_the_example_fleet_makes_its_graph(tmp_path):
    assert fleet_launch.main([FLEET, "--out", str(tmp_path), "--write-only"]) == 0
    launch = str(tmp_path / "fleet.launch")
    fleet = fleet_file.load_fleet(FLEET)
    names = [r["name"] for r in fleet["robots"]]
    nodes, params, _ = graph(launch)
    assert loaded(params, "/fleet/local_manager") == sorted(
        [("/fleet/sim", "prismbot/FleetSim")] +
        [("/%s/controller" % n, "prismbot/Controller") for n in names])
    sim = yaml.safe_load(open(params["/fleet/sim/robots_file"]))
    assert sim["format"] == "prismbot-fleet-sim/1"
    assert [r["name"] for r in sim["robots"]] == names
    assert sim["robots"][7]["plant_file"].endswith("plant_weak_battery.yaml")
    assert sim["robots"][24]["plant_file"].endswith("plant_four.yaml")
    assert "/rviz" in nodes and not [n for n in nodes if "radio" in n]
    assert params["/prism25/controller/mdp/model_file"].endswith("prism_four_mlp.yaml")
    assert params["/prism25/controller/robot_file"].endswith("prism_four.yaml")
    assert params["/prism02/controller/path_file"].endswith("rounded_square.csv")
    assert params["/prism02/controller/path_offset"] == [-2.8, 1.6]
    assert params["/prism01/controller/trail_length"] == 400  # the fleet's controller_params
    nodes, params, _ = graph(launch, "sim:=false", "record:=true")
    assert loaded(params, "/fleet/local_manager") == sorted(
        ("/%s/controller" % n, "prismbot/Controller") for n in names)
    for d, rs in fleet["dongles"].items():
        assert loaded(params, "/radio_dongle%d" % d) == sorted(
            ("/%s/radio" % r["name"], "prismbot/Radio") for r in rs)
        assert nodes["/radio_dongle%d" % d].respawn
    # Ten robots of one packet share 500 exchanges/s: 50 Hz; with a four-motor
    # robot (four packets a send) on its dongle, 500/13 Hz.
    rates = sorted(round(params["/%s/radio/send_rate" % n], 3) for n in names)
    assert rates == [38.462] * 20 + [50.0] * 30
    # Sharing a dongle, a change waits for the robot's share of it.
    assert {params["/%s/radio/send_on_change" % n] for n in names} == {False}
    assert params["/prism07/radio/uri"] == "radio://0/80/2M/E7E7E7E707"
    assert "/mocap" in nodes and "/recorder" in nodes
    assert not [k for k in params if k.startswith("/fleet/sim/")]
    bodies = yaml.safe_load((tmp_path / "mocap_bodies.yaml").read_text())["bodies"]
    assert [b["robot"] for b in bodies] == names
    rviz = yaml.safe_load((tmp_path / "fleet.rviz").read_text())
    groups = [d for d in rviz["Visualization Manager"]["Displays"] if d["Class"] == "rviz/Group"]
    assert [g["Name"] for g in groups] == names
    colours = {g["Displays"][1]["Color"] for g in groups}
    assert len(colours) == len(names)  # every trail its own colour


def test_a_robot_on_another_machine_runs_there(tmp_path):
    doc = {"format": "prismbot-fleet/1",
           "machines": {"local": {"address": "localhost"},
                        "lab2": {"address": "10.0.0.2", "env_loader": "/opt/prismbot/env.sh",
                                 "user": "robot"}},
           "robots": [{"name": "a", "uri": "radio://0/80/2M/E7E7E7E701"},
                      {"name": "b", "uri": "radio://0/80/2M/E7E7E7E702", "machine": "lab2",
                       "path_offset": [1.0, 0.0]}]}
    (tmp_path / "two.yaml").write_text(yaml.safe_dump(doc))
    assert fleet_launch.main([str(tmp_path / "two.yaml"), "--out", str(tmp_path / "out"),
                              "--write-only"]) == 0
    nodes, params, config = graph(str(tmp_path / "out" / "fleet.launch"))
    assert nodes["/fleet/lab2_manager"].machine_name == "lab2"
    assert nodes["/fleet/local_manager"].machine_name == "local"
    assert loaded(params, "/fleet/lab2_manager") == [("/b/controller", "prismbot/Controller")]
    assert ("/fleet/sim", "prismbot/FleetSim") in loaded(params, "/fleet/local_manager")
    assert config.machines["lab2"].address == "10.0.0.2"
    assert config.machines["lab2"].env_loader == "/opt/prismbot/env.sh"
    assert config.machines["lab2"].user == "robot"


def test_the_radios_and_motion_capture_run_on_the_radio_machine(tmp_path):
    # radio: machine: names the machine the dongles are plugged into: its
    # radio managers and the motion capture (the mocap include's nodes too)
    # run there, and nothing of sim:=false is left on "local", so each machine
    # can run the one launch with `roslaunch --local` (test_three_hosts.py).
    doc = {"format": "prismbot-fleet/1",
           "radio": {"machine": "radios"},
           "machines": {"radios": {"address": "10.0.0.1"}, "ctl": {"address": "10.0.0.2"}},
           "robots": [{"name": "a", "uri": "radio://0/80/2M/E7E7E7E701", "machine": "ctl"}]}
    (tmp_path / "f.yaml").write_text(yaml.safe_dump(doc))
    assert fleet_launch.main([str(tmp_path / "f.yaml"), "--out", str(tmp_path / "out"),
                              "--write-only"]) == 0
    nodes, params, config = graph(str(tmp_path / "out" / "fleet.launch"), "sim:=false",
                                  "rviz:=false")
    assert nodes["/radio_dongle0"].machine_name == "radios"
    assert nodes["/mocap_manager"].machine_name == "radios"
    assert nodes["/mocap"].machine_name == "radios"
    assert nodes["/fleet/ctl_manager"].machine_name == "ctl"
    assert {n.machine_name for n in nodes.values()} == {"radios", "ctl"}
    assert config.machines["radios"].address == "10.0.0.1"
    assert params["/a/radio/send_on_change"] is True  # alone on its dongle


def test_a_shared_floor_gives_every_controller_the_fleet_in_order(tmp_path):
    crossing = os.path.join(REPO, "config", "fleet_crossing.yaml")
    assert fleet_launch.main([crossing, "--out", str(tmp_path), "--write-only"]) == 0
    _, params, _ = graph(str(tmp_path / "fleet.launch"))
    names = [r["name"] for r in fleet_file.load_fleet(crossing)["robots"]]
    for n in names:
        assert params["/%s/controller/floor_robots" % n] == " ".join(names)
        assert params["/%s/controller/floor_radii" % n] == [0.03] * len(names)
    # Without the flag, config/controller.yaml's default: nobody (each alone).
    assert fleet_launch.main([FLEET, "--out", str(tmp_path / "plain"), "--write-only"]) == 0
    _, plain, _ = graph(str(tmp_path / "plain" / "fleet.launch"))
    assert {v for k, v in plain.items() if k.endswith("/floor_robots")} == {""}
