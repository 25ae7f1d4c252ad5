"""What a node can learn of the ROS graph through public interfaces: the master's and the other
nodes' XML-RPC APIs (getSystemState, lookupNode, getBusInfo, getPid), waited for in wall time."""
import threading
import time
from xmlrpc.client import ServerProxy

import rosgraph
import rospy


def in_wall_time(fn, seconds):
    """Whether fn() returns true within `seconds` of wall time. rospy's and actionlib's own
    timeouts count ROS time, which stands still while no simulator publishes /clock (or, in
    lockstep, between goals): fn runs in a thread, abandoned if it takes longer."""
    ready = threading.Event()
    threading.Thread(target=lambda: fn() and ready.set(), daemon=True).start()
    return ready.wait(seconds)


def node_api(node):
    """An XML-RPC proxy for `node`'s API, looked up at the master."""
    return ServerProxy(rosgraph.Master(rospy.get_name()).lookupNode(node))


def pid_of(node):
    """`node`'s process id, from its own API."""
    code, _, pid = node_api(node).getPid(rospy.get_name())
    assert code == 1, "no pid for %s" % node
    return pid


def publishers_of(topic):
    """The nodes that the master lists as publishing `topic` (a resolved name)."""
    publishers = rosgraph.Master(rospy.get_name()).getSystemState()[0]
    return next((nodes for name, nodes in publishers if name == topic), [])


def outbound_topics(bus_info, to):
    """The topics of getBusInfo's answer that the node sends to `to` on a live connection. An
    entry: [connection id, destination, direction, transport, topic, connected, ...]."""
    return {i[4] for i in bus_info if i[1] == to and i[2] == "o" and (len(i) < 6 or i[5])}


def wait_until_listed(nodes, topics, seconds):
    """Until each node of `nodes()` lists an outbound connection to this node on each of `topics`
    (getBusInfo): a subscriber's side of a connection is up before the publisher's, and what is
    published in between is lost. None once they all do, else why not (one line). In a thread,
    so that a node that hangs counts in wall time."""
    me, deadline = rospy.get_name(), time.time() + seconds
    done, why = threading.Event(), []

    def check():
        try:
            names = nodes()
            if not names:
                raise RuntimeError("no such node")
            apis = [node_api(n) for n in names]
            while time.time() < deadline:
                answers = [api.getBusInfo(me) for api in apis]
                if all(code == 1 and set(topics) <= outbound_topics(info, me) for code, _, info in answers):
                    return done.set()
                time.sleep(0.02)
            why.append("not listed within %.1f s" % seconds)
        except Exception as e:  # cannot ask: waiting longer would not help
            why.append(str(e) or type(e).__name__)
        done.set()

    threading.Thread(target=check, daemon=True).start()
    if done.wait(seconds + 0.5) and not why:  # a little longer: the thread's reason is the better one
        return None
    return why[0] if why else "no answer within %.1f s" % seconds


def sender_of(msg):
    """The node that sent `msg`, a message received on a subscription. rospy has no public
    accessor for it: its transport sets the private _connection_header on every message it
    delivers (actionlib's own wait_for_server reads it too). This function is the one place that
    reads it; test/python/test_bus.py fails if rospy stops setting it."""
    header = getattr(msg, "_connection_header", None)
    if header is None or "callerid" not in header:
        raise RuntimeError("rospy no longer records a message's sender (_connection_header)")
    return header["callerid"]
