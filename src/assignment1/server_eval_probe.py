"""A server mission's goal side, in a process of its own on the mission's master (rospy holds one
node per process): `python3 -m assignment1.server_eval_probe ARGS_JSON`, started by
assignment1.server_eval."""
import json
import os
import sys
import threading
import time

DEFAULT_FRAME = "base_link"  # a server that names no frame: the robot's, as the assignment and this server


def _probe(args):
    """Waits for the action server, sends the seed's goal, and prints one JSON line per event:
    server_ready, accepted, feedback; then the last: no_server, not_accepted, time_limit, lost or
    result (state, text, the tables in map, the collision count, sim and wall time)."""
    import rospy
    import tf2_ros
    from std_msgs.msg import UInt32

    from assignment1 import frames
    from assignment1.goal_client import STATE_NAMES, GoalClient
    from assignment1.msg import InfoAction, InfoActionResult, InfoGoal

    def emit(event, **data):
        sys.stdout.write(json.dumps(dict(data, event=event)) + "\n")
        sys.stdout.flush()

    rospy.init_node("evaluate_client", anonymous=True, disable_signals=True)
    collisions, results = [], []
    rospy.Subscriber("/simulator/collisions", UInt32, lambda m: collisions.append(m.data), queue_size=10)
    action = "/" + args["action"].strip("/")
    rospy.Subscriber(action + "/result", InfoActionResult, results.append, queue_size=10)
    tf = tf2_ros.Buffer(cache_time=rospy.Duration(60.0))
    tf2_ros.TransformListener(tf)
    client = GoalClient(action, InfoAction)
    t0 = time.time()

    def times():
        return {"collisions": collisions[-1] if collisions else None, "sim_s": rospy.get_time() - sim0,
                "wall_s": time.time() - wall0}

    sim0, wall0 = rospy.get_time(), t0
    if not client.wait_for_server(args["server_timeout"]):
        return emit("no_server", **times())
    client.wait_for_publishers(max(t0 + args["server_timeout"] - time.time(), 1.0))  # else a first line may go
    emit("server_ready")
    done, active = threading.Event(), threading.Event()

    def on_active():
        active.set()
        emit("accepted")

    sim0, wall0 = rospy.get_time(), time.time()
    client.send_goal(InfoGoal(pose_B_x=args["x"], pose_B_y=args["y"], pose_B_yaw=args["yaw_deg"],
                              motion_control_law=args["law"]),
                     done_cb=lambda state, result: done.set(), active_cb=on_active,
                     feedback_cb=lambda fb: emit("feedback", t=rospy.get_time() - sim0, text=fb.status))
    while not done.wait(0.1):
        if not active.is_set() and time.time() - wall0 > args["accept_timeout"]:
            client.cancel_goal()
            return emit("not_accepted", **times())
        if rospy.get_time() - sim0 > args["time_limit"]:
            client.cancel_goal()
            return emit("time_limit", **times())
        if not client.server_alive():
            return emit("lost", **times())
    end = times()
    result = client.get_result()
    frame = args["result_frame"]
    if frame == "auto":
        frame = rospy.get_param(action + "/result_frame", DEFAULT_FRAME)
    frame = frame.lstrip("/")
    points = list(zip(result.obstacles_positions_x, result.obstacles_positions_y)) if result else []
    out = dict(end, state=STATE_NAMES.get(client.get_state(), "UNKNOWN"), text=client.get_goal_status_text(), frame=frame)
    if frame != "map" and points:
        stamp = results[-1].header.stamp if results else rospy.Time.now()  # the result's time, as the server stamped it
        points, why = frames.to_frame(tf, "map", frame, stamp, points, seconds=3.0)
        if points is None:
            out["tf_error"] = "no transform from %s to map at the result's time: %s" % (frame, why)
            points = []
    time.sleep(0.2)  # a collision counted as it ended comes on its latched topic
    out["collisions"] = collisions[-1] if collisions else None
    emit("result", obstacles=[[round(x, 5), round(y, 5)] for x, y in points], **out)


if __name__ == "__main__" and len(sys.argv) == 2:
    code = 0
    try:
        _probe(json.loads(sys.argv[1]))
    except BaseException:
        import traceback
        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)  # at once: rospy's orderly shutdown talks to a master that may be going
