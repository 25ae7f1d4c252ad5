#!/usr/bin/python3
"""Times the default mission on the nodes (start, corridor with the law, Pose_B (11, 0, -45 deg),
detection): the simulation and the server are up, this script is the client; it prints the sim
and wall time from the goal sent to the result received. Run by tools/bench, which starts the
nodes (see there); arguments: the label to print."""
import math
import sys
import time

import actionlib
import rospy

from assignment1.msg import InfoAction, InfoActionFeedback, InfoActionResult, InfoGoal


def main():
    label = sys.argv[1] if len(sys.argv) > 1 else "mission"
    rospy.init_node("bench_mission", disable_signals=True)
    client = actionlib.SimpleActionClient("info", InfoAction)
    client.wait_for_server()  # (tools/bench puts a wall-time limit on the whole run)
    time.sleep(0.5)  # the server's publishers connect to us
    goal = InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=-45.0, motion_control_law=1)
    # Sim time from the server's own stamps (its first feedback, at the goal, and its result):
    # this node's /clock may lag (in lockstep /clock goes out only at the participants' turns).
    stamps = {}
    rospy.Subscriber("info/feedback", InfoActionFeedback, lambda m: stamps.setdefault("first", m.header.stamp))
    rospy.Subscriber("info/result", InfoActionResult, lambda m: stamps.__setitem__("result", m.header.stamp))
    time.sleep(0.5)  # those subscriptions connect
    wall0 = time.time()
    client.send_goal(goal)
    client.wait_for_result()
    wall = time.time() - wall0
    while "result" not in stamps and time.time() - wall0 < wall + 2.0:
        time.sleep(0.01)
    sim = (stamps["result"] - stamps["first"]).to_sec() if "result" in stamps and "first" in stamps else float("nan")
    state = actionlib.GoalStatus.to_string(client.get_state())
    print("%s: %s, %.1f s of sim time in %.2f s of wall time (%.0fx real time), %d tables" %
          (label, state, sim, wall, sim / wall, len(client.get_result().obstacles_positions_x)))
    return 0 if state == "SUCCEEDED" else 1


if __name__ == "__main__":
    sys.exit(main())
