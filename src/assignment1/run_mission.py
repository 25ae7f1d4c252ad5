"""Runs launch/mission.launch as `roslaunch assignment1 mission.launch ARGS` would, quietly: the
client's lines and what the nodes write to stderr (warnings, errors) reach the terminal;
roslaunch's own lines (its summary of every parameter, the processes it started, the log
directory check, the terminal title, its shutdown, the red banner when the client ends) go to
roslaunch's log instead. It ends when the client ends (with rviz:=true, when RViz is closed:
the nodes stay up after the result for it to show), and exits with the client's exit code
(0 SUCCEEDED, 1 failed, 3 no server, 130 Ctrl-C); 1 when another node dies first, with one line
naming it; 2 for a bad argument or launch file.

  rosrun assignment1 run_mission x:=11 y:=0 yaw:=-45 rtf:=10
"""
import os
import sys
import threading

import roslaunch
import roslaunch.core
import roslaunch.parent
import roslaunch.pmon
import roslaunch.rlutil
import rospkg

USAGE = "usage: rosrun assignment1 run_mission [NAME:=VALUE ...]   (mission.launch's arguments)"


class Listener(roslaunch.pmon.ProcessListener):
    """The client's end ends the run, or with a viewer the viewer's end after it; another node's
    death before the client's end does too."""

    def __init__(self, stderr, viewer=False):
        self.stderr = stderr
        self.viewer = viewer
        self.done = threading.Event()
        self.code = None
        self.ending = False

    def process_died(self, name, exit_code):
        if self.ending or self.done.is_set():
            return  # shutting down: every node goes
        if name.startswith("client-"):
            if self.code is not None:
                return  # seen already (the monitor's list of the dead, then the listener)
            # A client killed by a signal has a negative code: a failure all the same.
            self.code = exit_code if exit_code is not None and exit_code >= 0 else 1
            if self.viewer:
                self.stderr.write("run_mission: RViz stays up with the result; close it (or Ctrl-C) to end\n")
                return
        elif self.viewer and name.startswith("rviz-") and not exit_code:
            if self.code is None:
                self.code = 130  # closed before the result: as Ctrl-C
        elif exit_code:  # a node that fails: the client could only wait for its timeout
            self.stderr.write("run_mission: %s died (exit code %s; its log is in %s); stopping the mission\n" %
                              (name.rsplit("-", 1)[0], exit_code, os.path.join(rospkg.get_log_dir(), "latest")))
            if self.code is None:  # after the result (RViz up), the client's code stands
                self.code = 1
        else:
            return
        self.done.set()


def wants_rviz(argv):
    """Whether mission.launch's arguments start RViz (roslaunch's true: any case, or 1)."""
    values = [a.split(":=", 1)[1] for a in argv if a.startswith("rviz:=")]
    return bool(values) and values[-1].strip().lower() in ("true", "1")


def main(argv):
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__.strip() + "\n\n" + USAGE)
        return 0
    bad = [a for a in argv if ":=" not in a]
    if bad:
        sys.stderr.write("run_mission: expected NAME:=VALUE arguments, got %s\n%s\n" % (" ".join(bad), USAGE))
        return 2
    path = os.path.join(rospkg.RosPack().get_path("assignment1"), "launch", "mission.launch")
    # roslaunch's own lines (printed to sys.stdout and sys.stderr, from its threads too) go to
    # the log; the nodes write to the file descriptors, which stay the terminal's.
    out, err = sys.stdout, sys.stderr
    log_dir = rospkg.get_log_dir()
    os.makedirs(log_dir, exist_ok=True)
    log = open(os.path.join(log_dir, "run_mission.log"), "a", buffering=1)
    if not err.isatty():
        os.environ["NO_COLOR"] = "1"  # rosconsole's colours would be escape codes in a log
    listener = Listener(err, viewer=wants_rviz(argv))
    parent = None
    try:
        sys.stdout = sys.stderr = log
        run_id = roslaunch.rlutil.get_or_generate_uuid(None, False)
        roslaunch.configure_logging(run_id)
        # The client does not end the launch itself here (end_with_client): this script does,
        # when the client ends, and its listener sees the client's exit code.
        parent = roslaunch.parent.ROSLaunchParent(run_id, [(path, list(argv) + ["end_with_client:=false"])],
                                                  process_listeners=[listener], show_summary=False)
        parent.start()
        while not listener.done.wait(0.1):
            if parent.pm is None or parent.pm.is_shutdown:  # Ctrl-C, or every node gone
                break
            # A client that ended before the listener was added (roslaunch adds listeners once
            # every node is started) is only in the monitor's list of the dead.
            gone = [d for d in list(parent.pm.dead_list) if d.name.startswith("client-") or
                    (listener.viewer and d.name.startswith("rviz-"))]
            for d in gone:  # the client's first: its code is the run's
                if not listener.done.is_set() and (listener.code is None or d.name.startswith("rviz-")):
                    listener.process_died(d.name, d.exit_code)
    except roslaunch.core.RLException as e:
        err.write("run_mission: %s\n" % e)
        return 2
    except KeyboardInterrupt:
        listener.code = listener.code if listener.code is not None else 130
    finally:
        listener.ending = True
        if parent is not None:
            parent.shutdown()
        sys.stdout, sys.stderr = out, err
        log.close()
    if listener.code is None:  # roslaunch shut down (Ctrl-C: its own handler) before the client's end
        return 130 if parent is not None else 1
    return listener.code

