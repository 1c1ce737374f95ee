"""Where a scan's per-point classes come from: the simulator's exact ones, or PolarNet's (paper Sec. III-A).

DeepIPCv2 never sees true classes: every scan is first segmented by PolarNet and the views are drawn from
its predictions ([Conventions: PolarNet][conventions-polarnet]). ipclab can draw them either way, and every
place where scans become views takes the same ``segmenter`` option: ``"oracle"`` (the default: the recorded
``velodyne/lidseg`` files, or in closed loop the simulator's classes, exact) or the path of a PolarNet
checkpoint ([Segmenter][ipclab.polarnet.segment.Segmenter]), which labels every scan again.
[resolve_labels][ipclab.dataset.labels.resolve_labels] is the one function that reads that option, for
[DrivingDataset][ipclab.dataset.driving.DrivingDataset],
[DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver], ``ipclab evaluate``, ``ipclab reproduce`` and
``ipclab online``; the [Labels][ipclab.dataset.labels.Labels] it returns labels scans and says, in reports and
cache keys, which labels were used (the checkpoint's SHA-256, so a changed file is never taken for the old
one).

PolarNet is imported only when a checkpoint is named, so the oracle path loads nothing more than before.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ipclab._hash import sha256_file
from ipclab.dataset.layout import LABELS_ORACLE
from ipclab.perception.scans import ego_to_kitti

ORACLE = LABELS_ORACLE  # the option's value for the simulator's exact classes
POLARNET = "polarnet"  # Labels.kind of classes predicted by a PolarNet checkpoint


@dataclass(frozen=True, eq=False)
class Labels:
    """Where per-point classes come from, and (for PolarNet) the loaded network that makes them.

    Attributes
    ----------
    kind : str
        ``"oracle"`` or ``"polarnet"``.
    checkpoint : Path or None
        The PolarNet checkpoint (None for the oracle, or a network built in memory).
    sha256 : str or None
        Hex SHA-256 of the checkpoint file's bytes (of the weights for a network built in memory).
    segmenter : Segmenter or None
        The loaded [Segmenter][ipclab.polarnet.segment.Segmenter] (None for the oracle).
    """

    kind: str = ORACLE
    checkpoint: Path | None = None
    sha256: str | None = None
    segmenter: Any = field(default=None, repr=False)

    @property
    def oracle(self) -> bool:
        """True when the recorded (or simulated) classes are used as they are."""
        return self.kind == ORACLE

    @property
    def key(self) -> str:
        """What caches are keyed by: ``"oracle"`` or ``"polarnet-<SHA-256>"``."""
        return ORACLE if self.oracle else f"{POLARNET}-{self.sha256}"

    def to_dict(self) -> dict:
        """The record written into reports: ``{"labels": "oracle"}`` or labels, checkpoint and SHA-256."""
        if self.oracle:
            return {"labels": ORACLE}
        return {"labels": POLARNET, "checkpoint": None if self.checkpoint is None else str(self.checkpoint),
                "sha256": self.sha256}

    def describe(self) -> str:
        """One line for tables and logs, e.g. ``PolarNet checkpoints/polarnet_lite.pt (SHA-256 1a2b...)``."""
        if self.oracle:
            return "oracle (the simulator's exact classes)"
        return f"PolarNet {self.checkpoint or '(in memory)'} (SHA-256 {self.sha256[:12]})"

    def classify(self, points: np.ndarray) -> np.ndarray:
        """PolarNet's learning classes of a scan in the sensor frame (x forward, y left, z up).

        Parameters
        ----------
        points : ndarray, shape (N, 4)
            x, y, z [m] and remission, as [read_pcd][ipclab.perception.scans.read_pcd] returns them; N may be
            0.

        Returns
        -------
        ndarray, shape (N,), int64
            Classes 1..19.

        Raises
        ------
        RuntimeError
            For the oracle, which has no network to ask.
        """
        if self.segmenter is None:
            raise RuntimeError("oracle labels come with the scan: there is no segmenter to run")
        if len(points) == 0:  # a scan that hit nothing (PolarNet refuses an empty scan)
            return np.zeros(0, dtype=np.int64)
        return self.segmenter(points)

    def classify_ego(self, points: np.ndarray) -> np.ndarray:
        """[classify][ipclab.dataset.labels.Labels.classify] for a scan in the ego frame (x right, y forward,
        z up; [Conventions: frames][conventions-frames]), as [load_scan][ipclab.perception.scans.load_scan]
        and the simulator give it: turned back into the sensor frame first (exactly: only axes swap and change
        sign)."""
        points = np.asarray(points)
        return self.classify(ego_to_kitti(points) if len(points) else points)


def weights_sha256(model) -> str:
    """Hex SHA-256 over a network's ``state_dict`` (names, shapes and bytes), for one built in memory."""
    h = hashlib.sha256()
    for name, tensor in model.state_dict().items():
        array = tensor.detach().cpu().contiguous().numpy()
        h.update(f"{name}:{array.dtype}:{array.shape};".encode())
        h.update(array.tobytes())
    return h.hexdigest()


def resolve_labels(segmenter: Any = None, device: str = "cpu") -> Labels:
    """Read a ``segmenter`` option: ``None`` or ``"oracle"``, a PolarNet checkpoint path, a loaded
    [Segmenter][ipclab.polarnet.segment.Segmenter], or [Labels][ipclab.dataset.labels.Labels] (returned as it
    is).

    Parameters
    ----------
    segmenter : None, str, Path, Segmenter or Labels
        What to label scans with.
    device : str
        Where a PolarNet named by path runs.

    Returns
    -------
    Labels

    Raises
    ------
    FileNotFoundError
        If a checkpoint path does not exist.
    ValueError
        If the file is not a PolarNet checkpoint (a DeepIPCv2 checkpoint, say), or the value is none of
        the above.
    """
    if isinstance(segmenter, Labels):
        return segmenter
    if segmenter is None or (isinstance(segmenter, str) and segmenter == ORACLE):
        return Labels()
    from ipclab.polarnet.segment import Segmenter  # deferred: torch's PolarNet loads only when asked for

    if isinstance(segmenter, Segmenter):
        path = segmenter.checkpoint
        digest = sha256_file(path) if path else weights_sha256(segmenter.model)
        return Labels(POLARNET, path, digest, segmenter)
    if not isinstance(segmenter, (str, Path)):
        raise ValueError(f"segmenter must be 'oracle', a PolarNet checkpoint path or a Segmenter, got "
                         f"{type(segmenter).__name__}")
    path = Path(segmenter)
    if not path.is_file():
        raise FileNotFoundError(f"segmenter checkpoint not found: {path} (expected 'oracle' or a PolarNet "
                                "checkpoint such as checkpoints/polarnet_lite.pt)")
    try:
        loaded = Segmenter.from_checkpoint(path, device)
    except ValueError as exc:
        raise ValueError(f"segmenter must be 'oracle' or a PolarNet checkpoint: {exc}") from None
    return Labels(POLARNET, path, sha256_file(path), loaded)
