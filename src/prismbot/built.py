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
