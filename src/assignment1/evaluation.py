"""The mission over generated worlds, for the default methods and the report's side by side.

  rosrun assignment1 evaluate --worlds 200 --starts 1 --out eval/

Each method runs `evaluate_worlds` (the mission in-process on the code the nodes run, one
thread per core) on the same worlds and starts, then this script writes, per method, its
runs.csv and tables.csv, and for all of them summary.txt, summary.json and evaluation.png
(drawn with python3-matplotlib, a dependency of the package). With --nodes K, the first K
worlds also run on the nodes (`roslaunch mission.launch rtf:=0`, in lockstep), and the summary
says whether they agree with the in-process runs.

  rosrun assignment1 evaluate --server "rosrun assignment1 assignment1_server" --worlds 3 --rtf 5 --out eval/

With --server CMD (repeatable), each world x start is a mission of CMD instead, any command that
starts an Info action server at /info: a fresh master, the simulator and move_base_lite paced at
--rtf, CMD, the seed's goal (assignment1.server_eval); per server the same files, and a
side-by-side summary of the servers.

  rosrun assignment1 evaluate --workers 2 ...   |   --scheduler tcp://HOST:8786 ...

Either way, with --workers N (a local Dask cluster) or --scheduler ADDR (a running one), the
missions go to Dask workers (assignment1.worker_runs, doc/distributed.md): the in-process runs.csv and
tables.csv are the same bytes as a plain run's; a --server row names the host that ran it."""
import argparse
import csv
import json
import math
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from assignment1.cli import OneLineParser
from assignment1.scoring import TrueTable, score_tables
from assignment1 import dask_cluster, executables, server_eval, server_eval_scoring, worker_runs

METHODS = {"default": ("centering", "circle_fit"), "report": ("report", "report")}
TARGETS = "targets for the default methods: success 100 %, 0 collisions, recall 1.0, precision 1.0, p95 error <= 2 cm"


def fail(why, code=2):
    print("evaluate: " + why, file=sys.stderr)
    sys.exit(code)


SCRIPT_DIR = None  # the folder of the command's script, set by main()


def executable(name):
    """A package executable: beside the command's script in the workspace, or found by rospack."""
    path = executables.find(name, SCRIPT_DIR)
    if path is None:
        fail("cannot find the %s executable: build the package and source devel/setup.bash" % name, 1)
    return path


def percentile(values, p):
    if not values:
        return float("nan")
    s = sorted(values)
    k = (len(s) - 1) * p / 100.0
    lo, hi = int(math.floor(k)), int(math.ceil(k))
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def count(value):
    """An integer column; empty (not known, e.g. no simulator to count collisions) counts 0."""
    return int(value) if value not in ("", None) else 0


def summarize(runs, tables):
    """The figures of runs.csv and tables.csv rows (as read back, strings), whichever way they ran:
    in-process, or a server's missions (whose failures are grouped by their `reason`)."""
    n = len(runs)
    ok = sum(r["state"] == "SUCCEEDED" for r in runs)
    in_view = sum(count(r["tables_in_view"]) for r in runs)
    found = sum(count(r["found"]) for r in runs)
    true_reports = found + sum(count(r["found_out_of_view"]) for r in runs)
    false = sum(count(r["false"]) for r in runs)
    errors = [float(t["error"]) for t in tables if t["found"] == "1" and t["in_view"] == "1"]
    failures = {}
    for r in runs:
        if r["state"] != "SUCCEEDED":
            reason = re.sub(r"[-0-9.]+", "N", r.get("reason") or r["text"])[:90]
            failures[reason] = failures.get(reason, 0) + 1
    return {
        "runs": n,
        "success_rate": ok / n if n else float("nan"),
        "collisions": sum(count(r["collisions"]) for r in runs),
        "runs_with_collisions": sum(count(r["collisions"]) > 0 for r in runs),
        "recall": found / in_view if in_view else float("nan"),
        "precision": true_reports / (true_reports + false) if true_reports + false else float("nan"),
        "false_tables": false,
        "error_p50_m": percentile(errors, 50),
        "error_p95_m": percentile(errors, 95),
        "error_max_m": max(errors) if errors else float("nan"),
        "sim_time_p50_s": percentile([float(r["sim_s"]) for r in runs if r["sim_s"]], 50),
        "failures": dict(sorted(failures.items(), key=lambda kv: -kv[1])),
    }


