"""assignment1.dask_cluster: the in-process evaluation on a local Dask cluster of 2 workers
(loopback) gives the CSV files of a plain evaluate_worlds run byte for byte, map keeps the task
order and reports a failed task, the worker check refuses what it should, Ctrl-C ends the tasks
cleanly, no worker process is left after the cluster closes, and `evaluate --workers` gives a
plain run's files. Needs the package built (evaluate_worlds in the devel space) and
python3-distributed."""
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import cloudpickle

from assignment1 import worker_check, worker_runs

# The workers cannot import this file (test/python is not on their path): its functions go by value.
cloudpickle.register_pickle_by_value(sys.modules[__name__])

FIRST_SEED, WORLDS, STARTS = 20000, 4, 2


def square_or_fail(x):
    if x == 3:
        raise ValueError("task %d fails on purpose" % x)
    time.sleep(0.05 * (5 - x))  # the later tasks finish first: the order must still be the tasks'
    return x * x


def pid():
    return os.getpid()


def until_cancelled(cancel, seconds):
    """A long task that ends when `cancel` is set, as server_eval.run_mission does."""
    end = time.time() + seconds
    while time.time() < end:
        if cancel.is_set():
            return "cancelled"
        time.sleep(0.05)
    return "not cancelled in %g s" % seconds


def alive(p):
    try:
        os.kill(p, 0)
    except ProcessLookupError:
        return False
    return True


class DaskClusterTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.evaluator = worker_check.find_evaluator()
        if cls.evaluator is None:
            raise AssertionError("no evaluate_worlds: build the package and source the workspace's devel/setup.bash")
        cls.tmp = tempfile.TemporaryDirectory(prefix="test_dask_cluster_")
        cls.runner = worker_runs.make_runner(workers=2, log=None)
        cls.worker_pids = sorted(cls.runner.client.run(pid).values())

    @classmethod
    def tearDownClass(cls):
        cls.runner.close()
        cls.tmp.cleanup()

    def test_a_cluster_of_two_local_workers(self):
        self.assertEqual(len(self.runner.workers()), 2)
        self.assertTrue(all(w.startswith("tcp://127.0.0.1:") for w in self.runner.workers()), self.runner.workers())
        self.assertEqual(len(set(self.worker_pids)), 2)
        self.assertNotIn(os.getpid(), self.worker_pids)

    def test_inprocess_evaluation_equals_a_plain_run(self):
        plain = os.path.join(self.tmp.name, "plain")
        os.makedirs(plain)
        subprocess.run([self.evaluator, "--out", plain, "--first-seed", str(FIRST_SEED), "--worlds", str(WORLDS),
                        "--starts", str(STARTS), "--jobs", "2"], check=True, stderr=subprocess.DEVNULL)
        dask_out = os.path.join(self.tmp.name, "dask")
        info = worker_runs.run_inprocess(self.evaluator, FIRST_SEED, WORLDS, STARTS, "centering", "circle_fit", dask_out,
                                     self.runner)
        self.assertEqual(info["tasks"], WORLDS)  # one task per world
        for name, rows in (("runs.csv", WORLDS * STARTS), ("tables.csv", None)):
            with open(os.path.join(plain, name)) as f:
                expected = f.read()
            with open(os.path.join(dask_out, name)) as f:
                got = f.read()
            lines = expected.splitlines()
            if rows is not None:
                self.assertEqual(len(lines), 1 + rows)
            self.assertGreater(len(lines), WORLDS)
            # Every column is deterministic (sim time, not wall time): the files are the same bytes.
            self.assertEqual(got, expected, name)

    def test_map_keeps_the_task_order_and_reports_a_failed_task(self):
        got = self.runner.map(square_or_fail, [(x,) for x in range(5)], errors="return", with_host=True)
        self.assertEqual([r for _, r in got if not isinstance(r, worker_runs.TaskFailed)], [0, 1, 4, 16])
        host, failed = got[3]
        self.assertIsInstance(failed, worker_runs.TaskFailed)
        self.assertIn("ValueError: task 3 fails on purpose", failed.reason)
        self.assertTrue(host)
        with self.assertRaises(worker_runs.ClusterError) as e:
            self.runner.map(square_or_fail, [(x,) for x in range(5)])
        self.assertIn("task 3 fails on purpose", str(e.exception))
        self.assertEqual(len(str(e.exception).splitlines()), 1)

    def test_a_cancel_event_reaches_the_tasks(self):
        cancel = self.runner.cancel_event()
        threading.Timer(1.0, cancel.set).start()
        started = time.time()
        self.assertEqual(self.runner.map(until_cancelled, [(cancel, 30), (cancel, 30)]), ["cancelled", "cancelled"])
        self.assertLess(time.time() - started, 15)

    def test_ctrl_c_sets_the_event_and_lets_the_running_tasks_end(self):
        cancel, seen = self.runner.cancel_event(), []

        def on_result(i, host, result):  # Ctrl-C as the first task ends: the other still runs
            seen.append((i, result))
            if len(seen) == 1:
                raise KeyboardInterrupt

        with self.assertRaises(KeyboardInterrupt):
            self.runner.map(until_cancelled, [(cancel, 0), (cancel, 30)], on_result=on_result, cancel=cancel)
        self.assertTrue(cancel.is_set())
        self.assertEqual(sorted(seen), [(0, "not cancelled in 0 s"), (1, "cancelled")])

    def test_the_workers_check_refuses_a_missing_server_command(self):
        reports = self.runner.check_workers(server_cmd="rosrun assignment1 evaluate_worlds --help")
        self.assertEqual(len(reports), 2)
        self.assertEqual({r["evaluator"] for r in reports}, {self.evaluator})
        with self.assertRaises(worker_runs.ClusterError) as e:
            self.runner.check_workers(server_cmd="rosrun assignment1 no_such_node")
        self.assertIn("lacks the node no_such_node of package assignment1", str(e.exception))
        self.assertIn("127.0.0.1", str(e.exception))

    def test_z_no_worker_process_is_left_after_close(self):  # "z": the last test of the class, it closes it
        self.runner.close()
        deadline = time.time() + 20
        while any(alive(p) for p in self.worker_pids) and time.time() < deadline:
            time.sleep(0.2)
        self.assertEqual([p for p in self.worker_pids if alive(p)], [])


