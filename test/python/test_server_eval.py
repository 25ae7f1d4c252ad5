"""assignment1.server_eval on plain data: the missions' order and the refused options (no ROS
needed; a mission's rows: test_server_eval_scoring.py, whole missions: test/ros/server_eval.test)."""
import unittest

from assignment1 import server_eval


class ServerEvalTest(unittest.TestCase):
    def test_missions_in_row_order(self):
        self.assertEqual(server_eval.mission_tasks(["a", "b"], 5, 2, 2),
                         [("a", 5, 0), ("a", 5, 1), ("a", 6, 0), ("a", 6, 1),
                          ("b", 5, 0), ("b", 5, 1), ("b", 6, 0), ("b", 6, 1)])

    def test_refused_options(self):
        with self.assertRaises(ValueError):
            server_eval.run_mission("true", 1, 0, 0.0)
        with self.assertRaises(ValueError):
            server_eval.run_mission("true", 1, 0, 5.0, {"time_limt": 3})


if __name__ == "__main__":
    unittest.main()
