"""The occlusion experiment's bar (issue 35): through occlusions up to 1 s no
stop, every lap completed, and the RMS within 20 % of the unoccluded run on
motion capture; longer ones are reported, not judged."""
from prismbot.experiments.occlusion_experiment import holds, occlusion_table, cell_args


def figures(rms, stops=0, completed=10):
    return {"rms_mm": rms, "measured_rms_mm": rms, "speed_mm_s": 20.0, "completed": completed,
            "of": 10, "stops": stops, "occlusions": 30, "stopped_s": 0.0}


def test_the_bar():
    clear = figures(1.0)
    assert holds(figures(1.2), clear)
    assert not holds(figures(1.21), clear)
    assert not holds(figures(0.9, stops=1), clear)
    assert not holds(figures(0.9, completed=9), clear)


def test_the_table_judges_up_to_one_second_only():
    results = {}
    for d, rms in ((0.0, 1.0), (1.0, 1.1), (2.0, 5.0)):
        results[("occ", "mdp", 0.0, "mocap", d)] = figures(1.0, stops=0 if d == 0 else 30)
        results[("occ", "mdp", 0.0, "estimator", d)] = figures(rms)
    text = occlusion_table(results, [1.0, 2.0], [0.0])
    rows = [line for line in text.splitlines() if line.startswith("| every pose")]
    assert len(rows) == 3
    assert rows[0].endswith("| 1.00 |  |")  # the unoccluded run itself
    assert rows[1].endswith("| 1.10 | holds |")
    assert rows[2].endswith("| 5.00 |  |")  # 2 s: reported, no verdict


def test_the_estimator_runs_on_the_same_model_as_the_mdp():
    args = cell_args("mdp", 0, "estimator", 0.5, 10)
    model = args[args.index("--model") + 1]
    assert args[args.index("--estimator-model") + 1] == model
    assert args[args.index("--occlusion") + 1] == "0.5"
    assert "--occlusion" not in cell_args("diff_drive", 0.5, "mocap", 0, 10)
