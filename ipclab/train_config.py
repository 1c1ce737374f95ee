"""The options of one training run ([TrainConfig][ipclab.train_config.TrainConfig]) and the device it runs on.

The defaults are the paper's (Sec. III-C; [Conventions: training][conventions-training]): AdamW at learning
rate 1e-4 with decoupled weight decay 1e-3, batch 10, the rate halved after 5 epochs without validation
improvement, early stopping after 30. Only the network preset differs: ``lite`` trains on a laptop CPU.
[ipclab.train][] runs a config, [ipclab.checkpoint][] stores it with every checkpoint.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from ipclab._config import PlainConfig
from ipclab.dataset import VIEWS
from ipclab.model import DeepIPCv2Config
from ipclab.projection import INPUT_SETS, ProjectionConfig

PLATEAU_PATIENCE = {"paper": 5, "reference": 4}  # [epochs] without val improvement before the lr halves
PRESETS = ("lite", "paper")
PROJECTIONS = ("paper", "reference")  # ProjectionConfig() (BEV from y = 0) or .reference() (from 1.25 m)
TASKS = ("wp", "st", "th")  # waypoints, steering, throttle: the order of the loss weights a0, a1, a2
RESUMABLE_CHANGES = ("max_epochs", "device", "num_workers")  # may differ between a run and its resume
PRECISIONS = ("fp32", "bf16")  # float32 throughout, or the forward pass under bfloat16 autocast
SEED_LIMIT = 2**63  # seeds are integers 0 .. 2**63 - 1, the range every ipclab command accepts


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
    mgn_lr: float | None = None  # learning rate of the loss weights; None = ipclab.mgn's default
    seed: int = 0
    device: str = "cpu"  # "cpu", "cuda", "cuda:N" or "mps"
    num_workers: int = 0  # DataLoader worker processes
    init: str | None = None  # warm start: a checkpoint whose network weights a fresh run starts from
    precision: str = "fp32"  # see PRECISIONS; bf16 is meant for CUDA (on most CPUs it is slower)

    def __post_init__(self) -> None:
        for name, options in (("inputs", INPUT_SETS), ("views", VIEWS), ("preset", PRESETS),
                              ("projection", PROJECTIONS), ("schedule", tuple(PLATEAU_PATIENCE)),
                              ("precision", PRECISIONS)):
            if getattr(self, name) not in options:
                raise ValueError(f"{name} must be one of {options}, got {getattr(self, name)!r}")
        for name in ("batch_size", "max_epochs", "early_stop_patience"):
            if not isinstance(getattr(self, name), int) or getattr(self, name) < 1:
                raise ValueError(f"{name} must be an integer >= 1, got {getattr(self, name)!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or not 0 <= self.seed < SEED_LIMIT:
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
        """The network this run trains ([DeepIPCv2Config.lite][ipclab.model_config.DeepIPCv2Config.lite] or
        ``.paper``)."""
        return getattr(DeepIPCv2Config, self.preset)(inputs=self.inputs, views=self.views)

    def projection_config(self) -> ProjectionConfig:
        return ProjectionConfig() if self.projection == "paper" else ProjectionConfig.reference()



def resolve_device(name: str) -> torch.device:
    """A torch device for ``"cpu"``, ``"cuda"``/``"cuda:N"`` or ``"mps"``, checked to be available."""
    if name == "cpu":
        return torch.device("cpu")
    if name == "cuda" or name.startswith("cuda:"):
        if not torch.cuda.is_available():
            raise ValueError(
                f"device {name!r} asked for, but this torch ({torch.__version__}) sees no CUDA GPU"
            )
        return torch.device(name)
    if name == "mps":
        if not torch.backends.mps.is_available():
            raise ValueError("device 'mps' asked for, but torch.backends.mps.is_available() is False")
        return torch.device("mps")
    raise ValueError(f"device must be 'cpu', 'cuda', 'cuda:N' or 'mps', got {name!r}")
