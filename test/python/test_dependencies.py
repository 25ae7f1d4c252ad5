"""package.xml declares every third-party Python module the package imports (tools/check_deps.py):
on the tree, and not once a declaration is taken out of a copy of it."""
import os
import re
import shutil
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import check_deps  # noqa: E402


class DependenciesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.table = check_deps.key_table()
        with open(os.path.join(ROOT, "package.xml")) as f:
            cls.manifest = f.read()

    def without(self, key):
        """problems() of a copy of package.xml without the lines that declare `key`."""
        lines = [l for l in self.manifest.splitlines(True) if not re.search(r">%s</" % re.escape(key), l)]
        self.assertLess(len(lines), len(self.manifest.splitlines()), key)
        folder = tempfile.mkdtemp()
        try:
            path = os.path.join(folder, "package.xml")
            with open(path, "w") as f:
                f.writelines(lines)
            return check_deps.problems(path, self.table)
        finally:
            shutil.rmtree(folder)

    def test_every_imported_module_is_declared(self):
        self.assertEqual(check_deps.problems(table=self.table), [])

    def test_a_module_whose_declaration_is_removed_is_named_with_its_file(self):
        for key, module, importer in (("python3-matplotlib", "matplotlib", "src/assignment1/evaluation.py"),
                                      ("rospy", "rospy", "src/assignment1/mission_client.py"),
                                      ("python3-pykdl", "PyKDL", "test/ros/mission_common.py")):
            found = self.without(key)
            self.assertTrue(any(p.startswith(importer + ": imports " + module + " ") and
                                "package.xml does not declare" in p for p in found), (key, found))

    def test_a_test_only_declaration_does_not_cover_the_package_itself(self):
        manifest = self.manifest.replace("<exec_depend>python3-yaml</exec_depend>",
                                         "<test_depend>python3-yaml</test_depend>")
        self.assertNotEqual(manifest, self.manifest)
        folder = tempfile.mkdtemp()
        try:
            path = os.path.join(folder, "package.xml")
            with open(path, "w") as f:
                f.write(manifest)
            found = check_deps.problems(path, self.table)
        finally:
            shutil.rmtree(folder)
        self.assertTrue(found)
        self.assertTrue(all(p.split(":")[0].startswith(("src/", "scripts/")) for p in found), found)
        self.assertTrue(all("imports yaml " in p for p in found), found)

    def test_a_key_that_resolves_to_nothing_is_named(self):
        table = {k: v for k, v in self.table.items() if k != "python3-nose"}
        found = check_deps.problems(os.path.join(ROOT, "package.xml"), table)
        found = [p for p in found if "python3-nose" in p]
        self.assertTrue(found and "no rosdep key" in found[0], found)

    def test_imports_of_every_form_are_found(self):
        folder = tempfile.mkdtemp()
        try:
            path = os.path.join(folder, "sample.py")
            with open(path, "w") as f:
                f.write("import a.b, c\nfrom d.e import f\nfrom . import g\nfrom .h import i\n"
                        "def late():\n    import j\n")
            self.assertEqual(check_deps.imports(path), {"a", "c", "d", "j"})
        finally:
            shutil.rmtree(folder)


if __name__ == "__main__":
    unittest.main()
