#!/usr/bin/python3
"""`roslaunch assignment1 simulation.launch nav:=real` without the navigation stack, as a user runs it."""
import subprocess
import unittest

import rospkg
import rostest


def roslaunch(*args):
    return subprocess.run(["roslaunch", "assignment1", "simulation.launch"] + list(args),
                          capture_output=True, text=True, timeout=30)


def installed(pkg):
    try:
        rospkg.RosPack().get_path(pkg)
        return True
    except rospkg.ResourceNotFound:
        return False


class NavRealTest(unittest.TestCase):
    def check_stops(self, proc, needle):
        out = proc.stdout + proc.stderr
        self.assertNotEqual(proc.returncode, 0, out[-2000:])
        lines = [l for l in proc.stderr.splitlines() if needle in l]
        self.assertEqual(len(lines), 1, out[-2000:])
        # Nothing started: no node, no "cannot launch node" (several lines naming ROS paths).
        self.assertNotIn("process[", out)
        self.assertNotIn("cannot launch node", out)
        return lines[0]

    @unittest.skipIf(installed("move_base"), "move_base is installed here")
    def test_without_move_base_one_line_and_a_non_zero_exit(self):
        line = self.check_stops(roslaunch("nav:=real"), "not installed")
        self.assertTrue(line.startswith("nav:=real: move_base is not installed; "), line)
        self.assertIn("build navigation 1.17 from source", line)
        self.assertIn("README", line)
        self.assertIn("nav:=lite", line)

    def test_an_unknown_nav_one_line_and_a_non_zero_exit(self):
        self.check_stops(roslaunch("nav:=fast"), "nav must be lite or real, got 'fast'")


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_nav_real", NavRealTest)
