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

from assignment1.msg import InfoAction, InfoGoal


def main():
    label = sys.argv[1] if len(sys.argv) > 1 else "mission"
    rospy.init_node("bench_mission", disable_signals=True)
    client = actionlib.SimpleActionClient("assignment1", InfoAction)
    client.wait_for_server()  # (tools/bench puts a wall-time limit on the whole run)
    time.sleep(0.5)  # the server's publishers connect to us
    goal = InfoGoal(pose_B_x=11.0, pose_B_y=0.0, pose_B_yaw=math.radians(-45.0), motion_control_law=1)
    wall0, sim0 = time.time(), rospy.get_time()
    client.send_goal(goal)
    client.wait_for_result()
    wall, sim = time.time() - wall0, rospy.get_time() - sim0
    state = actionlib.GoalStatus.to_string(client.get_state())
    print("%s: %s, %.1f s of sim time in %.2f s of wall time (%.0fx real time), %d tables" %
          (label, state, sim, wall, sim / wall, len(client.get_result().obstacles_positions_x)))
    return 0 if state == "SUCCEEDED" else 1


if __name__ == "__main__":
    sys.exit(main())
