#!/usr/bin/python3
"""A participant of the simulator's lockstep, written as a user's node would be
(doc/lockstep.md, "The protocol"): it asks for turns, gets them at exactly those instants with sim
time held, and one that stops answering is dropped with a warning while the others go on."""
import os
import threading
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock, Log

from assignment1.bus import sender_of
from assignment1.msg import LockstepReport, LockstepTick


def rounded(times):
    return [round(t, 6) for t in times]


class Participant:
    """Joins under `name` (a name it makes up, as a node would use its own)."""

    def __init__(self, name):
        self.name, self.ticks, self.hello, self.cv = name, [], None, threading.Condition()
        self.pub = rospy.Publisher("/lockstep/report", LockstepReport, queue_size=10, latch=True)
        rospy.Subscriber("/lockstep/tick" + name, LockstepTick, self.on_tick, queue_size=100)

    def on_tick(self, tick):
        if tick.node != self.name:
            return
        if tick.stamp.is_zero():  # no turn: the simulator's hello, with its name and data topics
            self.hello = (sender_of(tick), list(tick.topics))
        else:
            with self.cv:
                self.ticks.append(tick.stamp.to_sec())
                self.cv.notify_all()

    def report(self, done, next_turn):
        self.pub.publish(LockstepReport(node=self.name, incarnation=str(os.getpid()),
                                        done=rospy.Time(done), next=rospy.Time(next_turn)))

    def wait_tick(self, count, seconds=10.0):
        with self.cv:
            self.cv.wait_for(lambda: len(self.ticks) >= count, seconds)
            return list(self.ticks)


class LockstepProtocolTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_lockstep_protocol")
        self.clock, self.warnings = 0.0, []
        rospy.Subscriber("/clock", Clock, lambda m: setattr(self, "clock", m.clock.to_sec()))
        rospy.Subscriber("/rosout", Log, lambda m: self.warnings.append(m.msg) if m.level >= Log.WARN else None)
        deadline = time.time() + 20
        while self.clock == 0.0 and time.time() < deadline:
            time.sleep(0.05)

    def test_turns_hold_time_and_a_silent_participant_is_dropped(self):
        start = self.clock
        self.assertLess(start, 0.05, "with no participant sim time stands after the first step")
        a, b = Participant("/user_node_a"), Participant("/user_node_b")
        time.sleep(0.5)  # connections
        a.report(0.0, 0.5)  # a first: b's report alone would let time run past 0.5
        time.sleep(0.2)
        b.report(0.0, 3.0)
        self.assertEqual(rounded(a.wait_tick(1)), [0.5])
        self.assertIsNotNone(a.hello, "the hello comes before the first turn")
        self.assertEqual(a.hello[0], "/simulator")
        self.assertIn("/scan", a.hello[1])
        time.sleep(0.5)
        self.assertAlmostEqual(self.clock, 0.5, 6, "sim time waits for the turn")
        a.report(0.5, 1.0)
        self.assertEqual(rounded(a.wait_tick(2)), [0.5, 1.0])
        # a now keeps silent: after the guard (1 s here) it is dropped, and b gets its turn at 3.0
        self.assertEqual(rounded(b.wait_tick(1)), [3.0])
        # The warning travels on /rosout, whose connection a loaded machine may make late.
        deadline = time.time() + 10
        while not any("dropped /user_node_a" in w for w in self.warnings) and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(any("dropped /user_node_a" in w for w in self.warnings), self.warnings)
        b.report(3.0, 0.0)  # done and idle: time stands still again
        time.sleep(0.5)
        self.assertAlmostEqual(self.clock, 3.0, 6)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "test_lockstep_protocol", LockstepProtocolTest)
