"""The commands' argument parsing: a bad argument is one line on stderr and exit code 2, as for
every command of the package; and the client's two forms of Pose_B."""
import argparse
import math
import sys

import PyKDL

ACTION = "info"  # the seed's name; the server's ~action_name
EXAMPLE = "rosrun assignment1 assignment1_client 11 0 -45 1"
USAGE = ("client X Y YAW_DEG [FLAG] (the seed's form: FLAG 1 drives the corridor with the law first, 0 or none "
         "goes with move_base only) | client X Y ROLL PITCH YAW (the report's form, with the law unless "
         "--no-control-law)")


class OneLineParser(argparse.ArgumentParser):
    """Argument errors as one line on stderr, `error_line` with the message in it, exit code 2."""

    def __init__(self, *args, error_line="%(prog)s: error: %(message)s (try --help)", **kwargs):
        super().__init__(*args, **kwargs)
        self.error_line = error_line

    def error(self, message):
        sys.stderr.write(self.error_line % {"prog": self.prog, "message": message} + "\n")
        sys.exit(2)


def finite(name):
    """An argparse type: a finite number, else an error that names `name`."""
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError("%s must be a number, got '%s'" % (name, text))
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError("%s must be a finite number, got '%s'" % (name, text))
        return value
    return parse


def yaw_degrees_from_rpy(roll, pitch, yaw):
    """Through a quaternion, as the report's client did: the heading of RPY, all in degrees, in
    (-180, 180]. KDL (python3-pykdl, what tf2_geometry_msgs and tf2_kdl convert with) does both
    steps."""
    q = PyKDL.Rotation.RPY(*(math.radians(a) for a in (roll, pitch, yaw))).GetQuaternion()
    return math.degrees(PyKDL.Rotation.Quaternion(*q).GetRPY()[2])


def client_parser():
    p = OneLineParser(
        prog="client", allow_abbrev=False, usage="%(prog)s [options] X Y YAW_DEG [FLAG] | X Y ROLL PITCH YAW",
        description="Send Pose_B to the mission server (/%s): the robot drives through the corridor "
                    "(with the motion control law if asked), reaches Pose_B with move_base, and finds the "
                    "cylindrical tables with its laser. Two forms: the seed's X Y YAW_DEG [FLAG] (FLAG 1: the "
                    "law first; 0 or none: move_base only) and the report's X Y ROLL PITCH YAW (the law unless "
                    "--no-control-law). Angles in degrees; X, Y in metres in map." % ACTION,
        epilog="examples: %s   (Pose_B at x = 11 m, y = 0 m, facing -45 degrees, with the law)\n"
               "          rosrun assignment1 client 11 0 0 0 -45   (the same, the report's form)" % EXAMPLE,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("numbers", metavar="NUMBER", nargs="*", help="X Y YAW_DEG [FLAG] or X Y ROLL PITCH YAW")
    p.add_argument("--no-control-law", action="store_true",
                   help="go to Pose_B with move_base only, without the corridor control law")
    p.add_argument("--action", default=ACTION, metavar="NAME",
                   help="the Info action's name (default %s, as the seed's client)" % ACTION)
    p.add_argument("--timeout", type=finite("--timeout"), default=15.0, metavar="SEC",
                   help="seconds to wait for the server (default 15)")
    p.add_argument("--json", action="store_true",
                   help="print one JSON object on stdout instead of the human-readable lines")
    p.add_argument("--end-launch", action="store_true",
                   help="when done, end the roslaunch that started this client, as Ctrl-C would "
                        "(mission.launch: the launch ends with the client, without roslaunch's "
                        "'REQUIRED process has died' banner)")
    return p


def parse_client_args(argv):
    """The client's arguments (without the program's name): x, y, yaw_deg, control_law and the
    options, from either form; a bad one exits 2 with one line."""
    p = client_parser()
    args = p.parse_intermixed_args(argv)  # options may stand between the numbers
    n = args.numbers
    if len(n) not in (3, 4, 5):
        p.error("expected 3, 4 or 5 numbers, got %d: %s" % (len(n), USAGE))
    names = ["X", "Y", "YAW_DEG", "FLAG"] if len(n) < 5 else ["X", "Y", "ROLL", "PITCH", "YAW"]
    try:
        values = [finite(name)(text) for name, text in zip(names, n)]
    except argparse.ArgumentTypeError as e:
        p.error(str(e))
    args.x, args.y = values[0], values[1]
    if len(n) == 5:
        roll, pitch, yaw = values[2:]
        if roll != 0.0 or pitch != 0.0:
            p.error("a ground robot cannot take a roll or pitch: ROLL and PITCH must be 0 (got %g, %g)" %
                    (roll, pitch))
        args.yaw_deg = yaw_degrees_from_rpy(roll, pitch, yaw)
        args.control_law = not args.no_control_law
    else:
        args.yaw_deg = yaw_degrees_from_rpy(0.0, 0.0, values[2])
        flag = values[3] if len(n) == 4 else 0.0
        if flag not in (0.0, 1.0):
            p.error("FLAG must be 0 (move_base only) or 1 (the corridor law first), got '%s'" % n[3])
        if flag == 1.0 and args.no_control_law:
            p.error("FLAG 1 asks for the control law and --no-control-law for none: give one of them")
        args.control_law = flag == 1.0
    if args.timeout <= 0:
        p.error("--timeout must be positive, got %g" % args.timeout)
    if not args.action:
        p.error("--action must not be empty")
    return args
