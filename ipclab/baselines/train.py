"""Training the camera-LiDAR baselines, TransFuser and late fusion (``ipclab train --model transfuser`` or
``latefusion``), as the DeepIPCv2 authors train them.

The loss is the L1 distance between the 4 predicted and the ground-truth waypoints only (the mean over the
batch and the 8 coordinates; no control heads, so no steering or throttle terms). AdamW at learning rate 1e-4
with decoupled weight decay 1e-3, batch 10; the rate halves when the validation loss has not improved for 4
epochs (torch's ``ReduceLROnPlateau``, floor 1e-6); training stops after 30 epochs without improvement. The
data are [BaselineDataset][ipclab.baselines.dataset.BaselineDataset]'s.

The run folder is [ipclab.deepipcv2.training][]'s: every epoch ends with ``last.pt``, then ``best.pt`` when
the validation loss is the lowest so far, then ``log.csv``, each written atomically; the shuffling of epoch e
is seeded by (seed, e) alone and the checkpoint holds the optimiser, scheduler and RNG states, so a resumed
run equals an uninterrupted one bit for bit. A baseline checkpoint has the format ``"ipclab.baseline"``
(DeepIPCv2's is ``"ipclab.deepipcv2"``) and names its network in ``model`` (``"transfuser"`` or
``"latefusion"``) beside its config;
[load_baseline_checkpoint][ipclab.baselines.train.load_baseline_checkpoint] rebuilds it and refuses a
DeepIPCv2 checkpoint in one line, as [ipclab.deepipcv2.training.load_checkpoint][] refuses a baseline one.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import torch
from torch import nn
from torch.utils.data import DataLoader
from tqdm.auto import tqdm

import ipclab
from ipclab._config import PlainConfig, is_seed
from ipclab.baselines.config import NORMALIZATIONS, BaselineConfig, LateFusionConfig, TransFuserConfig
from ipclab.baselines.dataset import BaselineDataset
from ipclab.baselines.latefusion import LateFusion
from ipclab.baselines.transfuser import TransFuser
from ipclab.dataset.layout import sensor_settings
from ipclab.deepipcv2.training import DEEPIPCV2_FORMAT as DEEPIPCV2_FORMAT
from ipclab.deepipcv2.training import NETWORK_PRESETS
from ipclab.runs import (
    LAST,
    TrainResult,
    checkpoint_error,
    commit_epoch,
    peek_checkpoint,
    resolve_device,
    rng_state,
    save_checkpoint,
    seed_everything,
    seed_worker,
    set_rng_state,
    sync_run,
    torch_load,
)

BASELINE_MODELS = {"transfuser": (TransFuser, TransFuserConfig), "latefusion": (LateFusion, LateFusionConfig)}
BASELINE_FORMAT = "ipclab.baseline"
BASELINE_FORMAT_VERSION = 1
BASELINE_LOG_COLUMNS = ("epoch", "train_wp", "val_wp", "lr", "epoch_time_s")
# may differ between a run and its resume
BASELINE_RESUMABLE_CHANGES = ("max_epochs", "device", "num_workers")
_REQUIRED = ("model", "model_config", "model_state", "train_config", "epoch", "history", "best_val")


@dataclass
class BaselineTrainConfig(PlainConfig):
    """Options of one baseline training run; the defaults are the authors' except the network preset."""

    model: str = "transfuser"  # see BASELINE_MODELS
    preset: str = "lite"  # "paper" (Table 2: 66.23M / 32.64M parameters) or "lite" (trains on a CPU)
    normalize: str = "authors"  # camera normalisation, see ipclab.baselines.config.NORMALIZATIONS
    batch_size: int = 10  # the authors'
    max_epochs: int = 300  # a cap; early stopping usually ends the run first
    lr: float = 1e-4  # AdamW initial learning rate
    weight_decay: float = 1e-3  # AdamW decoupled weight decay
    lr_factor: float = 0.5  # the lr halves on a plateau
    lr_patience: int = 4  # [epochs] without val improvement before it does
    min_lr: float = 1e-6  # floor of the plateau schedule
    early_stop_patience: int = 30  # [epochs] without val improvement before stopping
    seed: int = 0
    device: str = "cpu"  # "cpu", "cuda", "cuda:N" or "mps"
    num_workers: int = 0  # DataLoader worker processes
    speed_input: bool = True  # TransFuser reads the wheel speeds (the authors'); False: the remedy, see
    # ipclab.baselines.config.TransFuserConfig.speed_input

    def __post_init__(self) -> None:
        if not isinstance(self.speed_input, bool):
            raise ValueError(f"speed_input must be True or False, got {self.speed_input!r}")
        if not self.speed_input and self.model != "transfuser":
            raise ValueError(f"speed_input=False is TransFuser's remedy; {self.model} reads no speed already")
        for name, options in (("model", tuple(BASELINE_MODELS)), ("preset", NETWORK_PRESETS), ("normalize",
                                                                                               NORMALIZATIONS)):
            if getattr(self, name) not in options:
                raise ValueError(f"{name} must be one of {options}, got {getattr(self, name)!r}")
        for name in ("batch_size", "max_epochs", "lr_patience", "early_stop_patience", "num_workers"):
            value, low = getattr(self, name), 0 if name in ("lr_patience", "num_workers") else 1
            if isinstance(value, bool) or not isinstance(value, int) or value < low:
                raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
        if not is_seed(self.seed):
            raise ValueError(f"seed must be an integer from 0 to 2**63 - 1, got {self.seed!r}")
        for name in ("lr", "weight_decay", "min_lr"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
        if not 0 < self.lr_factor < 1:
            raise ValueError(f"lr_factor must be in (0, 1), got {self.lr_factor!r}")

    def model_config(self) -> BaselineConfig:
        """The network this run trains (the ``paper`` or ``lite`` preset of the model's config class)."""
        config = getattr(BASELINE_MODELS[self.model][1], self.preset)(normalize=self.normalize)
        return config if self.speed_input else dataclasses.replace(config, speed_input=False)



@dataclass
class BaselineCheckpoint:
    """A loaded baseline checkpoint: the rebuilt model (eval mode) and what was saved with it."""

    model: nn.Module  # TransFuser or LateFusion
    config: BaselineConfig
    epoch: int  # completed epochs
    train_config: BaselineTrainConfig
    history: list[dict]
    best_val: float  # lowest validation waypoint L1 [m]
    path: Path
    state: dict = field(repr=False)  # the raw saved mapping (optimiser, scheduler and RNG states)


def read_baseline_state(path: str | Path) -> dict:
    """The raw mapping of a baseline checkpoint, checked for format, version, keys and model name.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is unreadable, of another format (a DeepIPCv2 or PolarNet checkpoint: the message says
        so), newer than this ipclab reads, or lacks keys.
    """
    path = Path(path)
    state = torch_load(path)  # weights_only; a missing or unreadable file raises in one line
    found = state.get("format") if isinstance(state, dict) else None
    if found != BASELINE_FORMAT:
        why = {DEEPIPCV2_FORMAT: "it is a DeepIPCv2 checkpoint: ipclab.deepipcv2.training.load_checkpoint "
               "reads it, "
               "ipclab train resumes it without --model", "ipclab.polarnet": "it is a PolarNet checkpoint"}
        why = why.get(found, f"expected format {BASELINE_FORMAT!r}, got {found!r}")
        raise ValueError(f"{path}: not a TransFuser / late-fusion checkpoint ({why})")
    if state.get("version", 0) > BASELINE_FORMAT_VERSION:
        raise ValueError(f"{path}: checkpoint version {state['version']} is newer than this ipclab reads")
    missing = [k for k in _REQUIRED if k not in state]
    if missing or state["model"] not in BASELINE_MODELS:
        raise ValueError(f"{path}: checkpoint lacks keys {missing}" if missing else
                         f"{path}: model must be one of {tuple(BASELINE_MODELS)}, got {state['model']!r}")
    return state


def is_baseline_checkpoint(path: str | Path) -> bool:
    """Whether ``path`` is a baseline checkpoint (format ``"ipclab.baseline"`` naming a network of
    ``BASELINE_MODELS``), read memory-mapped ([peek_checkpoint][ipclab.runs.peek_checkpoint]); False for
    anything else, a DeepIPCv2 checkpoint or an unreadable file included."""
    kind = peek_checkpoint(path)
    return kind.format == BASELINE_FORMAT and kind.model in BASELINE_MODELS


def build_model(model: str, config: dict | BaselineConfig, seed: int | None = None) -> nn.Module:
    """A TransFuser or LateFusion from its name and config (or the config's ``to_dict`` form)."""
    cls, config_cls = BASELINE_MODELS[model]
    return cls(config if isinstance(config, BaselineConfig) else config_cls.from_dict(config), seed=seed)


def load_baseline_checkpoint(path: str | Path, device: str = "cpu") -> BaselineCheckpoint:
    """Load a baseline checkpoint and rebuild its network from the stored config alone (``weights_only``).

    Raises
    ------
    FileNotFoundError, ValueError
        As [read_baseline_state][ipclab.baselines.train.read_baseline_state]; also when the weights do not fit
        the config.
    """
    state = read_baseline_state(path)
    try:  # a stored config that does not build: its error, with the file's name
        model = build_model(state["model"], state["model_config"])
        train_config = BaselineTrainConfig.from_dict(state["train_config"])
        epoch, history, best_val = int(state["epoch"]), list(state["history"]), float(state["best_val"])
    except (ValueError, TypeError) as exc:
        raise checkpoint_error(path, exc) from exc
    try:
        model.load_state_dict(state["model_state"])
    except RuntimeError as exc:
        raise ValueError(f"{path}: weights do not fit the stored model config "
                         f"({str(exc).splitlines()[0]})") from exc
    model.to(resolve_device(device)).eval()
    return BaselineCheckpoint(model, model.config, epoch, train_config, history, best_val, Path(path), state)


def waypoint_loss(model: nn.Module, batch: dict, device: torch.device) -> torch.Tensor:
    """L1 between predicted and ground-truth waypoints, the mean over the batch and the 4 x 2 coordinates
    [m] (the authors' only loss)."""
    batch = {k: v.to(device, non_blocking=True) for k, v in batch.items()}
    pred = model(batch["image"], batch["lidar"], batch["velocity"], batch["rp1"], batch["rp2"])
    return (pred - batch["waypoints"]).abs().mean()


class BaselineTrainer:
    """One baseline training run: datasets, model, AdamW, plateau schedule, checkpoints and the CSV log.

    Parameters
    ----------
    data_root : str or Path
        Data set in the published layout with camera images (``train_routes/`` and ``val_routes/``).
    out_dir : str or Path
        Run folder for ``last.pt``, ``best.pt`` and ``log.csv``.
    config : BaselineTrainConfig
    progress : bool
        Show tqdm bars.
    """

    def __init__(self, data_root: str | Path, out_dir: str | Path, config: BaselineTrainConfig,
                 progress: bool = True) -> None:
        self.config, self.out_dir, self.progress = config, Path(out_dir), progress
        self.device = resolve_device(config.device)
        seed_everything(config.seed)
        self.train_data = BaselineDataset(data_root, "train", progress=progress)
        self.val_data = BaselineDataset(data_root, "val", progress=progress)
        self.sensor = sensor_settings(data_root)
        self.model = build_model(config.model, config.model_config(), seed=config.seed).to(self.device)
        self.optimizer = torch.optim.AdamW(self.model.parameters(), lr=config.lr,
                                           weight_decay=config.weight_decay)
        self.scheduler = torch.optim.lr_scheduler.ReduceLROnPlateau(
            self.optimizer, mode="min", factor=config.lr_factor, patience=config.lr_patience,
            min_lr=config.min_lr)
        self.epoch, self.best_val, self.best_epoch, self.bad_epochs = 0, math.inf, 0, 0
        self.stopped_early, self.history = False, []

    def state_dict(self) -> dict:
        return {"format": BASELINE_FORMAT, "version": BASELINE_FORMAT_VERSION,
                "ipclab_version": ipclab.__version__, "model": self.config.model,
                "model_config": self.model.to_dict(), "model_state": self.model.state_dict(),
                "optimizer_state": self.optimizer.state_dict(),
                "scheduler_state": self.scheduler.state_dict(), "epoch": self.epoch,
                "train_config": self.config.to_dict(),
                "histogram_config": dataclasses.asdict(self.train_data.histogram), "rng": rng_state(),
                "history": self.history, "best_val": self.best_val, "best_epoch": self.best_epoch,
                "bad_epochs": self.bad_epochs, "stopped_early": self.stopped_early, "sensor": self.sensor}

    def load_state_dict(self, state: dict) -> None:
        self.model.load_state_dict(state["model_state"])
        self.optimizer.load_state_dict(state["optimizer_state"])
        self.scheduler.load_state_dict(state["scheduler_state"])
        self.epoch, self.history = int(state["epoch"]), list(state["history"])
        self.best_val, self.best_epoch = float(state["best_val"]), int(state["best_epoch"])
        self.bad_epochs, self.stopped_early = int(state["bad_epochs"]), bool(state["stopped_early"])
        set_rng_state(state["rng"])

    def _loader(self, dataset: BaselineDataset, shuffle: bool) -> DataLoader:
        seed = (self.config.seed * 100_003 + self.epoch) % 2**64  # (seed, epoch) alone: resumable shuffles
        return DataLoader(dataset, batch_size=self.config.batch_size, shuffle=shuffle,
                          num_workers=self.config.num_workers, worker_init_fn=seed_worker,
                          generator=torch.Generator().manual_seed(seed),
                          pin_memory=self.device.type == "cuda")

    def train_epoch(self) -> float:
        """One pass over the training set; returns the mean waypoint L1 [m]."""
        self.model.train()
        total, n = 0.0, 0
        bar = tqdm(self._loader(self.train_data, shuffle=True),
                   desc=f"epoch {self.epoch}/{self.config.max_epochs}", disable=not self.progress,
                   leave=False)
        for batch in bar:
            loss = waypoint_loss(self.model, batch, self.device)
            self.optimizer.zero_grad(set_to_none=True)
            loss.backward()
            self.optimizer.step()
            b = int(batch["index"].shape[0])
            total, n = total + float(loss.detach()) * b, n + b
            bar.set_postfix(loss=f"{total / n:.4f}")
        return total / n

    @torch.no_grad()
    def validate(self) -> float:
        """Mean waypoint L1 [m] over the validation set (eval mode: no dropout)."""
        self.model.eval()
        total, n = 0.0, 0
        for batch in self._loader(self.val_data, shuffle=False):
            b = int(batch["index"].shape[0])
            total, n = total + float(waypoint_loss(self.model, batch, self.device)) * b, n + b
        return total / n

    def fit(self) -> TrainResult:
        """Train until early stopping or ``max_epochs``, writing ``last.pt`` (then ``best.pt``, then
        ``log.csv``) after every epoch."""
        cfg = self.config
        while self.epoch < cfg.max_epochs and not self.stopped_early:
            self.epoch += 1
            start, lr = time.perf_counter(), self.optimizer.param_groups[0]["lr"]
            train_wp = self.train_epoch()
            val_wp = self.validate()
            self.scheduler.step(val_wp)
            improved = val_wp < self.best_val
            if improved:
                self.best_val, self.best_epoch, self.bad_epochs = val_wp, self.epoch, 0
            else:
                self.bad_epochs += 1
            self.stopped_early = self.bad_epochs >= cfg.early_stop_patience
            self.history.append({"epoch": self.epoch, "train_wp": train_wp, "val_wp": val_wp, "lr": lr,
                                 "epoch_time_s": time.perf_counter() - start})
            commit_epoch(self.out_dir, self.state_dict(), improved, self.history, BASELINE_LOG_COLUMNS)
        return TrainResult(self.out_dir, self.epoch, self.best_epoch, self.best_val, self.stopped_early,
                           list(self.history))





TRAINING_ONLY = ("optimizer_state", "scheduler_state", "rng")  # what only a resume needs


def weights_only_copy(src: str | Path, dst: str | Path) -> Path:
    """Copy a baseline checkpoint without what only a resume needs (optimiser, schedule and RNG states), as
    the bundled ``checkpoints/transfuser`` and ``checkpoints/latefusion`` are: a third of the size, the same
    network, config, history and sensor settings. The copy loads with
    [load_baseline_checkpoint][ipclab.baselines.train.load_baseline_checkpoint] but cannot be resumed.

    Raises
    ------
    FileNotFoundError, ValueError
        As [read_baseline_state][ipclab.baselines.train.read_baseline_state] for ``src``.
    """
    state = {k: v for k, v in read_baseline_state(src).items() if k not in TRAINING_ONLY}
    save_checkpoint(Path(dst), state)
    return Path(dst)


def train_baseline(data_root: str | Path, out_dir: str | Path, config: BaselineTrainConfig | None = None,
                   resume: bool = False, progress: bool = True) -> TrainResult:
    """Train TransFuser or late fusion on a data set in the published layout with camera images.

    Parameters
    ----------
    data_root : str or Path
        Dataset root (``train_routes/``, ``val_routes/``, each recording with ``stereolabs/rgb``).
    out_dir : str or Path
        Run folder. A fresh run refuses a folder that already holds ``last.pt``.
    config : BaselineTrainConfig, optional
        Defaults to ``BaselineTrainConfig()`` (lite TransFuser). When resuming, ``None`` takes the run's own
        config, and a given one may differ from it only in ``max_epochs``, ``device`` and ``num_workers``.
    resume : bool
        Continue from ``out_dir/last.pt`` (the epoch in progress when a run was killed is repeated);
        ``best.pt`` and ``log.csv`` are first brought in line with it
        ([sync_run][ipclab.runs.sync_run]).
    progress : bool
        Show tqdm bars.

    Returns
    -------
    TrainResult
        [ipclab.runs.TrainResult][]; ``best_val`` is the lowest validation waypoint L1 [m].
    """
    out_dir = Path(out_dir)
    if not resume:
        if (out_dir / LAST).exists():
            raise ValueError(f"{out_dir} already holds a run ({LAST}); pass resume=True (--resume) to "
                             "continue it or choose another output folder")
        return BaselineTrainer(data_root, out_dir, config or BaselineTrainConfig(), progress).fit()
    saved = read_baseline_state(out_dir / LAST)  # FileNotFoundError when there is nothing to resume
    if any(k not in saved for k in TRAINING_ONLY):
        raise ValueError(f"{out_dir / LAST} is a weights-only copy (no optimiser, schedule or RNG state): it "
                         "cannot be resumed; start a new run with it elsewhere, or resume the original run")
    notes = sync_run(out_dir)
    run_config = BaselineTrainConfig.from_dict(saved["train_config"])
    if config is not None:
        differ = {k: v for k, v in run_config.to_dict().items()
                  if k not in BASELINE_RESUMABLE_CHANGES and getattr(config, k) != v}
        if differ:
            raise ValueError(f"cannot resume {out_dir} with different {sorted(differ)}: the run was started "
                             "with " + ", ".join(f"{k}={v!r}" for k, v in differ.items()))
        run_config = dataclasses.replace(run_config, **{k: getattr(config,
                                                                   k) for k in BASELINE_RESUMABLE_CHANGES})
    trainer = BaselineTrainer(data_root, out_dir, run_config, progress)
    trainer.load_state_dict(saved)
    result = trainer.fit()
    result.notes = notes
    return result
