"""The mission client (scripts/client, `rosrun assignment1 client`): sends Pose_B to the
assignment1 mission server and prints every feedback line and the result: the positions of the
cylindrical tables it found."""
import json
import logging
import os
import signal
import sys
import threading
import time
import traceback

import rosgraph
import rospy
from actionlib_msgs.msg import GoalStatus
from std_msgs.msg import UInt32
from visualization_msgs.msg import MarkerArray

from assignment1.cli import parse_client_args
from assignment1 import frames
from assignment1.goal_client import STATE_NAMES, GoalClient
from assignment1.msg import InfoAction, InfoGoal

GLOBAL_FRAME = "map"  # Pose_B's frame, and the frame the tables are also printed in
# The simulator's collision counter (std_msgs/UInt32, latched); a real robot has none: "n/a".
COLLISIONS = "simulator/collisions"
HOW_TO_START = "start it with: roslaunch assignment1 mission.launch (or simulation.launch and server.launch)"


class Mission:
    def __init__(self, args):
        self.args = args
        self.feedback = []
        self.client = GoalClient(args.action, InfoAction)
        self.collisions = None  # the latest count from COLLISIONS, if any came
        self.collisions_at_goal = None
        self.started = None  # sim and wall time when the goal went out
        self.tf = None  # a tf buffer, to print base_link tables in map as well, if the server
        self.markers = []  # publishes no table markers in map (its ~tables), which come here
        self.markers_sub = None
        if not args.json:
            rospy.Subscriber(COLLISIONS, UInt32, self.on_collisions, queue_size=10)

    def on_collisions(self, msg):
        self.collisions = msg.data
        if self.started is not None and self.collisions_at_goal is None:
            self.collisions_at_goal = msg.data  # the latched count came after the goal went out

    def wait_for_publishers(self, seconds):
        """Until the server's node sends its feedback and result (and the table markers, if
        subscribed) to this client: the first feedback line goes out at once."""
        why = self.client.wait_for_publishers(seconds, [self.markers_sub.resolved_name] if self.markers_sub else [])
        if why is None:
            return
        # Not exit 3: our side of both connections is up, so what is unconfirmed is only the
        # server's bookkeeping (or a client library without getBusInfo); the mission itself
        # runs, and at worst its first feedback line is missed.
        sys.stderr.write("client: warning: could not confirm that %s sends its feedback to this client (%s); "
                         "the first feedback line may be missed\n" % (rospy.resolve_name(self.args.action), why))

    def say(self, line):
        if not self.args.json:
            print(line, flush=True)

    def on_feedback(self, msg):
        self.feedback.append(msg.status)
        self.say("[%8.2f s] %s" % (rospy.get_time(), msg.status))

    def run(self):
        a = self.args
        deadline = time.time() + a.timeout  # for the server and its connections to us, together
        if not self.client.wait_for_server(a.timeout):
            why = ""
            if rospy.get_param("/use_sim_time", False) and rospy.get_time() == 0.0:
                why = " (use_sim_time is set but nothing publishes /clock)"
            sys.stderr.write("client: no action server at %s after %g s%s; %s\n" %
                             (rospy.resolve_name(self.args.action), a.timeout, why, HOW_TO_START))
            return 3
        if not a.json and self.frame() != GLOBAL_FRAME:
            # The tables in map too: from the server's table markers, which it publishes in map
            # beside the result (latched: the last goal's come at once, and are dropped at the
            # goal); else through tf, which costs a listener all the way (every /tf message, in
            # Python).
            topic = rospy.get_param("/%s/tables_topic" % a.action, "")
            if topic:
                self.markers_sub = rospy.Subscriber(topic, MarkerArray, lambda m: self.markers.append(m),
                                                    queue_size=10)
            else:
                self.listen_to_tf()
        # At least 1 s: a server found just before the deadline still gets confirmed (it takes ms).
        self.wait_for_publishers(max(deadline - time.time(), 1.0))
        # Info.action as the seed's client and server use it: the yaw in degrees, the law a flag.
        goal = InfoGoal(pose_B_x=a.x, pose_B_y=a.y, pose_B_yaw=a.yaw_deg, motion_control_law=1 if a.control_law else 0)
        self.say("Pose_B (%.3f, %.3f, %.1f deg), %s" % (
            a.x, a.y, a.yaw_deg, "corridor control law, then move_base" if a.control_law else "move_base only"))
        cancelled = []

        def on_sigint(signum, frame):
            cancelled.append(True)

        signal.signal(signal.SIGINT, on_sigint)
        done = threading.Event()
        self.started = (rospy.get_time(), time.time())
        self.markers = []  # what came before the goal is an older goal's
        self.collisions_at_goal = self.collisions
        self.client.send_goal(goal, done_cb=lambda state, result: done.set(), feedback_cb=self.on_feedback)
        # Wait in wall time: a stalled simulation stops sim time, and Ctrl-C must still work.
        while not done.wait(0.1):
            if cancelled or rospy.is_shutdown():
                return self.cancel()
            if not self.client.server_alive():
                return self.lost()
        return self.report()

    def lost(self):
        self.client.cancel_goal()  # in case it is only the connection that went
        sys.stderr.write("client: the mission server went away before the goal ended; what the robot does now "
                         "is unknown\n")
        if self.args.json:
            print(json.dumps({"state": "LOST", "frame": self.frame(), "obstacles": [],
                              "feedback": self.feedback, "text": "the mission server went away"}), flush=True)
        else:
            print(self.summary("LOST", "the mission server went away", ""), flush=True)
        return 1

    def cancel(self):
        sys.stderr.write("client: cancelling the goal\n")
        self.client.cancel_goal()
        # The server stops the robot before it ends the goal: wait for that (in wall time,
        # since a cancelled simulation may no longer advance its clock).
        deadline = time.time() + 10.0
        while time.time() < deadline and self.client.get_state() not in (
                GoalStatus.PREEMPTED, GoalStatus.RECALLED, GoalStatus.ABORTED, GoalStatus.SUCCEEDED):
            time.sleep(0.05)
        code = self.client.get_state()
        state = STATE_NAMES.get(code, "UNKNOWN")
        if code in (GoalStatus.PREEMPTED, GoalStatus.ABORTED, GoalStatus.SUCCEEDED):
            # The server stops the robot before it ends a goal, however it ends.
            sys.stderr.write("client: goal %s, the robot has stopped\n" % state)
        elif code == GoalStatus.RECALLED:
            sys.stderr.write("client: goal RECALLED before it started\n")
        else:
            sys.stderr.write("client: goal %s: the server did not confirm the cancel, so the robot may still be "
                             "moving\n" % state)
        if self.args.json:
            print(json.dumps({"state": state, "frame": self.frame(), "obstacles": [],
                              "feedback": self.feedback, "text": self.client.get_goal_status_text()}), flush=True)
        else:
            print(self.summary(state, self.client.get_goal_status_text(), ""), flush=True)
        return 130

    @staticmethod
    def print_tables(obstacles, frame, how=""):
        print("\n%d tables (frame %s%s):" % (len(obstacles), frame, how))
        print("  %5s %9s %9s" % ("index", "x [m]", "y [m]"))
        for i, o in enumerate(obstacles, 1):
            print("  %5d %9.3f %9.3f" % (i, o["x"], o["y"]))

    def print_in_global_frame(self, obstacles, frame):
        """The same tables in map: from the server's markers of this goal (stamped with its
        scans, after the goal went out), or through tf's latest transform (the robot has stood
        still since it took the scans: the server ends the goal at standstill). Waited for in
        wall time, since sim time may stand still once no goal runs."""
        if self.tf is None:
            if self.print_from_markers(len(obstacles)):
                return
            self.listen_to_tf()  # no markers of this goal in map (the server's tf failed): tf's latest
        points, why = frames.to_frame(self.tf, GLOBAL_FRAME, frame, rospy.Time(0),
                                      [(o["x"], o["y"]) for o in obstacles])
        if points is None:
            print("\n(the tables in %s: no transform from %s: %s)" % (GLOBAL_FRAME, frame, why))
            return
        self.print_tables([{"x": x, "y": y} for x, y in points], GLOBAL_FRAME, ", through tf")

    def print_from_markers(self, count):
        deadline, tables = time.time() + 2.0, None
        while tables is None and time.time() < deadline:
            for msg in reversed(list(self.markers)):
                ours = [m for m in msg.markers if m.ns == "tables" and m.header.stamp.to_sec() > self.started[0]]
                if ours and all(m.header.frame_id == GLOBAL_FRAME for m in ours):
                    tables = [{"x": m.pose.position.x, "y": m.pose.position.y} for m in ours]
                    break
            else:
                time.sleep(0.02)
        if tables is None or len(tables) != count:
            return False
        self.print_tables(tables, GLOBAL_FRAME, ", from the server's markers")
        return True

    def listen_to_tf(self):
        import tf2_ros  # here: a tenth of a second to import, which most runs do without
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)

    def summary(self, state, text, image):
        """The closing line: state, the mission's sim and wall time, collisions, the picture."""
        sim0, wall0 = self.started
        if self.collisions is None:
            collisions = "n/a"  # no counter: a real robot, or no simulator
        else:
            collisions = str(self.collisions - (self.collisions_at_goal or 0))
        return "Mission %s%s: %.1f s of sim time, %.1f s of wall time, collisions: %s, picture: %s" % (
            state, " (%s)" % text if text else "", rospy.get_time() - sim0, time.time() - wall0, collisions,
            image or "none")

    def frame(self):
        return rospy.get_param("/%s/result_frame" % self.args.action, "unknown")

    def report(self):
        state_code = self.client.get_state()
        state = STATE_NAMES.get(state_code, "UNKNOWN")
        text = self.client.get_goal_status_text()
        result = self.client.get_result()
        frame = self.frame()
        obstacles = []
        if result is not None:
            obstacles = [{"x": round(float(x), 4), "y": round(float(y), 4)}
                         for x, y in zip(result.obstacles_positions_x, result.obstacles_positions_y)]
        if self.args.json:
            print(json.dumps({"state": state, "frame": frame, "obstacles": obstacles,
                              "feedback": self.feedback, "text": text}), flush=True)
        else:
            image = ""
            if state_code == GoalStatus.SUCCEEDED:
                self.print_tables(obstacles, frame)
                if frame != GLOBAL_FRAME:
                    self.print_in_global_frame(obstacles, frame)
                image = rospy.get_param("/%s/cluster_image" % self.args.action, "")
            print(self.summary(state, text, image), flush=True)
        if state_code != GoalStatus.SUCCEEDED:
            sys.stderr.write("client: %s: %s\n" % (state, text or "no reason given"))
            return 1
        return 0