def summary_lines(label, s):
    lines = ["%s: %d runs, success %.1f %%, %d collisions (in %d runs), recall %.3f, precision %.3f "
             "(%d false tables), centre error p50 %.1f mm, p95 %.1f mm, max %.1f mm, sim time p50 %.0f s" %
             (label, s["runs"], 100 * s["success_rate"], s["collisions"], s["runs_with_collisions"], s["recall"],
              s["precision"], s["false_tables"], 1000 * s["error_p50_m"], 1000 * s["error_p95_m"],
              1000 * s["error_max_m"], s["sim_time_p50_s"])]
    for reason, n in s["failures"].items():
        lines.append("  %4d x %s" % (n, reason))
    return lines


def label_axes(ax, xlabel, ylabel, title, grid="both"):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis=grid)


def plot(out, results, detail=None):
    """evaluation.png in `out`: results is {label: (runs, tables)}; `detail` the label whose
    centre errors the middle panel shows (default: "default", else the first)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("evaluate: no plot: python3-matplotlib is not installed (tools/install_deps installs it)",
              file=sys.stderr)
        return None
    fig, axes = plt.subplots(1, 3, figsize=(18, 5.5))
    ax = axes[0]
    for (label, (runs, _)), marker, dx in zip(results.items(), "o^", (-0.004, 0.004)):
        for good, colour in ((True, "tab:green"), (False, "tab:red")):
            pts = [(float(r["corridor_width"]) + dx, sum(abs(float(b)) for b in r["bends_deg"].split()))
                   for r in runs if r["corridor_width"] and (r["state"] == "SUCCEEDED" and r["collisions"] == "0") == good]
            if pts:
                ax.scatter(*zip(*pts), c=colour, marker=marker, s=22, alpha=0.7,
                           label="%s: %s (%d)" % (label, "succeeded" if good else "failed", len(pts)))
    label_axes(ax, "corridor clear width [m]", "sum of |bends| [deg]", "Missions: success without collision, per world")

    ax = axes[1]
    detail = detail or ("default" if "default" in results else next(iter(results)))
    runs, tables = results[detail]
    found = [t for t in tables if t["found"] == "1" and t["in_view"] == "1"]
    if found:
        sc = ax.scatter([float(t["range_from_pose_b"]) for t in found], [1000 * float(t["error"]) for t in found],
                        c=[float(t["radius"]) for t in found], cmap="viridis", s=14, vmin=0.1, vmax=0.4)
        fig.colorbar(sc, ax=ax, label="table radius [m]")
    ax.axhline(20, color="tab:red", ls="--", lw=1, label="target: 20 mm")
    label_axes(ax, "range from Pose_B [m]", "centre error [mm]",
               "Tables in clear view, found: centre error (%s)" % ("default methods" if detail == "default" else detail))

    ax = axes[2]
    bands = [(0.10, 0.15), (0.15, 0.20), (0.20, 0.25), (0.25, 0.30), (0.30, 0.35), (0.35, 0.401)]
    width = 0.8 / max(1, len(results))
    for i, (label, (_, tables)) in enumerate(results.items()):
        recall = []
        for lo, hi in bands:
            band = [t for t in tables if t["in_view"] == "1" and lo <= float(t["radius"] or 0) < hi]
            recall.append(sum(t["found"] == "1" for t in band) / len(band) if band else 0.0)
        ax.bar([k + (i - (len(results) - 1) / 2) * width for k in range(len(bands))], recall, width, label=label)
    ax.set_xticks(range(len(bands)))
    ax.set_xticklabels(["%.2f-%.2f" % (lo, min(hi, 0.4)) for lo, hi in bands])
    ax.set_ylim(0, 1.05)
    label_axes(ax, "table radius [m]", "recall (tables in clear view from Pose_B)", "Detection recall by table size",
               grid="y")
    fig.tight_layout()
    path = os.path.join(out, "evaluation.png")
    fig.savefig(path, dpi=90)
    return path


def run_on_nodes(world_yaml, pose_b, start):
    """One mission on the nodes in lockstep (mission.launch rtf:=0) on a master of its own on a
    free port: (state, collisions, tables)."""
    port = server_eval.free_port()
    env = dict(os.environ, ROS_HOME=tempfile.mkdtemp(prefix="evaluate_ros_"))
    env["ROS_MASTER_URI"] = "http://localhost:%d" % port
    env["ROS_LOG_DIR"] = os.path.join(env["ROS_HOME"], "log")  # where the simulator's last line is read
    args = ["roslaunch", "-p", str(port), "assignment1", "mission.launch", "rtf:=0", "json:=true", "result_frame:=map",
            "world:=" + world_yaml, "x:=%.4f" % pose_b[0], "y:=%.4f" % pose_b[1], "yaw:=%.4f" % math.degrees(pose_b[2]),
            "start_x:=%.4f" % start[0], "start_y:=%.4f" % start[1], "start_yaw_deg:=%.4f" % math.degrees(start[2])]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=900, env=env)
    out = next((json.loads(l) for l in proc.stdout.splitlines() if l.startswith('{"state"')), None)
    collisions = None
    for root, _, files in os.walk(os.path.join(env["ROS_HOME"], "log")):
        for name in files:
            if name.startswith("simulator") and name.endswith("stdout.log"):
                m = re.findall(r"(\d+) collisions", open(os.path.join(root, name)).read())
                collisions = int(m[-1]) if m else collisions
    shutil.rmtree(env["ROS_HOME"], ignore_errors=True)
    if out is None:
        return "NO RESULT", collisions, []
    return out["state"], collisions, [(o["x"], o["y"]) for o in out["obstacles"]]


def compare_on_nodes(out, first_seed, count, runs, tables):
    """The first `count` worlds (start 0) on the nodes, as many at once as there are cores: do
    they agree with the in-process runs?"""
    import concurrent.futures

    def one(k):
        seed = first_seed + k
        path = os.path.abspath(os.path.join(out, "worlds", "%d.yaml" % seed))  # the nodes run elsewhere
        try:
            w = server_eval_scoring.generate_world(seed, path, SCRIPT_DIR or "")
        except RuntimeError as e:
            return False, str(e)
        row = next(r for r in runs if int(r["seed"]) == seed and r["start"] == "0")
        state, collisions, found = run_on_nodes(path, w["mission"]["pose_b"], w["robot"]["start"])
        # As the in-process figure (eval::scoreTables): the tables in clear view count.
        in_view = {int(t["table"]) for t in tables if int(t["seed"]) == seed and t["start"] == "0" and t["in_view"] == "1"}
        score = score_tables(found, [TrueTable(tuple(c["center"]), i in in_view)
                                     for i, c in enumerate(w.get("cylinders", []))])
        reported = int(row["found"]) + int(row["found_out_of_view"]) + int(row["false"])
        same = state == row["state"] and collisions == int(row["collisions"]) and len(found) == reported
        return same, ("seed %d: in-process %s, %s collisions, %d tables (max error %.1f mm); nodes %s, %s collisions, "
                      "%d tables (max error %.1f mm)%s" %
                      (seed, row["state"], row["collisions"], reported, 1000 * float(row["max_error"]), state, collisions,
                       len(found), 1000 * score.max_error, "" if same else "  <- differs"))

    os.makedirs(os.path.join(out, "worlds"), exist_ok=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        done = list(pool.map(one, range(count)))
    return ["on the nodes (lockstep, rtf 0), the first %d worlds: %d agree with the in-process runs "
            "(same state, collisions and number of tables)" % (count, sum(same for same, _ in done))] + \
        ["  " + line for _, line in done]


def write_csv(path, columns, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: "" if r.get(k) is None else r[k] for k in columns})


def server_extras(runs):
    """What only a server's missions have: the feedback check, wall time, the pace achieved."""
    rtfs = [float(r["achieved_rtf"]) for r in runs if r["achieved_rtf"]]
    walls = [float(r["mission_wall_s"]) for r in runs if r["mission_wall_s"]]
    return {
        "feedback_ok": sum(r["feedback_ok"] == "1" for r in runs),
        "achieved_rtf_p50": percentile(rtfs, 50),
        "achieved_rtf_min": min(rtfs) if rtfs else float("nan"),
        "mission_wall_p50_s": percentile(walls, 50),
        "mission_wall_s": sum(walls),
        "hosts": sorted({r["host"] for r in runs}),
    }


