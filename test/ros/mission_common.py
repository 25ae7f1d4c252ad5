"""What the tests share beyond the package (assignment1.feedback, .goal_client, .scoring,
.bus): the world's tables and checks against them, lockstep's waits, and yaw <-> quaternion
through KDL (python3-pykdl, what tf2_geometry_msgs and tf2_kdl convert with)."""
import json
import os
import time

import PyKDL
import rospkg
import rospy
import yaml
from geometry_msgs.msg import Quaternion

from assignment1 import feedback
from assignment1.scoring import score_tables

TABLE_TOLERANCE = 0.05  # m: how far a reported table may be from the world's


def quaternion_of_yaw(yaw):
    """A geometry_msgs/Quaternion turning yaw radians about z."""
    return Quaternion(*PyKDL.Rotation.RPY(0.0, 0.0, yaw).GetQuaternion())


def yaw_of(q):
    """The yaw (radians, in [-pi, pi]) of a geometry_msgs/Quaternion."""
    return PyKDL.Rotation.Quaternion(q.x, q.y, q.z, q.w).GetRPY()[2]


def world_tables():
    path = os.path.join(rospkg.RosPack().get_path("assignment1"), "worlds", "robotics_library.yaml")
    with open(path) as f:
        return [tuple(c["center"]) for c in yaml.safe_load(f)["cylinders"]]


def json_line(text):
    """The client's one JSON object, from its stdout (or from roslaunch's)."""
    lines = [l for l in text.splitlines() if l.startswith("{")]
    assert len(lines) == 1, "expected one JSON line, got %r" % text[-2000:]
    return json.loads(lines[0])


def assert_tables_in_place(test, found, truth=None, tolerance=TABLE_TOLERANCE):
    """Each reported table (x, y) is a table of `truth` (default the world's), one to one and
    within `tolerance`, as eval::scoreTables counts."""
    truth = world_tables() if truth is None else truth
    score = score_tables(found, truth, tolerance)
    off = [p for p, wrong in zip(found, score.is_false) if wrong]
    test.assertEqual(off, [], "reported tables that are no table within %.3f m, one to one, of %s" % (tolerance, truth))


def check_mission_json(test, out, law, frame="map", count=4):
    """A successful mission: state, frame, feedback in the report's order, tables in place."""
    test.assertEqual(out["state"], "SUCCEEDED", out["text"])
    test.assertEqual(out["frame"], frame)
    fixed = [f for f in out["feedback"] if not feedback.is_progress(f)]
    test.assertEqual(fixed, feedback.expected(law))
    test.assertEqual(len(out["obstacles"]), count)
    assert_tables_in_place(test, [(o["x"], o["y"]) for o in out["obstacles"]])


# Lockstep (doc/lockstep.md): sim time stands still while no goal runs, so a test waits in
# wall time between goals and reads the robot's state from the last message that went out.

class Latest:
    """A topic's latest message, from a subscription made up front: in lockstep nothing is
    published while sim time stands still, so waiting for a new message would hang."""

    def __init__(self, topic, msg_type):
        self.msg, self.arrived = None, 0.0
        self.sub = rospy.Subscriber(topic, msg_type, self._on, queue_size=10)

    def _on(self, msg):
        self.msg, self.arrived = msg, time.time()

    def get(self, timeout=10.0, quiet=0.3, settled=False):
        """The first message stamped at or after this node's sim time now (what a fresh
        wait_for_message gives while sim time runs), or, when none comes for `quiet` s of wall
        time (sim time stands still), the last one that came. `settled`: the caller knows sim
        time stands still now (a goal has ended, in lockstep with lockstep_idle_rtf 0): only the last
        message will do (with sim time running idle, none would ever be the last: a timeout).
        This node's clock can lag behind the simulator's on a loaded machine, so a message
        stamped after it may still have later ones queued behind it."""
        hold = settled and lockstep()
        now, deadline = rospy.get_time(), time.time() + timeout
        while time.time() < deadline:
            m = self.msg
            if m is not None and ((not hold and m.header.stamp.to_sec() >= now) or time.time() - self.arrived > quiet):
                return m
            time.sleep(0.005)
        raise AssertionError("nothing on %s within %.0f s" % (self.sub.resolved_name, timeout))


def lockstep():
    """Whether the simulator runs in lockstep (sim time stands still while no goal runs)."""
    return rospy.get_param("/simulator/lockstep", False)


def settle(seconds=0.5):
    """A pause between goals: `seconds` of sim time when paced, of wall time in lockstep (where
    sim time stands still then, and a sim-time sleep would never end)."""
    if lockstep():
        time.sleep(seconds)
    else:
        rospy.sleep(seconds)


def cases(test_class, argv):
    """`test_class` limited by the .test file's args: `--only NAME ...` runs just those test
    methods, `--skip NAME ...` all but those (one test script, split between a lockstep and a
    paced .test file). The others are left out, not counted as skipped."""
    names = [a for a in argv[1:] if a.startswith("test_")]
    if not names or ("--only" not in argv and "--skip" not in argv):
        return test_class
    every = [n for n in dir(test_class) if n.startswith("test_")]
    unknown = set(names) - set(every)
    assert not unknown, "no such test in %s: %s" % (test_class.__name__, ", ".join(sorted(unknown)))
    keep = set(names) if "--only" in argv else set(every) - set(names)
    return type(test_class.__name__, (test_class,), {n: None for n in every if n not in keep})
