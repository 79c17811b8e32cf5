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
