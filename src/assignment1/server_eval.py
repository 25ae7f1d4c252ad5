"""Any Info.action server evaluated over generated worlds, one mission at a time on a fresh ROS
master: the simulator and move_base_lite (TIAGo's interface, simulation.launch, paced by the wall
clock at a real-time factor), then the server's command, the seed's goal, and the mission scored
as the in-process evaluation scores it (assignment1.server_eval_scoring).

`run_mission` is the whole of one mission and `mission_tasks` lists an evaluation's missions, so
that any executor can map them (evaluation.py a thread pool; a Dask cluster just as well): both
are top-level, take and return plain data, and read no state of this module. Every process a
mission starts carries a token in its environment and goes when the mission ends, however it
ends; its ROS home is a temporary folder, removed with it.

The goal side of a mission runs in a child process (`python3 -m assignment1.server_eval_probe`):
rospy holds one node per process, and each mission has its own master."""
import errno
import json
import math
import os
import queue
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import uuid
import xmlrpc.client

from assignment1.server_eval_scoring import mission_rows, world_truth

# What a mission may be told; any other key of `options` is refused (a typo would go unseen).
DEFAULTS = {
    "law": 1,                # the goal's motion_control_law flag: the seed's default goal drives the law
    "action": "info",        # where the server serves Info, as the seed's client looks for it
    "result_frame": "auto",  # the result's frame: auto = the server's <action>/result_frame, else base_link
    "server_timeout": 30.0,  # s of wall time for the action server to come up after the command starts
    "accept_timeout": 10.0,  # s of wall time for the goal to become active
    "time_limit": 300.0,     # s of sim time from the goal to its result
    "wall_limit": 0.0,       # s of wall time from the command's start; 0: the server's, the accept's and
                             # twice the time limit's share at the rtf, plus 30 s
    "sim_timeout": 60.0,     # s of wall time for the simulator and move_base to come up
    "grace": 5.0,            # s between TERM and KILL at the end
    "bin_dir": "",           # where generate_world and evaluate_worlds are; empty: rospack finds them
}
SIM_TOPICS = ("/clock", "/scan", "/move_base/status")  # up: the simulator and move_base_lite serve


def mission_tasks(servers, first_seed, worlds, starts):
    """The missions of an evaluation, (server command, seed, start index), server by server, then
    seed, then start: the order of the rows, whatever order an executor runs them in."""
    return [(cmd, seed, k) for cmd in servers for seed in range(first_seed, first_seed + worlds)
            for k in range(starts)]


def run_mission(server_cmd, seed, start_index, rtf, options=None, cancel=None):
    """One mission of `server_cmd` (a shell command that starts an Info action server) on world
    `seed` from start `start_index` (0 the world's, the others the in-process evaluation's draws
    in the start box), the simulator paced at `rtf` (> 0: a foreign server takes no part in
    lockstep). `options`: keys of DEFAULTS. `cancel`: a threading.Event that ends it early (Ctrl-C).

    Returns plain data: {"run": a row of RUN_COLUMNS, "tables": rows of TABLE_COLUMNS (both of
    assignment1.server_eval_scoring), "host": the machine that ran it, "server": server_cmd}. A
    mission that fails is a row too: its state (the goal's end, or NO_SERVER, EXITED, NOT_ACCEPTED,
    NO_RESULT, LOST, NO_SIMULATION, INTERRUPTED, ERROR) and its reason."""
    opts = dict(DEFAULTS)
    unknown = set(options or {}) - set(DEFAULTS)
    if unknown:
        raise ValueError("unknown mission options: %s" % ", ".join(sorted(unknown)))
    opts.update(options or {})
    if not rtf > 0:
        raise ValueError("rtf must be > 0, got %r" % (rtf,))
    host = socket.gethostname()
    if cancel is not None and cancel.is_set():  # a queued mission after Ctrl-C: nothing to start
        return mission_rows(server_cmd, host, seed, start_index, rtf, opts, None, None, [],
                            _failed("INTERRUPTED", "interrupted before it started", mission_wall_s=0.0))
    began = time.time()
    tmp = tempfile.mkdtemp(prefix="assignment1_server_eval_")
    token = uuid.uuid4().hex
    procs = []
    world = truth_run = None
    truth_tables = []
    try:
        world, truth_run, truth_tables = world_truth(seed, start_index, tmp, opts["bin_dir"])
        outcome = _mission(server_cmd, world, truth_run, rtf, opts, tmp, token, procs, cancel)
    except Exception as e:  # a world that cannot be made, a missing executable: this row says so
        outcome = _failed("ERROR", "the evaluation failed: %s" % (str(e).strip().splitlines() or [type(e).__name__])[-1])
    finally:
        stop_all(procs, token, opts["grace"])
        shutil.rmtree(tmp, ignore_errors=True)
    outcome["mission_wall_s"] = time.time() - began
    return mission_rows(server_cmd, host, seed, start_index, rtf, opts, world, truth_run, truth_tables, outcome)