def main():
    args = parse_client_args(rospy.myargv(argv=sys.argv)[1:])
    if not rosgraph.is_master_online():
        sys.stderr.write("client: no ROS master at %s; %s\n" % (rosgraph.get_master_uri(), HOW_TO_START))
        return 3
    rospy.init_node("client", anonymous=True, disable_signals=True)
    try:
        return Mission(args).run()
    finally:
        # Ending a launch that stops its master too, the client leaves at once: rospy's orderly
        # shutdown unregisters every topic with that master one call at a time.
        if not (ends_launch(sys.argv) and master_ends_with_our_launch()):
            rospy.signal_shutdown("client done")


def ends_launch(argv):
    """With --end-launch, whether the parent process is a roslaunch, which the client then ends."""
    if "--end-launch" not in rospy.myargv(argv=argv)[1:]:
        return False
    try:
        with open("/proc/%d/cmdline" % os.getppid(), "rb") as f:
            return b"roslaunch" in f.read()
    except OSError:
        return False


def master_ends_with_our_launch():
    """Whether the master was started by the roslaunch that started this client (our parent),
    which stops it right after us (as sim_stack checks it)."""
    try:
        pid = rosgraph.Master(rospy.get_name()).getPid()
        with open("/proc/%d/cmdline" % pid, "rb") as f:
            if b"rosmaster" not in f.read():
                return False
        with open("/proc/%d/stat" % pid) as f:
            return int(f.read().rsplit(")", 1)[1].split()[1]) == os.getppid()
    except Exception:  # no master, another host, no such process: unregister as usual
        return False


def end_launch():
    """Ctrl-C for the roslaunch that started this client (its parent process), and for nothing
    else: run by hand (rosrun execs it), the parent is the user's shell."""
    sys.stdout.flush()
    sys.stderr.flush()
    os.kill(os.getppid(), signal.SIGINT)


def run():
    """The command: main(), and out at once with its exit code, however it ends."""
    code = 1
    try:
        code = main()
    except SystemExit as e:  # a bad argument (argparse's exit 2)
        code = e.code
    except KeyboardInterrupt:  # Ctrl-C before the goal went out
        code = 130
    except Exception:  # a bug: its traceback, and the launch still ends below
        traceback.print_exc()
        code = 1
    if ends_launch(sys.argv):  # whatever the way out, the launch ends with the client
        end_launch()
    # Out at once: rospy has shut down (and unregistered), but the interpreter's exit would wait
    # for its server threads to notice, half a second more.
    sys.stdout.flush()
    sys.stderr.flush()
    logging.shutdown()
    os._exit(code if isinstance(code, int) else (0 if code is None else 1))
