"""What a server's mission is scored against and how: the world of a seed with the truth the
in-process evaluation holds for it, and a mission's outcome as its run row and table rows,
scored as eval::scoreTables scores them (for assignment1.server_eval's missions)."""
import math
import os
import subprocess

from assignment1 import executables
from assignment1.feedback import expected, is_progress
from assignment1.scoring import TrueTable, score_tables

RUN_COLUMNS = ["seed", "start", "start_x", "start_y", "start_yaw_deg", "corridor_width", "corridor_length",
               "bends_deg", "tables", "tables_in_view", "state", "collisions", "corridor_done", "corridor_s", "sim_s",
               "found", "missed", "false", "found_out_of_view", "max_error", "text",
               "server", "host", "reason", "feedback_ok", "law", "result_frame", "wall_s", "rtf", "achieved_rtf", "mission_wall_s"]
TABLE_COLUMNS = ["seed", "start", "table", "radius", "in_view", "range_from_pose_b", "wall_gap", "table_gap", "found",
                 "error", "fitted_radius", "server", "host"]


def _executable(name, bin_dir):
    path = executables.find(name, bin_dir)
    if path is None:
        raise RuntimeError("cannot find the %s executable: build the package and source devel/setup.bash" % name)
    return path


def generate_world(seed, path, bin_dir=""):
    """The world of `seed`, written to `path` by generate_world and read back (with "path")."""
    import yaml
    gen = subprocess.run([_executable("generate_world", bin_dir), "--seed", str(seed), "--out", path],
                         capture_output=True, text=True)
    if gen.returncode != 0:
        raise RuntimeError("seed %d: %s" % (seed, gen.stderr.strip() or "generate_world exited %d" % gen.returncode))
    with open(path) as f:
        world = yaml.safe_load(f)
    world["path"] = path
    return world


def world_truth(seed, start_index, folder, bin_dir=""):
    """The world file of `seed` (written into `folder`) and the truth the in-process evaluation
    holds for it: its run row up to tables_in_view (the start pose, as evaluate_worlds draws it,
    to 1 mm and 0.1 deg) and its tables' rows (radius, in clear view from Pose_B, range and gaps),
    read from `evaluate_worlds` run on that seed (a second or so of CPU)."""
    import csv
    path = os.path.join(folder, "world_%d.yaml" % seed)
    world = generate_world(seed, path, bin_dir)
    truth_dir = os.path.join(folder, "truth")
    os.makedirs(truth_dir)
    ev = subprocess.run([_executable("evaluate_worlds", bin_dir), "--out", truth_dir, "--first-seed", str(seed),
                         "--worlds", "1", "--starts", str(start_index + 1), "--jobs", "1"],
                        capture_output=True, text=True)
    if ev.returncode != 0:
        raise RuntimeError("evaluate_worlds exited %d: %s" % (ev.returncode, ev.stderr.strip()))
    with open(os.path.join(truth_dir, "runs.csv"), newline="") as f:
        run = next((r for r in csv.DictReader(f) if r["start"] == str(start_index)), None)
    with open(os.path.join(truth_dir, "tables.csv"), newline="") as f:
        tables = [r for r in csv.DictReader(f) if r["start"] == str(start_index) and r["table"] != "-1"]
    if run is None:
        raise RuntimeError("evaluate_worlds gave no row for seed %d start %d" % (seed, start_index))
    cylinders = world.get("cylinders") or []
    if len(cylinders) != len(tables) or any(abs(float(t["radius"]) - c["radius"]) > 1e-3
                                            for t, c in zip(tables, cylinders)):
        raise RuntimeError("seed %d: the world file's tables are not evaluate_worlds' tables" % seed)
    keep = RUN_COLUMNS[:RUN_COLUMNS.index("tables_in_view") + 1]
    return world, {k: run[k] for k in keep}, [{k: t[k] for k in TABLE_COLUMNS[:8]} for t in tables]


def mission_rows(server_cmd, host, seed, start_index, rtf, opts, world, truth_run, truth_tables, o):
    """The run row and the table rows, scored as eval::scoreTables (one to one within 0.10 m)."""
    run = {k: "" for k in RUN_COLUMNS}
    run.update(truth_run or {"seed": str(seed), "start": str(start_index)})
    tables = []
    reported = [tuple(p) for p in o.get("obstacles", [])]
    truth = [TrueTable(tuple(c["center"]), t["in_view"] == "1")
             for c, t in zip((world or {}).get("cylinders") or [], truth_tables)]
    score = score_tables(reported, truth)
    pose_b = world["mission"]["pose_b"] if world else None
    for j, (t, row) in enumerate(zip(truth, truth_tables)):
        m = score.match[j]
        tables.append(dict(row, found=int(m >= 0), server=server_cmd, host=host, fitted_radius="",
                           error="%.5f" % math.hypot(reported[m][0] - t.center[0], reported[m][1] - t.center[1])
                           if m >= 0 else ""))
    for i, p in enumerate(reported):
        if score.is_false[i]:
            tables.append({"seed": seed, "start": start_index, "table": -1, "radius": "", "in_view": 0,
                           "range_from_pose_b": "%.4f" % math.hypot(p[0] - pose_b[0], p[1] - pose_b[1]),
                           "wall_gap": "", "table_gap": "", "found": 0, "error": "", "fitted_radius": "",
                           "server": server_cmd, "host": host})
    law = int(opts["law"])
    lines = [text for _, text in o.get("feedback", [])]
    fixed = [l for l in lines if not is_progress(l)]
    it = iter(fixed)
    feedback_ok = all(any(l == want for l in it) for want in expected(law))  # in order, as a subsequence
    corridor = next((t for t, text in o.get("feedback", []) if text == expected(1)[1]), None)
    sim_s, wall_s = o.get("sim_s"), o.get("wall_s")
    run.update({
        "state": o["state"], "collisions": o.get("collisions", ""), "corridor_done": int(corridor is not None),
        "corridor_s": "%.1f" % corridor if corridor is not None else "", "sim_s": "%.1f" % sim_s if sim_s else "",
        "found": score.found, "missed": score.missed, "false": score.false_tables,
        "found_out_of_view": score.found_uncounted, "max_error": "%.4f" % score.max_error, "text": o.get("text", ""),
        "server": server_cmd, "host": host, "reason": o["reason"], "feedback_ok": int(feedback_ok), "law": law,
        "result_frame": o.get("frame", ""), "wall_s": "%.1f" % wall_s if wall_s else "", "rtf": "%g" % rtf,
        "achieved_rtf": "%.2f" % (sim_s / wall_s) if sim_s and wall_s else "",
        "mission_wall_s": "%.1f" % o["mission_wall_s"]})
    return {"run": run, "tables": tables, "host": host, "server": server_cmd}