def failed_result(server_cmd, seed, start_index, rtf, host, reason, options=None):
    """The result of a mission whose task never returned one (it raised on its worker, or the
    worker was lost more often than the cluster retries): an ERROR row with the reason."""
    opts = dict(DEFAULTS, **(options or {}))
    outcome = _failed("ERROR", reason, mission_wall_s=0.0)
    return mission_rows(server_cmd, host, seed, start_index, rtf, opts, None, None, [], outcome)


# ---- one mission ----

def _failed(state, reason, **more):
    return dict({"state": state, "reason": reason, "text": "", "obstacles": [], "feedback": []}, **more)


def free_port():
    """A TCP port free at this instant on IPv4 and IPv6 (the kernel's pick): another mission's or
    anyone's master cannot hold it; the launch is retried on another if someone takes it in between."""
    while True:
        with socket.socket() as s:
            s.bind(("", 0))
            port = s.getsockname()[1]
            try:
                with socket.socket(socket.AF_INET6) as s6:
                    s6.setsockopt(socket.IPPROTO_IPV6, socket.IPV6_V6ONLY, 1)
                    s6.bind(("::", port))
            except OSError as e:
                if e.errno == errno.EADDRINUSE:
                    continue  # a listener on the other family: localhost could reach it instead
            return port


class _Transport(xmlrpc.client.Transport):
    """XML-RPC with a timeout: what listens on a port may never answer."""

    def make_connection(self, host):
        conn = super().make_connection(host)
        conn.timeout = 5.0
        return conn


def _master(uri):
    return xmlrpc.client.ServerProxy(uri, transport=_Transport())


def _spawn(args, env, folder, name):
    """A process in a session of its own, its output in `folder`/name.out and .err."""
    out = open(os.path.join(folder, name + ".out"), "wb")
    err = open(os.path.join(folder, name + ".err"), "wb")
    try:
        return subprocess.Popen(_with_parent(args), env=env, stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                                start_new_session=True)
    finally:
        out.close()
        err.close()


def _with_parent(args):
    """`args` behind util-linux's setpriv, where it is: SIGTERM to the process when the thread that
    started it goes (the mission's, alive until it has ended the mission's processes itself), so
    that an evaluation killed outright leaves no launch behind (roslaunch ends its nodes on
    SIGTERM). Without setpriv the token sweep at the end is all there is."""
    setpriv = shutil.which("setpriv")
    return [setpriv, "--pdeathsig", "TERM", "--"] + list(args) if setpriv else list(args)


def last_line(path):
    """The last non-empty line of a log, without terminal colours; empty if none."""
    try:
        with open(path, "rb") as f:
            f.seek(max(0, os.path.getsize(path) - 8192))
            text = f.read().decode("utf-8", "replace")
    except OSError:
        return ""
    lines = [re.sub(r"\x1b\[[0-9;]*m", "", l).strip() for l in text.splitlines()]
    lines = [l for l in lines if l]
    return lines[-1][:300] if lines else ""


def _master_pid_is_ours(uri, token):
    """The master's pid, if the master at `uri` answers; and whether it is ours (its environment
    holds the token): roslaunch uses a master it finds on its port instead of starting one."""
    code, _, pid = _master(uri).getPid("/evaluate")
    if code != 1:
        raise RuntimeError("getPid: %d" % code)
    return pid, token.encode() in _environ(pid)


