"""The shared floor closed loop: config/fleet_crossing.yaml (ten robots whose
figure-8s cross, docs/fleet.md) for one seed of 60 s through
scripts/crossing_experiment. The expectations are the issue's and the
geometry's: giving way, no two footprints touch; blind, the crossing paths
bring robots into contact; giving way costs speed, not the cross-track error
alone (within a quarter of it)."""
import json
import os
import subprocess
import sys

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_robots_that_give_way_never_touch_and_blind_ones_do(tmp_path):
    out = tmp_path / "crossing.json"
    p = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "crossing_experiment"),
                        "--seeds", "1", "--duration", "60", "--json", str(out)],
                       capture_output=True, text=True, timeout=900, cwd=str(tmp_path))
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    run = json.loads(out.read_text())[0]
    assert run["give_way"]["contacts"] == []
    assert run["give_way"]["closest"]["clearance"] > 0
    assert len(run["blind"]["contacts"]) >= 1
    alone = [m["rms_cross_track"] for m in run["alone"]]
    shared = [m["rms_cross_track"] for m in run["give_way"]["members"]]
    assert sum(shared) / len(shared) < 1.25 * sum(alone) / len(alone)
    assert sum(m["yields"] for m in run["give_way"]["members"]) > 0
