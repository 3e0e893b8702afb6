# Type stubs of `import failurespot` (the compiled _failurespot module and labels()).
from typing import Any, Iterator, Optional, Union, overload

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float32]

class DataError(ValueError):
    """The engine's error for bad input: the message names the file, trajectory and field."""

class StoreError(RuntimeError):
    """A label database could not be read (missing, locked, another schema)."""

class Trajectory:
    """One rollout of an open dataset. Arrays load on first access and are read-only views."""
    @property
    def key(self) -> str: ...
    @property
    def index(self) -> int: ...
    @property
    def task_id(self) -> int: ...
    @property
    def task(self) -> str: ...
    @property
    def success(self) -> Optional[bool]: ...
    @property
    def num_timestamps(self) -> int:
        """T, the policy queries."""
    @property
    def num_samples(self) -> int:
        """N, the environment steps."""
    @property
    def features(self) -> FloatArray:
        """The policy's hidden states h_t, float32 (T, F)."""
    @property
    def action_chunks(self) -> FloatArray:
        """The predicted action chunks, float32 (T, H, D)."""
    @property
    def env_step(self) -> npt.NDArray[np.int32]:
        """The env step of each query, int32 (T,)."""
    @property
    def actions(self) -> FloatArray:
        """The executed actions, float32 (N, D)."""
    @property
    def signals(self) -> dict[str, FloatArray]:
        """Named per-timestep signals, float32 (T,) each."""
    @property
    def ground_truth(self) -> Optional[dict[str, Any]]:
        """Simulated ground truth {'t_dev', 't_rec', 'mode'}, or None."""
    def frame_count(self, camera: int = 0) -> int: ...
    def frame(self, index: int, camera: int = 0) -> npt.NDArray[np.uint8]:
        """Frame `index` (an env step) as RGB uint8 (H, W, 3)."""

class Dataset:
    """A rollout dataset opened with failurespot.open()."""
    @property
    def info(self) -> dict[str, Any]:
        """path, format, policy, chunk_size (H), exec_steps (K), action_dim, feature_dim, trajectories, signal_names, cameras."""
    def __len__(self) -> int: ...
    @overload
    def __getitem__(self, index: int) -> Trajectory: ...
    @overload
    def __getitem__(self, key: str) -> Trajectory: ...
    def __contains__(self, key: str) -> bool: ...
    def __iter__(self) -> Iterator[Trajectory]: ...
    def keys(self) -> list[str]: ...

def open(path: str, features: str = "") -> Dataset:
    """Opens a rollout file, a robomimic/LIBERO HDF5 file, a LeRobot dataset folder, a folder of them or the pi0
    JSON-lines folder; `features` names a LeRobot per-frame column to use as the features."""

class RolloutWriter:
    """Records rollouts one trajectory at a time; the file appears at `path` only when closed cleanly."""
    def __init__(self, path: str, *, policy: str, chunk_size: int, exec_steps: int, compression: int = 4) -> None: ...
    def begin(self, task_id: int, task: str = "") -> None:
        """Starts a trajectory (demo_0, demo_1, ...)."""
    def add_step(self, features: FloatArray, chunk: FloatArray, env_step: int, executed: Optional[FloatArray] = None) -> None:
        """One policy query: features (F,), chunk (H, D), its env step; executed (k <= K, D) defaults to the chunk's first K."""
    def add_frame(self, rgb: npt.NDArray[np.uint8]) -> None:
        """The camera frame of the next env step, uint8 (H, W, 3)."""
    def end(self, success: bool) -> str:
        """Writes the trajectory with its outcome; returns its key."""
    def close(self) -> None:
        """Finishes the file and renames it into place."""
    def abort(self) -> None:
        """Drops the file; nothing is left at the path."""
    @property
    def closed(self) -> bool: ...
    @property
    def count(self) -> int: ...
    @property
    def path(self) -> str: ...
    def __enter__(self) -> "RolloutWriter": ...
    def __exit__(self, *exc: Any) -> bool: ...

Task = Union[int, str, None]

recommended_method: str
"""The trajectory method `train --labels trajectory` and the workbench train by default."""

class Detector:
    """A trained failure detector (.fsdet)."""
    @staticmethod
    def load(path: str) -> "Detector": ...
    def score(self, features: FloatArray, task: Task = None) -> FloatArray:
        """The failure score per timestep, float32 (T,), from features float32 (T, F); task: the trajectory's task_id."""
    def probabilities(self, features: FloatArray, task: Task = None) -> FloatArray:
        """p_t per timestep, float32 (T,)."""
    def observe_unlabeled(self, task: Task, features: FloatArray) -> None:
        """Adds an unlabeled rollout (T, F) of a task to a task-normalised detector's statistics."""
    def save(self, path: str) -> None:
        """Writes the detector with its statistics as updated."""
    @property
    def feature_dim(self) -> int: ...
    @property
    def kind(self) -> str: ...
    @property
    def cumulative(self) -> bool: ...
    @property
    def method(self) -> str: ...
    @property
    def task_normalised(self) -> bool: ...
    @property
    def task_projected(self) -> bool:
        """True for a detector that projects the task-predictive directions out of h_t (TaskProject-MLP)."""
    @property
    def removed_directions(self) -> int: ...
    @property
    def tasks(self) -> list[str]: ...

class Monitor:
    """The streaming detector: one step per policy query, constant work per step."""
    def __init__(self, detector: Detector, band_file: Optional[str] = None, task: Task = None) -> None: ...
    def step(self, features: FloatArray) -> tuple[float, float, bool]:
        """(score, threshold, alarm) for this step's features float32 (F,); threshold is NaN without a band."""
    def reset(self, task: Task = None) -> None:
        """Starts a new episode (of `task`; None keeps the current task)."""
    def observe_unlabeled(self, task: Task, features: FloatArray) -> None:
        """Adds a finished unlabeled rollout (T, F) of a task to this monitor's task statistics."""
    @property
    def task(self) -> Optional[str]: ...
    @property
    def detector(self) -> Detector: ...
    @property
    def probability(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def first_alarm(self) -> Optional[int]: ...
    @property
    def alpha(self) -> Optional[float]: ...
    @property
    def band(self) -> Optional[FloatArray]: ...

def labels(db: str, dataset: Optional[str] = None, as_dataframe: Optional[bool] = None) -> Union[list[dict[str, Any]], Any]:
    """The counting annotations of a label database (labeled or needs review, with an outcome), as a pandas DataFrame when pandas is importable, else a list of dicts."""