def _start_simulation(world, truth_run, rtf, opts, tmp, env, token, procs, cancel):
    """roslaunch simulation.launch on a free port, until the simulator and move_base serve:
    (its process, None) or (None, the failed outcome)."""
    why = ""
    for attempt in range(3):
        port = free_port()
        uri = "http://localhost:%d" % port
        env["ROS_MASTER_URI"] = uri
        name = "roslaunch%d" % attempt
        launch = _spawn(["roslaunch", "-p", str(port), "assignment1", "simulation.launch", "world:=" + world["path"],
                         "rtf:=%g" % rtf, "lockstep:=false", "output:=log", "start_x:=" + truth_run["start_x"],
                         "start_y:=" + truth_run["start_y"], "start_yaw_deg:=" + truth_run["start_yaw_deg"]],
                        env, tmp, name)
        procs.append(launch)
        deadline, ours = time.time() + opts["sim_timeout"], None
        while time.time() < deadline:
            if cancel is not None and cancel.is_set():
                return None, _failed("INTERRUPTED", "interrupted")
            if launch.poll() is not None:
                break
            try:
                if ours is None:
                    pid, ours = _master_pid_is_ours(uri, token)
                    if not ours:
                        why = "port %d: a master not started by this mission answers there" % port
                        break
                code, _, state = _master(uri).getSystemState("/evaluate")
                if code == 1 and all(any(t == topic and nodes for t, nodes in state[0]) for topic in SIM_TOPICS):
                    return launch, None
            except socket.timeout:  # something listens there and does not answer
                why = "port %d: something else listens there" % port
                break
            except Exception:  # not up yet
                pass
            time.sleep(0.2)
        else:
            return None, _failed("NO_SIMULATION", "the simulation did not come up within %g s (%s)" %
                                 (opts["sim_timeout"], last_line(os.path.join(tmp, name + ".err")) or
                                  last_line(os.path.join(tmp, name + ".out")) or "no output"))
        stop_all([launch], token, opts["grace"])  # on a taken port: another port
        if launch.returncode is not None and not why:
            why = "roslaunch exited with code %d: %s" % (launch.returncode,
                                                        last_line(os.path.join(tmp, name + ".err")) or
                                                        last_line(os.path.join(tmp, name + ".out")))
    return None, _failed("NO_SIMULATION", "the simulation did not start: %s" % why)


def _mission(server_cmd, world, truth_run, rtf, opts, tmp, token, procs, cancel):
    env = dict(os.environ, ROS_HOME=tmp, ROS_LOG_DIR=os.path.join(tmp, "log"), ASSIGNMENT1_EVAL_TOKEN=token)
    env.pop("ROS_NAMESPACE", None)
    launch, failed = _start_simulation(world, truth_run, rtf, opts, tmp, env, token, procs, cancel)
    if failed:
        return failed
    started = time.time()
    wall_limit = opts["wall_limit"] or (opts["server_timeout"] + opts["accept_timeout"] +
                                        2.0 * opts["time_limit"] / rtf + 30.0)
    # The command in a subshell that bash waits for, and a TERM to bash (setpriv's, when the
    # evaluation is killed outright) goes to its whole process group: a compound command
    # ("source ... && rosrun ...") is not exec'ed by bash, and would outlive it otherwise.
    wrapper = 'trap "trap - TERM; kill -TERM 0" TERM\n(\n%s\n) &\nwait $!\n' % server_cmd
    server = _spawn(["bash", "-c", wrapper], env, tmp, "server")
    procs.append(server)
    pose_b = world["mission"]["pose_b"]
    probe_args = {"action": opts["action"], "x": pose_b[0], "y": pose_b[1], "yaw_deg": math.degrees(pose_b[2]),
                  "law": int(opts["law"]), "server_timeout": opts["server_timeout"],
                  "accept_timeout": opts["accept_timeout"], "time_limit": opts["time_limit"],
                  "result_frame": opts["result_frame"]}
    with open(os.path.join(tmp, "probe.err"), "wb") as err:
        probe = subprocess.Popen(_with_parent([sys.executable, "-m", "assignment1.server_eval_probe",
                                               json.dumps(probe_args)]),
                                 env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=err,
                                 start_new_session=True)
    procs.append(probe)
    events = queue.Queue()

    def read():
        for line in probe.stdout:
            try:
                events.put(json.loads(line))
            except ValueError:
                pass
        events.put(None)

    threading.Thread(target=read, daemon=True).start()
    feedback, probe_done = [], False

    def terminal(ev):
        if ev["event"] == "feedback":
            feedback.append((ev["t"], ev["text"]))
            return None
        if ev["event"] in ("server_ready", "accepted"):
            return None
        return ev

    while True:
        if cancel is not None and cancel.is_set():
            return _failed("INTERRUPTED", "interrupted", feedback=feedback)
        try:
            ev = events.get(timeout=0.2)
        except queue.Empty:
            ev = False
        if ev is None:
            probe_done = True
        elif ev:
            end = terminal(ev)
            if end is not None and end["event"] == "lost":
                # A crashed server drops its connections before its exit shows: its exit says more.
                deadline = time.time() + 1.0
                while server.poll() is None and time.time() < deadline:
                    time.sleep(0.05)
            if end is not None and not (end["event"] == "lost" and server.poll() is not None):
                return _outcome(end, feedback, opts)
        if server.poll() is not None:
            end = _drain(events, terminal, 1.0)  # a result sent just before it went
            if end is not None:
                return _outcome(end, feedback, opts)
            code = server.returncode  # bash's: the command's, 128 + N when signal N ended it
            what = "signal %d" % -code if code < 0 else "signal %d" % (code - 128) if code > 128 else "code %d" % code
            line = last_line(os.path.join(tmp, "server.err"))
            return _failed("EXITED", "the server exited with %s before the result%s" %
                           (what, ": " + line if line else ""), feedback=feedback)
        if launch.poll() is not None:
            return _failed("NO_SIMULATION", "the simulation stopped during the mission (roslaunch exited with %d)" %
                           launch.returncode, feedback=feedback)
        if probe_done and probe.poll() is not None:
            return _failed("ERROR", "the evaluation's goal client exited with %d: %s" %
                           (probe.returncode, last_line(os.path.join(tmp, "probe.err"))), feedback=feedback)
        if time.time() - started > wall_limit:
            return _failed("NO_RESULT", "no result within %.0f s of wall time" % wall_limit, feedback=feedback)


