import math

import pytest

from prismbot.bags.tracking_monitor import TrackingSummary


def test_rms_and_speed_of_hand_computed_samples():
    s = TrackingSummary()
    # errors 3, -4 mm: RMS = sqrt((9 + 16) / 2) mm
    s.add(10.0, 0.003, 0.1, 1.0, 0)
    s.add(12.0, -0.004, -0.3, 1.05, 0)
    assert s.rms_cross_track == pytest.approx(math.sqrt(12.5) * 1e-3)
    assert s.rms_heading == pytest.approx(math.sqrt((0.01 + 0.09) / 2))
    assert s.mean_speed == pytest.approx(0.025)  # 50 mm in 2 s
    assert "RMS cross-track 3.54 mm" in s.report()


def test_empty_and_nonfinite():
    s = TrackingSummary()
    assert math.isnan(s.rms_cross_track)
    with pytest.raises(ValueError, match="non-finite"):
        s.add(1.0, float("nan"), 0.0, 0.0, 0)


class _KV:
    def __init__(self, key, value):
        self.key, self.value = key, value


class _Status:
    def __init__(self, name, values):
        self.name, self.values = name, [_KV(k, v) for k, v in values.items()]


def test_planner_report_from_the_controllers_and_the_sims_diagnostics():
    from prismbot.bags.tracking_monitor import PlannerReport
    r = PlannerReport()
    assert r.report() is None  # no planner: no line
    r.add_status(_Status("/prismbot/radio: radio", {"ack ratio": "1.0"}))
    r.add_status(_Status("/prismbot/controller: controller",
                         {"strategy": "mdp", "planner solves": "110",
                          "planner max solve ms": "4.485", "planner overruns": "0"}))
    r.add_status(_Status("/prismbot/sim_bot: sim bot lockstep",
                         {"lockstep": "on", "planner overruns": "2", "answer timeouts": "0"}))
    text = r.report()
    assert text.startswith("110 solves, max 4.485 ms; 0 overruns")
    assert "sim lockstep on: 2 overruns in sim time, 0 answer timeouts" in text
    # A diff drive's controller status has no planner keys: still no line.
    d = PlannerReport()
    d.add_status(_Status("/prismbot/controller: controller", {"strategy": "diff_drive"}))
    assert d.report() is None
