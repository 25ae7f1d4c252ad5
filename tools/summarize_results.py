"""Counts test cases in catkin's result files, each once: gtest-*.xml and rosunit-*.xml hold
the cases; rostest-*.xml adds a failure when a test node crashed or ran past its limit.
(catkin_test_results counts suites and cases alike, so its total is not the number of tests.)
Prints failing cases, then 'tests: N passed, N failed, N skipped'; exits 1 on any failure."""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        yield os.path.basename(path), "unreadable result file: %s" % e, False
        return
    for case in root.iter("testcase"):
        name = "%s.%s" % (case.get("classname", ""), case.get("name", ""))
        problem = case.find("failure")
        if problem is None:
            problem = case.find("error")
        skipped = case.find("skipped") is not None or case.get("status") == "notrun"
        text = None if problem is None else (problem.get("message") or problem.text or "failed").strip()
        yield name, text, skipped


def main(results_dir):
    passed = failed = skipped = 0
    for path in sorted(glob.glob(os.path.join(results_dir, "**", "*.xml"), recursive=True)):
        kind, _, name = os.path.basename(path)[:-4].partition("-")
        counts = [0, 0, 0]  # passed, failed, skipped in this file
        for case, problem, was_skipped in cases(path):
            if kind == "rostest" and not problem:
                continue  # one case per test node; its own cases are in rosunit-*
            if problem:
                counts[1] += 1
                print("    FAILED %s: %s" % (case, problem.splitlines()[0][:300]))
            elif was_skipped:
                counts[2] += 1
            else:
                counts[0] += 1
        if kind != "rostest" or counts[1]:
            print("  %-28s %3d passed, %d failed%s" % ("%s (%s)" % (name, kind), counts[0], counts[1],
                                                      ", %d skipped" % counts[2] if counts[2] else ""))
        passed, failed, skipped = passed + counts[0], failed + counts[1], skipped + counts[2]
    if passed + failed == 0:
        print("no test results in %s" % results_dir)
        return 1
    print("tests: %d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
