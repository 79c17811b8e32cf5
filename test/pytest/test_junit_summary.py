"""tools/junit_summary.py on a real rostest result whose required controller
died before its checker reported: rostest passes the case, the summary must not."""
import importlib.util
import os
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
DIED = os.path.join(HERE, "data", "rostest_required_node_died.xml")


def summary():
    spec = importlib.util.spec_from_file_location(
        "junit_summary", os.path.join(HERE, "..", "..", "tools", "junit_summary.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_rostest_whose_node_ran_no_test_fails(tmp_path):
    shutil.copy(DIED, str(tmp_path / "rostest-died.xml"))
    passed, failed, _, failures = summary().count(str(tmp_path))
    assert (passed, failed) == (0, 1)
    assert "testmdp_completes_lap ran no test" in failures[0]


def test_the_same_rostest_with_its_test_run_passes(tmp_path):
    with open(DIED) as f:
        text = f.read().replace("0 failures, 0 tests", "0 failures, 1 tests")
    (tmp_path / "rostest-ran.xml").write_text(text)
    passed, failed, _, _ = summary().count(str(tmp_path))
    assert (passed, failed) == (1, 0)
