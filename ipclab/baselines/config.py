"""What shapes the two camera-LiDAR baselines: [TransFuserConfig][ipclab.baselines.config.TransFuserConfig],
[LateFusionConfig][ipclab.baselines.config.LateFusionConfig] and their ``paper`` and ``lite`` presets.

The ``paper`` presets are the networks of the DeepIPCv2 authors' code, whose trainable parameter counts are
the paper's Table 2 exactly: TransFuser 66,233,922 (66.23M) and late fusion 32,644,482 (32.64M). The ``lite``
presets keep the layout, inputs and token grid at a size that trains on a laptop CPU. ``to_dict`` and
``from_dict`` store a config in a checkpoint as plain data. This module needs no torch.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

NORMALIZATIONS = ("authors", "imagenet")  # see ipclab.baselines.parts.normalize_image
BASELINE_CONFIG_VERSION = 1  # bump when a field changes meaning; from_dict refuses newer versions
ROUTE_POINTS = 2  # rp1 and rp2 feed the GRU with the current waypoint: 2 + 2 x 2 = 6 inputs


@dataclass(frozen=True)
class BaselineConfig:
    """Fields both baselines share; the defaults are the authors' (paper Table 2).

    Attributes
    ----------
    image_layers : tuple of 4 int
        BasicBlocks per stage of the camera trunk: ResNet-34's (3, 4, 6, 3).
    lidar_layers : tuple of 4 int
        BasicBlocks per stage of the LiDAR trunk: ResNet-18's (2, 2, 2, 2).
    width : int
        Stem and layer1 channels of both trunks (64); the stages have width x (1, 2, 4, 8), so the pooled
        features are 8 x width = 512.
    join : tuple of int
        Widths of the MLP from the pooled features to the GRU's initial state: 512 -> 256 -> 128 -> 64. The
        last one is the GRU's hidden size.
    join_relu : bool
        A ReLU after each join layer (TransFuser's and the original late fusion's).
    num_waypoints : int
        GRU steps: 4 waypoints, 1, 2, 3 and 4 s ahead (4 frames/s).
    normalize : {"authors", "imagenet"}
        How the encoder normalises the 0-255 BGR camera image: ``authors`` subtracts the ImageNet mean and
        divides by its std without dividing by 255 first (the authors' quirk); ``imagenet`` is the correct
        form. See [normalize_image][ipclab.baselines.parts.normalize_image].
    image_size, lidar_size : (int, int)
        Input heights and widths: the camera frame resized to 128 x 256, the histogram's 128 x 256 grid.
    lidar_channels : int
        Histogram bins per cell: points at or below and above the sensor plane (2).
    """

    model: ClassVar[str] = ""
    image_layers: tuple[int, ...] = (3, 4, 6, 3)
    lidar_layers: tuple[int, ...] = (2, 2, 2, 2)
    width: int = 64
    join: tuple[int, ...] = (256, 128, 64)
    join_relu: bool = True
    num_waypoints: int = 4
    normalize: str = "authors"
    image_size: tuple[int, int] = (128, 256)
    lidar_size: tuple[int, int] = (128, 256)
    lidar_channels: int = 2

    def __post_init__(self) -> None:
        if self.normalize not in NORMALIZATIONS:
            raise ValueError(f"normalize must be one of {NORMALIZATIONS}, got {self.normalize!r}")
        for name in ("image_layers", "lidar_layers"):
            if len(getattr(self, name)) != 4:
                raise ValueError(f"{name} must have 4 entries (one per ResNet stage), got "
                                 f"{getattr(self, name)}")
        if not self.join:
            raise ValueError("join must have at least one layer (its last width is the GRU's hidden size)")
        ints = [*self.image_layers, *self.lidar_layers, self.width, *self.join, self.num_waypoints,
                *self.image_size, *self.lidar_size, self.lidar_channels]
        if any(not isinstance(v, int) or isinstance(v, bool) or v < 1 for v in ints):
            raise ValueError(f"sizes must be positive integers, got {self}")
        if min(*self.image_size, *self.lidar_size) < 32:
            raise ValueError(f"image_size and lidar_size must be at least 32 x 32 (the trunks' stride), got "
                             f"{self.image_size} and {self.lidar_size}")

    @property
    def features(self) -> int:
        """Width of each trunk's pooled output (8 x width = 512)."""
        return 8 * self.width

    @property
    def gru_inputs(self) -> int:
        """GRU input size: the current waypoint and the two route points (6)."""
        return 2 + 2 * ROUTE_POINTS

    def to_dict(self) -> dict[str, Any]:
        """Plain dict (lists, str, int, bool) that checkpoints, YAML and JSON store and ``from_dict``
        reads."""
        def plain(v: Any) -> Any:
            return [plain(x) for x in v] if isinstance(v, tuple) else v

        fields = {f.name: plain(getattr(self, f.name)) for f in dataclasses.fields(self)}
        return {"version": BASELINE_CONFIG_VERSION, "model": self.model, **fields}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> BaselineConfig:
        """Rebuild a config from ``to_dict`` output; unknown keys, another model and newer versions are
        refused."""
        if not isinstance(data, Mapping):
            raise ValueError(f"config must be a mapping, got {type(data).__name__}")
        data = dict(data)
        version = data.pop("version", BASELINE_CONFIG_VERSION)
        if not isinstance(version, int) or version > BASELINE_CONFIG_VERSION:
            raise ValueError(f"config version {version!r} is newer than this ipclab reads "
                             f"({BASELINE_CONFIG_VERSION})")
        model = data.pop("model", cls.model)
        if model != cls.model:
            raise ValueError(f"this is a {model!r} config, expected {cls.model!r}")
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown {cls.__name__} keys {unknown}; expected some of {sorted(names)}")

        def tuples(v: Any) -> Any:
            return tuple(tuples(x) for x in v) if isinstance(v, (list, tuple)) else v

        return cls(**{k: tuples(v) for k, v in data.items()})


@dataclass(frozen=True)
class TransFuserConfig(BaselineConfig):
    """TransFuser as the DeepIPCv2 authors built it: the fields of
    [BaselineConfig][ipclab.baselines.config.BaselineConfig] plus the fusion transformers.

    Attributes
    ----------
    n_layer : int
        Transformer blocks per fusion module (8).
    n_head : int
        Attention heads (4).
    anchors : (int, int)
        Token grid per modality, (vertical, horizontal) = (4, 8): 64 tokens per module. The original
        TransFuser uses 8 x 8; 4 x 8 is what gives the paper's 66.23M.
    dropout : float
        Embedding, attention, residual and MLP dropout of the transformers (0.1).
    velocity_size : int
        Inputs of the velocity embedding: the two wheel angular speeds (the original: one speed).
    speed_input : bool
        True (the authors'): the velocity embedding is added to every token of every fusion module. False
        leaves it out (3 C parameters fewer a module): the network plans from the camera, the LiDAR and the
        route points alone, as late fusion does, and the measured speed reaches only the throttle PID. The
        remedy for the causal confusion of a cloned policy that reads its own speed (Codevilla et al., ICCV
        2019, "Exploring the limitations of behavior cloning"): with it, the speed it drives at feeds back
        into the waypoints it plans, and a slow or fast start keeps itself going.
    """

    model: ClassVar[str] = "transfuser"
    n_layer: int = 8
    n_head: int = 4
    anchors: tuple[int, int] = (4, 8)
    dropout: float = 0.1
    velocity_size: int = 2
    speed_input: bool = True

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.speed_input, bool):
            raise ValueError(f"speed_input must be True or False, got {self.speed_input!r}")
        ints = (self.n_layer, self.n_head, *self.anchors, self.velocity_size)
        if len(self.anchors) != 2 or any(not isinstance(v, int) or v < 1 for v in ints):
            raise ValueError(f"n_layer, n_head, anchors and velocity_size must be positive integers, "
                             f"got {self}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must lie in [0, 1), got {self.dropout}")
        if self.width % self.n_head:
            raise ValueError(f"width {self.width} must be divisible by n_head={self.n_head}")

    @property
    def stage_widths(self) -> tuple[int, ...]:
        """Token width C of the four fusion modules (64, 128, 256, 512)."""
        return tuple(self.width * 2**i for i in range(4))

    @classmethod
    def paper(cls, normalize: str = "authors") -> TransFuserConfig:
        """The authors' TransFuser: ResNet-34 camera and ResNet-18 LiDAR trunks, four 8-block transformers on
        4 x 8 anchors; 66,233,922 trainable parameters (paper Table 2: 66.23M)."""
        return cls(normalize=normalize)

    @classmethod
    def lite(cls, normalize: str = "authors") -> TransFuserConfig:
        """A CPU-sized TransFuser: the same layout, inputs and 4 x 8 anchors, with one BasicBlock per stage in
        both trunks, width 16 (stages 16, 32, 64, 128), one transformer block per fusion module, join
        128 -> 64 -> 32 and a 32-wide GRU. 913,170 trainable parameters (1/73 of the paper preset). A training
        step at batch 10 (forward, backward, AdamW) takes 0.16 s on one core of the development machine,
        against the paper preset's 3.6 s; inference at batch 1 0.013 s against 0.16 s."""
        return cls(image_layers=(1, 1, 1, 1), lidar_layers=(1, 1, 1, 1), width=16, join=(64, 32), n_layer=1,
                   normalize=normalize)


