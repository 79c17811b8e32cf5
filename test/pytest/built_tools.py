"""The package's built programs, found as rosrun finds them."""
import roslib.packages


def tool(name):
    """The path of the built program `name` of prismbot; fails the test when it is not built."""
    found = roslib.packages.find_node("prismbot", name)
    assert found, name + " is not built"
    return found[0]
