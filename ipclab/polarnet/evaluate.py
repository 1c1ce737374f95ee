"""How well a PolarNet segments: per-class IoU, mIoU, a confusion matrix, time per scan.

IoU of class c over a set of points is TP / (TP + FP + FN), counted from the confusion matrix (rows: true
class, columns: predicted), over the points whose true class is not unlabeled: SemanticKITTI ignores
unlabeled points in scoring, so a prediction on them is neither right nor wrong. The mIoU is the mean over
the classes that occur, in the truth or the predictions (a class that is neither true nor predicted anywhere
has no IoU; one predicted but never true scores 0), as PolarNet's own evaluation takes ``nanmean``. On
SemanticKITTI's test set every class occurs, so this is its usual mIoU.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from tqdm.auto import tqdm

from ipclab.dataset.layout import list_recordings
from ipclab.perception.classes import CLASS_NAMES, NUM_CLASSES
from ipclab.perception.scans import read_lidseg
from ipclab.polarnet.segment import Segmenter, read_scan, scan_frames

IGNORED = (0,)  # unlabeled
RANGE_EDGES = (0.0, 5.0, 10.0, 20.0, 30.0, 50.0, np.inf)  # [m] distance bins of accuracy_by_range


def confusion_matrix(truth: np.ndarray, predicted: np.ndarray, num_classes: int = NUM_CLASSES) -> np.ndarray:
    """Counts (num_classes, num_classes), int64: entry [t, p] = points of true class t predicted p.

    Raises
    ------
    ValueError
        If the arrays differ in shape or hold classes outside 0 .. num_classes - 1.
    """
    truth, predicted = np.asarray(truth).reshape(-1), np.asarray(predicted).reshape(-1)
    if truth.shape != predicted.shape:
        raise ValueError(f"truth and predicted must have the same shape, got {truth.shape} and "
                         f"{predicted.shape}")
    for name, a in (("truth", truth), ("predicted", predicted)):
        if a.size and (a.dtype.kind not in "iu" or a.min() < 0 or a.max() >= num_classes):
            raise ValueError(f"{name} must be integer classes 0..{num_classes - 1}")
    flat = truth.astype(np.int64) * num_classes + predicted.astype(np.int64)
    return np.bincount(flat, minlength=num_classes**2).reshape(num_classes, num_classes)


def class_iou(confusion: np.ndarray, ignored: tuple[int, ...] = IGNORED) -> np.ndarray:
    """IoU = TP / (TP + FP + FN) per class, (C,) float64, from a confusion matrix (C, C).

    Rows of ``ignored`` classes (points whose truth is unlabeled) are left out before counting, and those
    classes get NaN, as does a class with no true and no predicted point.
    """
    conf = np.array(confusion, dtype=np.float64)
    if conf.ndim != 2 or conf.shape[0] != conf.shape[1]:
        raise ValueError(f"confusion must be a square matrix, got shape {conf.shape}")
    conf[list(ignored), :] = 0.0
    tp = np.diag(conf)
    union = conf.sum(axis=0) + conf.sum(axis=1) - tp
    with np.errstate(invalid="ignore", divide="ignore"):
        iou = np.where(union > 0, tp / union, np.nan)
    iou[list(ignored)] = np.nan
    return iou


def mean_iou(iou: np.ndarray) -> float:
    """Mean of the classes that have an IoU (NaN entries left out); NaN when none has."""
    iou = np.asarray(iou, dtype=np.float64)
    return float(np.nanmean(iou)) if np.isfinite(iou).any() else float("nan")


@dataclass
class SegmentationScore:
    """What [evaluate_segmenter][ipclab.polarnet.evaluate.evaluate_segmenter] measured."""

    confusion: np.ndarray  # (20, 20) int64 point counts, rows true class
    iou: np.ndarray  # (20,) float64, NaN for unlabeled and for classes absent from truth and predictions
    miou: float
    frames: int
    points: int
    ms_per_scan: float  # mean wall time of voxelisation + network + labels per scan [ms]
    range_accuracy: np.ndarray = field(default_factory=lambda: np.zeros(0))  # per RANGE_EDGES bin

    def to_dict(self) -> dict:
        """The score as plain values for a results file: confusion, per-class IoU (None where undefined),
        mIoU, frames, points and the range accuracy; not the time per scan, which differs between runs."""
        return {"miou": round(float(self.miou), 6), "frames": int(self.frames), "points": int(self.points),
                "iou": {CLASS_NAMES[c]: (round(float(v), 6) if np.isfinite(v) else None)
                        for c, v in enumerate(self.iou)},
                "confusion": self.confusion.astype(int).tolist(),
                "range_accuracy": [round(float(v), 6) if np.isfinite(v) else None
                                   for v in self.range_accuracy]}

    def table(self) -> str:
        """Per-class IoU as text lines, one class a line, and the mIoU."""
        lines = [f"{CLASS_NAMES[c]:>14s}  {self.iou[c]:.3f}" for c in range(len(self.iou))
                 if np.isfinite(self.iou[c])]
        return "\n".join([*lines, f"{'mIoU':>14s}  {self.miou:.3f}"])


def accuracy_by_range(points: np.ndarray, truth: np.ndarray, predicted: np.ndarray,
                      edges: tuple[float, ...] = RANGE_EDGES) -> tuple[np.ndarray, np.ndarray]:
    """Point accuracy in horizontal-distance bins (unlabeled points left out).

    Parameters
    ----------
    points : ndarray, shape (N, >=2)
        x, y [m] in the sensor frame.
    truth, predicted : ndarray, shape (N,)
    edges : tuple of float
        Bin edges [m], increasing.

    Returns
    -------
    correct, total : ndarray, shape (len(edges) - 1,), int64
        Correct and scored points per bin; accuracy = correct / total.
    """
    rho = np.hypot(np.asarray(points)[:, 0], np.asarray(points)[:, 1])
    scored = np.asarray(truth) != 0
    bins = np.digitize(rho, edges[1:-1])
    total = np.bincount(bins[scored], minlength=len(edges) - 1)
    right = scored & (np.asarray(truth) == np.asarray(predicted))
    correct = np.bincount(bins[right], minlength=len(edges) - 1)
    return correct, total


def evaluate_segmenter(segmenter: Segmenter, root, split: str = "test_routes", every: int = 1,
                       progress: bool = True) -> SegmentationScore:
    """Segment every ``every``-th scan of a split and score it against its ``velodyne/lidseg`` labels.

    Parameters
    ----------
    segmenter : Segmenter
    root : str or Path
        Data set in the published layout.
    split : str
        ``train_routes``, ``val_routes`` or ``test_routes``.
    every : int
        Take frames 0, every, 2 * every, ... of each recording (consecutive scans at 4 Hz are much alike).
    progress : bool

    Returns
    -------
    SegmentationScore

    Raises
    ------
    ValueError
        If the split holds no labelled scan or ``every`` < 1.
    """
    if not isinstance(every, int) or every < 1:
        raise ValueError(f"every must be an integer >= 1, got {every!r}")
    jobs = [(r, f) for r in list_recordings(root, (split,)) for f in scan_frames(r)[::every]
            if r.lidseg_path(f).is_file()]
    if not jobs:
        raise ValueError(f"{root}/{split}: no scan with labels (velodyne/lidar/*.pcd with "
                         "velodyne/lidseg/*.npy)")
    confusion = np.zeros((NUM_CLASSES, NUM_CLASSES), dtype=np.int64)
    correct = total = np.zeros(len(RANGE_EDGES) - 1, dtype=np.int64)
    seconds, points = 0.0, 0
    for recording, frame in tqdm(jobs, desc=f"evaluate {split}", disable=not progress, leave=False):
        scan, truth = read_scan(recording.pcd_path(frame)), read_lidseg(recording.lidseg_path(frame))
        if len(truth) != len(scan):
            raise ValueError(f"{recording.lidseg_path(frame)}: {len(truth)} labels for {len(scan)} points")
        start = time.perf_counter()
        predicted = segmenter(scan)
        seconds += time.perf_counter() - start
        confusion += confusion_matrix(truth, predicted)
        c, t = accuracy_by_range(scan, truth, predicted)
        correct, total, points = correct + c, total + t, points + len(scan)
    iou = class_iou(confusion)
    with np.errstate(invalid="ignore", divide="ignore"):
        range_accuracy = np.where(total > 0, correct / np.maximum(total, 1), np.nan)
    return SegmentationScore(confusion, iou, mean_iou(iou), len(jobs), points, 1000 * seconds / len(jobs),
                             range_accuracy)

