"""simulation.launch runs this while it parses, for any nav but lite: before anything starts,
it prints where the real move_base is (the value of the /real_move_base parameter), or says in
one line on stderr what is missing and how to get it, and exits 1, which stops roslaunch.
Usage: check_nav NAV"""
import sys

import rospkg
from roslib.packages import find_node

# What config/real_move_base/ loads: move_base and the plugins it names.
NEEDED = ("move_base", "costmap_2d", "navfn", "dwa_local_planner", "rotate_recovery", "clear_costmap_recovery")
HOW = ("the ROS navigation stack is not in Debian: build navigation 1.17 from source and source its workspace"
       " (assignment1's doc/real_move_base.md, \"Where move_base is not installed\"), or use nav:=lite")


def main(argv):
    nav = argv[1] if len(argv) > 1 else ""
    if nav != "real":
        sys.stderr.write("nav must be lite or real, got '%s'\n" % nav)
        return 1
    rospack = rospkg.RosPack()
    missing = []
    for pkg in NEEDED:
        try:
            rospack.get_path(pkg)
        except rospkg.ResourceNotFound:
            missing.append(pkg)
    # The package alone is not enough: roslaunch needs the built executable.
    if "move_base" not in missing and not find_node("move_base", "move_base", rospack):
        missing.insert(0, "the move_base executable")
    if missing:
        # move_base missing says it all; else name the plugins that are
        what = "move_base is" if "move_base" in missing else ", ".join(missing) + (" are" if len(missing) > 1 else " is")
        sys.stderr.write("nav:=real: %s not installed; %s\n" % (what, HOW))
        return 1
    sys.stdout.write(rospack.get_path("move_base"))
    return 0

