#!/usr/bin/python3
"""`roslaunch assignment1 mission.launch` as the README gives it, with and without the law; and
`rosrun assignment1 run_mission` (what tools/demo runs): the same mission, quietly."""
import math
import os
import re
import subprocess
import sys
import unittest

import rostest

from assignment1.feedback import FIXED, is_progress
from assignment1.scoring import score_tables

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import assert_tables_in_place, check_mission_json, json_line, world_tables  # noqa: E402


# The pace, from the .test file's args (rtf:=0: lockstep, as fast as the machine allows).
RTF = ([a for a in sys.argv[1:] if a.startswith("rtf:=")] or ["rtf:=10"])[-1]


def mission(*args):
    return subprocess.run(["roslaunch", "assignment1", "mission.launch", RTF, "json:=true",
                           "result_frame:=map"] + list(args), capture_output=True, text=True, timeout=300)


def quiet(*args):
    return subprocess.run(["rosrun", "assignment1", "run_mission", RTF] + list(args), capture_output=True,
                          text=True, timeout=300)


def tables(lines, frame):
    """The rows of the client's table headed 'N tables (frame FRAME...)'."""
    head = [i for i, l in enumerate(lines) if re.match(r"\d+ tables \(frame %s[,)]" % frame, l)]
    assert len(head) == 1, lines
    rows = []
    for l in lines[head[0] + 2:]:
        cols = l.split()
        if len(cols) != 3:
            break
        rows.append((float(cols[1]), float(cols[2])))
    return rows


class MissionLaunchTest(unittest.TestCase):
    def test_with_the_control_law(self):
        proc = mission("x:=11", "y:=0", "yaw:=-45")
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        check_mission_json(self, json_line(proc.stdout), law=True)
        # The launch ended with the client, which stopped it as Ctrl-C would: no red banner.
        self.assertNotIn("REQUIRED", proc.stdout + proc.stderr)
        self.assertIn("shutting down processing monitor", proc.stdout + proc.stderr)

    def test_with_move_base_only(self):
        proc = mission("x:=12", "y:=-2", "yaw:=0", "control_law:=false")
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        check_mission_json(self, json_line(proc.stdout), law=False, count=2)  # two in view from there

    def test_the_seeds_detector_in_the_laser_frame(self):
        # The seed's server as its code runs it: the middle third of the beams, centroids in
        # its "robot frame", the laser's.
        proc = mission("detector_mode:=seed_code", "result_frame:=base_laser_link")
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        out = json_line(proc.stdout)
        self.assertEqual((out["state"], out["frame"]), ("SUCCEEDED", "base_laser_link"), out["text"])
        self.assertGreaterEqual(len(out["obstacles"]), 3)
        # Where the world's tables are seen from the laser at Pose_B (11, 0, -45 deg), give or
        # take where the robot stopped (0.1 m, a few degrees) and the centroid's bias (the
        # visible arc's, 0.1-0.2 m towards the laser). The seed's rule also keeps the cluster of
        # the smallest variance, table or not: at least two of the tables in view, in this frame.
        yaw = math.radians(-45.0)
        lx, ly = 11.0 + 0.202 * math.cos(yaw), 0.202 * math.sin(yaw)
        seen = [((x - lx) * math.cos(yaw) + (y - ly) * math.sin(yaw),
                 -(x - lx) * math.sin(yaw) + (y - ly) * math.cos(yaw)) for x, y in world_tables()]
        near = score_tables([(o["x"], o["y"]) for o in out["obstacles"]], seen, 0.35)
        self.assertGreaterEqual(near.found, 2, (out["obstacles"], seen))

    def test_run_mission_prints_the_mission_and_nothing_else(self):
        proc = quiet()  # mission.launch's defaults: Pose_B (11, 0, -45 deg), tables in base_link
        self.assertEqual(proc.returncode, 0, proc.stdout[-2000:] + proc.stderr[-2000:])
        out = proc.stdout + proc.stderr
        for noise in ("SUMMARY", "PARAMETERS", "REQUIRED", "has died", "roslaunch", "process[", "\x1b"):
            self.assertNotIn(noise, out)
        self.assertEqual(proc.stderr, "")
        lines = proc.stdout.splitlines()
        self.assertTrue(lines[0].startswith("Pose_B (11.000, 0.000, -45.0 deg"), lines[0])
        stamped = [l.split("] ", 1)[1] for l in lines if re.match(r"\[ *[0-9.]+ s\] ", l)]
        self.assertEqual([l for l in stamped if not is_progress(l)], FIXED)
        # In lockstep the corridor's lines are the same on every run: 0.5 m every 5 s (0.1 m/s)
        corridor = [l for l in stamped if l.startswith("In the corridor: ")]
        self.assertEqual(corridor, ["In the corridor: %.1f m driven in %d s (commanded speed x time)" % (0.5 * k, 5 * k)
                                    for k in range(1, len(corridor) + 1)])
        self.assertGreaterEqual(len(corridor), 11)
        distance = [l for l in stamped if l.startswith("Distance to Pose_B: ")]
        self.assertGreater(len(distance), 10)
        self.assertTrue(all(l.endswith(" m along move_base's plan") for l in distance), distance)
        self.assertTrue(all(a != b for a, b in zip(distance, distance[1:])), "no line repeated")
        # the tables in base_link, as asked, and in map, where they can be checked
        self.assertEqual(len(tables(lines, "base_link")), 4)
        assert_tables_in_place(self, tables(lines, "map"))
        self.assertRegex(lines[-1], r"^Mission SUCCEEDED \(Found 4 tables \(base_link frame\)\): [0-9.]+ s of sim time, "
                                    r"[0-9.]+ s of wall time, collisions: 0, picture: \S+\.png$")

    def test_run_mission_fails_with_the_reason_and_exit_1(self):
        proc = quiet("x:=9.69", "y:=-1.5", "yaw:=0", "control_law:=false")  # Pose_B inside a wall
        self.assertEqual(proc.returncode, 1, proc.stdout[-2000:] + proc.stderr[-2000:])
        self.assertIn("client: ABORTED: move_base did not reach Pose_B (ABORTED): The goal (9.69, -1.50) is in an "
                      "occupied cell", proc.stderr)
        self.assertNotIn("REQUIRED", proc.stderr)
        self.assertRegex(proc.stdout.splitlines()[-1], r"^Mission ABORTED \(.*occupied cell\): .* picture: none$")

    def test_a_client_that_refuses_its_goal_ends_the_launch(self):
        # The client exits 2 at once (argparse); the launch must end with it, not run on.
        proc = mission("yaw:=north")
        self.assertIn("YAW must be a number, got 'north'", proc.stdout + proc.stderr)
        self.assertIn("shutting down processing monitor", proc.stdout + proc.stderr)

    def test_run_mission_refuses_a_bad_argument(self):
        proc = quiet("x=11")
        self.assertEqual(proc.returncode, 2)
        self.assertIn("expected NAME:=VALUE", proc.stderr)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_mission_launch", MissionLaunchTest)
