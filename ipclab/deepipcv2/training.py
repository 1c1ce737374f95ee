"""Multi-task training of DeepIPCv2 with MGN (paper Sec. III-C and Eq. 8;
[Conventions: training][conventions-training]).

The loss is L_MTL = a0 L_WP + a1 L_ST + a2 L_TH (Eq. 8), each an L1 loss (Eq. 13-14), with the weights a_i
set by MGN ([ipclab.deepipcv2.mgn.MGN][]) at the model's shared layer (the fusion 1x1 conv). The optimiser is
AdamW (lr 1e-4, decoupled weight decay 1e-3) at batch 10; the learning rate halves when the validation
L_MTL has not improved for 5 epochs (4 in the reference code: ``schedule="reference"``), and training stops
after 30 epochs without improvement. The validation L_MTL is Eq. 8 on the validation set with the weights
at the end of the epoch; it drives the schedule, early stopping and ``best.pt``. The schedule is torch's
``ReduceLROnPlateau(patience=5)``: the rate halves on the 6th epoch in a row that does not beat the best by
its relative threshold of 1e-4 (the paper's "not dropping in 5 epochs in a row" allows both readings).

The run's options are a [TrainConfig][ipclab.deepipcv2.training.TrainConfig]; its files are read and repaired
by [ipclab.runs][]. Every epoch ends with ``last.pt`` (and ``best.pt`` when the validation L_MTL is the
lowest so far), written atomically, holding everything needed to rebuild the model (its config) and to resume
bit for bit (optimiser, scheduler, MGN and RNG states); ``log.csv`` is rewritten from the history stored in
the checkpoint. A run killed mid-epoch resumes from ``last.pt`` and repeats only that epoch. The shuffling of
epoch e is seeded by (seed, e) alone, which is what makes a resumed run equal an uninterrupted one.

``last.pt`` is the commit point of an epoch: it is written first, then ``best.pt`` (a copy of the same state
when the epoch improved), then ``log.csv``. A kill between these writes leaves ``best.pt`` or ``log.csv``
behind ``last.pt``, never ahead of it, and only ever for the epoch ``last.pt`` holds, so both can be derived
from ``last.pt`` again: [`sync_run`][ipclab.runs.sync_run] does that on ``--resume`` (also of a finished
run), in ``ipclab evaluate`` and ``ipclab reproduce``. ``best.pt`` then holds the best epoch's weights bit for
bit, and ``log.csv`` one row per epoch of ``last.pt``'s history.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader, Dataset
from tqdm.auto import tqdm

import ipclab
from ipclab._config import PlainConfig, is_seed
from ipclab.dataset.driving import DrivingDataset
from ipclab.dataset.layout import sensor_settings
from ipclab.deepipcv2 import distributed
from ipclab.deepipcv2.distributed import DistContext
from ipclab.deepipcv2.mgn import MGN, multitask_losses
from ipclab.deepipcv2.network import PRECISIONS, DeepIPCv2, DeepIPCv2Config, DeepIPCv2Output
from ipclab.perception.projection import INPUT_SETS, VIEWS, ProjectionConfig
from ipclab.runs import (
    LAST,
    TrainResult,
    check_bf16_training,
    checkpoint_error,
    commit_epoch,
    resolve_device,
    rng_state,
    seed_everything,
    seed_worker,
    set_rng_state,
    sync_run,
    torch_load,
)

PLATEAU_PATIENCE = {"paper": 5, "reference": 4}  # [epochs] without val improvement before the lr halves
NETWORK_PRESETS = ("lite", "paper")
PROJECTIONS = ("paper", "reference")  # ProjectionConfig() (BEV from y = 0) or .reference() (from 1.25 m)
TASK_KEYS = ("wp", "st", "th")  # waypoints, steering, throttle: the order of the loss weights a0, a1, a2
# may differ between a run and its resume
DEEPIPCV2_RESUMABLE_CHANGES = ("max_epochs", "device", "num_workers")
DEEPIPCV2_FORMAT = "ipclab.deepipcv2"
DEEPIPCV2_FORMAT_VERSION = 1
DEEPIPCV2_LOG_COLUMNS = ("epoch", *(f"train_{t}" for t in TASK_KEYS), "train_total",
                         *(f"val_{t}" for t in TASK_KEYS),
               "val_total", "val_metric", "lr", *(f"a_{t}" for t in TASK_KEYS), "epoch_time_s")


@dataclass
class TrainConfig(PlainConfig):
    """Options of one training run; the defaults are the paper's (Sec. III-C) except the network preset."""

    inputs: str = "seg"  # projection channels: the paper's best variant
    views: str = "both"  # front + BEV, the paper's best (Table 4)
    preset: str = "lite"  # network size: "paper" (docs: Conventions, network); "lite" trains on a laptop CPU
    projection: str = "paper"  # see PROJECTIONS
    batch_size: int = 10  # paper
    max_epochs: int = 300  # a cap; early stopping usually ends the run first
    lr: float = 1e-4  # AdamW initial learning rate (paper)
    weight_decay: float = 1e-3  # AdamW decoupled weight decay (paper)
    lr_factor: float = 0.5  # the lr halves on a plateau (paper)
    schedule: str = "paper"  # plateau patience preset, see PLATEAU_PATIENCE
    early_stop_patience: int = 30  # [epochs] without val improvement before stopping (paper)
    mgn_alpha: float = 1.5  # MGN restoring-force exponent (docs: Conventions, training)
    mgn_lr: float | None = None  # learning rate of the loss weights; None = ipclab.deepipcv2.mgn's default
    seed: int = 0
    device: str = "cpu"  # "cpu", "cuda", "cuda:N" or "mps"
    num_workers: int = 0  # DataLoader worker processes
    init: str | None = None  # warm start: a checkpoint whose network weights a fresh run starts from
    precision: str = "fp32"  # see PRECISIONS; bf16 is meant for CUDA (on most CPUs it is slower)
    control_bias: float | None = None  # the command MLPs' starting last bias (DeepIPCv2Config.control_bias)

    def __post_init__(self) -> None:
        for name, options in (("inputs", INPUT_SETS), ("views", VIEWS), ("preset", NETWORK_PRESETS),
                              ("projection", PROJECTIONS), ("schedule", tuple(PLATEAU_PATIENCE)),
                              ("precision", PRECISIONS)):
            if getattr(self, name) not in options:
                raise ValueError(f"{name} must be one of {options}, got {getattr(self, name)!r}")
        for name in ("batch_size", "max_epochs", "early_stop_patience"):
            if not isinstance(getattr(self, name), int) or getattr(self, name) < 1:
                raise ValueError(f"{name} must be an integer >= 1, got {getattr(self, name)!r}")
        if not is_seed(self.seed):
            raise ValueError(f"seed must be an integer from 0 to 2**63 - 1, got {self.seed!r}")
        if not isinstance(self.num_workers, int) or self.num_workers < 0:
            raise ValueError(f"num_workers must be an integer >= 0, got {self.num_workers!r}")
        for name in ("lr", "weight_decay", "lr_factor", "mgn_alpha"):
            if not (math.isfinite(getattr(self, name)) and getattr(self, name) >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {getattr(self, name)!r}")
        if not 0 < self.lr_factor < 1:
            raise ValueError(f"lr_factor must be in (0, 1), got {self.lr_factor}")
        if self.init is not None and not isinstance(self.init, str):
            raise ValueError(f"init must be a checkpoint path (str) or None, got {self.init!r}")

    @property
    def lr_patience(self) -> int:
        """Epochs without validation improvement before the learning rate is multiplied by ``lr_factor``."""
        return PLATEAU_PATIENCE[self.schedule]

    def model_config(self) -> DeepIPCv2Config:
        """The network this run trains ([DeepIPCv2Config.lite][ipclab.deepipcv2.network.DeepIPCv2Config.lite]
        or ``.paper``)."""
        return getattr(DeepIPCv2Config, self.preset)(inputs=self.inputs, views=self.views,
                                                     control_bias=self.control_bias)

    def projection_config(self) -> ProjectionConfig:
        return ProjectionConfig() if self.projection == "paper" else ProjectionConfig.reference()









@dataclass
class Checkpoint:
    """A loaded checkpoint: the rebuilt model (eval mode) and what was saved with it."""

    model: DeepIPCv2
    config: DeepIPCv2Config
    loss_weights: np.ndarray  # (3,) MGN weights a0 (waypoints), a1 (steering), a2 (throttle)
    epoch: int  # completed epochs
    train_config: TrainConfig
    projection: ProjectionConfig
    history: list[dict]
    best_val: float
    path: Path
    state: dict = field(repr=False)  # the raw saved mapping (optimizer, scheduler, MGN and RNG states)
    sensor: dict | None = None  # training data sensor settings (layout.sensor_settings); None: older file


def load_checkpoint(path: str | Path, device: str = "cpu") -> Checkpoint:
    """Load a training checkpoint and rebuild its model from the stored config alone.

    Uses ``torch.load(..., weights_only=True)``: checkpoints hold only tensors and plain Python values.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    ValueError
        If the file is not a readable ipclab checkpoint (truncated, corrupt, foreign or missing keys).
    """
    path = Path(path)
    state = torch_load(path)
    if not isinstance(state, dict) or state.get("format") != DEEPIPCV2_FORMAT:
        raise ValueError(
            f"{path}: not an ipclab DeepIPCv2 checkpoint (expected format {DEEPIPCV2_FORMAT!r})"
        )
    if state.get("version", 0) > DEEPIPCV2_FORMAT_VERSION:
        raise ValueError(f"{path}: checkpoint version {state['version']} is newer than this ipclab reads")
    required = ("model_config", "model_state", "loss_weights", "epoch", "train_config", "projection_config",
                "history", "best_val")
    missing = [k for k in required if k not in state]
    if missing:
        raise ValueError(f"{path}: checkpoint lacks keys {missing}")
    try:  # a stored config that does not build: its error, with the file's name
        config = DeepIPCv2Config.from_dict(state["model_config"])
        train_config = TrainConfig.from_dict(state["train_config"])
        projection = ProjectionConfig(**state["projection_config"])
        epoch, history, best_val = int(state["epoch"]), list(state["history"]), float(state["best_val"])
        weights = np.asarray(state["loss_weights"], dtype=np.float64)
    except (ValueError, TypeError) as exc:
        raise checkpoint_error(path, exc) from exc
    model = DeepIPCv2(config)
    try:
        model.load_state_dict(state["model_state"])
    except RuntimeError as exc:
        raise ValueError(
            f"{path}: weights do not fit the stored model config ({str(exc).splitlines()[0]})"
        ) from exc
    model.to(resolve_device(device)).eval()
    if weights.shape != (3,) or not np.all(np.isfinite(weights)):
        raise ValueError(f"{path}: loss_weights must be 3 finite numbers, got {state['loss_weights']!r}")
    return Checkpoint(model, config, weights, epoch, train_config, projection, history, best_val, path, state,
                      _sensor(state.get("sensor"), path))


def _sensor(value, path: Path) -> dict | None:
    if value is None:
        return None
    if not isinstance(value, dict) or "source" not in value:
        raise ValueError(f"{path}: sensor settings must be a mapping with a 'source', got {value!r:.80}")
    return dict(value)


def _check_warm_start(source: Checkpoint, config: DeepIPCv2Config) -> None:
    if source.config != config:
        raise ValueError(f"{source.path}: its network ({source.config}) differs from this run's "
                         f"({config}); a warm start needs the same preset, inputs and views")


class _Batches(Dataset):
    """The batches of an epoch, each fetched whole by
    [DrivingDataset.batch][ipclab.dataset.driving.DrivingDataset.batch] (one unpacking of the cached views per
    batch instead of one per item and a collation)."""

    def __init__(self, dataset: DrivingDataset, batches: list[list[int]]) -> None:
        self.dataset, self.batches = dataset, batches

    def __len__(self) -> int:
        return len(self.batches)

    def __getitem__(self, k: int) -> dict[str, torch.Tensor]:
        return self.dataset.batch(self.batches[k])


class Trainer:
    """One training run: datasets, model, AdamW, plateau scheduler, MGN, checkpoints and the CSV log.

    Parameters
    ----------
    data_root : str or Path
        Dataset in the published layout (``train_routes/`` and ``val_routes/`` are used).
    out_dir : str or Path
        Run folder for ``last.pt``, ``best.pt`` and ``log.csv``.
    config : TrainConfig
    progress : bool
        Show tqdm bars (projection cache build, each epoch).
    cache_dir : str or Path, optional
        Projection cache folder ([ipclab.dataset.driving.DrivingDataset][]); ``<data_root>/.ipclab_cache``
        when None.
    ctx : DistContext, optional
        This process's place in a multi-process run (``torchrun``; [ipclab.deepipcv2.distributed][]); one
        process when None. The trainer joins the process group;
        [close][ipclab.deepipcv2.training.Trainer.close] leaves it.
    """

    def __init__(self, data_root: str | Path, out_dir: str | Path, config: TrainConfig, progress: bool = True,
                 cache_dir: str | Path | None = None, ctx: DistContext | None = None) -> None:
        self.ctx = ctx or DistContext()
        self.config, self.out_dir, self.progress = config, Path(out_dir), progress and self.ctx.is_main
        self.device = distributed.process_device(self.ctx, resolve_device(config.device))
        self.local_batch = distributed.per_process_batch(config.batch_size, self.ctx)
        self._group = distributed.start(self.ctx, self.device)
        seed_everything(config.seed)
        projection = config.projection_config()
        kw = dict(inputs=config.inputs, views=config.views, projection=projection, cache_dir=cache_dir,
                  progress=self.progress)
        if not self.ctx.is_main:
            distributed.barrier(self.ctx)  # rank 0 builds the projection caches first, the others read them
        self.train_data = DrivingDataset(data_root, "train", **kw)
        self.val_data = DrivingDataset(data_root, "val", **kw)
        if self.ctx.is_main:
            distributed.barrier(self.ctx)
        self.projection = projection
        self.sensor = sensor_settings(data_root)
        self.model = DeepIPCv2(config.model_config(), seed=config.seed).to(self.device)
        self.net = self.model  # what the batches go through: the model, or its DDP wrapper
        if self.ctx.enabled:
            ids = [self.device.index] if self.device.type == "cuda" else None
            self.net = DistributedDataParallel(self.model, device_ids=ids)
        self.optimizer = torch.optim.AdamW(
            self.model.parameters(), lr=config.lr, weight_decay=config.weight_decay
        )
        self.scheduler = torch.optim.lr_scheduler.ReduceLROnPlateau(
            self.optimizer, mode="min", factor=config.lr_factor, patience=config.lr_patience
        )
        mgn_kw = {} if config.mgn_lr is None else {"lr": config.mgn_lr}
        self.mgn = MGN(num_tasks=len(TASK_KEYS), alpha=config.mgn_alpha, **mgn_kw)
        self.mgn.distributed = self.ctx.enabled
        self.epoch, self.best_val, self.best_epoch, self.bad_epochs = 0, math.inf, 0, 0
        self.stopped_early, self.history = False, []
        self.init_from: dict | None = None  # the warm start's checkpoint: path, sha256, epoch

    def warm_start(self, source: Checkpoint) -> None:
        """Start from the network weights of a loaded checkpoint (fine-tuning on new data).

        Only the weights are taken: the optimiser, the learning-rate schedule, MGN's loss weights, the epoch
        count and early stopping start fresh, as in any new run. The checkpoint's path, SHA-256 and epoch are
        kept in every checkpoint of this run (``init_from``), so its history can be traced.

        Raises
        ------
        ValueError
            If the checkpoint's network (preset, inputs, views) differs from this run's.
        """
        from ipclab._hash import sha256_file

        _check_warm_start(source, self.model.config)
        self.model.load_state_dict(source.model.state_dict())
        self.init_from = {"path": str(source.path), "sha256": sha256_file(source.path), "epoch": source.epoch}

    # ----------------------------------------------------------------------------------- state
    def state_dict(self) -> dict:
        return {"format": DEEPIPCV2_FORMAT, "version": DEEPIPCV2_FORMAT_VERSION,
                "ipclab_version": ipclab.__version__, "model_config": self.model.to_dict(),
                "model_state": self.model.state_dict(), "optimizer_state": self.optimizer.state_dict(),
                "scheduler_state": self.scheduler.state_dict(), "mgn_state": self.mgn.state_dict(),
                "loss_weights": self.loss_weights.tolist(), "epoch": self.epoch,
                "train_config": self.config.to_dict(),
                "projection_config": dataclasses.asdict(self.projection), "rng": rng_state(),
                "history": self.history, "best_val": self.best_val, "best_epoch": self.best_epoch,
                "bad_epochs": self.bad_epochs, "stopped_early": self.stopped_early, "sensor": self.sensor,
                "init_from": self.init_from, "world_size": self.ctx.world_size}

    def load_state_dict(self, state: dict) -> None:
        self.model.load_state_dict(state["model_state"])
        self.optimizer.load_state_dict(state["optimizer_state"])
        self.scheduler.load_state_dict(state["scheduler_state"])
        self.mgn.load_state_dict(state["mgn_state"])
        self.epoch, self.history = int(state["epoch"]), list(state["history"])
        self.best_val, self.best_epoch = float(state["best_val"]), int(state["best_epoch"])
        self.bad_epochs, self.stopped_early = int(state["bad_epochs"]), bool(state["stopped_early"])
        self.init_from = state.get("init_from")
        set_rng_state(state["rng"])

    @property
    def loss_weights(self) -> np.ndarray:
        """Current MGN loss weights (a0, a1, a2), shape (3,)."""
        return self.mgn.weights.detach().cpu().double().numpy().copy()

    # ----------------------------------------------------------------------------------- epochs
    def _loader(self, dataset: DrivingDataset, shuffle: bool) -> DataLoader:
        # (seed, epoch) -> a 64-bit generator seed; the modulo only matters for seeds above 1.8e14
        seed = (self.config.seed * 100_003 + self.epoch) % 2**64
        if shuffle:  # the order of a shuffling DataLoader with this generator, what every epoch always took
            order = distributed.epoch_order(len(dataset), seed)
            if self.ctx.enabled:  # this process's share of every batch of the one-process order
                order = distributed.shard_indices(order, self.config.batch_size, self.ctx)
        elif self.ctx.enabled:  # validation: every sample once, summed over the processes
            order = list(range(self.ctx.rank, len(dataset), self.ctx.world_size))
        else:
            order = list(range(len(dataset)))
        size = self.local_batch if self.ctx.enabled else self.config.batch_size
        batches = _Batches(dataset, [order[i:i + size] for i in range(0, len(order), size)])
        return DataLoader(batches, batch_size=None, num_workers=self.config.num_workers,
                          worker_init_fn=seed_worker, generator=torch.Generator().manual_seed(seed),
                          pin_memory=self.device.type == "cuda")

    def _forward(self, batch: dict) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        batch = {k: v.to(self.device, non_blocking=True) for k, v in batch.items()}
        # training goes through DDP; validation through the model itself (the shards may differ by one)
        net = self.net if self.model.training else self.model
        with torch.autocast(self.device.type, dtype=torch.bfloat16, enabled=self.config.precision == "bf16"):
            out = net(batch.get("front"), batch.get("bev"), batch["rp1"], batch["rp2"], batch["wheels"],
                           batch["command"])
        out = DeepIPCv2Output(*(t.float() for t in out))  # the losses in float32 (a no-op without bf16)
        return multitask_losses(out, batch)

    def _sum(self, sums: np.ndarray, *scalars: float) -> np.ndarray:
        """``sums`` and ``scalars`` in one float64 vector, summed over the processes of the run."""
        values = torch.tensor([*sums, *scalars], dtype=torch.float64)
        if self.ctx.enabled:  # on the run's device: NCCL reduces CUDA tensors only
            values = distributed.all_reduce_sum(values.to(self.device), self.ctx).cpu()
        return values.numpy()

    def train_epoch(self) -> tuple[np.ndarray, float]:
        """One pass over the training set with MGN; returns mean task losses (3,) and mean weighted L_MTL."""
        self.model.train()
        self.mgn.start_epoch()
        sums, total, n = np.zeros(3), 0.0, 0
        bar = tqdm(self._loader(self.train_data, shuffle=True),
                   desc=f"epoch {self.epoch}/{self.config.max_epochs}", disable=not self.progress,
                   leave=False)
        for batch in bar:
            losses = self._forward(batch)
            self.optimizer.zero_grad(set_to_none=True)
            weighted = self.mgn.backward(losses, self.model.shared_layer)  # a.L into the model, then MGN on a
            self.optimizer.step()
            values = np.array([float(v.detach()) for v in losses])
            b = int(batch["index"].shape[0])
            sums, total, n = sums + values * b, total + weighted * b, n + b
            bar.set_postfix(loss=f"{total / n:.4f}")
        *sums, total, n = self._sum(sums, total, n)
        return np.array(sums) / n, float(total / n)

    @torch.no_grad()
    def validate(self) -> np.ndarray:
        """Mean task losses (3,) over the validation set, the network's own outputs (no PID blending)."""
        self.model.eval()
        distributed.broadcast_buffers(self.model, self.ctx)  # rank 0's BatchNorm statistics everywhere
        sums, n = np.zeros(3), 0
        for batch in self._loader(self.val_data, shuffle=False):
            b = int(batch["index"].shape[0])
            sums, n = sums + np.array([float(v) for v in self._forward(batch)]) * b, n + b
        *sums, n = self._sum(sums, n)
        return np.array(sums) / n

    def fit(self) -> TrainResult:
        """Train until early stopping or ``max_epochs``, checkpointing and logging after every epoch."""
        cfg = self.config
        while self.epoch < cfg.max_epochs and not self.stopped_early:
            self.epoch += 1
            start = time.perf_counter()
            lr = self.optimizer.param_groups[0]["lr"]
            train_losses, train_total = self.train_epoch()
            val_losses = self.validate()
            if not np.all(np.isfinite(val_losses)):  # never commit an epoch whose weights give NaN
                losses = ", ".join(f"{t} {v}" for t, v in zip(TASK_KEYS, val_losses))
                raise ValueError(f"epoch {self.epoch}: the validation losses are not finite ({losses}, "
                                 f"precision {cfg.precision}); last.pt keeps epoch {self.epoch - 1}")
            weights = self.loss_weights
            val_total = float(weights @ val_losses)  # the validation L_MTL of Eq. 8 with the current weights
            self.scheduler.step(val_total)
            improved = val_total < self.best_val
            if improved:
                self.best_val, self.best_epoch, self.bad_epochs = val_total, self.epoch, 0
            else:
                self.bad_epochs += 1
            self.stopped_early = self.bad_epochs >= cfg.early_stop_patience
            row = {"epoch": self.epoch, **{f"train_{t}": float(v) for t, v in zip(TASK_KEYS, train_losses)},
                   "train_total": train_total,
                   **{f"val_{t}": float(v) for t, v in zip(TASK_KEYS, val_losses)},
                   "val_total": val_total, "val_metric": float(val_losses.sum()), "lr": lr,
                   **{f"a_{t}": float(v) for t, v in zip(TASK_KEYS, weights)},
                   "epoch_time_s": time.perf_counter() - start}
            self.history.append(row)
            if self.ctx.is_main:  # one writer; every process holds the same weights and history
                commit_epoch(self.out_dir, self.state_dict(), improved, self.history)
        distributed.barrier(self.ctx)
        return TrainResult(
            self.out_dir, self.epoch, self.best_epoch, self.best_val, self.stopped_early, list(self.history)
        )

    def close(self) -> None:
        """Leave the process group of a multi-process run (nothing on one process)."""
        distributed.stop(self._group)
        self._group = False


def train(data_root: str | Path, out_dir: str | Path, config: TrainConfig | None = None, resume: bool = False,
          progress: bool = True, cache_dir: str | Path | None = None) -> TrainResult:
    """Train DeepIPCv2 on a dataset in the published layout (paper Sec. III-C).

    Parameters
    ----------
    data_root : str or Path
        Dataset root (``train_routes/``, ``val_routes/``).
    out_dir : str or Path
        Run folder. A fresh run refuses a folder that already holds ``last.pt``.
    config : TrainConfig, optional
        Options; defaults to ``TrainConfig()``. A fresh run with ``config.init`` starts from that checkpoint's
        network weights ([Trainer.warm_start][ipclab.deepipcv2.training.Trainer.warm_start]). When resuming,
        ``None`` takes the run's own config, and a given one may differ from it only in ``max_epochs``,
        ``device`` and ``num_workers``.
    resume : bool
        Continue from ``out_dir/last.pt`` (the epoch in progress when a run was killed is repeated);
        ``best.pt`` and ``log.csv`` are first brought in line with it
        ([`sync_run`][ipclab.runs.sync_run]).
    progress : bool
        Show tqdm bars.
    cache_dir : str or Path, optional
        Projection cache folder; ``<data_root>/.ipclab_cache`` when None.

    Returns
    -------
    TrainResult

    Under ``torchrun`` (its environment variables set) every process calls this function and the run is
    spread over them with DistributedDataParallel ([ipclab.deepipcv2.distributed][]); rank 0 writes the files.
    """
    out_dir = Path(out_dir)
    last = out_dir / LAST
    ctx = distributed.context_from_env()
    if not resume:
        if last.exists():
            raise ValueError(
                f"{out_dir} already holds a run ({LAST}); pass resume=True (--resume) to continue "
                "it or choose another output folder"
            )
        config = config or TrainConfig()
        _check_precision(config)
        source = None if config.init is None else load_checkpoint(config.init)  # checked before any work
        if source is not None:
            _check_warm_start(source, config.model_config())
        trainer = Trainer(data_root, out_dir, config, progress, cache_dir, ctx)
        if source is not None:
            trainer.warm_start(source)
        return _fit(trainer)
    if not last.is_file():
        raise FileNotFoundError(f"nothing to resume: {last} does not exist")
    saved = load_checkpoint(last).state
    notes = sync_run(out_dir, saved) if ctx.is_main else []  # the others only read last.pt
    run_config = TrainConfig.from_dict(saved["train_config"])
    if config is not None:
        differ = [
            f.name
            for f in dataclasses.fields(TrainConfig)
            if f.name not in DEEPIPCV2_RESUMABLE_CHANGES
            and getattr(config, f.name) != getattr(run_config, f.name)
        ]
        if differ:
            raise ValueError(f"cannot resume {out_dir} with different {differ}: the run was started with "
                             + ", ".join(f"{k}={getattr(run_config, k)!r}" for k in differ))
        run_config = dataclasses.replace(run_config, **{k: getattr(config,
                                                                   k) for k in DEEPIPCV2_RESUMABLE_CHANGES})
    _check_precision(run_config)
    trainer = Trainer(data_root, out_dir, run_config, progress, cache_dir, ctx)
    trainer.load_state_dict(saved)
    result = _fit(trainer)
    result.notes = notes
    return result


def _check_precision(config: TrainConfig) -> None:
    if config.precision == "bf16":
        check_bf16_training(resolve_device(config.device))


def _fit(trainer: Trainer) -> TrainResult:
    try:
        return trainer.fit()
    finally:
        trainer.close()
