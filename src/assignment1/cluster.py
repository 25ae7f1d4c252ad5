"""Where the evaluation's missions run: on this machine (a thread pool, or `evaluate_worlds`'s own
threads) or on a Dask distributed cluster (Debian's python3-distributed), and the in-process
evaluation split into Dask tasks.

    runner = make_runner(scheduler="tcp://HOST:8786")   # or workers=N (a local cluster), or neither
    with runner:
        run_inprocess(evaluator, 20000, 200, 2, "centering", "circle_fit", "eval/default", runner)
        cancel = runner.cancel_event()
        rows = runner.map(server_eval.run_mission, [(cmd, seed, k, rtf, options, cancel) for ...],
                          errors="return", with_host=True, server_cmd=cmd, on_result=print_row, cancel=cancel)

`map` runs a picklable top-level function over a list of tasks (each a tuple of its positional
arguments) and returns the results in task order. On a cluster, every worker is checked first
(`check_workers`): the host, this package's version (package.xml's and, from a git checkout, its
commit) and the executables the missions need; a worker with other code or without them is
refused with one line that names it. doc/distributed.md says how to start a cluster."""
import concurrent.futures
import functools
import hashlib
import logging
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

from assignment1 import executables

PACKAGE = "assignment1"
EVALUATOR = "evaluate_worlds"
RUNS_CSV, TABLES_CSV = "runs.csv", "tables.csv"


class ClusterError(RuntimeError):
    """A cluster that cannot run the evaluation, a refused worker, or a task that failed where the
    caller asked to stop: its text is one line that says what and where."""


class TaskFailed:
    """The result of a task that raised, or whose worker was lost too often, with errors="return"."""

    def __init__(self, host, reason):
        self.host, self.reason = host, reason

    def __repr__(self):
        return "TaskFailed(%r, %r)" % (self.host, self.reason)

    def __str__(self):
        return "on %s: %s" % (self.host, self.reason)


def one_line(text):
    return " ".join(str(text).split())


# ---------------------------------------------------------------------------------------------
# What a machine has: this package's version and executables (run on every worker, and here).

