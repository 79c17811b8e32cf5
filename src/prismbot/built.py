"""The package's built programs, found as rosrun finds them (the devel or the
install space of the sourced workspace)."""


def program(name, who):
    """The path of the built program `name`; exits naming `who` when it is not built."""
    import roslib.packages
    found = roslib.packages.find_node("prismbot", name)
    if not found:
        raise SystemExit("%s: %s is not built (bash tools/build.sh, then source the "
                         "workspace's setup.bash), or give its path" % (who, name))
    return found[0]


def first_batch(binary, args):
    """The first batch of `binary args --json` (prismbot_eval): its per_seed and mean."""
    import json
    import subprocess
    out = subprocess.run([binary] + args + ["--json"], check=True, stdout=subprocess.PIPE,
                         universal_newlines=True).stdout
    return json.loads(out)["runs"][0]


def cached_json(binary, args, file, quiet=False):
    """The JSON `binary args` prints (an experiment's cell, prismbot_eval
    --json), kept in `file`: a rerun reads it back instead, so an experiment
    that stopped resumes where it was (written whole or not at all). The
    cells share the cores among them: one evaluation thread each. quiet:
    the program's stderr is dropped."""
    import json
    import os
    import subprocess
    if not os.path.exists(file):
        env = dict(os.environ, PRISMBOT_EVAL_THREADS="1")
        out = subprocess.run([binary] + args, check=True, stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL if quiet else None,
                             universal_newlines=True, env=env).stdout
        with open(file + ".part", "w") as f:
            f.write(out)
        os.replace(file + ".part", file)
    with open(file) as f:
        return json.load(f)
