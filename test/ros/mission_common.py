"""What the tests share: the report's feedback, the world's tables, and yaw <-> quaternion
through KDL (python3-pykdl, what tf2_geometry_msgs and tf2_kdl convert with)."""
import json
import math
import os
import threading
import time
import xmlrpc.client

import actionlib
import PyKDL
import rosgraph
import rospkg
import rospy
import yaml
from geometry_msgs.msg import Quaternion

FIXED = ["The robot started moving using the motion control law",
         "The robot has reached the end of the corridor",
         "The robot started moving using move_base",
         "The robot has arrived at the goal location and it stopped",
         "The robot is starting the detection of the obstacles",
         "The robot has finished the detection of the obstacles"]


def is_progress(line):
    """A progress line ("In the corridor: ...", "Distance to Pose_B: ..."), not one of the six."""
    return line.startswith("In the corridor: ") or line.startswith("Distance to Pose_B: ")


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


def check_mission_json(test, out, law, frame="map", count=4):
    """A successful mission: state, frame, feedback in the report's order, tables in place."""
    test.assertEqual(out["state"], "SUCCEEDED", out["text"])
    test.assertEqual(out["frame"], frame)
    fixed = [f for f in out["feedback"] if not is_progress(f)]
    test.assertEqual(fixed, FIXED if law else FIXED[2:])
    test.assertEqual(len(out["obstacles"]), count)
    for o in out["obstacles"]:
        error = min(math.hypot(o["x"] - x, o["y"] - y) for x, y in world_tables())
        test.assertLess(error, 0.05, o)


# Lockstep (README "Lockstep"): sim time stands still while no goal runs, so a test waits in
# wall time between goals and reads the robot's state from the last message that went out.

class Latest:
    """A topic's latest message, from a subscription made up front: in lockstep nothing is
    published while sim time stands still, so waiting for a new message would hang."""

    def __init__(self, topic, msg_type):
        self.msg, self.arrived = None, 0.0
        self.sub = rospy.Subscriber(topic, msg_type, self._on, queue_size=10)

    def _on(self, msg):
        self.msg, self.arrived = msg, time.time()

    def get(self, timeout=10.0, quiet=0.3):
        """The first message stamped at or after this node's sim time now (what a fresh
        wait_for_message gives while sim time runs), or, when none comes for `quiet` s of wall
        time (sim time stands still), the last one that came."""
        now, deadline = rospy.get_time(), time.time() + timeout
        while time.time() < deadline:
            m = self.msg
            if m is not None and (m.header.stamp.to_sec() >= now or time.time() - self.arrived > quiet):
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


class GoalClient(actionlib.SimpleActionClient):
    """A SimpleActionClient that does not lose a goal's first feedback (as scripts/client):
    rospy's learns its goal's handle only when send_goal returns, and drops what the server sent
    before that (the mission's first line goes out the moment the server takes the goal)."""

    def __init__(self, *args):
        super().__init__(*args)
        self._sending, self._earlier = False, []  # the earlier goals' handles: never adopted

    def wait_for_server(self, timeout=rospy.Duration(60)):
        """`timeout` in wall time (actionlib counts ROS time, which in lockstep stands still or
        races), and also until the server's feedback and result publishers list this node
        (getBusInfo): this node's side of the connections is up first, and feedback sent in
        between is lost."""
        deadline = time.time() + timeout.to_sec()
        ready = threading.Event()
        threading.Thread(target=lambda: super(GoalClient, self).wait_for_server() and ready.set(),
                         daemon=True).start()
        if not ready.wait(timeout.to_sec()):
            return False
        ac, me = self.action_client, rospy.get_name()
        topics = {ac.feedback_sub.resolved_name, ac.result_sub.resolved_name}
        server = ac.last_status_msg._connection_header["callerid"]
        node = xmlrpc.client.ServerProxy(rosgraph.Master(me).lookupNode(server))
        while time.time() < deadline:
            code, _, info = node.getBusInfo(me)
            if code == 1 and topics <= {i[4] for i in info if i[1] == me and i[2] == "o" and (len(i) < 6 or i[5])}:
                return True
            time.sleep(0.02)
        return False

    def send_goal(self, goal, done_cb=None, active_cb=None, feedback_cb=None):
        self._sending = True
        try:
            super().send_goal(goal, done_cb, active_cb, feedback_cb)
        finally:
            self._sending = False
        self._earlier.append(self.gh)

    def _adopt(self, gh):
        if self._sending and self.gh is None and gh not in self._earlier:
            self.gh = gh

    def _handle_transition(self, gh):
        self._adopt(gh)
        super()._handle_transition(gh)

    def _handle_feedback(self, gh, feedback):
        self._adopt(gh)
        super()._handle_feedback(gh, feedback)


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
