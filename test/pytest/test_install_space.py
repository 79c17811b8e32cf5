"""The package from its install space alone (tools/test_install.sh): `make
install` of the built workspace into the test's own folder, then a simulated
collection, a fit, the evaluator and a simulated lap with only the install's
setup.bash sourced, none of them opening a file of the source tree or the
devel space (strace says which files each opened)."""
import os
import subprocess

import pytest

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
WS = os.environ.get("PRISMBOT_WS", os.path.join(REPO, ".ws"))


@pytest.mark.skipif(not os.path.exists(os.path.join(WS, "build", "Makefile")),
                    reason="the workspace is not built (bash tools/build.sh)")
def test_collection_fit_evaluator_and_lap_run_from_the_install_alone(tmp_path):
    r = subprocess.run(["bash", os.path.join(REPO, "tools", "test_install.sh"), str(tmp_path)],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1500)
    assert r.returncode == 0, r.stdout[-4000:]
    assert "no file of %s opened" % REPO in r.stdout, r.stdout[-2000:]
    assert "a completed lap" in r.stdout and "1 laps" in r.stdout, r.stdout[-2000:]
