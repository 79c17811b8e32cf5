"""scripts/data_budget: per parameter the standard error against the robot
time of the collection. Expectations from sampling, not from the code: the
table's mean step is a mean of n steps, so its standard error at twice the
steps per pair is 1/sqrt(2) of it (within the spread of a spread estimate);
a robot without a lurch has none to measure at any size ("-")."""
import os
import subprocess
import sys

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_more_robot_time_narrows_the_table_and_no_lurch_stays_unknown(tmp_path):
    out = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "data_budget"),
                          "--repeats", "10,40", "--out", str(tmp_path)], check=True,
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    rows = {l.split("|")[1].strip(): [c.strip() for c in l.split("|")[2:-1]]
            for l in out.splitlines() if l.startswith("| ") and "---" not in l}
    minutes = [float(c.split()[0]) for c in rows["standard error of"]]
    assert 3.0 < minutes[1] / minutes[0] < 5.0, minutes  # four times the steps
    table = [float(v) for v in rows["the table's moving mean step, dx (mm, median pair)"]]
    assert 0.35 < table[1] / table[0] < 0.65, table  # 1/sqrt(4) = 0.5
    assert rows["lurch period (s)"] == ["-", "-"] and rows["lurch depth"] == ["-", "-"], rows


def test_the_joint_fits_errors_narrow_with_robot_time_and_the_drain_is_a_row(tmp_path):
    # fit_plant's default, the joint fit, at two sizes: its correlation time's
    # standard error falls with twice the steps (1/sqrt(2) from sampling; the
    # binding's own slope uncertainty falls too); the robot has no lurch.
    out = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "data_budget"),
                          "--repeats", "20,40", "--joint", "--out", str(tmp_path)], check=True,
                         stdout=subprocess.PIPE, universal_newlines=True, timeout=1800).stdout
    rows = {l.split("|")[1].strip(): [c.strip() for c in l.split("|")[2:-1]]
            for l in out.splitlines() if l.startswith("| ") and "---" not in l}
    tau = [float(v) for v in rows["disturbance correlation time (s)"]]
    assert tau[1] < 0.95 * tau[0], tau
    assert "battery drain (joint fit) (/min)" in rows, rows
    assert rows["lurch period (s)"] == ["-", "-"], rows
    assert all(v.startswith("range") for v in rows["stop command to still (ms)"]), rows
