#!/usr/bin/python3
"""Figures (not pass/fail) of the evaluation's throughput on this machine, run by
tools/bench_evaluate: missions per hour in-process (evaluate_worlds on its threads, then on a
local Dask cluster of 1 and 2 workers, one world a task) and how that scales from 1 to 2 workers;
with --server, a server's missions per hour at each --rtf (assignment1.server_eval, as
`evaluate --server` runs them). It says what else ran on the machine meanwhile."""
import argparse
import os
import resource
import shutil
import socket
import subprocess
import sys
import tempfile
import time

from assignment1 import worker_check, worker_runs


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def machine_busy():
    """Seconds of CPU the whole machine has spent (every process, every core), from /proc/stat."""
    with open("/proc/stat") as f:
        fields = [int(v) for v in f.readline().split()[1:]]
    user, nice, system, idle, iowait, irq, softirq, steal = (fields + [0] * 8)[:8]
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def own_cpu():
    t = os.times()
    return t.user + t.system + children_cpu()


class Others:
    """The CPU that other processes took while a measurement ran: the machine's less this one's."""

    def __init__(self):
        self.busy, self.own, self.t = machine_busy(), own_cpu(), time.time()

    def text(self):
        others = max(0.0, machine_busy() - self.busy - (own_cpu() - self.own))
        return "other processes meanwhile: %.1f cores on average" % (others / max(1e-6, time.time() - self.t))


def machine_line():
    load = os.getloadavg()
    busy = []
    try:  # a 2 s sample of the processes by CPU
        top = subprocess.run(["top", "-b", "-n", "2", "-d", "2", "-w", "200"], capture_output=True, text=True).stdout
        last = top.split("\n\n\n")[-1] if "\n\n\n" in top else top
        rows = [l.split() for l in last.splitlines() if l.strip() and l.split()[0].isdigit()]
        busy = ["%s %s%%" % (r[-1], r[8]) for r in rows if len(r) >= 12 and float(r[8].replace(",", ".")) >= 10][:5]
    except (OSError, ValueError, IndexError):
        pass
    return "load average %.2f %.2f %.2f (1, 5, 15 min); processes above 10 %% of a core now: %s" % (
        load[0], load[1], load[2], ", ".join(busy) or "none")


def per_hour(n, seconds):
    return 3600.0 * n / seconds if seconds > 0 else float("nan")


def inprocess(a, evaluator, out):
    missions = a.worlds * a.starts
    print("== in-process mission (evaluate_worlds, law centering, detector circle_fit), seeds %d-%d x %d starts: "
          "%d missions" % (a.first_seed, a.first_seed + a.worlds - 1, a.starts, missions))
    figures, files = {}, {}
    for label, kw in [("plain (evaluate_worlds, %d threads)" % (os.cpu_count() or 1), {})] + \
            [("--workers %d (local Dask cluster, a world a task)" % n, {"workers": n}) for n in a.workers]:
        folder = os.path.join(out, "w%d" % kw.get("workers", 0))
        others = Others()
        cpu0, t0 = children_cpu(), time.time()
        with worker_runs.make_runner(log=None, **kw) as runner:
            t1 = time.time()
            if runner.distributed:
                runner.check_workers(evaluator_hint=evaluator)
            t2 = time.time()
            worker_runs.run_inprocess(evaluator, a.first_seed, a.worlds, a.starts, "centering", "circle_fit", folder,
                                  runner)
            t3 = time.time()
        t4 = time.time()
        cpu = children_cpu() - cpu0
        figures[label] = t3 - t2
        files[label] = [open(os.path.join(folder, f), "rb").read() for f in ("runs.csv", "tables.csv")]
        print("%-52s %6.0f missions/h (%.1f s for the missions; %.1f s with the cluster's start %.1f s, check %.1f s "
              "and close %.1f s: %.0f missions/h); CPU of the child processes (the workers' start too) %.2f s a mission; %s" %
              (label, per_hour(missions, t3 - t2), t3 - t2, t4 - t0, t1 - t0, t2 - t1, t4 - t3,
               per_hour(missions, t4 - t0), cpu / missions, others.text()))
    plain = next(iter(files.values()))
    for label, f in list(files.items())[1:]:
        print("%-52s runs.csv and tables.csv %s the plain run's" % (label, "identical to" if f == plain else
                                                                     "DIFFER FROM"))
    labels = list(figures)
    if len(labels) >= 3:
        one, two = figures[labels[1]], figures[labels[2]]
        print("scaling, 1 -> %d workers: %.2fx the missions per hour (ideal %dx)" % (a.workers[1], one / two,
                                                                                   a.workers[1]))


