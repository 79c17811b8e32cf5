"""The fleet experiment's engine (prismbot_fleet_run via scripts/fleet_experiment),
two robots of the example fleet for a few seconds in the thesis' regime.
Independent expectations: two robots of the MDP load about 1 % of a core (a
solve is a few ms every 0.5 s), so real time must hold with no late action,
and then each robot's run together must be its run alone to the digit (the
same commands at the same instants; a late action would change them); the
robots are 0.75 m apart (path offsets 0.8 m, the paths' widths), so no contact."""
import json
import os

from prismbot.fleet import fleet_experiment


def test_two_robots_in_real_time_are_each_robot_alone(tmp_path, capsys):
    out = tmp_path / "fleet.json"
    # A deadline of a fifth of the 0.5 s step, not the experiment's 25 ms: on a
    # machine whose cores other work takes, a 1 ms solve can take 25 ms, and
    # the test is of the engine (together is alone when nothing is late), not
    # of this machine's spare time.
    status = fleet_experiment.main(["--sizes", "1,2", "--duration", "6", "--deadline", "0.1",
                                    "--json", str(out)])
    text = capsys.readouterr().out
    assert status == 0, text
    doc = json.loads(out.read_text())
    alone = {m["name"]: m for m in doc["alone"]["alone"]}
    pair = doc["runs"][1]["together"]
    assert len(pair["members"]) == 2 and pair["contacts"] == []
    assert pair["closest"]["distance"] > 0.5
    assert pair["max_lag_s"] < 0.05 and pair["sim_time"] >= 6
    # Real time: the wall clock is the simulated one and the world's pauses
    # (each a stall of the simulator's clock past 2 ms) together.
    assert abs(pair["wall_time"] - pair["sim_time"] - pair["stalled_s"]) < 0.1, pair
    assert (pair["stalls"] == 0) == (pair["stalled_s"] == 0)
    for m in pair["members"]:
        assert m["late_actions"] == 0 and m["overruns"] == 0
        assert m["solves"] >= 11  # one per 0.5 s step
        assert m["rms_cross_track"] == alone[m["name"]]["rms_cross_track"]
        assert 0 < m["rms_cross_track"] < 0.01
    assert "N=2:" in text and "real time holds" in text


def test_a_bad_fleet_file_is_refused_by_name(tmp_path, capsys):
    bad = tmp_path / "fleet.yaml"
    bad.write_text("format: prismbot-fleet/1\nrobots: []\n")
    assert fleet_experiment.main(["--fleet", str(bad)]) == 1
    assert "robots: must list at least one robot" in capsys.readouterr().err
