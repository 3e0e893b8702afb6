"""`import failurespot` end to end: recording, reading, the monitor against the CLI, labels and
bad input. Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH at build/python and
FS_CLI / FS_GUI naming the binaries."""

import csv
import gc
import os
import subprocess
import tempfile
import unittest

import numpy as np

import failurespot as fs

CLI = os.environ["FS_CLI"]
GUI = os.environ.get("FS_GUI", "")


def cli(*args):
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"failurespot-cli {' '.join(map(str, args))}: {done.stderr}")
    return done.stdout


def record(path, trajectories=2, T=12, F=16, H=4, K=2, D=3, frames=True, seed=0):
    """A stand-in policy's rollouts; returns what was written, per trajectory."""
    rng = np.random.default_rng(seed)
    written = []
    with fs.RolloutWriter(str(path), policy="test-policy", chunk_size=H, exec_steps=K) as writer:
        for k in range(trajectories):
            writer.begin(task_id=k % 2, task=f"task {k % 2}")
            feats = rng.standard_normal((T, F)).astype(np.float32)
            chunks = rng.standard_normal((T, H, D)).astype(np.float32)
            rgb = rng.integers(0, 255, (T * K, 8, 10, 3), dtype=np.uint8)
            for t in range(T):
                writer.add_step(feats[t], chunks[t], env_step=t * K)
            if frames:
                for f in rgb:
                    writer.add_frame(f)
            key = writer.end(success=bool(k % 2))
            written.append(dict(key=key, features=feats, chunks=chunks, frames=rgb, success=bool(k % 2), task_id=k % 2))
    return written


