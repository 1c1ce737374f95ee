"""What one DeepIPCv2 training sample is: where it comes from, what it holds, and its waypoint ground truth
(paper Sec. III-B; [Conventions: layout][conventions-layout]).

- [Sample][ipclab.samples.Sample]: a sample's recording, frame name and position in record order;
  ``resolve_split`` maps ``"train"``, ``"val"``, ``"test"`` to the layout's split folders;
- ``_RecordingIndex``: the arrays of one recording's samples (route points rp1 and rp2 and the command of
  Algorithm 1, waypoint targets, wheel speeds, steering and throttle);
- [waypoint_targets][ipclab.samples.waypoint_targets]: the waypoint ground truth, the odometry position 4, 8
  and 12 frames later (1, 2 and 3 s at 4 Hz, ``WAYPOINT_OFFSETS``) in the current ego frame.

[ipclab.dataset][] reads recordings into these ([index_recording][ipclab.dataset.index_recording]) and
serves them to PyTorch ([DrivingDataset][ipclab.dataset.DrivingDataset]); it also re-exports every name of
this module.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ipclab.layout import SPLITS, Recording, odometry_to_ego

WAYPOINT_OFFSETS = (4, 8, 12)  # frames ahead of the current one: 1, 2, 3 s at the 4 Hz record rate
_SPLIT_ALIASES = {"train": "train_routes", "val": "val_routes", "test": "test_routes"}


@dataclass(frozen=True)
class Sample:
    """Where one sample comes from: its recording, frame name and position in record order."""

    recording: Recording
    frame: str
    position: int  # index of the frame in the recording's record order


@dataclass
class _RecordingIndex:
    """Per-recording arrays for the frames that have three future poses (n = frames - 12)."""

    frames: list[str]
    rp1: np.ndarray  # (n, 2) m, ego
    rp2: np.ndarray  # (n, 2) m, ego
    command: np.ndarray  # (n,) int64, 0 straight, 1 left, 2 right
    waypoints: np.ndarray  # (n, 3, 2) m, ego
    wheels: np.ndarray  # (n, 2) rad/s
    steering: np.ndarray  # (n,)
    throttle: np.ndarray  # (n,)
    skipped: int


def resolve_split(split: str) -> str:
    """Map ``"train"``/``"val"``/``"test"`` (or the folder names) to the layout's split folder name."""
    name = _SPLIT_ALIASES.get(split, split)
    if name not in SPLITS:
        raise ValueError(f"split must be one of {tuple(_SPLIT_ALIASES)} or {SPLITS}, got {split!r}")
    return name


def waypoint_targets(
    positions: np.ndarray, yaws: np.ndarray, offsets: tuple[int, ...] = WAYPOINT_OFFSETS
) -> np.ndarray:
    """Waypoint ground truth of every frame that has all future poses (paper Sec. III-B).

    Parameters
    ----------
    positions : ndarray, shape (T, 2)
        Odometry positions [m] in record order (``whill_local_position_xyz`` x, y).
    yaws : ndarray, shape (T,)
        Odometry yaw [rad], counter-clockwise.
    offsets : tuple of int
        Frames ahead of the current frame, ascending (default 4, 8, 12: 1, 2, 3 s at 4 Hz).

    Returns
    -------
    ndarray, shape (T - max(offsets), K, 2)
        Future positions in each frame's ego frame (x right, y forward) [m]; the last ``max(offsets)``
        frames have no complete target and are left out.
    """
    positions = np.asarray(positions, dtype=np.float64)
    yaws = np.asarray(yaws, dtype=np.float64)
    if positions.ndim != 2 or positions.shape[1] != 2 or yaws.shape != positions.shape[:1]:
        raise ValueError(
            f"positions must have shape (T, 2) and yaws (T,), got {positions.shape} and {yaws.shape}"
        )
    horizon = max(offsets)
    n = max(positions.shape[0] - horizon, 0)
    steps = np.asarray(offsets)
    out = np.empty((n, len(offsets), 2))
    for t in range(n):  # a loop over frames, not points: odometry_to_ego is the one home of the maths
        out[t] = odometry_to_ego(positions[t], yaws[t], positions[t + steps])
    return out
