#!/usr/bin/python3
"""`rosrun assignment1 evaluate --server CMD` as a user runs it: this package's server scored on
generated worlds; servers that exit, never serve, never accept or never end each give failed
rows with their reason while the run goes on; Ctrl-C ends it; and after each, no process of the
run is left (ps, and every process's environment)."""
import csv
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import rostest

FAULTY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "faulty_info_server.py")
OUR_SERVER = "rosrun assignment1 assignment1_server"


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class ServerEvalTest(unittest.TestCase):
    def setUp(self):
        # Every temporary folder of the run is made in this one (TMPDIR), so its processes can
        # be told from anyone else's: their command lines name it (ROS logs) and their
        # environment holds it.
        self.tag = tempfile.mkdtemp(prefix="server_eval_test_")
        self.out = os.path.join(self.tag, "out")
        self.env = dict(os.environ, TMPDIR=self.tag)

    def tearDown(self):
        shutil.rmtree(self.tag, ignore_errors=True)

    def faulty(self, mode):
        return "%s %s %s %s" % (sys.executable, FAULTY, mode, self.tag)

    def evaluate(self, *args, timeout=240):
        return subprocess.run(["rosrun", "assignment1", "evaluate", "--out", self.out, "--rtf", "5"] + list(args),
                              env=self.env, capture_output=True, text=True, timeout=timeout)

    def leftovers(self):
        """The processes of this run still there: by ps, and by their environment."""
        ps = subprocess.run(["ps", "-eo", "pid,args"], capture_output=True, text=True).stdout.splitlines()
        left = [l for l in ps if self.tag in l and " ps -eo" not in l]
        needle = ("TMPDIR=" + self.tag).encode()
        for name in os.listdir("/proc"):
            try:
                with open("/proc/%s/environ" % name, "rb") as f:
                    if name.isdigit() and needle in f.read():
                        with open("/proc/%s/stat" % name) as g:
                            if g.read().rsplit(")", 1)[1].split()[0] != "Z":
                                left.append("pid %s (by its environment)" % name)
            except OSError:
                pass
        return left

    def assert_nothing_left(self):
        self.assertEqual(self.leftovers(), [], "processes outlived their missions")

    def server_rows(self, label):
        return rows(os.path.join(self.out, label, "runs.csv")), rows(os.path.join(self.out, label, "tables.csv"))

    def test_our_server_scored_and_failing_servers_reasoned(self):
        proc = self.evaluate("--server", OUR_SERVER, "--server", "false", "--server", self.faulty("silent"),
                             "--worlds", "2", "--server-timeout", "5", "--jobs", "3")  # our two side by side
        self.assertEqual(proc.returncode, 0, proc.stderr[-3000:])
        self.assert_nothing_left()
        runs, tables = self.server_rows("server1")
        self.assertEqual([(r["seed"], r["start"]) for r in runs], [("20000", "0"), ("20001", "0")])
        for r in runs:
            self.assertEqual((r["state"], r["reason"], r["feedback_ok"], r["collisions"], r["false"]),
                             ("SUCCEEDED", "", "1", "0", "0"), r)
            self.assertEqual(r["found"], r["tables_in_view"], r)
            self.assertGreater(int(r["found"]), 0, r)
            self.assertLessEqual(float(r["max_error"]), 0.02, r)
            self.assertEqual((r["host"], r["server"], r["result_frame"]), (socket.gethostname(), OUR_SERVER,
                                                                            "base_link"))
            self.assertGreater(float(r["achieved_rtf"]), 1.0, r)  # paced, not in lockstep
            mine = [t for t in tables if t["seed"] == r["seed"] and t["table"] != "-1"]
            self.assertEqual(len(mine), int(r["tables"]))
            self.assertEqual(sum(t["found"] == "1" for t in mine if t["in_view"] == "1"), int(r["found"]))
        for label, state, reason in (("server2", "EXITED", "the server exited with code 1 before the result"),
                                     ("server3", "NO_SERVER", "no Info action server at /info within 5 s")):
            runs, tables = self.server_rows(label)
            self.assertEqual([(r["seed"], r["state"], r["reason"]) for r in runs],
                             [("20000", state, reason), ("20001", state, reason)], label)
            self.assertFalse(any(t["found"] == "1" for t in tables))
        with open(os.path.join(self.out, "summary.txt")) as f:
            summary = f.read()
        self.assertIn("side by side:", summary)
        self.assertIn("server2: false", summary)
        for label in ("server1", "server2", "server3"):
            self.assertTrue(os.path.exists(os.path.join(self.out, label, "evaluation.png")), label)

    def test_a_goal_never_accepted_or_never_ended(self):
        proc = self.evaluate("--server", self.faulty("ignore"), "--server", self.faulty("stall"), "--worlds", "1",
                             "--accept-timeout", "3", "--time-limit", "30", "--jobs", "2")
        self.assertEqual(proc.returncode, 0, proc.stderr[-3000:])
        self.assert_nothing_left()
        for label, state, reason in (("server1", "NOT_ACCEPTED", "the server did not accept the goal within 3 s"),
                                     ("server2", "NO_RESULT", "no result within 30 s of sim time")):
            runs, _ = self.server_rows(label)
            self.assertEqual([(r["state"], r["reason"]) for r in runs], [(state, reason)], label)

    def test_ctrl_c_ends_every_process(self):
        cmd = ["rosrun", "assignment1", "evaluate", "--out", self.out, "--rtf", "5", "--worlds", "1",
               "--server", self.faulty("stall"), "--time-limit", "1000"]
        proc = subprocess.Popen(cmd, env=self.env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            # The stalling server's own process (evaluate's command line names it too, from the start).
            server = self.faulty("stall")
            running = lambda: any(l.split(None, 1)[-1].startswith(server) for l in self.leftovers())  # noqa: E731
            deadline = time.time() + 90
            while time.time() < deadline and not running():
                time.sleep(0.5)
            self.assertTrue(running(), "the server never ran")
            time.sleep(2.0)  # its goal out
            proc.send_signal(signal.SIGINT)
            _, err = proc.communicate(timeout=40)
        finally:
            if proc.poll() is None:
                proc.kill()
        self.assertEqual(proc.returncode, 130, err[-2000:])
        self.assert_nothing_left()

    def test_bad_arguments_are_one_line(self):
        for args, why in ((["--server", OUR_SERVER, "--rtf", "0"], "--rtf must be a finite number > 0"),
                          (["--server", OUR_SERVER, "--rtf", "-2"], "--rtf must be a finite number > 0"),
                          (["--server", " "], "--server needs a command")):
            proc = subprocess.run(["rosrun", "assignment1", "evaluate", "--out", self.out] + args, env=self.env,
                                  capture_output=True, text=True, timeout=60)
            self.assertEqual(proc.returncode, 2, args)
            self.assertEqual(len(proc.stderr.strip().splitlines()), 1, proc.stderr)
            self.assertIn(why, proc.stderr)


if __name__ == "__main__":
    rostest.rosrun("assignment1", "server_eval", ServerEvalTest)
