"""The morphology experiment's tools: a fit checked against a plant file's
own table (any motor count), the trajectory plots' reader, and the report's
bar, each against hand-made inputs whose verdict is known."""
import json
import os

import numpy as np
import pytest
import yaml

from prismbot.fitting.gaussian_fit import Cell, read_plant_table, read_reference, reproduction
from prismbot.experiments.morphology_report import Robot, bar, render
from prismbot.experiments.plot_trajectories import plot, read_trajectories

HERE = os.path.dirname(os.path.realpath(__file__))
CONFIG = os.path.join(HERE, "..", "..", "config")


def test_a_plant_files_table_is_a_reference_of_its_motor_count():
    four = read_plant_table(os.path.join(CONFIG, "plant_four.yaml"))
    assert len(four) == 256 and all(len(k) == 4 for k in four)
    two = read_reference(os.path.join(CONFIG, "plant_staggered.yaml"))
    mean, std = two[(30000, 30000)]
    np.testing.assert_allclose(mean, [0.004335, 0.015074, 0.0144158])  # the file's numbers
    # A fit equal to the table reproduces it; one mean 5 standard errors off does not,
    # and is named by its four-motor command.
    cells = [Cell(k[0], k[1], 100, m.copy(), s.copy(), pwm=k) for k, (m, s) in four.items()]
    assert reproduction(cells, four)[0] == []
    k = (30000, 0, 30000, 10000)
    i = next(j for j, c in enumerate(cells) if c.command == k)
    m = cells[i].mean.copy()
    m[0] += 5 * max(four[k][1][0] / 10, 1e-4)
    cells[i] = cells[i]._replace(mean=m)
    off = reproduction(cells, four)[0]
    assert len(off) == 1 and off[0].startswith("30000/0/30000/10000 dx mean")


def test_a_file_that_is_not_a_plant_is_named(tmp_path):
    bad = tmp_path / "plant.yaml"
    bad.write_text("name: x\n")
    with pytest.raises(ValueError, match="plant.yaml: not a plant file"):
        read_plant_table(str(bad))


def write_trajectory(path, rows):
    with open(path, "w") as f:
        f.write("kind,label,seed,t,x,y,yaw,cross_track,progress,command\n")
        f.write("path,,,,0,0,,,,\npath,,,,0.1,0,,,,\n")
        for r in rows:
            f.write(r + "\n")


def test_trajectories_are_read_by_run_and_a_bad_row_is_named(tmp_path):
    good = tmp_path / "t.csv"
    write_trajectory(good, ["pose,mdp,1,0,0,0.001,0,0.001,0,0/0",
                            "pose,mdp,1,0.1,0.01,0.001,0,0.001,0.01,30000/30000",
                            "pose,mdp,2,0,0,-0.002,0,-0.002,0,0/0"])
    ref, runs = read_trajectories(str(good))
    assert ref == [(0.0, 0.0), (0.1, 0.0)]
    assert sorted(runs) == [("mdp", 1), ("mdp", 2)] and len(runs[("mdp", 1)]) == 2
    out = tmp_path / "t.png"
    plot([str(good)], ["a title"], str(out))
    assert out.stat().st_size > 1000 and out.read_bytes()[:4] == b"\x89PNG"
    bad = tmp_path / "bad.csv"
    write_trajectory(bad, ["pose,mdp,1,zero,0,0,0,0,0,0/0"])
    with pytest.raises(ValueError, match="bad.csv line 4"):
        read_trajectories(str(bad))


def write_result(path, cte_mm, speed_mm_s, completed, runs=10, solve_ms=None):
    doc = {"runs": [{"mean": {"rms_cross_track_m": cte_mm * 1e-3,
                              "mean_speed_mps": speed_mm_s * 1e-3},
                     "per_seed": [{"completed": i < completed} for i in range(runs)]}]}
    if solve_ms is not None:
        doc["runs"][0]["planner"] = {"solve_median_s": solve_ms * 1e-3}
    with open(path, "w") as f:
        json.dump(doc, f)