def server(a, out):
    try:
        from assignment1 import server_eval
    except ImportError:
        print("== --server: skipped (this checkout has no assignment1.server_eval)")
        return
    missions = a.server_missions
    print("== --server %r (assignment1.server_eval.run_mission), %d missions %d at a time (%s), seeds %d.., start 0" %
          (a.server, missions, a.server_jobs, "a local Dask cluster" if a.server_dask else "a thread pool", a.first_seed))
    for rtf in a.rtf:
        others = Others()
        cpu0, t0 = children_cpu(), time.time()
        kw = {"workers": a.server_jobs} if a.server_dask else {"jobs": a.server_jobs}
        with worker_runs.make_runner(log=None, **kw) as runner:
            rows = runner.map(server_eval.run_mission, [(a.server, a.first_seed + i, 0, rtf, {}) for i in range(missions)],
                              errors="return", server_cmd=a.server)
        wall, cpu = time.time() - t0, children_cpu() - cpu0
        runs = [r["run"] for r in rows if isinstance(r, dict)]
        states = {}
        for r in runs:
            states[r["state"]] = states.get(r["state"], 0) + 1
        mission_wall = sorted(float(r["mission_wall_s"]) for r in runs if r.get("mission_wall_s"))
        achieved = sorted(float(r["achieved_rtf"]) for r in runs if r.get("achieved_rtf"))
        print("rtf %-4g %6.0f missions/h (%d missions in %.0f s, %d at a time; %s); a mission %.0f s of wall time "
              "(median), achieved rtf %s, CPU of the child processes %.1f s a mission; %s" %
              (rtf, per_hour(missions, wall), missions, wall, a.server_jobs,
               ", ".join("%d %s" % (n, s) for s, n in sorted(states.items())),
               mission_wall[len(mission_wall) // 2] if mission_wall else float("nan"),
               "%.2f" % achieved[len(achieved) // 2] if achieved else "-", cpu / missions, others.text()))
        failed = [r["reason"] for r in runs if r["state"] != "SUCCEEDED"] + [str(r) for r in rows if not isinstance(r, dict)]
        if failed:
            print("  a failure's reason: %s" % failed[0])


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--first-seed", type=int, default=20000)
    p.add_argument("--worlds", type=int, default=20)
    p.add_argument("--starts", type=int, default=2)
    p.add_argument("--workers", default="1,2", help="the local clusters' sizes (default 1,2)")
    p.add_argument("--no-inprocess", action="store_true", help="only the server's missions")
    p.add_argument("--server", default="", help="also a server command's missions, e.g. 'rosrun assignment1 server'")
    p.add_argument("--rtf", default="1,3", help="the server missions' real-time factors (default 1,3)")
    p.add_argument("--server-missions", type=int, default=2, help="server missions per rtf (default 2)")
    p.add_argument("--server-jobs", type=int, default=2, help="server missions at a time (default 2)")
    p.add_argument("--server-dask", action="store_true", help="the server's missions on a local Dask cluster of "
                   "--server-jobs workers (default: a thread pool)")
    a = p.parse_args()
    a.workers = [int(w) for w in a.workers.split(",") if w]
    a.rtf = [float(r) for r in a.rtf.split(",") if r]
    evaluator = worker_check.find_evaluator()
    if evaluator is None:
        sys.exit("bench_evaluate: no evaluate_worlds: build the package and source devel/setup.bash")
    out = tempfile.mkdtemp(prefix="bench_evaluate_")
    try:
        print("== machine: %s, %d cores; %s" % (socket.gethostname(), os.cpu_count() or 1, machine_line()))
        if not a.no_inprocess:
            inprocess(a, evaluator, out)
        if a.server:
            server(a, out)
        print("== after: %s" % machine_line())
    finally:
        shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    main()
