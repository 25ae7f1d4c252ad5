"""assignment1.feedback against the server's texts in include/assignment1/mission/mission.h:
every string constant there, the same here, so that the two cannot drift apart."""
import os
import re
import unittest

from assignment1 import feedback

HEADER = os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "include", "assignment1", "mission",
                      "mission.h")


def header_texts():
    """mission.h's string constants, in order: [(kName, text)]."""
    with open(HEADER) as f:
        source = f.read()
    return re.findall(r'inline\s+constexpr\s+const\s+char\s*\*\s*(k\w+)\s*=\s*"((?:[^"\\]|\\.)*)"\s*;', source)


def python_name(cpp_name):
    """kStartedMoveBase -> STARTED_MOVE_BASE."""
    return re.sub(r"(?<!^)(?=[A-Z])", "_", cpp_name[1:]).upper()


class FeedbackTextsTest(unittest.TestCase):
    def test_the_header_has_the_six_lines_and_the_two_prefixes(self):
        texts = header_texts()
        self.assertEqual(len([n for n, _ in texts if not n.endswith("Prefix")]), 6, texts)
        self.assertEqual(len([n for n, _ in texts if n.endswith("Prefix")]), 2, texts)

    def test_every_text_of_the_header_is_the_same_in_python(self):
        for cpp, text in header_texts():
            name = python_name(cpp)
            self.assertTrue(hasattr(feedback, name), "mission.h's %s has no %s in assignment1.feedback" % (cpp, name))
            self.assertEqual(getattr(feedback, name), text, "%s differs from mission.h's %s" % (name, cpp))

    def test_the_six_lines_in_the_headers_order(self):
        six = [text for name, text in header_texts() if not name.endswith("Prefix")]
        self.assertEqual(feedback.FIXED, six)
        self.assertEqual(feedback.expected(law=True), six)
        self.assertEqual(feedback.expected(law=False), six[2:])

    def test_progress_lines_are_told_from_the_six(self):
        self.assertTrue(feedback.is_progress("In the corridor: 0.5 m driven in 5 s (commanded speed x time)"))
        self.assertTrue(feedback.is_progress("Distance to Pose_B: 3.2 m along move_base's plan"))
        self.assertFalse(any(feedback.is_progress(line) for line in feedback.FIXED))


if __name__ == "__main__":
    unittest.main()
