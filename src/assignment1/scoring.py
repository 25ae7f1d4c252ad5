"""A mission's reported tables scored against the world's, by the rule of eval::scoreTables
(include/assignment1/eval/scoring.h): one to one, nearest pairs first, so that the evaluation,
the tests and the C++ count the same way."""
import math
from collections import namedtuple

MATCH_DISTANCE = 0.10  # m, as eval::scoreTables' default

TrueTable = namedtuple("TrueTable", "center counts")
TrueTable.__new__.__defaults__ = (True,)
TrueTable.__doc__ = "A table of the world: its centre (x, y), and whether it counts for recall (in clear view)."

TableScore = namedtuple("TableScore", "match is_false found missed found_uncounted false_tables errors max_error")
TableScore.__doc__ = """match: per true table, the index of the reported table it is, or -1; is_false: per
reported table, whether it matches no true table; found / missed: true tables that count, reported
or not; found_uncounted: true tables that do not count, reported all the same; errors: the centre
error of every found table that counts, in true table order, and max_error the largest."""


def score_tables(reported, truth, match_distance=MATCH_DISTANCE):
    """`reported`: (x, y) pairs; `truth`: TrueTable or plain (x, y) (which count). A reported
    table is the true table within `match_distance` of it that no nearer report took."""
    truth = [t if isinstance(t, TrueTable) else TrueTable(tuple(t)) for t in truth]
    pairs = []
    for i, (rx, ry) in enumerate(reported):
        for j, t in enumerate(truth):
            d = math.hypot(rx - t.center[0], ry - t.center[1])
            if d <= match_distance:
                pairs.append((d, i, j))
    pairs.sort(key=lambda p: p[0])  # stable: ties keep report-then-table order, as std::stable_sort
    match, is_false = [-1] * len(truth), [True] * len(reported)
    for _, i, j in pairs:
        if is_false[i] and match[j] < 0:
            is_false[i], match[j] = False, i
    found = missed = found_uncounted = 0
    errors = []
    for j, t in enumerate(truth):
        if match[j] < 0:
            missed += 1 if t.counts else 0
            continue
        if not t.counts:
            found_uncounted += 1
            continue
        found += 1
        rx, ry = reported[match[j]]
        errors.append(math.hypot(rx - t.center[0], ry - t.center[1]))
    return TableScore(match, is_false, found, missed, found_uncounted, sum(is_false), errors,
                      max(errors, default=0.0))
