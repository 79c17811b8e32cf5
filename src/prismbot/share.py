"""Where the package's files are (config/, data/): its share directory, found
as roslaunch's $(find prismbot) finds it, so that a module works from the
source tree (a devel space) and from an install alike. PRISMBOT_SHARE_DIR
overrides; without a sourced workspace, the source tree this module is in."""
import os

_SOURCE = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def share_dir():
    env = os.environ.get("PRISMBOT_SHARE_DIR")
    if env:
        return env
    try:
        import rospkg
        return rospkg.RosPack().get_path("prismbot")
    except Exception:  # rospkg missing or the package not on ROS_PACKAGE_PATH
        if os.path.exists(os.path.join(_SOURCE, "config")):
            return _SOURCE
        raise SystemExit("prismbot: cannot find the package's files: source the workspace's "
                         "setup.bash or set PRISMBOT_SHARE_DIR")


def config(*parts):
    """A file below config/, e.g. config("plant_default.yaml")."""
    return os.path.join(share_dir(), "config", *parts)


def data(*parts):
    """A file below data/, e.g. data("thesis", "README.md")."""
    return os.path.join(share_dir(), "data", *parts)