CTRL_C_CHILD = """
import os, signal, sys, time
from assignment1 import worker_runs

def until_cancelled(cancel, path):  # (in __main__: the workers get it by value)
    end = time.time() + 60
    while time.time() < end:
        if cancel.is_set():
            open(path, "w").write("ended")
            return "cancelled"
        time.sleep(0.05)
    return "not cancelled"

if __name__ == "__main__":
    signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal, even if started in the background
    with worker_runs.make_runner(workers=2, log=None) as runner:
        cancel = runner.cancel_event()
        print("workers", *runner.client.run(os.getpid).values(), flush=True)
        try:
            runner.map(until_cancelled, [(cancel, os.path.join(sys.argv[1], "task%d" % i)) for i in range(2)],
                       cancel=cancel, on_result=lambda i, host, r: print("result", i, r, flush=True))
        except KeyboardInterrupt:
            print("interrupted", flush=True)
    print("closed", flush=True)
"""


class CtrlCTest(unittest.TestCase):
    def test_ctrl_c_to_the_process_group_ends_the_tasks_cleanly(self):
        # A terminal's Ctrl-C goes to every process of the group, the local workers too: they must
        # leave it to the client, which sets the cancel event and lets the running tasks end.
        with tempfile.TemporaryDirectory(prefix="test_dask_cluster_ctrl_c_") as tmp:
            script = os.path.join(tmp, "child.py")
            with open(script, "w") as f:
                f.write(CTRL_C_CHILD)
            child = subprocess.Popen([sys.executable, script, tmp], stdout=subprocess.PIPE, text=True,
                                     start_new_session=True)
            try:
                workers = [int(p) for p in child.stdout.readline().split()[1:]]
                self.assertEqual(len(workers), 2)
                time.sleep(1.5)  # the tasks run
                os.killpg(child.pid, signal.SIGINT)
                out, _ = child.communicate(timeout=60)
            finally:
                if child.poll() is None:
                    os.killpg(child.pid, signal.SIGKILL)
            self.assertEqual(sorted(out.split("\n")[:-1]), ["closed", "interrupted", "result 0 cancelled",
                                                             "result 1 cancelled"], out)
            self.assertEqual(sorted(os.listdir(tmp)), ["child.py", "task0", "task1"])
            deadline = time.time() + 20
            while any(alive(p) for p in workers) and time.time() < deadline:
                time.sleep(0.2)
            self.assertEqual([p for p in workers if alive(p)], [])


class EvaluateCommandTest(unittest.TestCase):
    """`rosrun assignment1 evaluate` itself: --workers 2 gives a plain run's files, and the
    cluster's options are checked before anything runs."""

    def evaluate(self, *args):
        return subprocess.run(["rosrun", "assignment1", "evaluate", "--first-seed", str(FIRST_SEED), "--worlds",
                               str(WORLDS), "--starts", str(STARTS), "--methods", "default", *args],
                              capture_output=True, text=True, timeout=300)

    def test_two_workers_give_the_plain_runs_files(self):
        with tempfile.TemporaryDirectory() as plain, tempfile.TemporaryDirectory() as dask:
            p = self.evaluate("--out", plain)
            self.assertEqual(p.returncode, 0, p.stderr[-2000:])
            d = self.evaluate("--out", dask, "--workers", "2")
            self.assertEqual(d.returncode, 0, d.stderr[-2000:])
            self.assertIn("on the Dask cluster: ", d.stdout)
            for name in ("runs.csv", "tables.csv"):
                with open(os.path.join(plain, "default", name), "rb") as a, \
                        open(os.path.join(dask, "default", name), "rb") as b:
                    self.assertEqual(a.read(), b.read(), name)

    def test_bad_cluster_options_are_one_line(self):
        with tempfile.TemporaryDirectory() as out:
            for args in (["--workers", "-1"], ["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"],
                         ["--workers", "2", "--nodes", "1"], ["--scheduler", ""], ["--scheduler", "tcp://host:x"],
                         ["--scheduler", "http://127.0.0.1:8786"], ["--server", "echo 'unclosed"]):
                p = self.evaluate("--out", out, *args)
                self.assertEqual(p.returncode, 2, args)
                self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
                self.assertTrue(p.stderr.startswith("evaluate: "), p.stderr)


if __name__ == "__main__":
    unittest.main()