class TestFailureSpot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cls.sim = os.path.join(cls.dir, "sim.h5")
        cli("simulate", "--policy", "pi0", "--rollouts", 3, "--feature-dim", 16, "--no-frames", "-o", cls.sim)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_lerobot_folder(self):
        """A LeRobot dataset folder opens as it is; `features` picks one per-frame column."""
        folder = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "lerobot-g1")
        if not os.path.exists(os.path.join(folder, "meta", "info.json")):
            self.skipTest("../shared/data/lerobot-g1 is absent: the LeRobot dataset is not opened")
        d = fs.open(folder)
        self.assertEqual(len(d), 100)
        first = d[0]
        self.assertEqual(first.key, "episode_0")
        self.assertEqual(first.features.shape, (479, 52))  # action 26 + observation.state 26
        only = fs.open(folder, features="observation.state")
        np.testing.assert_array_equal(only[0].features, first.features[:, 26:])
        with self.assertRaises(fs.DataError):
            fs.open(folder, features="no.such.column")

    def test_round_trip(self):
        path = os.path.join(self.dir, "recorded.h5")
        written = record(path)
        ds = fs.open(path)
        self.assertEqual(len(ds), 2)
        self.assertEqual(ds.info["policy"], "test-policy")
        self.assertEqual((ds.info["chunk_size"], ds.info["exec_steps"], ds.info["feature_dim"]), (4, 2, 16))
        for w, traj in zip(written, ds):
            self.assertEqual(traj.key, w["key"])
            self.assertIs(traj.success, w["success"])
            self.assertEqual(traj.task_id, w["task_id"])
            np.testing.assert_array_equal(traj.features, w["features"])
            np.testing.assert_array_equal(traj.action_chunks, w["chunks"])
            np.testing.assert_array_equal(traj.env_step, np.arange(12) * 2)
            # Executed: each chunk's first K actions, one row per env step.
            np.testing.assert_array_equal(traj.actions, w["chunks"][:, :2, :].reshape(-1, 3))
            self.assertEqual(traj.frame_count(), 24)
            np.testing.assert_array_equal(traj.frame(5), w["frames"][5])
            self.assertEqual(traj.features.dtype, np.float32)
            self.assertFalse(traj.features.flags.writeable)
        self.assertEqual(ds["demo_1"].key, "demo_1")
        self.assertEqual(ds[-1].key, "demo_1")
        self.assertIn("demo_0", ds)

    def test_recorded_file_opens_in_cli_and_workbench(self):
        path = os.path.join(self.dir, "inspect.h5")
        record(path, trajectories=3)
        report = cli("inspect", path)
        self.assertIn("test-policy", report)
        self.assertIn("3", report)
        if GUI:
            shot = os.path.join(self.dir, "workbench.png")
            env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
            done = subprocess.run([GUI, "--screenshot", shot, "--db", os.path.join(self.dir, "gui.sqlite"), path],
                                  capture_output=True, text=True, env=env, timeout=120)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertGreater(os.path.getsize(shot), 1000)

    def test_monitor_equals_cli_score(self):
        for kind in ("mlp", "lstm"):
            with self.subTest(kind=kind):
                model = os.path.join(self.dir, f"{kind}.fsdet")
                cli("train", self.sim, "--model", kind, "--epochs", 2, "--hidden", 16, "-o", model)
                scores_csv = os.path.join(self.dir, f"{kind}-scores.csv")
                cli("score", model, self.sim, "-o", scores_csv)
                expected = {}
                with open(scores_csv) as f:
                    for row in csv.DictReader(f):
                        expected.setdefault(row["trajectory"], []).append(float(row["score"]))
                detector = fs.Detector.load(model)
                self.assertEqual(detector.kind, kind)
                monitor = fs.Monitor(detector)
                ds = fs.open(self.sim)
                for traj in list(ds)[:8]:
                    monitor.reset()
                    streamed = []
                    for h in traj.features:
                        score, threshold, alarm = monitor.step(h)
                        streamed.append(score)
                        self.assertTrue(np.isnan(threshold))
                        self.assertFalse(alarm)
                    np.testing.assert_allclose(streamed, expected[traj.key], atol=1e-6, rtol=0)
                    np.testing.assert_allclose(detector.score(traj.features), expected[traj.key], atol=1e-6, rtol=0)

    def test_band_alarms(self):
        model = os.path.join(self.dir, "band.fsdet")
        cli("train", self.sim, "--epochs", 2, "--hidden", 16, "-o", model)
        scores_csv = os.path.join(self.dir, "band-scores.csv")
        cli("score", model, self.sim, "-o", scores_csv)
        ds = fs.open(self.sim)
        successes = [t.key for t in ds if t.success][:12]
        band_json = os.path.join(self.dir, "band.json")
        cli("band", scores_csv, "--calibration", ",".join(successes), "--alpha", 0.2, "--explain", band_json)
        monitor = fs.Monitor(fs.Detector.load(model), band_file=band_json)
        self.assertAlmostEqual(monitor.alpha, 0.2)
        band = monitor.band
        traj = next(t for t in ds if t.success is False)
        first = None
        for t, h in enumerate(traj.features):
            score, threshold, alarm = monitor.step(h)
            self.assertAlmostEqual(threshold, band[min(t, len(band) - 1)], places=5)
            self.assertEqual(alarm, score >= threshold)
            if alarm and first is None:
                first = t
        self.assertEqual(monitor.first_alarm, first)

    def test_bad_dtypes_and_shapes(self):
        model = os.path.join(self.dir, "dtype.fsdet")
        cli("train", self.sim, "--epochs", 1, "--hidden", 8, "-o", model)
        detector = fs.Detector.load(model)
        monitor = fs.Monitor(detector)
        with self.assertRaisesRegex(ValueError, r"features: expected a float32 array of shape \(16,\), got float64"):
            monitor.step(np.zeros(16))
        with self.assertRaisesRegex(ValueError, r"features: expected a float32 array of shape \(16,\), got float32 of shape \(15,\)"):
            monitor.step(np.zeros(15, np.float32))
        with self.assertRaisesRegex(ValueError, r"features: expected a float32 array of shape \(T, 16\)"):
            detector.score(np.zeros((5, 17), np.float32))
        with self.assertRaisesRegex(ValueError, r"features: .* got list"):
            detector.score([[0.0] * 16])
        # A strided float32 view is fine (copied once).
        self.assertEqual(detector.score(np.zeros((5, 32), np.float32)[:, ::2]).shape, (5,))
        path = os.path.join(self.dir, "bad.h5")
        writer = fs.RolloutWriter(path, policy="p", chunk_size=4, exec_steps=2)
        writer.begin(0, "t")
        with self.assertRaisesRegex(ValueError, r"chunk: expected a float32 array of shape \(4, D\)"):
            writer.add_step(np.zeros(8, np.float32), np.zeros((3, 2), np.float32), 0)
        with self.assertRaisesRegex(ValueError, r"features: expected a float32 array of shape \(F,\), got int64"):
            writer.add_step(np.zeros(8, np.int64), np.zeros((4, 2), np.float32), 0)
        writer.add_step(np.zeros(8, np.float32), np.zeros((4, 2), np.float32), 0)
        with self.assertRaisesRegex(ValueError, r"features: expected a float32 array of shape \(8,\)"):
            writer.add_step(np.zeros(9, np.float32), np.zeros((4, 2), np.float32), 2)
        with self.assertRaisesRegex(ValueError, r"env steps must increase"):
            writer.add_step(np.zeros(8, np.float32), np.zeros((4, 2), np.float32), 0)
        with self.assertRaisesRegex(ValueError, r"rgb: expected a uint8 array"):
            writer.add_frame(np.zeros((4, 4, 3), np.float32))
        with self.assertRaisesRegex(ValueError, "NaN"):
            writer.add_step(np.full(8, np.nan, np.float32), np.zeros((4, 2), np.float32), 2)
            writer.end(False)
        writer.abort()
        self.assertFalse(os.path.exists(path))

    def test_unclosed_writer_leaves_no_file(self):
        path = os.path.join(self.dir, "unclosed.h5")
        writer = fs.RolloutWriter(path, policy="p", chunk_size=2, exec_steps=1)
        writer.begin(0, "t")
        writer.add_step(np.zeros(4, np.float32), np.zeros((2, 2), np.float32), 0)
        writer.end(True)
        self.assertFalse(os.path.exists(path))
        del writer
        gc.collect()
        self.assertFalse(os.path.exists(path))
        self.assertFalse(os.path.exists(path + ".partial"))
        with self.assertRaises(RuntimeError):
            with fs.RolloutWriter(path, policy="p", chunk_size=2, exec_steps=1) as w:
                w.begin(0, "t")
                w.add_step(np.zeros(4, np.float32), np.zeros((2, 2), np.float32), 0)
                w.end(True)
                raise RuntimeError("the policy crashed")
        self.assertFalse(os.path.exists(path))
        self.assertFalse(os.path.exists(path + ".partial"))
        with self.assertRaisesRegex(ValueError, "no trajectory was recorded"):
            fs.RolloutWriter(path, policy="p", chunk_size=2, exec_steps=1).close()
        self.assertFalse(os.path.exists(path))

    def test_engine_errors(self):
        missing = os.path.join(self.dir, "missing.h5")
        with self.assertRaises(fs.DataError) as caught:
            fs.open(missing)
        self.assertIn(missing, str(caught.exception))
        with open(os.path.join(self.dir, "garbage.h5"), "wb") as f:
            f.write(b"not hdf5")
        with self.assertRaises(fs.DataError) as caught:
            fs.open(os.path.join(self.dir, "garbage.h5"))
        self.assertIn("garbage.h5", str(caught.exception))
        ds = fs.open(self.sim)
        with self.assertRaisesRegex(KeyError, "no trajectory 'nope'"):
            ds["nope"]
        with self.assertRaises(IndexError):
            ds[len(ds)]
        with self.assertRaises(fs.DataError):
            fs.Detector.load(self.sim)

    def test_labels(self):
        db = os.path.join(self.dir, "labels.sqlite")
        cli("labels", "import", db, "--from-ground-truth", self.sim)
        rows = fs.labels(db, as_dataframe=False)
        ds = fs.open(self.sim)
        self.assertEqual(len(rows), len(ds))
        by_key = {r["trajectory"]: r for r in rows}
        for traj in ds:
            truth = traj.ground_truth
            self.assertEqual(by_key[traj.key]["t_dev"], truth["t_dev"])
            self.assertEqual(by_key[traj.key]["t_rec"], truth["t_rec"])
        self.assertEqual(len(fs.labels(db, dataset=self.sim, as_dataframe=False)), len(ds))
        other = os.path.join(self.dir, "other.h5")
        record(other)
        with self.assertRaises(fs.StoreError):
            fs.labels(db, dataset=other, as_dataframe=False)
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.assertIsInstance(fs.labels(db), list)
        else:
            self.assertEqual(len(fs.labels(db)), len(ds))

    def test_threads_share_a_dataset(self):
        # Arrays load without the GIL; threads reading one dataset (and one trajectory) get the
        # same arrays as a single reader.
        import threading
        ds = fs.open(self.sim)
        expected = [ds[i].features.copy() for i in range(len(ds))]
        shared = fs.open(self.sim)[0]
        failures = []

        def read(offset):
            for i in range(len(ds)):
                k = (i + offset) % len(ds)
                if not np.array_equal(ds[k].features, expected[k]) or not np.array_equal(shared.features, expected[0]):
                    failures.append(k)

        threads = [threading.Thread(target=read, args=(k * 7,)) for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(failures, [])

    def test_docstrings_and_stubs(self):
        for name in fs.__all__:
            self.assertTrue(getattr(fs, name).__doc__, name)
        for cls in (fs.Dataset, fs.Trajectory, fs.RolloutWriter, fs.Detector, fs.Monitor):
            for attr, value in vars(cls).items():
                if not attr.startswith("_"):
                    self.assertTrue(getattr(value, "__doc__", None), f"{cls.__name__}.{attr}")
        stub = os.path.join(os.path.dirname(fs.__file__), "__init__.pyi")
        with open(stub) as f:
            text = f.read()
        for name in ("def open", "class RolloutWriter", "def add_step", "class Monitor", "def step", "def labels"):
            self.assertIn(name, text)


if __name__ == "__main__":
    unittest.main()
