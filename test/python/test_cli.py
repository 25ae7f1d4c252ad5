"""assignment1.cli on plain data: the client's two forms of Pose_B, and a bad argument as one
line on stderr with exit code 2."""
import contextlib
import io
import unittest

from assignment1.cli import OneLineParser, parse_client_args


def refused(argv):
    """(exit code, stderr) of parse_client_args(argv), which must exit."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            parse_client_args(argv)
        except SystemExit as e:
            return e.code, err.getvalue()
    raise AssertionError("%r was accepted" % (argv,))


class ClientArgsTest(unittest.TestCase):
    def test_the_seeds_form_x_y_yaw_deg_flag(self):
        a = parse_client_args(["11", "0", "-45", "1"])
        self.assertEqual((a.x, a.y, a.control_law, a.action, a.timeout, a.json), (11.0, 0.0, True, "info", 15.0, False))
        self.assertAlmostEqual(a.yaw_deg, -45.0, places=9)
        self.assertFalse(parse_client_args(["11", "0", "-45", "0"]).control_law)
        self.assertFalse(parse_client_args(["11", "0", "-45"]).control_law, "no FLAG: move_base only")

    def test_the_reports_form_x_y_roll_pitch_yaw(self):
        a = parse_client_args(["11", "0", "0", "0", "-45"])
        self.assertEqual((a.x, a.y, a.control_law), (11.0, 0.0, True))
        self.assertAlmostEqual(a.yaw_deg, -45.0, places=9)
        self.assertFalse(parse_client_args(["11", "0", "0", "0", "-45", "--no-control-law"]).control_law)

    def test_the_yaw_is_wrapped_to_the_heading(self):
        self.assertAlmostEqual(parse_client_args(["1", "2", "270"]).yaw_deg, -90.0, places=9)
        self.assertAlmostEqual(parse_client_args(["1", "2", "0", "0", "-180"]).yaw_deg % 360.0, 180.0, places=9)

    def test_options_may_stand_between_the_numbers(self):
        a = parse_client_args(["--json", "11", "--timeout", "3", "0", "-45", "--action", "other", "1"])
        self.assertEqual((a.x, a.y, a.timeout, a.action, a.json, a.control_law), (11.0, 0.0, 3.0, "other", True, True))
        self.assertFalse(a.end_launch)

    def test_bad_input_is_one_line_and_exit_2(self):
        for argv, words in [
                ([], "expected 3, 4 or 5 numbers, got 0"),
                (["1", "2"], "expected 3, 4 or 5 numbers, got 2"),
                (["1", "2", "3", "4", "5", "6"], "got 6"),
                (["1", "x", "0"], "Y must be a number, got 'x'"),
                (["1", "2", "nan"], "YAW_DEG must be a finite number"),
                (["1", "2", "0", "2"], "FLAG must be 0 (move_base only) or 1"),
                (["1", "2", "0", "1", "--no-control-law"], "give one of them"),
                (["1", "2", "10", "0", "45"], "ROLL and PITCH must be 0 (got 10, 0)"),
                (["1", "2", "0", "--timeout", "0"], "--timeout must be positive"),
                (["1", "2", "0", "--timeout", "inf"], "--timeout must be a finite number"),
                (["1", "2", "0", "--action", ""], "--action must not be empty"),
                (["1", "2", "0", "--no-such-option"], "unrecognized arguments: --no-such-option"),
                (["1", "2", "0", "--no-control"], "unrecognized arguments"),  # no abbreviations
        ]:
            code, err = refused(argv)
            self.assertEqual(code, 2, argv)
            self.assertEqual(len(err.splitlines()), 1, err)
            self.assertTrue(err.startswith("client: error: ") and err.endswith(" (try --help)\n"), err)
            self.assertIn(words, err, argv)


class OneLineParserTest(unittest.TestCase):
    def test_the_commands_own_line(self):
        p = OneLineParser(prog="evaluate", error_line="evaluate: %(message)s (see --help)")
        p.add_argument("--worlds", type=int)
        err = io.StringIO()
        with contextlib.redirect_stderr(err), self.assertRaises(SystemExit) as e:
            p.parse_args(["--worlds", "many"])
        self.assertEqual(e.exception.code, 2)
        self.assertEqual(err.getvalue(), "evaluate: argument --worlds: invalid int value: 'many' (see --help)\n")


if __name__ == "__main__":
    unittest.main()
