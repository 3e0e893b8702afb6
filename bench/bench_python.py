"""The Python module's side of the monitor benchmark (bench/bench_monitor.cpp is the C++ side):
Monitor.step's median time per call from Python, and reading a trajectory's features through
failurespot.open. Same inputs and output lines as bench_monitor.
Usage: PYTHONPATH=build/python python3 bench/bench_python.py ROLLOUTS.h5 MODEL.fsdet [MODEL.fsdet ...]"""

import sys
import time

import failurespot as fs


def median_ms(repeats, work):
    times = []
    for r in range(repeats):
        start = time.perf_counter()
        work(r)
        times.append((time.perf_counter() - start) * 1000.0)
    times.sort()
    return times[len(times) // 2]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    path, models = sys.argv[1], sys.argv[2:]
    ds = fs.open(path)
    # A new Trajectory each time: its arrays load on first access (the cache is per object).
    read_ms = median_ms(21, lambda r: ds[0].features.sum())
    features = ds[0].features
    print(f"read trajectory 0 (T={features.shape[0]}, F={features.shape[1]}) features_ms median={read_ms:.3f}")
    T = features.shape[0]
    rows = [features[t] for t in range(T)]
    for model in models:
        detector = fs.Detector.load(model)
        monitor = fs.Monitor(detector)
        sink = [0.0]

        def step(r):
            if r % T == 0:
                monitor.reset()
            sink[0] += monitor.step(rows[r % T])[0]

        step_us = 1000.0 * median_ms(4001, step)
        print(f"monitor {detector.kind} F={detector.feature_dim} step_us median={step_us:.2f} (checksum {sink[0]:.3f})")


if __name__ == "__main__":
    main()
