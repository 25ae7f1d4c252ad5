#!/usr/bin/python3
"""~map_file: the simulator publishes the map file's grid on /map, as map_server would, and a
malformed file stops it at start with one line naming the file and the problem."""
import os
import subprocess
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid

MAPS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "maps")


class MapFileTest(unittest.TestCase):
    def test_the_map_file_is_on_map(self):
        rospy.init_node("test_map_file")
        m = rospy.wait_for_message("/map", OccupancyGrid, timeout=20)  # latched
        self.assertEqual((m.info.width, m.info.height), (8, 4))
        self.assertAlmostEqual(m.info.resolution, 0.1, places=6)
        self.assertAlmostEqual(m.info.origin.position.x, -0.4, places=6)
        self.assertAlmostEqual(m.info.origin.position.y, -0.2, places=6)
        self.assertEqual(m.header.frame_id, "map")
        rows = [list(m.data[r * 8:(r + 1) * 8]) for r in range(4)]  # row 0 at the origin: the image's bottom
        self.assertEqual(rows[3], [100] * 8, "the image's top row, a wall, is the map's last")
        self.assertEqual(rows[2][2], -1, "mid grey is unknown")
        self.assertEqual(rows[0], [0] * 7 + [100])
        self.assertEqual(rows[1], [0] * 8)

    def test_a_malformed_map_file_stops_the_node_with_one_line(self):
        bad = os.path.join(MAPS, "bad_threshold.yaml")
        # A second simulator on the same master: it exits before it publishes anything.
        proc = subprocess.run(["rosrun", "assignment1", "simulator", "__name:=bad_map", "_map_file:=" + bad],
                              capture_output=True, text=True, timeout=30)
        self.assertEqual(proc.returncode, 1)
        fatal = [l for l in (proc.stdout + proc.stderr).splitlines() if "FATAL" in l]
        self.assertEqual(len(fatal), 1, proc.stdout + proc.stderr)
        self.assertIn("bad_threshold.yaml: free_thresh must not exceed occupied_thresh", fatal[0])


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_map_file", MapFileTest)
