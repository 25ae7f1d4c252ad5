"""assignment1.worker_runs without a cluster: the in-process evaluation's tasks cover the seeds in
order, and the local runner keeps the task order and reports a failed task (the Dask cluster's
runner: test_dask_cluster.py)."""
import time
import unittest

from assignment1 import worker_runs


def square_or_fail(x):
    if x == 3:
        raise ValueError("task %d fails on purpose" % x)
    time.sleep(0.05 * (5 - x))  # the later tasks finish first: the order must still be the tasks'
    return x * x


class LocalTest(unittest.TestCase):
    def test_chunks_cover_the_seeds_in_order(self):
        self.assertEqual(worker_runs.seed_chunks(10, 5, 2), [(10, 2), (12, 2), (14, 1)])
        self.assertEqual(worker_runs.seed_chunks(10, 3), [(10, 1), (11, 1), (12, 1)])

    def test_local_runner_order_and_failure(self):
        with worker_runs.LocalRunner(jobs=2, log=None) as r:
            got = r.map(square_or_fail, [(x,) for x in range(5)], errors="return")
            self.assertEqual([g for g in got if not isinstance(g, worker_runs.TaskFailed)], [0, 1, 4, 16])
            self.assertIsInstance(got[3], worker_runs.TaskFailed)
            with self.assertRaises(worker_runs.ClusterError):
                r.map(square_or_fail, [(3,)])


if __name__ == "__main__":
    unittest.main()
