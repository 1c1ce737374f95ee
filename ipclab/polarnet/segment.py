"""Segment scans with a trained PolarNet and write the labels in the published layout.

[Segmenter][ipclab.polarnet.segment.Segmenter] turns one scan, points (N, 4) in the sensor frame of the PCD
files (x forward, y left, z up [m], remission), into one learning class 0..19 per point, the convention of
``velodyne/lidseg/*.npy`` ([Conventions: classes][conventions-classes]): every point takes the argmax of the
voxel it falls in, network class k written as learning class k + 1, so a prediction is never 0 (unlabeled).
[segment_dataset][ipclab.polarnet.segment.segment_dataset] labels every scan of a data set that way
(``ipclab segment DIR``), so a recording without labels can feed ipclab's projections.

Labelling is all or nothing. Every scan is read and checked first
([read_scan][ipclab.polarnet.segment.read_scan]: a broken or empty scan is refused by its file name) before
any label is written; the labels of a recording then go to a staging folder beside its labels
(``velodyne/.lidseg.staging``), and only when every scan of every recording is labelled are the staging
folders swapped in (the old ``velodyne/lidseg`` renamed to ``velodyne/.lidseg.replaced``, the staging folder
renamed to ``velodyne/lidseg``), ``.ipclab/segmenter.yml`` written, and the replaced folders removed. A
failure before the swap (a scan, the network, a full disk) leaves the old labels and the old manifest as they
were. Only a kill during the swap itself (two renames a recording, then the manifest) can leave a data set
part swapped; the next ``segment`` run then finishes the recording caught between its two renames (its old
labels back) and clears what was left, and ``--overwrite`` relabels the rest.
"""

from __future__ import annotations

import os
import shutil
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
from ipclab.perception.scans import check_not_empty, read_pcd, write_lidseg
from ipclab.polarnet.checkpoint import load_polarnet
from ipclab.polarnet.keymap import network_to_learning
from ipclab.polarnet.network import PolarNet, collate
from ipclab.polarnet.voxel import PolarVoxels, check_points, polar_voxelize

SELECTION_SEED = 0  # seeds the random choice of points in cells over the cap, so inference is repeatable
STAGING_FOLDER = ".lidseg.staging"  # velodyne/<this>: a segment run's labels until every scan is labelled
REPLACED_FOLDER = ".lidseg.replaced"  # velodyne/<this>: the labels swapped out, removed once the swap is done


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


def read_scan(path: str | Path) -> np.ndarray:
    """Read one PCD scan and check it is one PolarNet can label; every error names the file.

    Parameters
    ----------
    path : str or Path
        ``velodyne/lidar/<frame>.pcd``.

    Returns
    -------
    ndarray, shape (N, 4), float32
        x, y, z [m] in the sensor frame and remission ([read_pcd][ipclab.perception.scans.read_pcd]).

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ValueError
        If the file is not a readable PCD, holds no points
        ([check_not_empty][ipclab.perception.scans.check_not_empty]) or points that are not finite
        ([check_points][ipclab.polarnet.voxel.check_points]), as ``<path>: <what is wrong>``.
    """
    scan = check_not_empty(read_pcd(path), path)
    try:
        check_points(scan)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None
    return scan


def segment_dataset(root: str | Path, segmenter: Segmenter, overwrite: bool = False,
                    progress: bool = True) -> SegmentResult:
    """Label every scan under ``root`` and write ``velodyne/lidseg/<frame>.npy`` beside it, all or nothing.

    Every scan is checked before any label is written, and the labels go to staging folders that are
    swapped in only when all scans are labelled (see the module docstring), so a failure leaves the old
    labels (or none) and the old ``segmenter.yml`` as they were.

    Parameters
    ----------
    root : str or Path
        A data set in the published layout, or one recording folder.
    segmenter : Segmenter
    overwrite : bool
        Replace lidseg files that exist; without it, a folder that holds any is refused before any work.
        Files of the old ``velodyne/lidseg`` that this run does not write (labels of frames without a scan)
        are kept.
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
        If there are no scans, labels exist and ``overwrite`` is False, or a scan is broken or empty (the
        message names its file).
    """
    root = Path(root)
    recordings = find_recordings(root)
    for recording in recordings:
        recover_label_swap(recording)
    jobs = [(r, f) for r in recordings for f in scan_frames(r)]
    existing = [r.lidseg_path(f) for r, f in jobs if r.lidseg_path(f).exists()]
    if existing and not overwrite:
        raise ValueError(f"{root}: {len(existing)} of {len(jobs)} scans already have labels (e.g. "
                         f"{existing[0]}); pass overwrite=True (--overwrite) to replace them")
    start = time.perf_counter()
    points = sum(len(read_scan(r.pcd_path(f))) for r, f in tqdm(jobs, desc="check", disable=not progress,
                                                                 leave=False))
    staging = {r: r.path / "velodyne" / STAGING_FOLDER for r in recordings}
    try:
        for folder in staging.values():
            folder.mkdir()
        for recording, frame in tqdm(jobs, desc="segment", disable=not progress, leave=False):
            scan = read_scan(recording.pcd_path(frame))
            write_lidseg(staging[recording] / f"{frame}.npy", segmenter(scan))
        for recording, folder in staging.items():
            _keep_unlabelled(recording.path / "velodyne" / "lidseg", folder)
    except BaseException:
        for folder in staging.values():
            shutil.rmtree(folder, ignore_errors=True)
        raise
    seconds = time.perf_counter() - start
    manifest = root / SEGMENTER_MANIFEST
    doc = {"labels": "polarnet", "checkpoint": str(segmenter.checkpoint) if segmenter.checkpoint else None,
           "checkpoint_sha256": sha256_file(segmenter.checkpoint) if segmenter.checkpoint else None,
           "grid": segmenter.grid.to_dict(), "recordings": [str(r) for r in recordings], "frames": len(jobs)}
    for recording, folder in staging.items():  # the commit: renames only, then the manifest
        labels = recording.path / "velodyne" / "lidseg"
        if labels.exists():
            os.replace(labels, labels.parent / REPLACED_FOLDER)
        os.replace(folder, labels)
    with atomic_write(manifest, "w") as f:
        yaml.safe_dump(doc, f, sort_keys=False)
    for recording in recordings:
        shutil.rmtree(recording.path / "velodyne" / REPLACED_FOLDER, ignore_errors=True)
    return SegmentResult(len(recordings), len(jobs), points, seconds, manifest)


def recover_label_swap(recording: Recording) -> None:
    """Clear what a killed ``segment`` run left in a recording's ``velodyne`` folder.

    A staging folder is removed (its labels were never swapped in). A replaced-labels folder is put back as
    ``velodyne/lidseg`` when the kill came between the swap's two renames (no ``lidseg`` then), else removed
    (the swap was done).
    """
    velodyne = recording.path / "velodyne"
    shutil.rmtree(velodyne / STAGING_FOLDER, ignore_errors=True)
    replaced, labels = velodyne / REPLACED_FOLDER, velodyne / "lidseg"
    if replaced.is_dir():
        if labels.exists():
            shutil.rmtree(replaced)
        else:
            os.replace(replaced, labels)


def _keep_unlabelled(labels: Path, staging: Path) -> None:
    """Copy the files of ``labels`` this run did not write into ``staging`` (hard links where possible)."""
    if not labels.is_dir():
        return
    for old in labels.iterdir():
        new = staging / old.name
        if old.is_file() and not new.exists():
            try:
                os.link(old, new)
            except OSError:  # a file system without hard links
                shutil.copy2(old, new)
