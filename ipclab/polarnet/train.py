"""Training PolarNet on labelled scans (``ipclab train-segmenter``), with the driving trainer's habits
([ipclab.deepipcv2.training][]): atomic ``last.pt`` / ``best.pt`` after every epoch, ``--resume`` that repeats
only the epoch in progress, ``log.csv`` rewritten from the checkpoint's history, tqdm bars, ``weights_only``
loading.

Targets and loss as in the released PolarNet training script: each occupied voxel's target is the majority
class of its points ([voxel_labels][ipclab.polarnet.voxel.voxel_labels]; mostly-unlabeled voxels are
ignored), and the loss is cross-entropy plus Lovasz-softmax ([ipclab.polarnet.losses][]). Only the
occupied voxels' logits are computed ([PolarNet.point_logits][ipclab.polarnet.network.PolarNet.point_logits]),
which equals the full output there. Adam (the released script's optimiser) with a linear warm-up and a cosine
decay of the learning rate over the whole run.

Consecutive scans at 4 Hz are much alike, so an epoch reads every ``every``-th frame of each training
recording, starting at frame (epoch - 1) mod ``every``: successive epochs see different frames and ``every``
epochs see them all. The order inside an epoch is seeded by (seed, epoch) alone, so a resumed run equals an
uninterrupted one. Validation scores the point mIoU ([ipclab.polarnet.evaluate][]) on every
``val_every``-th validation frame; ``best.pt`` is the epoch with the highest.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm.auto import tqdm

import ipclab
from ipclab._config import PlainConfig, is_seed
from ipclab.dataset.layout import Recording, list_recordings, sensor_settings
from ipclab.perception.classes import CLASS_NAMES, NUM_CLASSES
from ipclab.perception.scans import read_lidseg
from ipclab.polarnet.checkpoint import POLARNET_FORMAT, POLARNET_FORMAT_VERSION, read_polarnet_state
from ipclab.polarnet.evaluate import class_iou, confusion_matrix, mean_iou
from ipclab.polarnet.keymap import learning_to_network
from ipclab.polarnet.losses import segmentation_loss
from ipclab.polarnet.network import PolarNet, collate
from ipclab.polarnet.presets import POLARNET_PRESETS, PolarNetConfig
from ipclab.polarnet.segment import predict_voxels, read_scan, scan_frames
from ipclab.polarnet.voxel import polar_voxelize, voxel_labels
from ipclab.runs import (
    LAST,
    commit_epoch,
    resolve_device,
    rng_state,
    save_checkpoint,
    seed_everything,
    set_rng_state,
    sync_run,
)

POLARNET_LOG_COLUMNS = ("epoch", "train_loss", "val_loss", "val_miou", "lr", "frames", "epoch_time_s")
_RESUMABLE_CHANGES = ("device", "num_workers")


@dataclass
class SegmenterTrainConfig(PlainConfig):
    """Options of one PolarNet training run (defaults: the ``lite`` preset on a CPU)."""

    preset: str = "lite"  # PolarNetConfig preset
    batch_size: int = 2  # the released script's
    max_epochs: int = 4
    lr: float = 2e-3  # Adam peak learning rate (the released script: 1e-3 at batch 2, for 40 epochs)
    weight_decay: float = 0.0
    warmup_steps: int = 50  # linear warm-up, then cosine decay to 0 at the last step
    every: int = 10  # an epoch reads every `every`-th training frame (phase rotates per epoch)
    val_every: int = 50  # validation reads every `val_every`-th validation frame
    lovasz: bool = True  # add the Lovasz-softmax loss to cross-entropy (the released script does)
    flip: bool = False  # mirror scans left-right (y -> -y) at random
    seed: int = 0
    device: str = "cpu"
    num_workers: int = 0

    def __post_init__(self) -> None:
        if self.preset not in POLARNET_PRESETS:
            raise ValueError(f"preset must be one of {POLARNET_PRESETS}, got {self.preset!r}")
        for name in ("batch_size", "max_epochs", "every", "val_every"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"{name} must be an integer >= 1, got {value!r}")
        for name in ("warmup_steps", "num_workers"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ValueError(f"{name} must be an integer >= 0, got {value!r}")
        if not is_seed(self.seed):
            raise ValueError(f"seed must be an integer from 0 to 2**63 - 1, got {self.seed!r}")
        for name in ("lr", "weight_decay"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")



class ScanDataset(torch.utils.data.Dataset):
    """The labelled scans of one split: voxelised points, their cells' majority targets.

    Parameters
    ----------
    root : str or Path
        Data set in the published layout.
    split : str
    grid : PolarGrid
    flip : bool
        Mirror a scan left-right with probability 1/2 (numpy's global RNG, seeded per worker).
    """

    def __init__(self, root, split: str, grid, flip: bool = False) -> None:
        self.items: list[tuple[Recording, str]] = [
            (r, f) for r in list_recordings(root, (split,)) for f in scan_frames(r)
            if r.lidseg_path(f).is_file()]
        self.grid, self.flip = grid, flip

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, i: int) -> dict:
        recording, frame = self.items[i]
        points, labels = read_scan(recording.pcd_path(frame)), read_lidseg(recording.lidseg_path(frame))
        if len(points) != len(labels):
            raise ValueError(f"{recording.lidseg_path(frame)}: {len(labels)} labels for {len(points)} points")
        if self.flip and np.random.random() < 0.5:  # noqa: NPY002 (seeded by seed_everything / the worker)
            points = points.copy()
            points[:, 1] = -points[:, 1]
        voxels = polar_voxelize(points, self.grid)
        cells, majority = voxel_labels(voxels.index, labels)
        return {"voxels": voxels, "cells": cells, "targets": learning_to_network(majority), "labels": labels}


def _collate(items: list[dict]):
    batch = collate([it["voxels"] for it in items])
    cells = torch.from_numpy(np.concatenate([it["cells"] for it in items]))
    owner = torch.cat([torch.full((len(it["cells"]),), i, dtype=torch.int64) for i, it in enumerate(items)])
    targets = torch.from_numpy(np.concatenate([it["targets"] for it in items]))
    return batch, cells, owner, targets


class SegmenterTrainer:
    """One PolarNet training run: data, model, Adam, warm-up + cosine schedule, checkpoints, CSV log."""

    def __init__(self, data_root, out_dir, config: SegmenterTrainConfig, progress: bool = True) -> None:
        self.config, self.progress = config, progress
        self.data_root, self.out_dir = Path(data_root), Path(out_dir)
        self.device = resolve_device(config.device)
        seed_everything(config.seed)
        self.model_config = PolarNetConfig.preset(config.preset)
        self.model = PolarNet(self.model_config).to(self.device)
        self.train_data = ScanDataset(data_root, "train_routes", self.model_config.grid, config.flip)
        self.val_data = ScanDataset(data_root, "val_routes", self.model_config.grid)
        for name, data in (("train_routes", self.train_data), ("val_routes", self.val_data)):
            if len(data) == 0:
                raise ValueError(f"{data_root}/{name}: no labelled scans (velodyne/lidar/*.pcd with "
                                 "velodyne/lidseg/*.npy)")
        self.optimizer = torch.optim.Adam(self.model.parameters(), lr=config.lr,
                                          weight_decay=config.weight_decay)
        total = config.max_epochs * math.ceil(len(self._epoch_indices(1)) / config.batch_size)
        self.scheduler = torch.optim.lr_scheduler.LambdaLR(self.optimizer,
                                                           _warmup_cosine(config.warmup_steps, total))
        self.epoch, self.best_miou, self.best_epoch = 0, -1.0, 0
        self.history: list[dict] = []

    def _epoch_indices(self, epoch: int) -> list[int]:
        every = self.config.every
        return [i for i in range(len(self.train_data)) if i % every == (epoch - 1) % every]

    def state_dict(self) -> dict:
        return {"format": POLARNET_FORMAT, "version": POLARNET_FORMAT_VERSION,
                "ipclab_version": ipclab.__version__,
                "model_config": self.model_config.to_dict(), "model_state": self.model.state_dict(),
                "train_config": self.config.to_dict(), "epoch": self.epoch, "history": list(self.history),
                "best_miou": self.best_miou, "best_epoch": self.best_epoch, "classes": list(CLASS_NAMES),
                "sensor": sensor_settings(self.data_root), "optimizer": self.optimizer.state_dict(),
                "scheduler": self.scheduler.state_dict(), "rng": rng_state()}

    def load_state_dict(self, state: dict) -> None:
        self.model.load_state_dict(state["model_state"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.scheduler.load_state_dict(state["scheduler"])
        set_rng_state(state["rng"])
        self.epoch, self.history = int(state["epoch"]), list(state["history"])
        self.best_miou, self.best_epoch = float(state["best_miou"]), int(state["best_epoch"])

    def train_epoch(self) -> tuple[float, int]:
        """One pass over this epoch's frames; returns the mean loss and the number of frames."""
        self.model.train()
        indices = self._epoch_indices(self.epoch)
        order = torch.randperm(len(indices), generator=torch.Generator().manual_seed(
            (self.config.seed * 1_000_003 + self.epoch) % 2**63)).tolist()
        loader = torch.utils.data.DataLoader(
            torch.utils.data.Subset(self.train_data, [indices[i] for i in order]),
            batch_size=self.config.batch_size, shuffle=False, collate_fn=_collate,
            num_workers=self.config.num_workers)
        bar = tqdm(loader, desc=f"epoch {self.epoch}/{self.config.max_epochs}", disable=not self.progress,
                   leave=False)
        total, n = 0.0, 0
        for batch, cells, owner, targets in bar:
            batch, cells, owner, targets = (t.to(self.device) for t in (batch, cells, owner, targets))
            logits = self.model.point_logits(batch, cells, owner)
            loss = segmentation_loss(logits, targets, self.config.lovasz)
            self.optimizer.zero_grad(set_to_none=True)
            loss.backward()
            self.optimizer.step()
            self.scheduler.step()
            total, n = total + loss.item() * batch.size, n + batch.size
            bar.set_postfix(loss=f"{total / n:.3f}")
        return total / n, len(indices)

    @torch.no_grad()
    def validate(self) -> tuple[float, float]:
        """Mean voxel loss and point mIoU over every ``val_every``-th validation frame."""
        self.model.eval()
        confusion = np.zeros((NUM_CLASSES, NUM_CLASSES), dtype=np.int64)
        total, n = 0.0, 0
        for i in range(0, len(self.val_data), self.config.val_every):
            item = self.val_data[i]
            batch, cells, owner, targets = (t.to(self.device) for t in _collate([item]))
            total += float(segmentation_loss(self.model.point_logits(batch, cells, owner), targets,
                                             self.config.lovasz))
            n += 1
            confusion += confusion_matrix(item["labels"], predict_voxels(self.model, [item["voxels"]])[0])
        return total / n, mean_iou(class_iou(confusion))

    def fit(self) -> list[dict]:
        """Train to ``max_epochs``, writing ``last.pt`` (then ``best.pt``, then ``log.csv``) every epoch."""
        while self.epoch < self.config.max_epochs:
            self.epoch += 1
            start, lr = time.perf_counter(), self.optimizer.param_groups[0]["lr"]
            train_loss, frames = self.train_epoch()
            val_loss, val_miou = self.validate()
            improved = val_miou > self.best_miou
            if improved:
                self.best_miou, self.best_epoch = val_miou, self.epoch
            self.history.append({"epoch": self.epoch, "train_loss": train_loss, "val_loss": val_loss,
                                 "val_miou": val_miou, "lr": lr, "frames": frames,
                                 "epoch_time_s": time.perf_counter() - start})
            commit_epoch(self.out_dir, self.state_dict(), improved, self.history, POLARNET_LOG_COLUMNS,
                         save_checkpoint)
        return list(self.history)


def _warmup_cosine(warmup: int, total: int):
    def factor(step: int) -> float:
        if step < warmup:
            return (step + 1) / warmup
        return 0.5 * (1.0 + math.cos(math.pi * min(1.0, (step - warmup) / max(1, total - warmup))))
    return factor



def train_segmenter(data_root, out_dir, config: SegmenterTrainConfig | None = None, resume: bool = False,
                    progress: bool = True) -> tuple[list[dict], list[str]]:
    """Train PolarNet on ``<data_root>/train_routes``, validate on ``val_routes``.

    Parameters
    ----------
    data_root, out_dir : str or Path
        Data set in the published layout (with ``velodyne/lidseg`` labels); run folder.
    config : SegmenterTrainConfig, optional
        Defaults to ``SegmenterTrainConfig()``. When resuming, ``None`` takes the run's own; a given one
        may differ from it only in ``device`` and ``num_workers``.
    resume : bool
        Continue from ``out_dir/last.pt`` (the epoch in progress when the run was killed is repeated).
    progress : bool

    Returns
    -------
    history, notes : list of dict, list of str
        One row per epoch (``POLARNET_LOG_COLUMNS``); files brought in line on resume.
    """
    out_dir = Path(out_dir)
    if not resume:
        if (out_dir / LAST).exists():
            raise ValueError(f"{out_dir} already holds a run ({LAST}); pass resume=True (--resume) to "
                             "continue it or choose another output folder")
        return SegmenterTrainer(data_root, out_dir, config or SegmenterTrainConfig(), progress).fit(), []
    if not (out_dir / LAST).is_file():
        raise FileNotFoundError(f"nothing to resume: {out_dir / LAST} does not exist")
    notes = sync_run(out_dir)
    saved = read_polarnet_state(out_dir / LAST)
    run_config = SegmenterTrainConfig.from_dict(saved["train_config"])
    if config is not None:
        differ = [f.name for f in dataclasses.fields(SegmenterTrainConfig)
                  if f.name not in _RESUMABLE_CHANGES
                  and getattr(config, f.name) != getattr(run_config, f.name)]
        if differ:
            raise ValueError(f"cannot resume {out_dir} with different {differ}: the run was started with "
                             + ", ".join(f"{k}={getattr(run_config, k)!r}" for k in differ))
        run_config = dataclasses.replace(run_config, **{k: getattr(config, k) for k in _RESUMABLE_CHANGES})
    trainer = SegmenterTrainer(data_root, out_dir, run_config, progress)
    trainer.load_state_dict(saved)
    return trainer.fit(), notes
