"""The package's executables (generate_world, evaluate_worlds, ...), found one way for every
command: in a given folder (the calling command's own, in the workspace) and by rospack, as
rosrun finds them."""
import os

PACKAGE = "assignment1"


def find(name, folder=None):
    """The path of executable `name`: `folder`/name if it is one, else rospack's; None if
    neither has it."""
    here = os.path.join(folder, name) if folder else None
    if here and os.access(here, os.X_OK):
        return here
    try:
        import roslib.packages
        found = roslib.packages.find_node(PACKAGE, name)
    except Exception:  # no ROS environment at all, or no such package
        found = []
    return found[0] if found else None
