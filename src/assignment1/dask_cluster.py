"""The evaluation's missions on a Dask distributed cluster (Debian's python3-distributed):
DaskRunner, on a running scheduler's workers or on a local cluster of worker processes, and
ClusterEvent, a cancel event its tasks see. Every worker is checked first (`check_workers`, with
assignment1.worker_check): the host, this package's version and the executables the missions
need; a worker with other code or without them is refused with one line that names it. Made by
assignment1.worker_runs.make_runner for --scheduler or --workers; doc/distributed.md says how to
start a cluster."""
import logging
import re
import signal
import socket
import sys
import threading
import time

from assignment1.worker_check import EVALUATOR, describe, package_version, refusal, server_commands, worker_report
from assignment1.worker_runs import ClusterError, Runner, TaskFailed, _call, one_line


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


