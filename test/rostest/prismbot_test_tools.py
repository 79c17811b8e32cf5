"""Helpers the rostest checkers share."""
import os


def built_tool(name):
    """The path of a prismbot executable in the workspace (devel or install)."""
    for root in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(root, "lib", "prismbot", name)
        if os.path.exists(path):
            return path
    raise RuntimeError(name + " not built")