class FakeRobot(Robot):
    """A robot folder's results without its bag: (controller: (cte, speed, completed))."""

    def __init__(self, tmp_path, name, results):
        folder = tmp_path / name / "runs"
        folder.mkdir(parents=True)
        self.name, self.motors, self.minutes, self.fit, self.sides = name, 2, 3.0, "yes", "0/1"
        self.results = {}
        from prismbot.experiments.morphology_report import Result
        for c, (cte, speed, done) in results.items():
            f = folder / ("step_figure8_%s.json" % c)
            write_result(f, cte, speed, done)
            self.results[("step", "figure8", c)] = Result(str(f))


def test_the_bar_is_twice_the_thesis_mdp_and_at_least_the_best_baseline(tmp_path):
    thesis = FakeRobot(tmp_path, "prism_thesis", {
        "dd_thesis_sides": (2.2, 22, 10), "dd_best": (2.2, 22, 10),
        "mdp_gaussian_table": (1.6, 30, 10), "mdp_mlp": (1.7, 30, 10)})
    staggered = FakeRobot(tmp_path, "prism_staggered", {
        "dd_thesis_sides": (80, 5, 0), "dd_best": (80, 5, 0),
        "mdp_gaussian_table": (3.3, 25, 10),   # within 2 x 1.6 = 3.2? no: 3.3 > 3.2
        "mdp_mlp": (3.1, 25, 10)})             # within, and the baseline fails
    lines = bar([thesis, staggered])
    assert "2 x 1.60 = 3.20 mm" in lines[0]
    assert any(l.startswith("- prism_staggered, table: DOES NOT HOLD") for l in lines)
    assert any(l.startswith("- prism_staggered, network: holds") for l in lines)
    # A baseline that beats the MDP breaks the bar even within twice the thesis' figure.
    assert any(l.startswith("- prism_thesis, network: holds") for l in lines)
    worse = FakeRobot(tmp_path, "prism_x", {
        "dd_thesis_sides": (2.0, 22, 10), "dd_best": (1.5, 22, 10),
        "mdp_gaussian_table": (1.8, 30, 10), "mdp_mlp": (1.4, 30, 9)})
    lines = bar([thesis, worse])
    assert any(l.startswith("- prism_x, table: DOES NOT HOLD") for l in lines)
    assert any(l.startswith("- prism_x, network: DOES NOT HOLD") for l in lines)  # 9/10 laps
    text = render([thesis, staggered])
    assert "| prism_staggered | 2 | 3.0 | yes | fails (0/10 laps; 80.0 mm)" in text


def test_the_error_is_split_at_the_start_over_every_seed(tmp_path):
    from prismbot.bags.trajectory_error import main, rows
    f = tmp_path / "t.csv"
    # Seed 1: 3 mm and -4 mm in its first second, then 1 mm twice; seed 2: 0 at
    # the start, then -1 mm. By hand: start sqrt((9 + 16 + 0) / 3) = 2.887 mm,
    # rest sqrt((1 + 1 + 1) / 3) = 1, its mean (1 + 1 - 1) / 3 = 0.333, all
    # sqrt(28 / 6) = 2.160.
    write_trajectory(f, ["pose,mdp,1,0,0,0,0,0.003,0,0/0",
                         "pose,mdp,1,0.5,0,0,0,-0.004,0.01,0/0",
                         "pose,mdp,1,1.0,0,0,0,0.001,0.02,0/0",
                         "pose,mdp,1,1.5,0,0,0,0.001,0.03,0/0",
                         "pose,mdp,2,0,0,0,0,0,0,0/0",
                         "pose,mdp,2,1.0,0,0,0,-0.001,0.01,0/0"])
    [(name, label, every, first, rest, mean, poses)] = rows([str(f)], 1.0)
    assert label == "mdp" and poses == 6
    assert every == pytest.approx(2.1602, abs=1e-4)
    assert first == pytest.approx(2.8868, abs=1e-4)
    assert rest == pytest.approx(1.0) and mean == pytest.approx(1 / 3)
    with pytest.raises(SystemExit, match="not a prismbot_eval --trajectory file"):
        bad = tmp_path / "bad.csv"
        bad.write_text("a,b\n1,2\n")
        main([str(bad)])
