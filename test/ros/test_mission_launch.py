#!/usr/bin/python3
"""`roslaunch assignment1 mission.launch` as the README gives it, with and without the law."""
import os
import subprocess
import sys
import unittest

import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import check_mission_json, json_line  # noqa: E402


# The pace, from the .test file's args (rtf:=0: lockstep, as fast as the machine allows).
RTF = ([a for a in sys.argv[1:] if a.startswith("rtf:=")] or ["rtf:=10"])[-1]


def mission(*args):
    return subprocess.run(["roslaunch", "assignment1", "mission.launch", RTF, "json:=true",
                           "result_frame:=map"] + list(args), capture_output=True, text=True, timeout=300)


class MissionLaunchTest(unittest.TestCase):
    def test_with_the_control_law(self):
        proc = mission("x:=11", "y:=0", "yaw:=-45")
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        check_mission_json(self, json_line(proc.stdout), law=True)

    def test_with_move_base_only(self):
        proc = mission("x:=12", "y:=-2", "yaw:=0", "control_law:=false")
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        check_mission_json(self, json_line(proc.stdout), law=False, count=2)  # two in view from there


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_mission_launch", MissionLaunchTest)
