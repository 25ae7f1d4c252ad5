#!/usr/bin/python3
"""config/*.yaml says what every parameter's default is; the code must agree."""
import os
import time
import unittest

import rospkg
import rospy
import rostest
import yaml

NODES = {"simulator": "simulator", "move_base": "move_base_lite", "server": "server",
         "scan_self_filter": "scan_self_filter"}


class DefaultsTest(unittest.TestCase):
    def test_code_defaults_match_the_config_files(self):
        rospy.init_node("test_defaults")
        config = os.path.join(rospkg.RosPack().get_path("assignment1"), "config")
        for node, name in NODES.items():
            with open(os.path.join(config, name + ".yaml")) as f:
                documented = yaml.safe_load(f)
            # A node writes its parameters one by one as it reads them, in no set order: wait
            # for all of them (a slow machine's start takes a while).
            deadline = time.time() + 30
            running = {}
            while time.time() < deadline:
                running = rospy.get_param("/" + node, {})
                if set(documented) <= set(running):
                    break
                time.sleep(0.2)
            for key, value in documented.items():
                self.assertIn(key, running, "%s: %s is documented but not read" % (name, key))
                if isinstance(value, float) or isinstance(running[key], float):
                    self.assertAlmostEqual(float(running[key]), float(value), places=9,
                                           msg="%s: %s is %r in the code, %r in the config" % (
                                               name, key, running[key], value))
                else:
                    self.assertEqual(running[key], value, "%s: %s" % (name, key))
            undocumented = set(running) - set(documented) - {"start_x", "start_y", "start_yaw", "plot_path"}
            self.assertEqual(undocumented, set(), "%s reads parameters config/%s.yaml does not document" % (name, name))


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_defaults", DefaultsTest)
