"""What a machine has for the evaluation's missions: this package's version (package.xml's and,
from a git checkout, its commit) and the executables the missions need, and why a worker that
differs from this machine is refused. DaskRunner.check_workers (assignment1.dask_cluster) runs
worker_report on every worker, LocalRunner's (assignment1.worker_runs) on this machine."""
import functools
import hashlib
import os
import shlex
import shutil
import socket
import subprocess

from assignment1 import executables

PACKAGE = "assignment1"
EVALUATOR = "evaluate_worlds"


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

