#!/usr/bin/python3
"""Checks that package.xml declares every third-party Python module the package imports.

Each module imported by a Python file under src/, scripts/, test/ or tools/ (the standard
library's and the package's own aside) is looked up where Python finds it, and the Debian
package that owns that file (dpkg -S) must be one that a key of package.xml resolves to -
through Debian's rosdep list of the ROS packages and this package's rosdep.yaml, as
tools/install_deps resolves them - under a tag that covers the file: exec_depend or depend for
src/ and scripts/, also test_depend for test/ and tools/. Every key of package.xml must resolve,
too. The C++ side is catkin_lint's (tools/test).

  tools/check_deps.py [--package-xml FILE]    one line a problem; exit 1 if any
"""
import argparse
import ast
import importlib.util
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEBIAN_KEYS = "/usr/share/python3-rosdep2/debian.yaml"
OWN_KEYS = os.path.join(ROOT, "rosdep.yaml")
SCANNED = ("src", "scripts", "test", "tools")
# The tags under which a module imported by a file in each folder may be declared.
RUN_TAGS = ("depend", "exec_depend")
TAGS = {"src": RUN_TAGS, "scripts": RUN_TAGS, "test": RUN_TAGS + ("test_depend",),
        "tools": RUN_TAGS + ("test_depend",)}


class DepsError(Exception):
    pass


def declared_keys(package_xml):
    """{tag: set of keys} of a format 3 package.xml (conditions are not used here)."""
    try:
        root = ET.parse(package_xml).getroot()
    except (OSError, ET.ParseError) as e:
        raise DepsError("%s: %s" % (package_xml, e))
    keys = {}
    for element in root:
        if element.tag.endswith("depend") and element.text:
            keys.setdefault(element.tag, set()).add(element.text.strip())
    return keys


def key_table(paths=(DEBIAN_KEYS, OWN_KEYS), codename="bookworm"):
    """{rosdep key: [Debian packages]} from rosdep YAML files, the first file's entry winning as
    in rosdep's own source order."""
    table = {}
    for path in paths:
        try:
            with open(path) as f:
                data = yaml.safe_load(f) or {}
        except (OSError, yaml.YAMLError) as e:
            raise DepsError("%s: %s (tools/install_deps installs Debian's python3-rosdep2)" % (path, e))
        for key, rules in data.items():
            debian = (rules or {}).get("debian")
            if isinstance(debian, dict):
                debian = debian.get(codename, debian.get("*"))
            if isinstance(debian, dict):  # {apt: {packages: [...]}}
                debian = (debian.get("apt") or {}).get("packages")
            if isinstance(debian, list):
                table.setdefault(key, debian)
    return table


def python_files():
    """The package's Python files: *.py, and files without an extension whose first line runs python."""
    files = []
    for top in SCANNED:
        for folder, dirs, names in os.walk(os.path.join(ROOT, top)):
            dirs[:] = sorted(d for d in dirs if d != "__pycache__")
            for name in sorted(names):
                path = os.path.join(folder, name)
                if name.endswith(".py"):
                    files.append(path)
                elif "." not in name:
                    try:
                        with open(path, "rb") as f:
                            first = f.readline()
                    except OSError:
                        continue
                    if first.startswith(b"#!") and b"python" in first:
                        files.append(path)
    return files


def imports(path):
    """The top-level names of the absolute imports in a Python file."""
    with open(path, "rb") as f:
        tree = ast.parse(f.read(), filename=path)
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def own_modules(files):
    """The package's own module names: its Python package and every file or folder of it that
    a test puts on sys.path (test/ros's helpers, the tools' modules)."""
    names = {"assignment1"}
    for path in files:
        name = os.path.basename(path)
        if name.endswith(".py"):
            names.add(name[:-3])
    for folder, dirs, _ in os.walk(os.path.join(ROOT, "src")):
        names.update(d for d in dirs if os.path.exists(os.path.join(folder, d, "__init__.py")))
    return names


def module_file(name):
    """The file a module is imported from, or None if Python cannot find it."""
    try:
        spec = importlib.util.find_spec(name)
    except (ImportError, ValueError):
        return None
    if spec is None:
        return None
    if spec.origin and spec.origin not in ("built-in", "frozen", "namespace"):
        return spec.origin
    locations = list(spec.submodule_search_locations or [])
    return locations[0] if locations else None


def owners(paths):
    """{file: Debian package} for the files dpkg knows."""
    if not paths:
        return {}
    out = subprocess.run(["dpkg-query", "-S"] + sorted(paths), stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL, universal_newlines=True).stdout
    found = {}
    for line in out.splitlines():
        package, _, path = line.partition(": ")
        if path in paths:
            found[path] = package.split(",")[0].split(":")[0].strip()
    return found


def problems(package_xml=os.path.join(ROOT, "package.xml"), table=None):
    """One text a problem: a key that resolves to nothing, an imported module that is not
    installed, or one whose Debian package package.xml does not declare under a fitting tag."""
    keys = declared_keys(package_xml)
    table = key_table() if table is None else table
    found = []
    for tag in sorted(keys):
        for key in sorted(keys[tag]):
            if key not in table:
                found.append("package.xml: <%s>%s</%s>: no rosdep key of that name in Debian's list or "
                             "rosdep.yaml" % (tag, key, tag))
    provided = {tag: {p for key in keys[tag] for p in table.get(key, [])} for tag in keys}
    files = python_files()
    own = own_modules(files)
    stdlib = set(sys.stdlib_module_names) | set(sys.builtin_module_names)
    wanted = []  # (file, module, origin)
    for path in files:
        try:
            names = imports(path)
        except (OSError, SyntaxError, ValueError) as e:
            found.append("%s: cannot be read as Python: %s" % (os.path.relpath(path, ROOT), e))
            continue
        for module in sorted(names - stdlib - own):
            wanted.append((os.path.relpath(path, ROOT), module, module_file(module)))
    owner = owners({origin for _, _, origin in wanted if origin})
    key_of = {}
    for key, packages in table.items():
        for p in packages:
            key_of.setdefault(p, key)
    for rel, module, origin in wanted:
        allowed = TAGS[rel.split(os.sep)[0]]
        if origin is None:
            found.append("%s: imports %s, which is not installed (no Debian package on this machine "
                         "provides it)" % (rel, module))
            continue
        package = owner.get(origin)
        if package is None:
            found.append("%s: imports %s from %s, which no Debian package owns (installed by hand?)" %
                         (rel, module, origin))
            continue
        if any(package in provided.get(tag, ()) for tag in allowed):
            continue
        hint = ("<%s>%s</%s>" % (allowed[-1], key_of[package], allowed[-1]) if package in key_of else
                "a key for it in rosdep.yaml, then <%s>KEY</%s>" % (allowed[-1], allowed[-1]))
        found.append("%s: imports %s from Debian's %s, which package.xml does not declare (as %s): add %s" %
                     (rel, module, package, " or ".join(allowed), hint))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--package-xml", default=os.path.join(ROOT, "package.xml"), help="the manifest to check")
    args = parser.parse_args()
    try:
        found = problems(args.package_xml)
    except DepsError as e:
        print("check_deps: %s" % e, file=sys.stderr)
        return 1
    for p in found:
        print(p)
    print("check_deps: %s" % ("%d problems" % len(found) if found else "every imported module is declared"))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
