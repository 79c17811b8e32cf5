"""The motion capture's latency is in a bag after all: a pose is stamped at
its exposure and recorded when it arrives, and a controller waits that long
for it, so a twin must have it (the default plant's 8 ms is not a room's).
fit_plant reads it as arrival less exposure; expectations: the plant files'
own latencies, and a bag whose times are its stamps says nothing."""
import os

import numpy as np
import pytest
import yaml
from built_tools import tool

from prismbot.plant.fit_plant import identify, mocap_latency

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT = os.path.join(REPO, "config", "plant_default.yaml")


@pytest.mark.parametrize("latency_ms", [0.0, 3.3, 15.6])
def test_the_latency_read_from_a_collection_is_the_plants(tmp_path, latency_ms):
    import subprocess
    doc = yaml.safe_load(open(DEFAULT))
    doc["latency"].update(enabled=True, mocap=latency_ms / 1e3)
    plant = str(tmp_path / "plant.yaml")
    yaml.safe_dump(doc, open(plant, "w"))
    bag = str(tmp_path / "c.bag")
    subprocess.run([tool("prismbot_sim_collect"), "--out", bag, "--plant", plant, "--seed", "2",
                    "--repeats", "6", "--quiet"], check=True, stdout=subprocess.PIPE)
    e = identify([bag], physics_dt=doc["physics_dt"])[1]["mocap_latency"]
    assert e.known(), e.how
    assert abs(e.value - latency_ms / 1e3) <= 2 * e.se, (e.value, e.se, latency_ms)
    assert e.se < 0.5e-3  # half a millisecond: far finer than the 0-16 ms a room may have


class _Run:
    def __init__(self, lag):
        self.pose_lag = np.asarray(lag, dtype=float)


def test_a_bag_written_at_its_stamps_says_unknown_and_held_up_poses_do_not_count():
    e = mocap_latency(_Run(np.zeros(500)), 0.001)
    assert not e.known() and "own stamps" in e.how
    # 1000 poses 10 ms late, three held up by a stalled recorder for a second.
    lag = np.r_[0.010 + 1e-4 * np.sin(np.arange(1000)), 1.0, 1.2, 1.1]
    e = mocap_latency(_Run(lag), 0.001)
    assert e.known() and abs(e.value - (0.010 - 0.0005)) < 1e-5, e.value
    assert "3 held-up poses left out" in e.how
