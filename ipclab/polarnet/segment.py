"""Segment scans with a trained PolarNet and write the labels in the published layout.

[Segmenter][ipclab.polarnet.segment.Segmenter] turns one scan, points (N, 4) in the sensor frame of the PCD
files (x forward, y left, z up [m], remission), into one learning class 0..19 per point, the convention of
``velodyne/lidseg/*.npy`` ([Conventions: classes][conventions-classes]): every point takes the argmax of the
voxel it falls in, network class k written as learning class k + 1, so a prediction is never 0 (unlabeled).
[segment_dataset][ipclab.polarnet.segment.segment_dataset] labels every scan of a data set that way
(``ipclab segment DIR``), so a recording without labels can feed ipclab's projections.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import yaml
from tqdm.auto import tqdm

from ipclab._atomic import atomic_write
from ipclab._hash import sha256_file
from ipclab.dataset.layout import SEGMENTER_MANIFEST, Recording, list_recordings
from ipclab.perception.scans import read_pcd, write_lidseg
from ipclab.polarnet.checkpoint import load_polarnet
from ipclab.polarnet.keymap import network_to_learning
from ipclab.polarnet.network import PolarNet, collate
from ipclab.polarnet.voxel import PolarVoxels, polar_voxelize

SELECTION_SEED = 0  # seeds the random choice of points in cells over the cap, so inference is repeatable


@torch.no_grad()
def predict_voxels(model: PolarNet, scans: list[PolarVoxels]) -> list[np.ndarray]:
    """Learning classes (1..19) of the points of voxelised scans, one (N_i,) int64 array per scan.

    The model runs in eval mode on its own device; points over a cell's cap are drawn with a generator
    seeded by ``SELECTION_SEED``, so equal inputs give equal labels.
    """
    model.eval()
    device = next(model.parameters()).device
    batch = collate(scans).to(device)
    generator = torch.Generator().manual_seed(SELECTION_SEED)
    classes = network_to_learning(model.point_logits(batch, generator=generator).argmax(dim=1)).cpu().numpy()
    return np.split(classes.astype(np.int64), np.cumsum([len(s.index) for s in scans])[:-1])


class Segmenter:
    """A loaded PolarNet that labels scans: ``segmenter(points) -> classes``.

    Parameters
    ----------
    model : PolarNet
        Put in eval mode; its grid comes from its config.

    Examples
    --------
    >>> seg = Segmenter.from_checkpoint("checkpoints/polarnet_lite.pt")  # doctest: +SKIP
    >>> classes = seg(read_pcd("velodyne/lidar/00000.pcd"))  # (N,) int64, 1..19  # doctest: +SKIP
    """

    def __init__(self, model: PolarNet) -> None:
        self.model = model.eval()
        self.grid = model.config.grid
        self.checkpoint: Path | None = None

    @classmethod
    def from_checkpoint(cls, path: str | Path, device: str | torch.device = "cpu") -> Segmenter:
        """Load an ipclab PolarNet checkpoint or weights file, or the released ``SemKITTI_PolarSeg.pt``
        ([load_polarnet][ipclab.polarnet.checkpoint.load_polarnet])."""
        segmenter = cls(load_polarnet(path, device).model)
        segmenter.checkpoint = Path(path)
        return segmenter

    def __call__(self, points: np.ndarray) -> np.ndarray:
        """Label one scan.

        Parameters
        ----------
        points : ndarray, shape (N, 4)
            x, y, z [m] in the sensor frame (x forward, y left, z up; what
            [read_pcd][ipclab.perception.scans.read_pcd] returns) and remission; N >= 1, all finite.

        Returns
        -------
        ndarray, shape (N,), int64
            Learning class 1..19 of every point (points outside the grid's volume take the class of the
            edge cell they are clipped onto).

        Raises
        ------
        ValueError
            If ``points`` is not (N, 4), is empty or holds NaN or infinite values.
        """
        return predict_voxels(self.model, [polar_voxelize(points, self.grid)])[0]


def segment_scan(model: PolarNet, points: np.ndarray) -> np.ndarray:
    """Learning classes (N,) int64, 1..19, of one scan (N, 4) in the sensor frame; see
    [Segmenter][ipclab.polarnet.segment.Segmenter]."""
    return Segmenter(model)(points)


@dataclass
class SegmentResult:
    """What [segment_dataset][ipclab.polarnet.segment.segment_dataset] did."""

    recordings: int
    frames: int
    points: int
    seconds: float  # wall time of reading, segmenting and writing
    manifest: Path


def scan_frames(recording: Recording) -> list[str]:
    """Frame names of a recording that have a scan (``velodyne/lidar/<frame>.pcd``), in record order."""
    lidar = recording.path / "velodyne" / "lidar"
    names = [p.stem for p in lidar.glob("*.pcd") if p.stem.isdigit()] if lidar.is_dir() else []
    return sorted(names, key=int)


def find_recordings(root: str | Path) -> list[Recording]:
    """The recordings under ``root``: ``root`` itself when it is one (it holds ``velodyne/lidar``), else every
    recording of the published layout below it.

    Raises
    ------
    FileNotFoundError
        If ``root`` is not a folder.
    ValueError
        If it holds no recording with scans.
    """
    root = Path(root)
    if not root.is_dir():
        raise FileNotFoundError(f"folder not found: {root}")
    if (root / "velodyne" / "lidar").is_dir():
        full = root.resolve()  # Recording(root, split, condition, route).path is full, however deep it is
        recordings = [Recording(full.parents[2], full.parents[1].name, full.parent.name, full.name)
                      if len(full.parents) >= 3 else Recording(full.parent, "", "", full.name)]
    else:
        recordings = [r for r in list_recordings(root) if scan_frames(r)]
    if not recordings or not any(scan_frames(r) for r in recordings):
        raise ValueError(f"{root}: no scans found (expected velodyne/lidar/*.pcd in a recording, or a "
                         "data set with train_routes/, val_routes/ or test_routes/)")
    return recordings


def segment_dataset(root: str | Path, segmenter: Segmenter, overwrite: bool = False,
                    progress: bool = True) -> SegmentResult:
    """Label every scan under ``root`` and write ``velodyne/lidseg/<frame>.npy`` beside it (atomically).

    Parameters
    ----------
    root : str or Path
        A data set in the published layout, or one recording folder.
    segmenter : Segmenter
    overwrite : bool
        Replace lidseg files that exist; without it, a folder that holds any is refused before any work.
    progress : bool
        Show a tqdm bar.

    Returns
    -------
    SegmentResult
        Counts, time and the manifest written to ``<root>/.ipclab/segmenter.yml`` (the checkpoint and its
        SHA-256, the grid, the frames labelled), so the labels can be told from the simulator's exact ones.

    Raises
    ------
    ValueError
        If there are no scans, or labels exist and ``overwrite`` is False.
    """
    root = Path(root)
    recordings = find_recordings(root)
    jobs = [(r, f) for r in recordings for f in scan_frames(r)]
    existing = [r.lidseg_path(f) for r, f in jobs if r.lidseg_path(f).exists()]
    if existing and not overwrite:
        raise ValueError(f"{root}: {len(existing)} of {len(jobs)} scans already have labels (e.g. "
                         f"{existing[0]}); pass overwrite=True (--overwrite) to replace them")
    start, points = time.perf_counter(), 0
    for recording, frame in tqdm(jobs, desc="segment", disable=not progress, leave=False):
        scan = read_pcd(recording.pcd_path(frame))
        write_lidseg(recording.lidseg_path(frame), segmenter(scan))
        points += len(scan)
    seconds = time.perf_counter() - start
    manifest = root / SEGMENTER_MANIFEST
    doc = {"labels": "polarnet", "checkpoint": str(segmenter.checkpoint) if segmenter.checkpoint else None,
           "checkpoint_sha256": sha256_file(segmenter.checkpoint) if segmenter.checkpoint else None,
           "grid": segmenter.grid.to_dict(), "recordings": [str(r) for r in recordings], "frames": len(jobs)}
    with atomic_write(manifest, "w") as f:
        yaml.safe_dump(doc, f, sort_keys=False)
    return SegmentResult(len(recordings), len(jobs), points, seconds, manifest)

