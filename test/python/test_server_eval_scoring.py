"""assignment1.server_eval_scoring on plain data: a mission's rows from its outcome (the tables
scored one to one, the feedback check), and the files written from them in any order, with and
without matplotlib (no ROS needed)."""
import csv
import io
import contextlib
import os
import shutil
import sys
import tempfile
import unittest
import unittest.mock

from assignment1 import evaluation, server_eval, server_eval_scoring
from assignment1.feedback import FIXED

WORLD = {"mission": {"pose_b": [8.0, 0.0, 0.0]},
         "cylinders": [{"center": [10.0, 0.0], "radius": 0.2}, {"center": [10.0, 2.0], "radius": 0.3},
                       {"center": [12.0, 5.0], "radius": 0.25}]}
TRUTH_RUN = {"seed": "7", "start": "0", "start_x": "0.000", "start_y": "0.000", "start_yaw_deg": "0.0",
             "corridor_width": "1.2", "corridor_length": "5.0", "bends_deg": "7.4", "tables": "3", "tables_in_view": "2"}
TRUTH_TABLES = [{"seed": "7", "start": "0", "table": str(j), "radius": str(c["radius"]), "in_view": v,
                 "range_from_pose_b": "2.0", "wall_gap": "0.5", "table_gap": "1.0"}
                for j, (c, v) in enumerate(zip(WORLD["cylinders"], ("1", "1", "0")))]
OPTS = dict(server_eval.DEFAULTS)


def outcome(**more):
    o = {"state": "SUCCEEDED", "reason": "", "text": "Found", "obstacles": [], "feedback": [], "sim_s": 100.0,
         "wall_s": 20.0, "collisions": 0, "frame": "base_link", "mission_wall_s": 25.0}
    o.update(more)
    return o


def rows(o, seed="7"):
    return server_eval_scoring.mission_rows("cmd", "host", int(seed), 0, 5.0, OPTS, WORLD,
                                            dict(TRUTH_RUN, seed=seed), [dict(t, seed=seed) for t in TRUTH_TABLES], o)


class MissionRowsTest(unittest.TestCase):
    def test_tables_scored_one_to_one_and_false_ones_listed(self):
        # Two reports near table 0 (one false: one to one), one on the uncounted table 2, one far off.
        r = rows(outcome(obstacles=[[10.01, 0.0], [10.05, 0.0], [12.0, 5.0], [3.0, 3.0]]))
        run = r["run"]
        self.assertEqual((run["found"], run["missed"], run["false"], run["found_out_of_view"], run["max_error"]),
                         (1, 1, 2, 1, "0.0100"))
        self.assertEqual([(t["table"], t["found"]) for t in r["tables"]],
                         [("0", 1), ("1", 0), ("2", 1), (-1, 0), (-1, 0)])
        self.assertEqual((run["achieved_rtf"], run["rtf"], run["host"], run["server"]), ("5.00", "5", "host", "cmd"))

    def test_feedback_in_order_with_progress_lines_ignored(self):
        fb = [(0.0, FIXED[0]), (5.0, "In the corridor: 1.0 m"), (20.0, FIXED[1])] + \
             [(30.0 + i, line) for i, line in enumerate(FIXED[2:])]
        run = rows(outcome(feedback=fb))["run"]
        self.assertEqual((run["feedback_ok"], run["corridor_done"], run["corridor_s"]), (1, 1, "20.0"))
        swapped = fb[:]
        swapped[3], swapped[4] = swapped[4], swapped[3]
        self.assertEqual(rows(outcome(feedback=swapped))["run"]["feedback_ok"], 0)
        self.assertEqual(rows(outcome(feedback=fb[:-1]))["run"]["feedback_ok"], 0, "a line missing")

    def test_files_from_results_in_any_order(self):
        out = tempfile.mkdtemp()
        try:
            results = [rows(outcome(obstacles=[[10.0, 0.0], [10.0, 2.0]]), seed="8"),
                       dict(rows(outcome(state="EXITED", reason="the server exited with code 1 before the result")),
                            server="false"),
                       rows(outcome(obstacles=[[10.0, 0.0]]), seed="7")]
            results[1]["run"]["server"] = "false"
            lines, pictures = evaluation.write_server_results(out, ["cmd", "false"], results, 5.0)
            self.assertEqual(pictures, [os.path.join(out, s, "evaluation.png") for s in ("server1", "server2")])
            self.assertTrue(all(os.path.getsize(p) > 0 for p in pictures))
            with open(os.path.join(out, "server1", "runs.csv"), newline="") as f:
                runs = list(csv.DictReader(f))
            self.assertEqual([r["seed"] for r in runs], ["7", "8"])
            text = "\n".join(lines)
            self.assertIn("server2 (false) at rtf 5: 1 runs, success 0.0 %", text)
            self.assertIn("1 x the server exited with code N before the result", text)
            self.assertIn("side by side:", text)
            self.assertIn("recall 0.750", text)  # 3 of the 4 tables in view over the two runs
        finally:
            shutil.rmtree(out)

    def test_no_plot_claimed_without_matplotlib(self):
        out = tempfile.mkdtemp()
        try:
            stderr = io.StringIO()
            with unittest.mock.patch.dict(sys.modules, {"matplotlib": None}), contextlib.redirect_stderr(stderr):
                lines, pictures = evaluation.write_server_results(out, ["cmd"], [rows(outcome())], 5.0)
            self.assertEqual(pictures, [])
            self.assertFalse(os.path.exists(os.path.join(out, "server1", "evaluation.png")))
            self.assertIn("no plot: python3-matplotlib is not installed", stderr.getvalue())
            self.assertTrue(lines)
        finally:
            shutil.rmtree(out)


if __name__ == "__main__":
    unittest.main()
