"""Where the evaluation's missions run: on this machine (a thread pool, or `evaluate_worlds`'s own
threads) or on the workers of a Dask distributed cluster (Debian's python3-distributed), and the
in-process evaluation split into tasks.

    runner = make_runner(scheduler="tcp://HOST:8786")   # or workers=N (a local cluster), or neither
    with runner:
        run_inprocess(evaluator, 20000, 200, 2, "centering", "circle_fit", "eval/default", runner)
        cancel = runner.cancel_event()
        rows = runner.map(server_eval.run_mission, [(cmd, seed, k, rtf, options, cancel) for ...],
                          errors="return", with_host=True, server_cmd=cmd, on_result=print_row, cancel=cancel)

`map` runs a picklable top-level function over a list of tasks (each a tuple of its positional
arguments) and returns the results in task order. Here: the runners' common part (Runner), this
machine's (LocalRunner), the choice between them (make_runner) and the in-process evaluation as
tasks. The Dask cluster's runner is assignment1.dask_cluster, the check of every worker
assignment1.worker_check; doc/distributed.md says how to start a cluster."""
import concurrent.futures
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time

from assignment1.worker_check import EVALUATOR, _own_refusal, find_evaluator, server_commands, worker_report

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


def make_runner(scheduler=None, workers=0, jobs=0, log=sys.stderr):
    """The runner for the command line's options: --scheduler ADDR, --workers N, or neither (this
    machine, `jobs` threads)."""
    if scheduler and workers:
        raise ClusterError("--scheduler and --workers exclude each other")
    if workers < 0:
        raise ClusterError("--workers wants a number >= 1")
    if not (scheduler or workers):
        return LocalRunner(jobs=jobs, log=log)
    from assignment1 import dask_cluster  # not at the top: it builds on this module's Runner
    if scheduler and dask_cluster.address_problem(scheduler):
        raise ClusterError(dask_cluster.address_problem(scheduler))
    return dask_cluster.DaskRunner(scheduler=scheduler, workers=workers, log=log)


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
