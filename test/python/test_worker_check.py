"""assignment1.worker_check: why a worker is refused, this package's version, and what a command
needs that this machine lacks. Needs the workspace sourced (rospack finds the package)."""
import os
import unittest

from assignment1 import worker_check


class CheckTest(unittest.TestCase):
    def test_refusal(self):
        here = {"version": "0.1.0", "commit": "a" * 40}
        ok = dict(here, missing=[], host="h")
        self.assertIsNone(worker_check.refusal(ok, here))
        self.assertIsNone(worker_check.refusal(dict(ok, commit=None), here))  # no checkout there: the version only
        self.assertIn("has other code", worker_check.refusal(dict(ok, commit="b" * 40), here))
        self.assertIn("0.0.9", worker_check.refusal(dict(ok, version="0.0.9"), here))
        self.assertIn("lacks the evaluate_worlds executable",
                      worker_check.refusal(dict(ok, missing=["the evaluate_worlds executable (build it)"]), here))

    def test_this_package_has_a_version(self):
        v = worker_check.package_version()
        with open(os.path.join(worker_check.package_root(), "package.xml")) as f:
            self.assertIn("<version>%s</version>" % v["version"], f.read())

    def test_command_missing(self):
        self.assertIsNone(worker_check.command_missing("rosrun assignment1 evaluate_worlds"))
        self.assertIsNone(worker_check.command_missing(["env", "X=1"]))
        self.assertIn("nosuchpkg", worker_check.command_missing("rosrun nosuchpkg node"))
        self.assertIn("no_such_command", worker_check.command_missing("A=1 no_such_command --x"))


if __name__ == "__main__":
    unittest.main()
