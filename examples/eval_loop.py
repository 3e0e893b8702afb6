#!/usr/bin/env python3
"""A policy evaluation loop with FailureSpot in it: record the rollout, monitor every step.

A stand-in policy replays the hidden states and action chunks of simulated rollouts (put your
policy's forward pass there: its h_t and its predicted chunk). Each step is recorded with
failurespot.RolloutWriter and fed to failurespot.Monitor, which raises an alarm as soon as the
detector's score crosses the conformal band; then the recording is opened again and summarised.

    PYTHONPATH=build/python python3 examples/eval_loop.py            # sets itself up with the CLI
    PYTHONPATH=build/python python3 examples/eval_loop.py --model det.fsdet --band band.json \\
        --replay rollouts.h5

Without --model it needs failurespot-cli (FS_CLI, or on PATH, or build/app/) to simulate a
small dataset, train an MLP detector on it and calibrate a band on its successful rollouts.
"""

import argparse
import csv
import os
import shutil
import subprocess
import sys

import numpy as np

import failurespot as fs


def find_cli():
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.environ.get("FS_CLI"), shutil.which("failurespot-cli"),
                      os.path.join(here, "..", "build", "app", "failurespot-cli")):
        if candidate and os.path.exists(candidate):
            return candidate
    sys.exit("eval_loop.py: no failurespot-cli found (set FS_CLI or build the project), or pass --model and --band")


def run(cli, *args):
    subprocess.run([cli, *map(str, args)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def set_up(out):
    """A simulated dataset, a detector trained on it and a band calibrated on its successes."""
    cli = find_cli()
    data, model = os.path.join(out, "simulated.h5"), os.path.join(out, "detector.fsdet")
    scores, band = os.path.join(out, "scores.csv"), os.path.join(out, "band.json")
    print("setting up: simulate, train, score, calibrate a band ...", flush=True)
    run(cli, "simulate", "--policy", "pi0", "--rollouts", 6, "--feature-dim", 64, "--no-frames", "-o", data)
    run(cli, "train", data, "--labels", "timestamp", "--epochs", 15, "--hidden", 64, "-o", model)
    run(cli, "score", model, data, "-o", scores)
    ds = fs.open(data)
    successes = [t.key for t in ds if t.success]
    run(cli, "band", scores, "--calibration", ",".join(successes), "--alpha", 0.1, "--explain", band)
    return data, model, band


class ReplayPolicy:
    """Stands in for a VLA policy: at each query returns (h_t, action chunk) of a recorded rollout."""

    def __init__(self, trajectory):
        self.features = trajectory.features
        self.chunks = trajectory.action_chunks
        self.t = 0

    def done(self):
        return self.t >= len(self.features)

    def act(self, observation):
        h, chunk = self.features[self.t], self.chunks[self.t]
        self.t += 1
        return h, chunk


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output-dir", default="eval-loop-output", help="where the recording (and the set-up files) go")
    parser.add_argument("--model", help="a trained detector (.fsdet)")
    parser.add_argument("--band", help="a band from `failurespot-cli band --explain` (no alarms without one)")
    parser.add_argument("--replay", help="rollouts whose steps the stand-in policy replays")
    parser.add_argument("--episodes", type=int, default=3)
    args = parser.parse_args()
    os.makedirs(args.output_dir, exist_ok=True)
    if args.model:
        data, model, band = args.replay, args.model, args.band
        if not data:
            sys.exit("eval_loop.py: --model needs --replay FILE for the stand-in policy")
    else:
        data, model, band = set_up(args.output_dir)

    source = fs.open(data)
    info = source.info
    monitor = fs.Monitor(fs.Detector.load(model), band_file=band)
    # Failures first, so the run shows an alarm; a real loop runs its own tasks.
    episodes = sorted(source, key=lambda t: bool(t.success))[: args.episodes]
    recording = os.path.join(args.output_dir, "recorded.h5")
    with fs.RolloutWriter(recording, policy=info["policy"], chunk_size=info["chunk_size"],
                          exec_steps=info["exec_steps"]) as writer:
        for episode in episodes:
            policy = ReplayPolicy(episode)
            writer.begin(task_id=episode.task_id, task=episode.task)
            monitor.reset()
            env_step, alarm_at = 0, None
            while not policy.done():
                h, chunk = policy.act(observation=None)
                score, threshold, alarm = monitor.step(h)  # before the chunk runs
                if alarm and alarm_at is None:
                    alarm_at = policy.t - 1
                    print(f"  {episode.key}: alarm at step {alarm_at} (score {score:.3f} >= band {threshold:.3f})")
                writer.add_step(h, chunk, env_step)
                env_step += info["exec_steps"]  # the executed part of the chunk
            outcome = bool(episode.success)
            key = writer.end(success=outcome)
            truth = episode.ground_truth or {}
            print(f"episode {key} (replaying {episode.key}, {'success' if outcome else 'failure'}, true onset "
                  f"{truth.get('t_dev')}): {'alarm at step %d' % alarm_at if alarm_at is not None else 'no alarm'}")

    recorded = fs.open(recording)
    print(f"recorded {len(recorded)} episodes to {recording}:")
    for traj in recorded:
        print(f"  {traj.key}: T={traj.num_timestamps} queries, N={traj.num_samples} env steps, "
              f"features {traj.features.shape}, chunks {traj.action_chunks.shape}, success={traj.success}")
    assert len(recorded) == len(episodes)


if __name__ == "__main__":
    main()
