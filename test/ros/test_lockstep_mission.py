#!/usr/bin/python3
"""The mission in lockstep gives one answer: the client's JSON is the same byte for byte on every
run, at rtf 0 and at rtf 10, with the nodes in one process or each in its own; a paced run (no
lockstep) agrees with it on the state, the fixed feedback lines and the tables to 1 mm (its scans
are other draws of the noise: with 100 scans averaged, six paced runs were within 0.6 mm of the
lockstep one; with 20, up to 2.04 mm)."""
import os
import subprocess
import sys
import unittest

import rostest

from assignment1.feedback import FIXED, is_progress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mission_common import assert_tables_in_place, check_mission_json, json_line  # noqa: E402


def mission(*args):
    proc = subprocess.run(["roslaunch", "assignment1", "mission.launch", "json:=true", "result_frame:=map"] +
                          list(args), capture_output=True, text=True, timeout=200)
    lines = [l for l in proc.stdout.splitlines() if l.startswith("{")]
    return proc, (lines[0] if len(lines) == 1 else proc.stdout[-3000:] + proc.stderr[-3000:])


class LockstepMissionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.proc, cls.answer = mission("rtf:=0")

    def test_rtf_0_is_lockstep_and_succeeds(self):
        self.assertEqual(self.proc.returncode, 0, self.answer)
        check_mission_json(self, json_line(self.answer), law=True)

    def test_the_same_json_on_another_run(self):
        self.assertEqual(mission("rtf:=0")[1], self.answer)

    def test_the_same_json_with_each_node_in_a_process_of_its_own(self):
        # rtf:=0 hosts move_base_lite and the server in the simulator's process (one_process).
        self.assertEqual(mission("rtf:=0", "one_process:=false")[1], self.answer)

    def test_the_same_json_paced_at_rtf_10(self):
        self.assertEqual(mission("rtf:=10", "lockstep:=true")[1], self.answer)

    def test_a_paced_run_without_lockstep_agrees(self):
        proc, paced = mission("rtf:=10", "lockstep:=false")
        self.assertEqual(proc.returncode, 0, paced)
        paced, locked = json_line(paced), json_line(self.answer)
        self.assertEqual(paced["state"], locked["state"])
        self.assertEqual([f for f in paced["feedback"] if not is_progress(f)], FIXED)
        self.assertEqual(len(paced["obstacles"]), len(locked["obstacles"]))
        assert_tables_in_place(self, [(p["x"], p["y"]) for p in paced["obstacles"]],
                               [(q["x"], q["y"]) for q in locked["obstacles"]], 0.001)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_lockstep_mission", LockstepMissionTest)
