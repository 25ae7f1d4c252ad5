#!/usr/bin/python3
"""move_base_lite started with a move_base parameter set (move_base_config/, loaded by
move_base_config.test as move_base loads it): what it can use shows on its flat names, what it
cannot is listed in one warning, nothing is called unknown, and a goal runs with those values.

The warning comes once, at startup, before a /rosout subscriber may be connected (see
test_unknown_params.py): it is counted on the node's console, and /rosout must hold it at most once.
"""
import math
import re
import os
import sys
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from watched_node import WatchedNode  # noqa: E402

# flat name -> the value move_base_config/ gives it (and where)
USED = {
    "controller_frequency": 10.0,    # move_base_params.yaml, the same name in both layouts
    "planner_frequency": 0.5,
    "planner_patience": 4.0,
    "controller_patience": 12.0,
    "global_frame": "map",           # global_costmap/global_frame
    "robot_base_frame": "base_footprint",
    "robot_radius": 0.275,           # global_costmap/robot_radius (common)
    "inflation_radius": 0.6,         # global_costmap/inflation_layer/ (common; the local 0.55 is not used)
    "cost_scaling_factor": 7.0,
    "obstacle_range": 2.2,           # global_costmap/obstacle_laser_layer/base_scan/ (common)
    "raytrace_range": 2.8,
    "max_vel_x": 0.5,                # DWAPlannerROS/, selected by base_local_planner
    "min_vel_x": 0.08,               # DWAPlannerROS/min_trans_vel
    "max_vel_theta": 0.9,            # DWAPlannerROS/max_rot_vel
    "min_in_place_vel_theta": 0.3,   # DWAPlannerROS/min_rot_vel
    "acc_lim_x": 1.2,
    "acc_lim_theta": 1.8,
    "xy_goal_tolerance": 0.12,
    "yaw_goal_tolerance": 0.08,
}
IGNORED = ["~recovery_behaviors", "~base_global_planner", "~oscillation_timeout", "~DWAPlannerROS/sim_time",
           "~DWAPlannerROS/min_vel_x", "~GlobalPlanner/cost_factor", "~super_conservative_reset/reset_distance",
           "~global_costmap/plugins", "~global_costmap/static_layer/map_topic", "~local_costmap/global_frame",
           "~local_costmap/inflation_layer/inflation_radius", "~TrajectoryPlannerROS/max_vel_x"]
NOT_IGNORED = ["~local_costmap/robot_radius", "~local_costmap/inflation_layer/cost_scaling_factor",
               "~global_costmap/robot_radius", "~DWAPlannerROS/max_vel_x", "~controller_frequency"]


def listed(line):
    return re.sub(r"\x1b\[[0-9;]*m", "", line).split("does not implement:", 1)[1].strip().split(", ")


class MoveBaseConfigTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_move_base_config")
        self.node = WatchedNode("move_base_lite", "move_base", "collisions:=simulator/collisions")

    def tearDown(self):
        self.node.stop()

    def lines(self):
        return self.node.lines()

    def test_the_move_base_set_is_used_and_the_rest_listed_once(self):
        client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(20)), "no move_base action server:\n" + "".join(self.lines()[0]))
        # The effective values, written back on the flat names.
        for name, value in USED.items():
            running = rospy.get_param("/move_base/" + name)
            if isinstance(value, float):
                self.assertAlmostEqual(float(running), value, places=9, msg=name)
            else:
                self.assertEqual(running, value, name)

        # A goal along the corridor runs with them: reached within the set's 0.12 m, never faster than its 0.5 m/s.
        fastest = [0.0]
        sub = rospy.Subscriber("/odom", Odometry, lambda m: fastest.__setitem__(0, max(fastest[0], m.twist.twist.linear.x)))
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = "map"
        g.target_pose.pose.position.x = 2.0
        g.target_pose.pose.orientation.w = 1.0
        client.send_goal(g)
        self.assertTrue(client.wait_for_result(rospy.Duration(20)), "no result in time")
        sub.unregister()
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())
        p = rospy.wait_for_message("/base_pose_ground_truth", Odometry, timeout=5).pose.pose.position
        self.assertLessEqual(math.hypot(p.x - 2.0, p.y), 0.12 + 0.005)
        self.assertGreater(fastest[0], 0.3)
        self.assertLessEqual(fastest[0], 0.5 + 0.01)

        time.sleep(0.5)
        console, rosout = self.lines()
        warnings = [line for line in console if "ignoring move_base parameters" in line]
        self.assertEqual(len(warnings), 1, "".join(console))
        self.assertIn("WARN", warnings[0])
        self.assertIn("does not implement:", warnings[0], repr(warnings[0][:300]))
        names = listed(warnings[0])
        for name in IGNORED:
            self.assertIn(name, names)
        for name in NOT_IGNORED:
            self.assertNotIn(name, names)
        self.assertEqual(len(names), len(set(names)), "each listed once")
        self.assertEqual([line for line in console if "unknown parameter" in line], [], "a move_base name called unknown")
        self.assertEqual(len([line for line in console if "using move_base parameters" in line]), 1)

        on_rosout = [m for m in rosout if "ignoring move_base parameters" in m.msg]
        print("/rosout brought %d line(s) of move_base, the ignored list %d time(s)" % (len(rosout), len(on_rosout)))
        self.assertLessEqual(len(on_rosout), 1)
        for m in on_rosout:
            self.assertEqual(m.level, Log.WARN)
            self.assertIn(m.msg, warnings[0])
        self.assertIsNone(self.node.proc.poll(), "move_base_lite exited")


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_move_base_config", MoveBaseConfigTest)
