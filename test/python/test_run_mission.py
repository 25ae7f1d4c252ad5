"""run_mission's ending on plain events: the client's end ends the run, or with RViz the
viewer's end after the result, with the client's exit code."""
import io
import unittest

from assignment1.run_mission import Listener, wants_rviz


class ListenerTest(unittest.TestCase):
    def test_the_client_ends_the_run_with_its_code(self):
        for code, expected in ((0, 0), (1, 1), (3, 3), (-15, 1), (None, 1)):
            listener = Listener(io.StringIO())
            listener.process_died("client-1", code)
            self.assertTrue(listener.done.is_set())
            self.assertEqual(listener.code, expected)

    def test_another_node_failing_first_ends_the_run_with_1(self):
        err = io.StringIO()
        listener = Listener(err)
        listener.process_died("simulator-2", 0)  # a clean exit is not a failure
        self.assertFalse(listener.done.is_set())
        listener.process_died("simulator-2", 134)
        self.assertTrue(listener.done.is_set())
        self.assertEqual(listener.code, 1)
        self.assertIn("simulator died (exit code 134", err.getvalue())

    def test_with_rviz_the_nodes_stay_up_after_the_result_until_rviz_is_closed(self):
        err = io.StringIO()
        listener = Listener(err, viewer=True)
        listener.process_died("client-1", 0)
        self.assertFalse(listener.done.is_set())
        self.assertIn("RViz stays up with the result", err.getvalue())
        listener.process_died("client-1", 0)  # seen again through the monitor's list of the dead
        self.assertEqual(err.getvalue().count("RViz stays up"), 1)
        listener.process_died("rviz-3", 0)
        self.assertTrue(listener.done.is_set())
        self.assertEqual(listener.code, 0)

    def test_with_rviz_a_failing_node_after_the_result_keeps_the_clients_code(self):
        listener = Listener(io.StringIO(), viewer=True)
        listener.process_died("client-1", 1)
        listener.process_died("sim_stack-2", 139)
        self.assertTrue(listener.done.is_set())
        self.assertEqual(listener.code, 1)
        listener = Listener(io.StringIO(), viewer=True)
        listener.process_died("client-1", 0)
        listener.process_died("sim_stack-2", 139)
        self.assertEqual(listener.code, 0)

    def test_rviz_closed_before_the_result_is_an_interruption_and_failing_is_a_failure(self):
        listener = Listener(io.StringIO(), viewer=True)
        listener.process_died("rviz-3", 0)
        self.assertEqual((listener.done.is_set(), listener.code), (True, 130))
        err = io.StringIO()
        listener = Listener(err, viewer=True)
        listener.process_died("rviz-3", 1)  # no display, say
        self.assertEqual((listener.done.is_set(), listener.code), (True, 1))
        self.assertIn("rviz died", err.getvalue())

    def test_rviz_argument(self):
        self.assertTrue(wants_rviz(["x:=11", "rviz:=true"]))
        self.assertTrue(wants_rviz(["rviz:=True"]))
        self.assertTrue(wants_rviz(["rviz:=1"]))
        self.assertFalse(wants_rviz(["rviz:=false"]))
        self.assertFalse(wants_rviz(["rviz:=true", "rviz:=false"]))  # the last one counts, as roslaunch's
        self.assertFalse(wants_rviz(["x:=11"]))


if __name__ == "__main__":
    unittest.main()