def _git(folder, *args):
    try:
        p = subprocess.run(["git", "-C", folder] + list(args), capture_output=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return p.stdout if p.returncode == 0 else None


def package_root():
    """The package's source folder as rospack finds it (the workspace sourced in this environment),
    else the one this module sits in (src/assignment1 of a checkout); None if neither."""
    try:
        import rospkg
        return rospkg.RosPack().get_path(PACKAGE)
    except Exception:  # no ROS environment, or the package is not on ROS_PACKAGE_PATH
        here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
        return here if os.path.isfile(os.path.join(here, "package.xml")) else None


def package_version(root=None):
    """{"version": package.xml's version, "commit": the checkout's commit or None}. A checkout with
    uncommitted changes to tracked files gets "+dirty." and a digest of `git diff HEAD`, so that two
    machines count as the same code only if their changes are the same too."""
    root = root or package_root()
    if root is None:
        return {"version": None, "commit": None}
    xml = os.path.realpath(os.path.join(root, "package.xml"))
    version = None
    try:
        import xml.etree.ElementTree as ET
        version = ET.parse(xml).getroot().findtext("version")
    except (OSError, Exception):  # no readable package.xml: the version stays unknown
        pass
    # The workspace's package folder is links into the checkout: git runs where package.xml is.
    checkout = os.path.dirname(xml)
    head = _git(checkout, "rev-parse", "HEAD")
    commit = head.decode().strip() if head else None
    if commit:
        status = _git(checkout, "status", "--porcelain", "--untracked-files=no")
        if status:
            diff = _git(checkout, "diff", "HEAD") or b""
            commit += "+dirty." + hashlib.sha1(diff).hexdigest()[:10]
    return {"version": version, "commit": commit}


def find_evaluator(hint=None):
    """evaluate_worlds as this environment's ROS finds it (rospack: the sourced workspace), else
    `hint` if it is an executable here; None if neither."""
    found = executables.find(EVALUATOR)
    if found:
        return found
    return hint if hint and os.access(hint, os.X_OK) else None


def command_missing(cmd):
    """What this machine lacks to run the command `cmd` (a string or a list of words): None if
    nothing. `rosrun PKG NODE`: the package (rospack find) and its node; `roslaunch PKG FILE`: the
    package and the launch file; anything else: its first word on PATH (after VAR=value words)."""
    try:
        words = shlex.split(cmd) if isinstance(cmd, str) else list(cmd)
    except ValueError as e:
        return "a server command that cannot be parsed (%s): %s" % (e, cmd)
    while words and "=" in words[0] and not words[0].startswith(("/", ".")):
        words = words[1:]
    if not words:
        return "an empty server command"
    if words[0] in ("rosrun", "roslaunch") and len(words) >= 3 and not words[1].startswith("-"):
        pkg, name = words[1], words[2]
        try:
            import rospkg
            rospkg.RosPack().get_path(pkg)
        except Exception:
            return "the package %s (rospack find %s fails: source the workspace that has it)" % (pkg, pkg)
        import roslib.packages
        if words[0] == "rosrun":
            if not roslib.packages.find_node(pkg, name):
                return "the node %s of package %s (rosrun %s %s finds no executable)" % (name, pkg, pkg, name)
        elif not (os.path.isfile(name) or roslib.packages.find_resource(pkg, name)):
            return "the launch file %s of package %s" % (name, pkg)
        return None
    if shutil.which(words[0]) is None and not (os.path.sep in words[0] and os.access(words[0], os.X_OK)):
        return "the command %s (not on PATH)" % words[0]
    return None


def server_commands(server_cmd):
    """None, one shell command or several (a list or tuple of them) as a tuple of commands (hashable:
    a key of the checks' record)."""
    if not server_cmd:
        return ()
    return (server_cmd,) if isinstance(server_cmd, str) else tuple(server_cmd)


def worker_report(server_cmd=None, evaluator_hint=None):
    """What this machine has (run on every worker by check_workers): a dict with its host, the
    package's root, version and commit, the evaluator's path and, in `missing`, what it lacks.
    `server_cmd`: one or several server commands; for them the missions need generate_world too."""
    root = package_root()
    report = {"host": socket.gethostname(), "pid": os.getpid(), "root": root}
    report.update(package_version(root))
    report["evaluator"] = find_evaluator(evaluator_hint)
    missing = []
    if root is None:
        missing.append("the package %s (rospack find %s fails: source its workspace's devel/setup.bash)" %
                       (PACKAGE, PACKAGE))
    if report["evaluator"] is None:
        missing.append("the %s executable (build the package in the workspace the worker has sourced)" % EVALUATOR)
    commands = server_commands(server_cmd)
    if commands:
        lacks = command_missing(["rosrun", PACKAGE, "generate_world"])
        if lacks:
            missing.append(lacks)
    for cmd in commands:
        lacks = command_missing(cmd)
        if lacks:
            missing.append(lacks)
    report["missing"] = missing
    return report


def describe(version):
    return "%s %s%s" % (PACKAGE, version.get("version"),
                        " at commit " + version["commit"][:12] + version["commit"][40:] if version.get("commit") else
                        " (no git commit)")


def refusal(report, expect):
    """Why a worker with `report` cannot run tasks for a client whose package is `expect`: None if it can."""
    if report["missing"]:
        return "lacks " + "; and ".join(report["missing"])
    if report.get("version") != expect.get("version"):
        return "has %s, this machine %s" % (describe(report), describe(expect))
    if report.get("commit") and expect.get("commit") and report["commit"] != expect["commit"]:
        return "has other code: %s, this machine %s" % (describe(report), describe(expect))
    return None


@functools.lru_cache(maxsize=None)
def _own_refusal(expect_items, commands):
    expect = dict(expect_items)
    return refusal(worker_report(commands, expect.get("evaluator")), expect)


def _call(fn, args, expect=None, commands=()):
    """One task on a worker: (host, result) or a TaskFailed. With `expect` (on a cluster) the worker
    checks itself once first, for workers that joined after check_workers."""
    host = socket.gethostname()
    if expect is not None:
        why = _own_refusal(tuple(sorted(expect.items())), commands)
        if why:
            return TaskFailed(host, "worker refused: " + why)
    try:
        return host, fn(*args) if isinstance(args, tuple) else fn(args)
    except Exception as e:  # noqa: BLE001 - the caller decides: a failed row or the end of the run
        return TaskFailed(host, "%s: %s" % (type(e).__name__, one_line(e)))


def _call_pickled(payload, args, expect=None, commands=()):
    """_call with the function as cloudpickle's bytes (DaskRunner's tasks)."""
    import cloudpickle
    try:
        fn = cloudpickle.loads(payload)
    except Exception as e:  # noqa: BLE001 - e.g. a module this worker cannot import
        return TaskFailed(socket.gethostname(), "cannot load the task's function: %s: %s" % (type(e).__name__,
                                                                                               one_line(e)))
    return _call(fn, args, expect, commands)


class ClusterEvent:
    """A threading.Event's set() and is_set() across a Dask cluster (a distributed.Event by name),
    to pass in a task's arguments as its `cancel`: the client sets it on Ctrl-C, the tasks see it
    within a second (is_set asks the scheduler at most once a second, then holds a True)."""

    def __init__(self, name, client=None):
        self.name, self._client, self._event, self._last, self._seen = name, client, None, 0.0, False

    def __getstate__(self):
        return {"name": self.name}

    def __setstate__(self, state):
        self.__init__(state["name"])

    def _get(self):
        if self._event is None:
            import distributed
            self._event = distributed.Event(self.name, client=self._client or distributed.get_client())
        return self._event

    def set(self):
        self._get().set()
        self._seen = True

    def is_set(self):
        if not self._seen and time.time() - self._last >= 1.0:
            self._last = time.time()
            try:
                self._seen = bool(self._get().is_set())
            except Exception:  # noqa: BLE001 - no scheduler any more: nothing can set it now
                pass
        return self._seen


# ---------------------------------------------------------------------------------------------
# Runners.

class _Progress:
    def __init__(self, label, total, log):
        self.label, self.total, self.log, self.done = label, total, log, 0
        self.step, self.last = max(1, total // 10), time.time()

    def tick(self):
        self.done += 1
        if self.log and (self.done % self.step == 0 or self.done == self.total or time.time() - self.last > 30):
            self.last = time.time()
            print("cluster: %d of %d %s" % (self.done, self.total, self.label), file=self.log, flush=True)


class Runner:
    """map() over tasks, in task order; a context manager that closes what it started."""
    distributed = False

    def __init__(self, log=sys.stderr):
        self.log = log
        self.checked = {}  # server commands (() for the in-process missions) -> what their check passed with

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        pass

    def check_workers(self, server_cmd=None, evaluator_hint=None):
        raise NotImplementedError

    def cancel_event(self):
        """An event with set() and is_set() that the tasks of this runner can be given (as
        server_eval.run_mission's `cancel`) and the caller sets to end them early."""
        raise NotImplementedError

    def _submit(self, fn, tasks, expect, commands):
        raise NotImplementedError

    def _completed(self, handles):
        raise NotImplementedError

    def _outcome(self, handle):
        raise NotImplementedError

    def _cancel(self, handles):
        pass

    def _wait(self, handles, seconds):
        pass

    def _cancel_queued(self, handles):
        """Cancels the tasks not started yet, where that can be told (a Dask task that starts after
        the cancel event is set ends at once: server_eval.run_mission looks at it first)."""

    def map(self, fn, tasks, errors="raise", with_host=False, label="tasks", server_cmd=None, on_result=None,
            cancel=None, grace=60.0):
        """fn(*task) for every task (a tuple of arguments; anything else is one argument), results in
        task order.
          errors: "raise" - the first failed task raises ClusterError, one line naming its host and
                  reason, and the others are cancelled; "return" - its result is a TaskFailed.
          with_host: each result is (host, result).
          server_cmd: the server command(s) the tasks run: the workers are checked for them (and
                  late-joining workers check themselves).
          on_result(index, host, result): called as each task ends, in the order they end (then
                  the caller reports progress, and map's own progress lines are left out).
          cancel: the event (cancel_event()) the tasks were given: on Ctrl-C it is set, the tasks
                  running get `grace` seconds to end (their results still go to on_result), the
                  others are cancelled, and KeyboardInterrupt goes on up."""
        if errors not in ("raise", "return"):
            raise ValueError("errors is 'raise' or 'return', not %r" % errors)
        tasks = list(tasks)
        if not tasks:
            return []
        commands = server_commands(server_cmd)
        if self.distributed and commands not in self.checked:
            self.check_workers(commands)
        expect = self.checked[commands] if self.distributed else None
        progress = _Progress(label, len(tasks), None if on_result else self.log)  # else the caller says it
        handles = self._submit(fn, tasks, expect, commands)
        index = {id(h): i for i, h in enumerate(handles)}
        results = [None] * len(tasks)

        def take(h):
            i = index[id(h)]
            r = results[i] = self._outcome(h)
            progress.tick()
            if on_result is not None:
                on_result(i, r.host if isinstance(r, TaskFailed) else r[0], r if isinstance(r, TaskFailed) else r[1])
            return r

        try:
            for h in self._completed(handles):
                r = take(h)
                if isinstance(r, TaskFailed):
                    if r.reason.startswith("worker refused: "):
                        raise ClusterError("a worker that joined after the check %s %s" %
                                           (r.host, r.reason[len("worker refused: "):]))
                    if errors == "raise":
                        raise ClusterError("a task failed %s" % r)
        except KeyboardInterrupt:
            if cancel is not None:
                cancel.set()
                self._cancel_queued(handles)  # only the running tasks get the grace
                self._wait(handles, grace)
                for i, h in enumerate(handles):
                    if results[i] is None and self._done(h):
                        take(h)
            self._cancel(handles)
            raise
        except BaseException:
            self._cancel(handles)
            raise
        return [(r.host, r) if isinstance(r, TaskFailed) else r for r in results] if with_host else \
            [r if isinstance(r, TaskFailed) else r[1] for r in results]

    def _done(self, handle):
        return handle.done()


class LocalRunner(Runner):
    """This machine: a pool of `jobs` threads (default one per core); the in-process evaluation is
    one evaluate_worlds run on as many threads, as before."""

    def __init__(self, jobs=0, log=sys.stderr):
        super().__init__(log)
        self.jobs = jobs or os.cpu_count() or 1
        self._pool = None

    def close(self):
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def check_workers(self, server_cmd=None, evaluator_hint=None):
        """The same check on this machine: a ClusterError if it lacks what the missions need."""
        r = worker_report(server_commands(server_cmd), evaluator_hint)
        if r["missing"]:
            raise ClusterError("this machine (%s) lacks %s" % (r["host"], "; and ".join(r["missing"])))
        return [r]

    def cancel_event(self):
        return threading.Event()

    def _submit(self, fn, tasks, expect, commands):
        if self._pool is None:
            self._pool = concurrent.futures.ThreadPoolExecutor(max_workers=self.jobs)
        return [self._pool.submit(_call, fn, t) for t in tasks]

    def _completed(self, handles):
        return concurrent.futures.as_completed(handles)

    def _outcome(self, handle):
        return handle.result()  # _call returns a TaskFailed rather than raise

    def _cancel(self, handles):
        for h in handles:
            h.cancel()

    def _wait(self, handles, seconds):
        concurrent.futures.wait(handles, timeout=seconds)

    def _cancel_queued(self, handles):
        for h in handles:
            h.cancel()  # a running future cannot be cancelled: it goes on to its end


class DaskRunner(Runner):
    """A Dask distributed cluster: `scheduler` "tcp://HOST:PORT" (a running scheduler and its
    workers), or `workers` N: a local cluster of N worker processes on 127.0.0.1, one thread each
    (each mission uses a core). Losing a worker mid-task, Dask runs the task again elsewhere (up
    to distributed.scheduler.allowed-failures times, 3 by default)."""
    distributed = True

    def __init__(self, scheduler=None, workers=0, connect_timeout=20, join_timeout=60, log=sys.stderr):
        super().__init__(log)
        if bool(scheduler) == bool(workers):
            raise ValueError("give a scheduler address or a number of local workers, not both or neither")
        try:
            import distributed
        except ImportError:
            raise ClusterError("Dask distributed is not installed here: apt-get install python3-distributed "
                               "(tools/install_deps installs it)")
        self._distributed, self.cluster, self.client = distributed, None, None
        try:
            if workers:
                # No dashboard (it needs bokeh), and the scheduler's HTTP server on a free loopback
                # port (its default, 8787, may be another cluster's).
                # The worker processes ignore SIGINT (they inherit it ignored): Ctrl-C in a terminal
                # goes to the whole process group, and a worker that took it would stop its event
                # loop with a mission running; the client alone handles it (map's `cancel`).
                restore = None
                if threading.current_thread() is threading.main_thread():
                    restore = signal.signal(signal.SIGINT, signal.SIG_IGN)
                try:
                    self.cluster = distributed.LocalCluster(
                        n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                        dashboard_address="127.0.0.1:0", scheduler_kwargs={"dashboard": False},
                        silence_logs=logging.ERROR)
                finally:
                    if restore is not None:
                        signal.signal(signal.SIGINT, restore)
                self.client = distributed.Client(self.cluster, set_as_default=False)
                self.address = self.cluster.scheduler_address
            else:
                self.address = scheduler
                try:
                    self.client = distributed.Client(scheduler, timeout=connect_timeout, set_as_default=False)
                except (OSError, TimeoutError) as e:
                    raise ClusterError("cannot reach the Dask scheduler at %s: %s" % (scheduler, one_line(e)))
                try:
                    self.client.wait_for_workers(1, timeout=join_timeout)
                except (TimeoutError, getattr(distributed, "TimeoutError", TimeoutError), OSError):
                    raise ClusterError("no worker joined the Dask scheduler at %s in %d s (start some with "
                                       "`dask worker %s --nthreads 1`)" % (scheduler, join_timeout, scheduler))
        except ClusterError:
            self.close()
            raise
        except Exception as e:  # a malformed address, a local cluster that cannot start: one line
            self.close()
            raise ClusterError("cannot start the Dask client for %s: %s" %
                               (scheduler or "a local cluster of %d workers" % workers, one_line(e)))
        except BaseException:
            self.close()
            raise

    def close(self):
        if self.client is not None:
            self.client.close()
            self.client = None
        if self.cluster is not None:
            self.cluster.close()
            self.cluster = None

    def workers(self):
        return sorted(self.client.scheduler_info()["workers"])

    def cancel_event(self):
        import uuid
        return ClusterEvent("assignment1-cancel-" + uuid.uuid4().hex, client=self.client)

    def check_workers(self, server_cmd=None, evaluator_hint=None):
        """Runs worker_report on every worker: ClusterError with one line naming the first worker
        refused (its host and what it lacks or has other), else one line on the log and the reports."""
        commands = server_commands(server_cmd)
        expect = package_version()
        replies = self.client.run(worker_report, commands, evaluator_hint, on_error="return")
        if not replies:
            raise ClusterError("the Dask scheduler at %s has no worker" % self.address)
        reports, refused = [], []
        for addr in sorted(replies):
            r = replies[addr]
            if isinstance(r, BaseException):
                # A worker that cannot import this module sends its error wrapped: Exception("ModuleNotFoundError(...)").
                text = one_line(r) if type(r) is Exception else "%s: %s" % (type(r).__name__, one_line(r))
                why = "cannot run this package's check (%s): the worker's environment needs the workspace " \
                      "sourced (devel/setup.bash) and python3-distributed" % text
                refused.append("worker %s: %s" % (addr, why))
                continue
            r["address"] = addr
            reports.append(r)
            why = refusal(r, expect)
            if why:
                refused.append("worker %s on host %s %s" % (addr, r["host"], why))
        if refused:
            more = " (and %d more workers refused)" % (len(refused) - 1) if len(refused) > 1 else ""
            raise ClusterError(refused[0] + more)
        hosts = {}
        for r in reports:
            hosts[r["host"]] = hosts.get(r["host"], 0) + 1
        if self.log:
            print("cluster: %d workers at %s (%s), all with %s and %s%s" %
                  (len(reports), self.address, ", ".join("%s: %d" % kv for kv in sorted(hosts.items())),
                   describe(expect), EVALUATOR, " and the server command(s)" if commands else ""),
                  file=self.log, flush=True)
        self.checked[commands] = dict(expect, evaluator=evaluator_hint)
        return reports

    def _submit(self, fn, tasks, expect, commands):
        # The function through cloudpickle itself: Dask pickles a task's arguments by reference, so
        # a function of a module the workers cannot import (registered with
        # cloudpickle.register_pickle_by_value) would not reach them; an importable one still goes
        # by reference. pure=False: two equal tasks (the same mission twice) are two runs.
        import cloudpickle
        payload = cloudpickle.dumps(fn)
        return [self.client.submit(_call_pickled, payload, t, expect, commands, pure=False) for t in tasks]

    def _completed(self, handles):
        return self._distributed.as_completed(handles, loop=self.client.loop)

    def _outcome(self, f):
        if f.status == "finished":
            return f.result()
        try:  # the task's workers died too often (KilledWorker), or it was cancelled
            e = f.exception()
        except BaseException as cancelled:  # noqa: BLE001 - a cancelled future raises here
            e = cancelled
        return TaskFailed("?", "%s: %s" % (type(e).__name__, one_line(e)))

    def _cancel(self, handles):
        if self.client is not None:
            self.client.cancel([h for h in handles if not h.done()])

    def _wait(self, handles, seconds):
        # (distributed.wait would need a default client: this one is not, so that two runners can coexist)
        deadline = time.time() + seconds
        while time.time() < deadline and not all(h.done() for h in handles):
            time.sleep(0.1)


def address_problem(address):
    """Why `address` is not a Dask scheduler's (None when it is one): checked before a Client is
    made, whose half-made self would hang 40 s in its destructor on a malformed one."""
    m = re.fullmatch(r"(tcp|tls)://([^:/\s\[\]]+|\[[0-9a-fA-F:.]+\]):([0-9]{1,5})", address or "")
    if m and 0 < int(m.group(3)) < 65536:
        return None
    return "a Dask scheduler's address is tcp://HOST:PORT (or tls://HOST:PORT), not %r" % address


def make_runner(scheduler=None, workers=0, jobs=0, log=sys.stderr):
    """The runner for the command line's options: --scheduler ADDR, --workers N, or neither (this
    machine, `jobs` threads)."""
    if scheduler and workers:
        raise ClusterError("--scheduler and --workers exclude each other")
    if workers < 0:
        raise ClusterError("--workers wants a number >= 1")
    if scheduler and address_problem(scheduler):
        raise ClusterError(address_problem(scheduler))
    if scheduler or workers:
        return DaskRunner(scheduler=scheduler, workers=workers, log=log)
    return LocalRunner(jobs=jobs, log=log)


# ---------------------------------------------------------------------------------------------
# The in-process evaluation as tasks.

def evaluator_command(evaluator, out, first_seed, worlds, starts, law, detector, jobs, control_law=True):
    """evaluate_worlds' command line for seeds first_seed.. x starts into `out`, on `jobs` threads."""
    cmd = [evaluator, "--out", out, "--first-seed", str(first_seed), "--worlds", str(worlds), "--starts", str(starts),
           "--law", law, "--detector", detector, "--jobs", str(jobs)]
    return cmd if control_law else cmd + ["--no-control-law"]


def evaluate_chunk(evaluator_hint, first_seed, worlds, starts, law, detector, control_law=True):
    """evaluate_worlds on seeds first_seed.. (`worlds` of them, every start each), one thread, in
    a temporary folder of the machine it runs on: {"header": (runs', tables' header lines), "runs",
    "tables": their rows as written, "stderr": its lines but the progress}."""
    evaluator = find_evaluator(evaluator_hint)
    if evaluator is None:
        raise RuntimeError("no %s executable on %s" % (EVALUATOR, socket.gethostname()))
    with tempfile.TemporaryDirectory(prefix="evaluate_chunk_") as out:
        cmd = evaluator_command(evaluator, out, first_seed, worlds, starts, law, detector, 1, control_law)
        p = subprocess.run(cmd, capture_output=True, text=True)
        messages = [l for l in p.stderr.splitlines() if l.strip() and not l.endswith(" runs")]
        if p.returncode != 0:
            raise RuntimeError("%s exited with %d on seeds %d-%d: %s" % (
                EVALUATOR, p.returncode, first_seed, first_seed + worlds - 1, " | ".join(messages[-3:])))
        texts = []
        for name in (RUNS_CSV, TABLES_CSV):
            with open(os.path.join(out, name), newline="") as f:
                texts.append(f.read())
    heads = [t.split("\n", 1)[0] + "\n" for t in texts]
    rows = [t.split("\n", 1)[1] if "\n" in t else "" for t in texts]
    return {"header": heads, "runs": rows[0], "tables": rows[1], "stderr": messages}


def seed_chunks(first_seed, worlds, worlds_per_task=1):
    """(first seed, number of worlds) per task, in seed order."""
    k = max(1, worlds_per_task)
    return [(first_seed + i, min(k, worlds - i)) for i in range(0, worlds, k)]


def merge_chunks(chunks):
    """The runs.csv and tables.csv texts of chunks in seed order, as one evaluate_worlds run writes
    them: one header, then every run's rows in (seed, start) order."""
    heads = {tuple(c["header"]) for c in chunks}
    if len(heads) != 1:
        raise ClusterError("the chunks' CSV headers differ (workers with other code?): %s" % sorted(heads))
    (runs_head, tables_head), = heads
    return (runs_head + "".join(c["runs"] for c in chunks), tables_head + "".join(c["tables"] for c in chunks))


def run_inprocess(evaluator, first_seed, worlds, starts, law, detector, out_folder, runner, control_law=True,
                  worlds_per_task=1):
    """The in-process missions of seeds first_seed.. x starts into out_folder's runs.csv and
    tables.csv, exactly as `evaluate_worlds` writes them, whichever runner: a LocalRunner runs
    `evaluator` once on its threads; a DaskRunner sends each world (`worlds_per_task` of them) with
    all its starts as one task, and merges the rows in seed order. Returns {"tasks", "hosts": {host:
    tasks run}}; raises ClusterError (one line) if the evaluator fails or a task does."""
    os.makedirs(out_folder, exist_ok=True)
    if not runner.distributed:
        cmd = evaluator_command(evaluator, out_folder, first_seed, worlds, starts, law, detector, runner.jobs,
                                control_law)
        rc = subprocess.run(cmd).returncode
        if rc != 0:
            raise ClusterError("%s exited with %d" % (EVALUATOR, rc))
        return {"tasks": 1, "hosts": {socket.gethostname(): 1}}
    if () not in runner.checked:  # once a runner: evaluate's methods run one after the other on it
        runner.check_workers(evaluator_hint=evaluator)
    tasks = [(evaluator, s, n, starts, law, detector, control_law) for s, n in seed_chunks(first_seed, worlds,
                                                                                          worlds_per_task)]
    done = runner.map(evaluate_chunk, tasks, errors="raise", with_host=True,
                      label="worlds" if worlds_per_task == 1 else "tasks of %d worlds" % worlds_per_task)
    hosts = {}
    for host, chunk in done:
        hosts[host] = hosts.get(host, 0) + 1
        for line in chunk["stderr"]:  # e.g. a seed the generator cannot make, as evaluate_worlds says it
            print(line, file=sys.stderr)
    runs, tables = merge_chunks([chunk for _, chunk in done])
    for name, text in ((RUNS_CSV, runs), (TABLES_CSV, tables)):
        with open(os.path.join(out_folder, name), "w", newline="") as f:
            f.write(text)
    return {"tasks": len(tasks), "hosts": hosts}
