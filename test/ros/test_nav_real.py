#!/usr/bin/python3
"""`roslaunch assignment1 simulation.launch nav:=real` as a user runs it: without the navigation
stack, and with stand-in packages of it (what roslaunch would start, with which parameters)."""
import os
import subprocess
import tempfile
import unittest

import rospkg
import rostest
import yaml

STACK = ("move_base", "costmap_2d", "navfn", "dwa_local_planner", "rotate_recovery", "clear_costmap_recovery")
PACKAGE_XML = ('<package format="2"><name>%s</name><version>0.0.0</version><description>stand-in</description>'
               '<maintainer email="none@example.com">none</maintainer><license>BSD</license></package>\n')


def roslaunch(*args, env=None, option=None):
    cmd = ["roslaunch"] + ([option] if option else []) + ["assignment1", "simulation.launch"] + list(args)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=30, env=env)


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
        lines = [line for line in proc.stderr.splitlines() if needle in line]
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
        self.assertIn("doc/real_move_base.md", line)
        self.assertIn("nav:=lite", line)

    def test_an_unknown_nav_one_line_and_a_non_zero_exit(self):
        self.check_stops(roslaunch("nav:=fast"), "nav must be lite or real, got 'fast'")

    def stand_ins(self, directory, executable=True):
        for pkg in STACK:
            os.makedirs(os.path.join(directory, pkg))
            with open(os.path.join(directory, pkg, "package.xml"), "w") as f:
                f.write(PACKAGE_XML % pkg)
        if executable:
            path = os.path.join(directory, "move_base", "move_base")
            with open(path, "w") as f:
                f.write("#!/bin/sh\nexit 0\n")
            os.chmod(path, 0o755)
        env = dict(os.environ)
        env["ROS_PACKAGE_PATH"] = directory + os.pathsep + env.get("ROS_PACKAGE_PATH", "")
        env["ROS_HOME"] = directory  # rospack's cache of the crawl
        return env

    @unittest.skipIf(installed("move_base"), "move_base is installed here")
    def test_a_move_base_package_without_its_executable_is_not_installed(self):
        with tempfile.TemporaryDirectory() as d:
            line = self.check_stops(roslaunch("nav:=real", env=self.stand_ins(d, executable=False)),
                                    "not installed")
            self.assertTrue(line.startswith("nav:=real: the move_base executable is not installed; "), line)

    @unittest.skipIf(installed("move_base"), "move_base is installed here")
    def test_with_the_stack_installed_the_nodes_their_remap_and_the_four_settings(self):
        with tempfile.TemporaryDirectory() as d:
            env = self.stand_ins(d)
            nodes = roslaunch("nav:=real", env=env, option="--nodes")
            self.assertEqual(nodes.returncode, 0, nodes.stderr)
            self.assertEqual(nodes.stdout.split(), ["/simulator", "/scan_self_filter", "/move_base"])
            args = roslaunch("nav:=real", env=env, option="--args=move_base")
            self.assertEqual(args.returncode, 0, args.stderr)
            self.assertIn(os.path.join(d, "move_base", "move_base"), args.stdout)
            self.assertIn("scan:=scan_filtered", args.stdout.split())
            dump = roslaunch("nav:=real", env=env, option="--dump-params")
            self.assertEqual(dump.returncode, 0, dump.stderr)
            params = yaml.safe_load(dump.stdout)
        self.assertEqual(params["/real_move_base"], os.path.join(d, "move_base"))
        self.assertNotIn("/move_base/lockstep", params)  # move_base_lite's, not started
        self.assertAlmostEqual(params["/scan_self_filter/radius"], 0.32)
        # The global costmap has the laser layer as well as the map; both read the (remapped) scan.
        for costmap, layers in (("global_costmap", ["static_layer", "obstacle_layer", "inflation_layer"]),
                                ("local_costmap", ["obstacle_layer", "inflation_layer"])):
            ns = "/move_base/%s/" % costmap
            self.assertEqual([p["name"] for p in params[ns + "plugins"]], layers)
            self.assertEqual(params[ns + "obstacle_layer/observation_sources"], "scan")
            self.assertEqual(params[ns + "obstacle_layer/scan/topic"], "scan")
            self.assertAlmostEqual(params[ns + "robot_radius"], 0.27)
            self.assertAlmostEqual(params[ns + "inflation_layer/inflation_radius"], 0.55)
        # The recoveries clear the layer of that name.
        for recovery in ("conservative_reset", "aggressive_reset"):
            self.assertEqual(params["/move_base/%s/layer_names" % recovery], ["obstacle_layer"])
        self.assertAlmostEqual(params["/move_base/DWAPlannerROS/min_vel_theta"], 0.2)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_nav_real", NavRealTest)
