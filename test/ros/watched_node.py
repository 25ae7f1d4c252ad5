"""A node a test starts itself (rosrun), so that it can read what the node prints: its console
and its own lines on /rosout, collected as they come, and the node stopped with SIGINT after."""
import ctypes
import signal
import subprocess
import sys
import threading

import rospy
from rosgraph_msgs.msg import Log


def die_with_parent():
    ctypes.CDLL(None).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG: no node left behind


class WatchedNode:
    def __init__(self, executable, name, *args):
        """Starts `rosrun assignment1 executable __name:=name args...`; call from a rospy node."""
        self.name = "/" + name
        self.lock = threading.Lock()
        self.console, self.rosout = [], []
        # /rosout itself: rostest starts no rosout node, so nothing aggregates on /rosout_agg.
        self.sub = rospy.Subscriber("/rosout", Log, self._on_log, queue_size=1000)
        # Both streams: roscpp prints INFO on stdout and WARN and above on stderr.
        self.proc = subprocess.Popen(["rosrun", "assignment1", executable, "__name:=" + name, *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     preexec_fn=die_with_parent)
        self.reader = threading.Thread(target=self._read_console, daemon=True)
        self.reader.start()

    def stop(self):
        self.sub.unregister()
        self.proc.send_signal(signal.SIGINT)
        try:
            self.proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.reader.join(5)

    def lines(self):
        """(console lines, /rosout messages) so far."""
        with self.lock:
            return list(self.console), list(self.rosout)

    def _on_log(self, msg):
        if msg.name == self.name:
            with self.lock:
                self.rosout.append(msg)

    def _read_console(self):
        for line in self.proc.stdout:
            sys.stderr.write(line)  # into the test's log
            with self.lock:
                self.console.append(line)
