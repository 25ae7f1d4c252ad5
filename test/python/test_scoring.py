"""assignment1.scoring on plain data: the rule of eval::scoreTables (test/unit/test_scoring.cpp's
cases, the same answers), and where it differs from "each table's nearest report within 0.10 m"."""
import unittest

from assignment1.scoring import TrueTable, score_tables


class ScoringTest(unittest.TestCase):
    def test_nearest_pairs_first_one_to_one(self):
        # As the C++ test: two reports near table 0, the nearer is it, the other is false.
        truth = [TrueTable((0.0, 0.0), True), TrueTable((1.0, 0.0), True), TrueTable((5.0, 5.0), False)]
        s = score_tables([(0.06, 0.0), (0.01, 0.0), (5.02, 5.0)], truth, 0.10)
        self.assertEqual(s.match, [1, -1, 2])
        self.assertEqual(s.is_false, [True, False, False])
        self.assertEqual((s.found, s.missed, s.found_uncounted, s.false_tables), (1, 1, 1, 1))
        self.assertAlmostEqual(s.max_error, 0.01, places=12)  # the out-of-view table's 0.02 is not held against it
        self.assertEqual(len(s.errors), 1)

    def test_nothing_reported_misses_what_counts(self):
        s = score_tables([], [TrueTable((0.0, 0.0), True), TrueTable((1.0, 0.0), False)])
        self.assertEqual((s.found, s.missed, s.false_tables, s.max_error), (0, 1, 0, 0.0))

    def test_one_report_is_one_table_where_nearest_within_would_count_it_twice(self):
        # Tables 0.15 m apart, one report between them: each table's nearest report is within
        # 0.10 m, so "nearest within 0.10 m" finds both; one to one, it is the nearer table's.
        s = score_tables([(0.07, 0.0)], [(0.0, 0.0), (0.15, 0.0)])
        self.assertEqual(s.match, [0, -1])
        self.assertEqual((s.found, s.missed, s.false_tables), (1, 1, 0))
        self.assertAlmostEqual(s.max_error, 0.07, places=12)

    def test_a_table_out_of_view_takes_the_report_nearer_to_it(self):
        # "Nearest within 0.10 m" over the tables in view alone finds the one in view, 0.07 m
        # off; one to one over all tables, the report is the hidden table's (0.05 m), and the
        # one in view is missed.
        s = score_tables([(0.07, 0.0)], [TrueTable((0.0, 0.0), True), TrueTable((0.12, 0.0), False)])
        self.assertEqual(s.match, [-1, 0])
        self.assertEqual((s.found, s.missed, s.found_uncounted, s.false_tables), (0, 1, 1, 0))
        self.assertEqual(s.errors, [])

    def test_nearest_pairs_first_not_table_by_table(self):
        # Taken table by table, table 0 would take its nearest report, report 0 (0.08 m), and
        # leave table 1 none within reach; nearest pairs first, report 0 is table 1 (0.02 m)
        # and report 1 table 0 (0.09 m).
        s = score_tables([(0.08, 0.0), (-0.09, 0.0)], [(0.0, 0.0), (0.10, 0.0)])
        self.assertEqual(s.match, [1, 0])
        self.assertEqual(s.false_tables, 0)
        self.assertAlmostEqual(s.max_error, 0.09, places=12)

    def test_the_distance_bound_is_inclusive_and_a_report_beyond_is_false(self):
        s = score_tables([(0.10, 0.0), (0.0, 1.0)], [(0.0, 0.0)], 0.10)
        self.assertEqual(s.match, [0])
        self.assertEqual(s.is_false, [False, True])
        self.assertEqual(score_tables([(0.1001, 0.0)], [(0.0, 0.0)], 0.10).false_tables, 1)


if __name__ == "__main__":
    unittest.main()
