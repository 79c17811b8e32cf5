"""The code stays clang-format and catkin_lint clean."""
import glob
import os
import shutil
import subprocess

import pytest

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
CPP = sorted(f for d in ("include", "src", "test") for ext in ("h", "cpp")
             for f in glob.glob(os.path.join(REPO, d, "**", "*." + ext), recursive=True))


@pytest.mark.skipif(shutil.which("clang-format") is None, reason="clang-format not installed")
def test_clang_format_clean():
    out = subprocess.run(["clang-format", "--dry-run", "--Werror"] + CPP, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True)
    assert out.returncode == 0, out.stdout[:3000]


def test_catkin_lint_clean():
    # The checkout's folder need not be named after the package.
    out = subprocess.run(["catkin_lint", "--ignore", "package_path_name", REPO],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True)
    assert out.returncode == 0 and "found 0 problems" in out.stdout, out.stdout
