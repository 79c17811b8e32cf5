import math

import pytest

from prismbot.tracking_monitor import TrackingSummary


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
