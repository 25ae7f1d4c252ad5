"""What the tests share: the report's feedback, the world's tables, and yaw <-> quaternion
through KDL (python3-pykdl, what tf2_geometry_msgs and tf2_kdl convert with)."""
import json
import math
import os

import PyKDL
import rospkg
import yaml
from geometry_msgs.msg import Quaternion

FIXED = ["The robot started moving using the motion control law",
         "The robot has reached the end of the corridor",
         "The robot started moving using move_base",
         "The robot has arrived at the goal location and it stopped",
         "The robot is starting the detection of the obstacles",
         "The robot has finished the detection of the obstacles"]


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
    fixed = [f for f in out["feedback"] if not f.startswith("Distance to Pose_B")]
    test.assertEqual(fixed, FIXED if law else FIXED[2:])
    test.assertEqual(len(out["obstacles"]), count)
    for o in out["obstacles"]:
        error = min(math.hypot(o["x"] - x, o["y"] - y) for x, y in world_tables())
        test.assertLess(error, 0.05, o)
