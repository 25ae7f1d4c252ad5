#!/usr/bin/python3
"""The client through the real script: argument errors, exit codes, JSON, Ctrl-C."""
import math
import os
import re
import select
import signal
import subprocess
import sys
import time
import unittest

import roslib.packages
import rospy
import rostest
from nav_msgs.msg import Odometry
from std_srvs.srv import Empty

from assignment1.feedback import FIXED, is_progress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import Latest, check_mission_json, json_line, yaw_of  # noqa: E402


def client(*args, env=None, timeout=300, name="client"):
    return subprocess.run(["rosrun", "assignment1", name] + [str(a) for a in args], capture_output=True,
                          text=True, timeout=timeout, env=env)


class ClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_client")
        rospy.wait_for_service("/simulator/reset", timeout=30)
        cls.reset = rospy.ServiceProxy("/simulator/reset", Empty)
        cls.truth = Latest("/base_pose_ground_truth", Odometry)

    def assert_one_line_error(self, proc, code, *words):
        self.assertEqual(proc.returncode, code, proc.stderr)
        self.assertEqual(len(proc.stderr.strip().splitlines()), 1, proc.stderr)
        for w in words:
            self.assertIn(w, proc.stderr)

    def test_bad_arguments_exit_2_with_one_line(self):
        # Through the script, one refusal of each kind (a value, the count, an option):
        # test/python/test_cli.py holds every refusal's text, in-process.
        self.assert_one_line_error(client(1, 2), 2, "expected 3, 4 or 5 numbers, got 2")
        self.assert_one_line_error(client(1, 2, -45, 2), 2, "FLAG must be 0")
        self.assert_one_line_error(client(1, 2, 0, 0, 0, "--frobnicate"), 2, "unrecognized")

    def test_help_explains_with_an_example(self):
        proc = client("--help")
        self.assertEqual(proc.returncode, 0)
        for word in ("X", "ROLL", "YAW_DEG [FLAG]", "--no-control-law", "--timeout", "--json",
                     "examples: rosrun assignment1 assignment1_client 11 0 -45 1"):
            self.assertIn(word, proc.stdout)

    def test_no_server_exits_3_naming_the_action(self):
        env = dict(os.environ, ROS_NAMESPACE="nowhere")
        proc = client(11, 0, 0, 0, -45, "--timeout", 1, env=env, timeout=30)
        self.assert_one_line_error(proc, 3, "/nowhere/info", "roslaunch assignment1 mission.launch")
        env = dict(os.environ, ROS_MASTER_URI="http://localhost:9")
        self.assert_one_line_error(client(11, 0, 0, 0, -45, env=env, timeout=30), 3, "no ROS master")

    def test_json_mission_with_move_base_only(self):
        self.reset()
        proc = client(11, 0, 0, 0, -45, "--no-control-law", "--json")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        check_mission_json(self, json_line(proc.stdout), law=False)
        self.assertEqual(len(proc.stdout.strip().splitlines()), 1, "nothing but the JSON on stdout")

    def test_first_feedback_reaches_the_client_every_time(self):
        # With the law on, the server sends its first line the moment it takes the goal: the
        # race a client must not lose. 5 goals in a row, each cancelled once a line is in
        # (first_feedback.test runs 20 short missions without the law).
        script = roslib.packages.find_node("assignment1", "client")[0]
        for run in range(5):
            self.reset()
            proc = subprocess.Popen([script, "11", "0", "0", "0", "-45"], stdout=subprocess.PIPE,
                                    stderr=subprocess.PIPE)
            out, first, deadline = b"", None, time.time() + 60
            while first is None and time.time() < deadline:
                if select.select([proc.stdout], [], [], 1.0)[0]:
                    out += os.read(proc.stdout.fileno(), 65536)  # unbuffered: select sees all
                stamped = [l for l in out.decode().splitlines() if l.startswith("[") and " s] " in l]
                first = stamped[0].split("] ", 1)[1] if stamped else None
            proc.send_signal(signal.SIGINT)
            proc.communicate(timeout=60)
            self.assertEqual(first, FIXED[0], "run %d: the first feedback line" % run)
            self.assertEqual(proc.returncode, 130, "run %d" % run)

    def test_text_mission_with_the_control_law(self):
        self.reset()
        proc = client(11, 0, 0, 0, -45)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        lines = proc.stdout.splitlines()
        stamped = [l.split("] ", 1)[1] for l in lines if l.startswith("[") and " s] " in l]
        self.assertEqual([l for l in stamped if not is_progress(l)], FIXED)
        self.assertIn("4 tables (frame map):", proc.stdout)
        self.assertTrue(any(l.split() == ["index", "x", "[m]", "y", "[m]"] for l in lines), proc.stdout)
        # the closing line: state, sim and wall time, collisions (the simulator's counter), picture
        summary = re.fullmatch(r"Mission SUCCEEDED \(Found 4 tables \(map frame\)\): ([0-9.]+) s of sim time, "
                               r"([0-9.]+) s of wall time, collisions: 0, picture: (\S+\.png)", lines[-1])
        self.assertIsNotNone(summary, lines[-1])
        self.assertGreater(float(summary.group(1)), 60.0)
        self.assertTrue(os.path.exists(summary.group(3)), summary.group(3))
        # the corridor's progress: one line every 5 s of sim time, the distance the commands drove
        corridor = [l for l in stamped if l.startswith("In the corridor: ")]
        self.assertGreaterEqual(len(corridor), 11, stamped)
        self.assertEqual(corridor[0], "In the corridor: 0.5 m driven in 5 s (commanded speed x time)")
        self.assertTrue(all(l.endswith(" m along move_base's plan") for l in stamped if l.startswith("Distance")),
                        stamped)

    def test_the_seeds_command_lines(self):
        # The seed's README: `assignment1_client 11 0 -45 1` (the law, then move_base) and
        # `... 11 0 -45 0` or `... 11 0 -45` (move_base only); the yaw in degrees.
        for args, law in (((11, 0, -45, 1), True), ((11, 0, -45, 0), False), ((11, 0, -45), False)):
            self.reset()
            proc = client(*args, "--json", name="assignment1_client")
            self.assertEqual(proc.returncode, 0, proc.stderr)
            check_mission_json(self, json_line(proc.stdout), law=law)
            time.sleep(0.3)  # wall time: the latest ground truth is the robot at rest at Pose_B
            pose = self.truth.get(settled=True).pose.pose
            self.assertAlmostEqual(pose.position.x, 11.0, delta=0.15, msg=args)
            self.assertAlmostEqual(math.degrees(yaw_of(pose.orientation)), -45.0, delta=5.0, msg=args)

    def test_failed_mission_exits_1_with_the_reason(self):
        self.reset()
        proc = client(9.69, -1.5, 0, 0, 0, "--no-control-law")
        self.assertEqual(proc.returncode, 1)
        self.assertIn("ABORTED", proc.stderr)
        self.assertIn("occupied cell", proc.stderr)

    def test_ctrl_c_cancels_and_stops_the_robot(self):
        self.reset()
        proc = subprocess.Popen(["rosrun", "assignment1", "client", "11", "0", "0", "0", "-45"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = ""
        deadline = time.time() + 60
        while FIXED[0] not in line and time.time() < deadline:
            line = proc.stdout.readline()
        self.assertIn(FIXED[0], line)
        # 20 s of sim time into the corridor (about 60 s long): 2 s of wall time at 10x, much
        # less in lockstep, where the whole mission can take 2 s.
        started, deadline = float(line.split("]")[0].strip("[ s")), time.time() + 30
        while rospy.get_time() < started + 20.0 and time.time() < deadline:
            time.sleep(0.01)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("PREEMPTED", err)
        time.sleep(0.5)  # wall time: in lockstep sim time stands still once no goal runs
        twist = self.truth.get(settled=True).twist.twist
        self.assertEqual((twist.linear.x, twist.angular.z), (0.0, 0.0))


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_client", ClientTest)
