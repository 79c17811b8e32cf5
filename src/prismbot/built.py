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
