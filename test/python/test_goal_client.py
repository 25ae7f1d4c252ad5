"""assignment1.goal_client on plain data: a stand-in for actionlib's ActionClient calls back
before its send_goal returns, as a server that answers at once does, and nothing is lost."""
import unittest
from unittest import mock

from actionlib import CommState
from actionlib_msgs.msg import GoalStatus

from assignment1.goal_client import GoalClient
from assignment1.msg import InfoAction, InfoFeedback, InfoGoal, InfoResult


class Sent:
    """What actionlib's goal state machine knows of one goal."""

    def __init__(self, goal):
        self.goal, self.comm, self.status, self.result, self.cancelled = goal, CommState.WAITING_FOR_GOAL_ACK, \
            GoalStatus.PENDING, None, False


class Handle:
    """A ClientGoalHandle: a new one for each callback, equal for the same goal."""

    def __init__(self, sent):
        self.sent = sent

    def __eq__(self, other):
        return isinstance(other, Handle) and other.sent is self.sent

    def get_comm_state(self):
        return self.sent.comm

    def get_goal_status(self):
        return self.sent.status

    def get_goal_status_text(self):
        return "text of %s" % self.sent.goal.pose_B_x

    def get_result(self):
        return self.sent.result

    def cancel(self):
        self.sent.cancelled = True


class ActionClient:
    """Calls back during send_goal: the goal taken, its first feedback, and what `script` says."""

    def __init__(self, ns, spec):
        self.script, self.sent = [], []

    def send_goal(self, goal, transition_cb, feedback_cb):
        sent = Sent(goal)
        self.sent.append((sent, transition_cb, feedback_cb))
        sent.comm, sent.status = CommState.ACTIVE, GoalStatus.ACTIVE
        transition_cb(Handle(sent))
        feedback_cb(Handle(sent), InfoFeedback(status="first line"))
        for step in self.script:
            step(sent, transition_cb, feedback_cb)
        return Handle(sent)


def finish(status, result):
    def step(sent, transition_cb, feedback_cb):
        sent.comm, sent.status, sent.result = CommState.DONE, status, result
        transition_cb(Handle(sent))
    return step


class GoalClientTest(unittest.TestCase):
    def setUp(self):
        patch = mock.patch("assignment1.goal_client.actionlib.ActionClient", ActionClient)
        patch.start()
        self.addCleanup(patch.stop)
        self.client = GoalClient("info", InfoAction)
        self.events = []

    def send(self, x):
        self.client.send_goal(InfoGoal(pose_B_x=x), done_cb=lambda s, r: self.events.append(("done", s, r)),
                              active_cb=lambda: self.events.append(("active",)),
                              feedback_cb=lambda f: self.events.append(("feedback", f.status)))

    def test_what_comes_before_send_goal_returns_is_the_goals(self):
        self.assertEqual(self.client.get_state(), GoalStatus.LOST, "no goal yet")
        self.send(1.0)
        self.assertEqual(self.events, [("active",), ("feedback", "first line")])
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE)

    def test_a_goal_done_during_send_goal_calls_done_once(self):
        result = InfoResult(obstacles_positions_x=[1.0], obstacles_positions_y=[2.0])
        self.client.action_client.script = [finish(GoalStatus.SUCCEEDED, result), finish(GoalStatus.SUCCEEDED, result)]
        with mock.patch("assignment1.goal_client.rospy.logerr") as logerr:
            self.send(2.0)
        self.assertEqual(self.events, [("active",), ("feedback", "first line"), ("done", GoalStatus.SUCCEEDED, result)])
        self.assertEqual(logerr.call_count, 1, "DONE twice is logged, as SimpleActionClient does")
        self.assertEqual((self.client.get_state(), self.client.get_result()), (GoalStatus.SUCCEEDED, result))
        self.assertEqual(self.client.get_goal_status_text(), "text of 2.0")

    def test_an_earlier_goals_callbacks_are_ignored(self):
        self.send(1.0)
        old, old_transition, old_feedback = self.client.action_client.sent[0]
        self.send(2.0)
        del self.events[:]
        old_feedback(Handle(old), InfoFeedback(status="old"))
        finish(GoalStatus.PREEMPTED, None)(old, old_transition, old_feedback)
        self.assertEqual(self.events, [])
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE, "the new goal's")
        self.client.cancel_goal()
        self.assertTrue(self.client.action_client.sent[1][0].cancelled)
        self.assertFalse(old.cancelled)

    def test_preempting_and_recalling_read_as_simple_action_clients(self):
        self.send(1.0)
        sent = self.client.action_client.sent[0][0]
        sent.status = GoalStatus.PREEMPTING
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE)
        sent.status = GoalStatus.RECALLING
        self.assertEqual(self.client.get_state(), GoalStatus.PENDING)

    def test_the_actions_topics(self):
        self.assertEqual(self.client.topic("feedback"), "/info/feedback")


if __name__ == "__main__":
    unittest.main()
