"""A client for one action, as actionlib's SimpleActionClient (the same methods, states and
callbacks), that loses nothing the server sends for a goal, on actionlib's public ActionClient.

SimpleActionClient learns its goal's handle only when send_goal returns, after the goal went
out, and drops a transition or feedback that comes first ("not tracking"): with it the mission's
first feedback line, which the server sends the moment it takes the goal. Here each goal's
callbacks are bound to that goal before it goes out, and ActionClient tracks it from then on."""
import threading
import time

import actionlib
import rospy
from actionlib import CommState
from actionlib_msgs.msg import GoalStatus

from assignment1 import bus

PENDING, ACTIVE, DONE = "PENDING", "ACTIVE", "DONE"  # SimpleActionClient's simple states
# actionlib's goal states by number, as the clients print them.
STATE_NAMES = {getattr(GoalStatus, n): n for n in ("PENDING", "ACTIVE", "PREEMPTED", "SUCCEEDED", "ABORTED",
                                                   "REJECTED", "PREEMPTING", "RECALLING", "RECALLED", "LOST")}


def seconds_of(timeout):
    return timeout.to_sec() if isinstance(timeout, rospy.Duration) else float(timeout)


class _Goal:
    """One goal's callbacks and simple state; it holds no handle, so that a goal dropped for a
    newer one is let go (ActionClient tracks a goal only while its handle lives)."""

    def __init__(self, done_cb, active_cb, feedback_cb):
        self.done_cb, self.active_cb, self.feedback_cb = done_cb, active_cb, feedback_cb
        self.state = PENDING


class GoalClient:
    def __init__(self, ns, action_spec):
        self.ns = ns
        self.action_client = actionlib.ActionClient(ns, action_spec)
        self._result_type = type(action_spec().action_result)
        self._goal, self._gh = None, None
        self._done = threading.Condition()
        self._result_watch, self._seen_connected = None, False

    def topic(self, name):
        """The resolved name of the action's topic `name` (goal, cancel, status, feedback, result)."""
        return rospy.resolve_name(rospy.remap_name(self.ns) + "/" + name)

    # ---- the server ----

    def wait_for_server(self, timeout):
        """actionlib's handshake with the server, within `timeout` (s or rospy.Duration) of wall time."""
        return bus.in_wall_time(self.action_client.wait_for_server, seconds_of(timeout))

    def wait_for_publishers(self, timeout, also=()):
        """After wait_for_server: until the server's node lists this client on its feedback and
        result topics (and on `also`'s): wait_for_server returns once this client's side of
        those connections is up, and what the server sends before its side is, the first
        feedback line among it, is lost. Status needs no check: one of its messages came. None
        once listed, else why not (one line)."""
        status = self.topic("status")
        return bus.wait_until_listed(lambda: bus.publishers_of(status),
                                     {self.topic("feedback"), self.topic("result")} | set(also), seconds_of(timeout))

    def wait_until_ready(self, timeout):
        """Both, within `timeout` in all (the listing is given at least a second)."""
        deadline = time.time() + seconds_of(timeout)
        return self.wait_for_server(timeout) and self.wait_for_publishers(max(deadline - time.time(), 1.0)) is None

    def server_alive(self):
        """Whether the server is still connected to this client: its result topic's connection
        closes the moment its node dies, whatever the clock does. Only a connection seen and
        then gone counts: at start-up it may not be made yet."""
        if self._result_watch is None:  # a subscription of our own shares actionlib's connections
            self._result_watch = rospy.Subscriber(self.topic("result"), self._result_type)
        connected = self._result_watch.get_num_connections() > 0
        self._seen_connected = self._seen_connected or connected
        return connected or not self._seen_connected

    # ---- a goal, as SimpleActionClient ----

    def send_goal(self, goal, done_cb=None, active_cb=None, feedback_cb=None):
        g = _Goal(done_cb, active_cb, feedback_cb)
        self._goal, self._gh = g, None  # before it goes out: what the server sends at once is g's
        gh = self.action_client.send_goal(goal, lambda h: self._on_transition(g, h),
                                          lambda h, feedback: self._on_feedback(g, h, feedback))
        if self._goal is g:
            self._gh = gh

    def _track(self, g, gh):
        """Whether g is the goal tracked; its handle, if its callbacks came before send_goal returned."""
        if g is not self._goal:
            return False  # an earlier goal's, as SimpleActionClient ignores them
        if self._gh is None:
            self._gh = gh
        return True

    def _on_feedback(self, g, gh, feedback):
        if self._track(g, gh) and g.feedback_cb:
            g.feedback_cb(feedback)

    def _on_transition(self, g, gh):
        if not self._track(g, gh):
            return
        comm = gh.get_comm_state()
        if comm in (CommState.ACTIVE, CommState.PREEMPTING) and g.state == PENDING:
            g.state = ACTIVE
            if g.active_cb:
                g.active_cb()
        elif comm == CommState.DONE and g.state != DONE:
            if g.done_cb:
                g.done_cb(gh.get_goal_status(), gh.get_result())
            with self._done:
                g.state = DONE
                self._done.notify_all()
        elif (comm in (CommState.ACTIVE, CommState.PREEMPTING, CommState.DONE) and g.state == DONE) or \
                (comm == CommState.RECALLING and g.state != PENDING):
            rospy.logerr("Received comm state %s when in simple state %s with GoalClient in NS %s" %
                         (CommState.to_string(comm), g.state, rospy.resolve_name(self.ns)))

    def wait_for_result(self, timeout=rospy.Duration()):
        """As SimpleActionClient's: `timeout` of ROS time (zero: none); whether the goal is done."""
        g = self._goal
        if g is None:
            rospy.logerr("Called wait_for_result when no goal exists")
            return False
        timeout_time = rospy.get_rostime() + timeout
        loop_period = rospy.Duration(0.1)
        with self._done:
            while not rospy.is_shutdown():
                time_left = timeout_time - rospy.get_rostime()
                if timeout > rospy.Duration(0.0) and time_left <= rospy.Duration(0.0):
                    break
                if g.state == DONE:
                    break
                if time_left > loop_period or timeout == rospy.Duration():
                    time_left = loop_period
                self._done.wait(time_left.to_sec())
        return g.state == DONE

    def get_state(self):
        if self._gh is None:
            return GoalStatus.LOST
        status = self._gh.get_goal_status()
        return {GoalStatus.RECALLING: GoalStatus.PENDING, GoalStatus.PREEMPTING: GoalStatus.ACTIVE}.get(status, status)

    def get_result(self):
        return self._gh.get_result() if self._gh is not None else None

    def get_goal_status_text(self):
        if self._gh is None:
            return "ERROR: Called get_goal_status_text when no goal is running"
        return self._gh.get_goal_status_text()

    def cancel_goal(self):
        if self._gh is not None:
            self._gh.cancel()