def _drain(events, terminal, seconds):
    deadline = time.time() + seconds
    while time.time() < deadline:
        try:
            ev = events.get(timeout=0.05)
        except queue.Empty:
            continue
        if ev is None:
            return None
        end = terminal(ev)
        if end is not None:
            return end
    return None


def _outcome(ev, feedback, opts):
    """The probe's last event as an outcome."""
    kind = ev["event"]
    more = {k: ev[k] for k in ("collisions", "sim_s", "wall_s", "frame") if k in ev}
    if kind == "no_server":  # no goal went out: no mission time
        return _failed("NO_SERVER", "no Info action server at /%s within %g s" % (opts["action"], opts["server_timeout"]),
                       collisions=ev.get("collisions"))
    if kind == "not_accepted":
        return _failed("NOT_ACCEPTED", "the server did not accept the goal within %g s" % opts["accept_timeout"],
                       feedback=feedback, **more)
    if kind == "time_limit":
        return _failed("NO_RESULT", "no result within %g s of sim time" % opts["time_limit"], feedback=feedback, **more)
    if kind == "lost":
        return _failed("LOST", "the server's node went away before the result", feedback=feedback, **more)
    if kind == "result":
        reason = ev.get("tf_error", "")
        if not reason and ev["state"] != "SUCCEEDED":
            reason = "the server ended the goal %s%s" % (ev["state"], ": " + ev["text"] if ev["text"] else "")
        return dict(more, state=ev["state"], reason=reason, text=ev["text"], obstacles=ev["obstacles"],
                    feedback=feedback)
    return _failed("ERROR", "the goal client said %s" % kind, feedback=feedback)


# ---- ending every process ----

def _environ(pid):
    try:
        with open("/proc/%d/environ" % pid, "rb") as f:
            return f.read()
    except OSError:
        return b""


def _alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return False


def processes_with(token):
    """The live processes whose environment holds `token`: every process a mission started,
    whichever session or parent it ended up in (roslaunch starts each node in a session of its own)."""
    needle = ("ASSIGNMENT1_EVAL_TOKEN=" + token).encode()
    pids = []
    for name in os.listdir("/proc"):
        if name.isdigit() and int(name) != os.getpid() and needle in _environ(int(name)) and _alive(int(name)):
            pids.append(int(name))
    return pids


def stop_all(procs, token, grace):
    """TERM for every process of the mission (its sessions and what holds its token), KILL for
    what is left after `grace` seconds; then reap our own children."""
    def signal_all(sig):
        for p in procs:
            if p.poll() is None:
                try:
                    os.killpg(p.pid, sig)
                except OSError:
                    pass
        for pid in processes_with(token):
            try:
                os.kill(pid, sig)
            except OSError:
                pass

    signal_all(signal.SIGTERM)
    deadline = time.time() + grace
    while time.time() < deadline and (any(p.poll() is None for p in procs) or processes_with(token)):
        time.sleep(0.1)
    for _ in range(3):
        if not processes_with(token) and all(p.poll() is not None for p in procs):
            break
        signal_all(signal.SIGKILL)
        time.sleep(0.2)
    for p in procs:
        try:
            p.wait(timeout=2.0)
        except subprocess.TimeoutExpired:
            pass
        if p.stdout:
            p.stdout.close()
