"""Every script in scripts/ is a thin entry point to the module of its name
in one of the package's concerns (prismbot.<concern>.<name>), whose main() parses its arguments with argparse (description = the module's
docstring) and answers --help."""
import ast
import glob
import os
import re
import subprocess
import sys

import pytest

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPTS = sorted(glob.glob(os.path.join(REPO, "scripts", "*")))


@pytest.mark.parametrize("script", SCRIPTS, ids=os.path.basename)
def test_the_script_is_its_modules_main(script):
    name = os.path.basename(script)
    text = open(script).read()
    assert re.search(r"^from prismbot\.\w+\.%s import main$" % name, text, re.M), text
    tree = ast.parse(text)
    assert ast.get_docstring(tree), "a docstring says what the command does"
    code = [n for n in tree.body[1:] if not isinstance(n, (ast.Import, ast.ImportFrom))]
    assert len(code) == 1 and isinstance(code[0], ast.If), "nothing but the call of main"
    out = subprocess.run([sys.executable, script, "--help"], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True, timeout=120)
    assert out.returncode == 0 and "usage:" in out.stdout, out.stdout
