#!/usr/bin/python3
"""An Info action server that fails on purpose, for test_server_eval: `silent` starts a node and
never serves, `ignore` serves /info but never accepts a goal, `stall` accepts it and never ends
it. Any other argument (the test's tag) is only there to be seen in `ps`."""
import sys

import actionlib
import rospy

from assignment1.msg import InfoAction


def main():
    mode = sys.argv[1]
    rospy.init_node("faulty_info_server")
    if mode == "ignore":
        server = actionlib.ActionServer("info", InfoAction, lambda goal: None, auto_start=False)
        server.start()
    elif mode == "stall":
        server = actionlib.ActionServer("info", InfoAction, lambda goal: goal.set_accepted(), auto_start=False)
        server.start()
    elif mode != "silent":
        sys.exit("faulty_info_server: silent, ignore or stall, not %r" % mode)
    rospy.spin()


if __name__ == "__main__":
    main()
