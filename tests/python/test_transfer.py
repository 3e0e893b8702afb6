"""The transfer methods from Python. The recommended one, what `failurespot-cli train --labels
trajectory` trains by default (TaskProject-MLP), projects the task-predictive directions out of
h_t, the same for every task, its projection travelling in the model file. A task-normalised one
(--method TaskNorm-SAFE-MLP) maps h_t by its task's statistics, and a new task's statistics are
updated online from its unlabeled rollouts through the Detector and the Monitor. Run by ctest
(tests/python/CMakeLists.txt) with PYTHONPATH at build/python and FS_CLI naming the CLI."""

import csv
import os
import subprocess
import tempfile
import unittest

import numpy as np

import failurespot as fs

CLI = os.environ["FS_CLI"]
F = 12
MOVE = 5.0  # a new task: task 0's rollouts moved by this much in every feature


def cli(*args):
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"failurespot-cli {' '.join(map(str, args))}: {done.stderr}")
    return done.stdout


def record(path, rng):
    """Two tasks in different places of feature space; a failure shifts two features late."""
    written = []
    with fs.RolloutWriter(str(path), policy="test-policy", chunk_size=4, exec_steps=2) as writer:
        for k in range(16):
            task, failed, T = k % 2, k % 3 == 0, 14 + k % 5
            feats = rng.standard_normal((T, F)).astype(np.float32) * (1 + task) + 3.0 * task
            if failed:
                feats[T // 2:, :2] += 1.5
            writer.begin(task_id=task, task=f"task {task}")
            for t in range(T):
                writer.add_step(feats[t], rng.standard_normal((4, 3)).astype(np.float32), env_step=2 * t)
            writer.end(success=not failed)
            written.append((task, feats))
    return written


class TestTransfer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.file = os.path.join(cls.tmp.name, "tasks.h5")
        cls.written = record(cls.file, np.random.default_rng(3))
        cls.projected = os.path.join(cls.tmp.name, "projected.fsdet")
        cls.out = cli("train", cls.file, "--labels", "trajectory", "--epochs", 6, "--hidden", 8, "--validation", 0, "-o", cls.projected)
        cls.model = os.path.join(cls.tmp.name, "transfer.fsdet")
        cli("train", cls.file, "--method", "TaskNorm-SAFE-MLP", "--epochs", 6, "--hidden", 8, "--validation", 0, "-o", cls.model)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def stream(self, monitor, features, task):
        monitor.reset(task=task)
        return np.array([monitor.step(h)[0] for h in features], dtype=np.float32)

    def cli_scores(self, model):
        scores = os.path.join(self.tmp.name, "scores.csv")
        cli("score", model, self.file, "-o", scores)
        with open(scores) as f:
            rows = list(csv.DictReader(f))
        return lambda key: np.array([float(r["score"]) for r in rows if r["trajectory"] == key], dtype=np.float32)

    def test_trained_by_the_recommended_method(self):
        det = fs.Detector.load(self.projected)
        self.assertEqual(fs.recommended_method, "TaskProject-MLP")
        self.assertEqual(det.method, fs.recommended_method)
        self.assertIn(f"method {fs.recommended_method}", self.out)
        self.assertTrue(det.task_projected)
        self.assertFalse(det.task_normalised)
        self.assertEqual(det.tasks, [])
        self.assertTrue(1 <= det.removed_directions <= F // 4)

    def test_projected_scores_as_the_cli_for_every_task(self):
        det = fs.Detector.load(self.projected)
        theirs = self.cli_scores(self.projected)
        for traj in fs.open(self.file):
            mine = det.score(traj.features, task=traj.task_id)
            np.testing.assert_allclose(mine, theirs(traj.key), rtol=1e-5, atol=1e-6)
            # One projection for every task: no task, or one never seen, scores the same.
            np.testing.assert_array_equal(det.score(traj.features), mine)
            np.testing.assert_array_equal(det.score(traj.features, task=7), mine)
            monitor = fs.Monitor(det, task=7)
            np.testing.assert_allclose(self.stream(monitor, traj.features, 7), mine, rtol=1e-5, atol=1e-6)
        # The projection travels in the file.
        path = os.path.join(self.tmp.name, "projected-again.fsdet")
        det.save(path)
        probe = self.written[0][1]
        np.testing.assert_array_equal(fs.Detector.load(path).score(probe), det.score(probe))

    def test_projected_has_no_task_statistics_to_update(self):
        det = fs.Detector.load(self.projected)
        for target in (det, fs.Monitor(det)):
            with self.assertRaisesRegex(ValueError, "needs nothing of a new task"):
                target.observe_unlabeled(0, self.written[0][1])

    def test_scores_by_task_as_the_cli(self):
        det = fs.Detector.load(self.model)
        self.assertTrue(det.task_normalised)
        self.assertFalse(det.task_projected)
        self.assertEqual(det.tasks, ["0", "1"])
        theirs_of = self.cli_scores(self.model)
        ds = fs.open(self.file)
        for traj in ds:
            mine = det.score(traj.features, task=traj.task_id)
            theirs = theirs_of(traj.key)
            np.testing.assert_allclose(mine, theirs, rtol=1e-5, atol=1e-6)
            monitor = fs.Monitor(det, task=traj.task_id)
            self.assertEqual(monitor.task, str(traj.task_id))
            np.testing.assert_allclose(self.stream(monitor, traj.features, traj.task_id), mine, rtol=1e-5, atol=1e-6)
        # A task key as text is the same task; None is the pooled statistics.
        first = ds[0]
        np.testing.assert_array_equal(det.score(first.features, task=str(first.task_id)), det.score(first.features, task=first.task_id))
        self.assertFalse(np.allclose(det.score(first.features), det.score(first.features, task=first.task_id)))

    def test_monitor_updates_a_new_task_from_unlabeled_rollouts(self):
        det = fs.Detector.load(self.model)
        task_zero = [f for task, f in self.written if task == 0]
        probe = task_zero[0]
        expected = det.score(probe, task=0)
        monitor = fs.Monitor(det, task=7)
        before = self.stream(monitor, probe + MOVE, 7)
        self.assertGreater(np.abs(before - expected).max(), 0.05 * max(1.0, np.abs(expected).max()))
        for f in task_zero:  # the same rollouts task 0 was fitted on, moved; no labels
            monitor.observe_unlabeled(7, f + MOVE)
        after = self.stream(monitor, probe + MOVE, 7)
        np.testing.assert_allclose(after, expected, rtol=1e-3, atol=1e-4)
        # The update is the monitor's; its detector carries it into a file.
        self.assertEqual(det.tasks, ["0", "1"])
        updated = monitor.detector
        self.assertEqual(updated.tasks, ["0", "1", "7"])
        path = os.path.join(self.tmp.name, "updated.fsdet")
        updated.save(path)
        np.testing.assert_allclose(fs.Detector.load(path).score(probe + MOVE, task=7), after, rtol=1e-5, atol=1e-6)

    def test_detector_updates_a_new_task(self):
        det = fs.Detector.load(self.model)
        task_zero = [f for task, f in self.written if task == 0]
        for f in task_zero:
            det.observe_unlabeled(9, f + MOVE)
        self.assertIn("9", det.tasks)
        np.testing.assert_allclose(det.score(task_zero[1] + MOVE, task=9), det.score(task_zero[1], task=0), rtol=1e-3, atol=1e-4)

    def test_bad_updates(self):
        det = fs.Detector.load(self.model)
        with self.assertRaises(ValueError):
            det.observe_unlabeled(0, np.zeros((3, F + 1), np.float32))  # wrong width
        bad = np.zeros((3, F), np.float32)
        bad[1, 2] = np.nan
        with self.assertRaises(ValueError):
            fs.Monitor(det).observe_unlabeled(0, bad)
        with self.assertRaises(TypeError):
            det.score(self.written[0][1], task=True)
        plain = os.path.join(self.tmp.name, "plain.fsdet")
        cli("train", self.file, "--epochs", 1, "--hidden", 4, "-o", plain)
        with self.assertRaises(ValueError):
            fs.Detector.load(plain).observe_unlabeled(0, self.written[0][1])
        self.assertFalse(fs.Detector.load(plain).task_normalised)


if __name__ == "__main__":
    unittest.main()