@dataclass(frozen=True)
class LateFusionConfig(BaselineConfig):
    """Late fusion as the DeepIPCv2 authors' code has it: no transformers and no velocity input.

    ``join_relu`` is False by default: the only copy of the authors' late-fusion class (commented out in their
    TransFuser file) has no ReLUs between its join layers; ``join_relu=True`` gives the original late fusion's
    ReLUs (the count is the same). ``lidar_kaiming`` re-initialises the LiDAR trunk Kaiming-normal as that
    class does (ipclab's trunks already start so; it only matters for the stem, see
    [LateFusion][ipclab.baselines.latefusion.LateFusion]).
    """

    model: ClassVar[str] = "latefusion"
    join_relu: bool = False
    lidar_kaiming: bool = True

    @classmethod
    def paper(cls, normalize: str = "authors") -> LateFusionConfig:
        """The authors' late fusion: the two trunks, summed pooled features, the join and the GRU;
        32,644,482 trainable parameters (paper Table 2: 32.64M)."""
        return cls(normalize=normalize)

    @classmethod
    def lite(cls, normalize: str = "authors") -> LateFusionConfig:
        """A CPU-sized late fusion with the trunks, join and GRU of
        [TransFuserConfig.lite][ipclab.baselines.config.TransFuserConfig.lite]: 632,370 trainable
        parameters. A training step at batch 10 takes 0.12 s on one core (the paper preset 2.1 s)."""
        return cls(image_layers=(1, 1, 1, 1), lidar_layers=(1, 1, 1, 1), width=16, join=(64, 32),
                   normalize=normalize)