SIDE_BY_SIDE = [("runs", "%d", "runs"), ("succeeded", "%.1f %%", "success_rate", 100), ("collisions", "%d", "collisions"),
                ("recall", "%.3f", "recall"), ("precision", "%.3f", "precision"), ("false tables", "%d", "false_tables"),
                ("centre error p95 [mm]", "%.1f", "error_p95_m", 1000), ("centre error max [mm]", "%.1f", "error_max_m", 1000),
                ("feedback in order", "%d", "feedback_ok"), ("sim time p50 [s]", "%.1f", "sim_time_p50_s"),
                ("achieved rtf p50", "%.2f", "achieved_rtf_p50"), ("achieved rtf min", "%.2f", "achieved_rtf_min"),
                ("mission wall time p50 [s]", "%.1f", "mission_wall_p50_s")]


def side_by_side(labels, report):
    """One column per server, one line per figure."""
    rows = [["", *labels]]
    for name, fmt, key, *scale in SIDE_BY_SIDE:
        rows.append([name] + [fmt % (report[l][key] * (scale[0] if scale else 1)) for l in labels])
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return ["  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))).rstrip()
            for r in rows]


def write_server_results(out, servers, results, rtf):
    """runs.csv, tables.csv and evaluation.png per server (folders server1, server2, ... in the
    order of `servers`), summary.txt and summary.json for all: `results` are run_mission's
    dicts, from any executor, in any order. Returns the summary's lines and the plots drawn."""
    report, lines, labels, pictures = {}, [], [], []
    for i, cmd in enumerate(servers, 1):
        label = "server%d" % i
        labels.append(label)
        mine = sorted((r for r in results if r["server"] == cmd),
                      key=lambda r: (int(r["run"]["seed"]), int(r["run"]["start"])))
        folder = os.path.join(out, label)
        os.makedirs(folder, exist_ok=True)
        write_csv(os.path.join(folder, "runs.csv"), server_eval_scoring.RUN_COLUMNS, [r["run"] for r in mine])
        write_csv(os.path.join(folder, "tables.csv"), server_eval_scoring.TABLE_COLUMNS,
                  [t for r in mine for t in r["tables"]])
        runs, tables = read_csv(os.path.join(folder, "runs.csv")), read_csv(os.path.join(folder, "tables.csv"))
        report[label] = dict(summarize(runs, tables), server=cmd, **server_extras(runs))
        e = report[label]
        lines += summary_lines("%s (%s) at rtf %g" % (label, cmd, rtf), report[label])
        lines.append("  feedback: the six lines in order in %d of %d runs; achieved rtf p50 %.2f, min %.2f; "
                     "a mission %.0f s of wall time (p50) from launch to the end" %
                     (e["feedback_ok"], e["runs"], e["achieved_rtf_p50"], e["achieved_rtf_min"], e["mission_wall_p50_s"]))
        picture = plot(folder, {label: (runs, tables)})
        if picture:
            pictures.append(picture)
    if len(servers) > 1:
        lines += ["", "side by side:"] + ["  " + l for l in side_by_side(labels, report)]
        lines += ["  %s: %s" % (l, cmd) for l, cmd in zip(labels, servers)]
    with open(os.path.join(out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(report, f, indent=2)
    return lines, pictures


def interrupted(signum, frame):
    """SIGTERM as Ctrl-C: the missions end their processes either way."""
    raise KeyboardInterrupt


def evaluate_servers(a, runner):
    """--server: every mission of every server through `runner` (a thread pool or Dask), then the files."""
    servers = a.server
    tasks = server_eval.mission_tasks(servers, a.first_seed, a.worlds, a.starts)
    options = {"law": a.law, "action": a.action, "result_frame": a.result_frame, "server_timeout": a.server_timeout,
               "accept_timeout": a.accept_timeout, "time_limit": a.time_limit,
               "bin_dir": "" if runner.distributed else SCRIPT_DIR or ""}  # a worker finds its own by rospack
    os.makedirs(a.out, exist_ok=True)
    where = ("%d at a time" % runner.jobs) if not runner.distributed else "on the Dask cluster's workers"
    print("evaluate: %d server(s) on %d worlds x %d starts at rtf %g, %s" %
          (len(servers), a.worlds, a.starts, a.rtf, where), file=sys.stderr)
    cancel = runner.cancel_event()
    done = [0]

    def result_of(task, host, r):
        if isinstance(r, worker_runs.TaskFailed):
            cmd, seed, k = task
            return server_eval.failed_result(cmd, seed, k, a.rtf, host, "the task failed: " + r.reason, options)
        return r

    def said(i, host, r):
        run = result_of(tasks[i], host, r)["run"]
        done[0] += 1
        print("evaluate: [%d/%d] server%d seed %s start %s on %s: %s%s (%s s)" %
              (done[0], len(tasks), servers.index(tasks[i][0]) + 1, run["seed"], run["start"], host, run["state"],
               ": " + run["reason"] if run["reason"] else "", run["mission_wall_s"]), file=sys.stderr)

    previous = signal.signal(signal.SIGTERM, interrupted)
    started = time.time()
    try:
        answers = runner.map(server_eval.run_mission, [(cmd, seed, k, a.rtf, options, cancel) for cmd, seed, k in tasks],
                             errors="return", with_host=True, label="missions", server_cmd=servers, on_result=said,
                             cancel=cancel)
    except KeyboardInterrupt:
        print("evaluate: interrupted: the running missions ended their processes", file=sys.stderr)
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)
    results = [result_of(t, host, r) for t, (host, r) in zip(tasks, answers)]
    lines, pictures = write_server_results(a.out, servers, results, a.rtf)
    lines.append("worlds: seeds %d-%d, %d start(s) each, %d missions in %.0f s of wall time, %s" %
                 (a.first_seed, a.first_seed + a.worlds - 1, a.starts, len(tasks), time.time() - started, where))
    with open(os.path.join(a.out, "summary.txt"), "a") as f:
        f.write(lines[-1] + "\n")
    print("\n".join(lines))
    print("written: %s (runs.csv, tables.csv%s per server), summary.txt, summary.json" %
          (a.out, " and evaluation.png" if len(pictures) == len(servers) else ""))
    return 0


def main(script=None):
    """The command; `script`: its path, where the package's executables may stand beside it."""
    global SCRIPT_DIR
    SCRIPT_DIR = os.path.dirname(os.path.realpath(script)) if script else None
    p = OneLineParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                      error_line="evaluate: %(message)s (see --help)")
    p.add_argument("--out", required=True, help="folder for the CSV files, the summary and the plot")
    p.add_argument("--first-seed", type=int, default=20000, help="worlds are seeds FIRST_SEED.. (default 20000)")
    p.add_argument("--worlds", type=int, default=200, help="generated worlds (default 200)")
    p.add_argument("--starts", type=int, default=1, help="starts per world: the world's, then random in the box")
    p.add_argument("--methods", help="default (centering, circle_fit), report, or both (default: both)")
    p.add_argument("--jobs", type=int, default=0,
                   help="threads (default: one per core; with --server one per two cores)")
    p.add_argument("--nodes", type=int, default=0, metavar="K", help="also run the first K worlds on the nodes")
    g = p.add_argument_group("evaluating a server of your own (doc/evaluation.md)")
    g.add_argument("--server", action="append", metavar="CMD",
                   help="a command that starts an Info action server (repeatable): each mission runs it")
    g.add_argument("--rtf", type=float, help="the simulator's real-time factor, > 0 (default 1)")
    g.add_argument("--law", type=int, choices=(0, 1),
                   help="the goal's motion_control_law flag (default %d: 1 the corridor law, then move_base)" %
                        server_eval.DEFAULTS["law"])
    g.add_argument("--action", help="the action's name (default %s, as the seed's client)" % server_eval.DEFAULTS["action"])
    g.add_argument("--result-frame",
                   help="the frame of the result's positions: auto (default) the server's <action>/result_frame "
                        "parameter, else base_link; or a frame name")
    g.add_argument("--server-timeout", type=float, metavar="SEC",
                   help="wall time for the action server to come up after CMD starts (default %g)" %
                        server_eval.DEFAULTS["server_timeout"])
    g.add_argument("--accept-timeout", type=float, metavar="SEC",
                   help="wall time for the goal to become active (default %g)" % server_eval.DEFAULTS["accept_timeout"])
    g.add_argument("--time-limit", type=float, metavar="SEC",
                   help="sim time from the goal to its result (default %g; a wall-time backstop follows from it)" %
                        server_eval.DEFAULTS["time_limit"])
    g = p.add_argument_group("on many machines (doc/distributed.md)")
    g.add_argument("--workers", type=int, default=0, metavar="N",
                   help="the missions on a local Dask cluster of N worker processes")
    g.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="the missions on a running Dask cluster's workers")
    a = p.parse_args()
    if a.workers < 0 or (a.workers and a.scheduler) or a.scheduler == "":
        fail("--workers wants a number >= 1, --scheduler an address (tcp://HOST:PORT), and one excludes the other")
    if a.scheduler and dask_cluster.address_problem(a.scheduler):
        fail("--scheduler: " + dask_cluster.address_problem(a.scheduler))
    if (a.workers or a.scheduler) and a.nodes:
        fail("--nodes runs on this machine: not with --workers or --scheduler")
    if a.worlds < 1 or a.starts < 1 or a.first_seed < 0 or a.jobs < 0 or a.nodes < 0 or a.nodes > a.worlds:
        fail("--worlds and --starts must be >= 1, --first-seed, --jobs >= 0, --nodes from 0 to --worlds")
    # The mission's own defaults (server_eval.DEFAULTS) for what is not given; rtf is evaluate's.
    server_options = dict({"rtf": 1.0}, **{k: server_eval.DEFAULTS[k] for k in
                                           ("law", "action", "result_frame", "server_timeout", "accept_timeout",
                                            "time_limit")})
    given = [k for k in server_options if getattr(a, k) is not None]
    for k in server_options:
        setattr(a, k, server_options[k] if getattr(a, k) is None else getattr(a, k))
    if a.server is not None:
        if any(not cmd.strip() for cmd in a.server):
            fail("--server needs a command, got an empty one")
        for cmd in a.server:
            try:
                shlex.split(cmd)
            except ValueError as e:
                fail("--server %r cannot be parsed as a shell command: %s" % (cmd, e))
        if len(set(a.server)) != len(a.server):
            fail("--server: the same command is given twice")
        if not (a.rtf > 0 and math.isfinite(a.rtf)):
            fail("--rtf must be a finite number > 0, got %g: a server of your own takes no part in lockstep" % a.rtf)
        if a.nodes or a.methods:
            fail("--nodes and --methods are for the in-process evaluation, not with --server")
        if not (a.server_timeout > 0 and a.accept_timeout > 0 and a.time_limit > 0):
            fail("--server-timeout, --accept-timeout and --time-limit must be > 0")
        if not a.action.strip("/") or not a.result_frame.strip("/"):
            fail("--action and --result-frame must not be empty")
        jobs = a.jobs or max(1, (os.cpu_count() or 1) // 2)  # a mission at rtf 5 takes about half a core
        return with_runner(a, jobs, lambda runner: evaluate_servers(a, runner))
    if given:
        fail("--%s is for --server only (the in-process evaluation has no clock, server or goal to set)" %
             given[0].replace("_", "-"))
    methods = [m.strip() for m in (a.methods or "default,report").split(",") if m.strip()]
    if not methods or any(m not in METHODS for m in methods):
        fail("--methods takes default and/or report, not %r" % a.methods)
    return with_runner(a, a.jobs, lambda runner: evaluate_inprocess(a, methods, runner))


def with_runner(a, jobs, work):
    """work(runner) with the runner of --workers / --scheduler (else this machine's `jobs`
    threads), closed after; a cluster's failure is one line."""
    try:
        with worker_runs.make_runner(scheduler=a.scheduler, workers=a.workers, jobs=jobs) as runner:
            return work(runner)
    except worker_runs.ClusterError as e:
        fail(str(e), 1)


def evaluate_inprocess(a, methods, runner):
    os.makedirs(a.out, exist_ok=True)
    evaluator = executable("evaluate_worlds")
    results, lines, report = {}, [], {}
    for m in methods:
        law, detector = METHODS[m]
        folder = os.path.join(a.out, m)
        started = time.time()
        print("evaluate: %s methods (law %s, detector %s) on %d worlds x %d starts" % (m, law, detector, a.worlds, a.starts),
              file=sys.stderr)
        ran = worker_runs.run_inprocess(evaluator, a.first_seed, a.worlds, a.starts, law, detector, folder, runner)
        runs, tables = read_csv(os.path.join(folder, "runs.csv")), read_csv(os.path.join(folder, "tables.csv"))
        results[m] = (runs, tables)
        report[m] = summarize(runs, tables)
        report[m]["wall_s"] = time.time() - started
        report[m]["hosts"] = ran["hosts"]
        lines += summary_lines("%s (law %s, detector %s), %.0f s of wall time" % (m, law, detector, report[m]["wall_s"]),
                               report[m])
    lines.append(TARGETS)
    lines.append("worlds: seeds %d-%d, %d start(s) each" % (a.first_seed, a.first_seed + a.worlds - 1, a.starts))
    if runner.distributed:
        hosts = report[methods[0]]["hosts"]
        lines.append("on the Dask cluster: %s" % ", ".join("%s %d worlds" % (h, n) for h, n in sorted(hosts.items())))
    if a.nodes:
        runs, tables = results.get("default", next(iter(results.values())))
        lines += compare_on_nodes(a.out, a.first_seed, a.nodes, runs, tables)
    picture = plot(a.out, results)
    with open(os.path.join(a.out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(report, f, indent=2)
    print("\n".join(lines))
    print("written: %s (runs.csv and tables.csv per method), summary.txt, summary.json%s" %
          (a.out, ", " + os.path.basename(picture) if picture else ""))
    return 0
