"""PolarNet sizes: the released SemanticKITTI model (``paper``) and a CPU-sized ``lite`` network.

The DeepIPCv2 paper (Sec. III-A) segments every scan with PolarNet (Zhang et al., CVPR 2020) using the
weights its authors released for SemanticKITTI, "around 14 million" parameters.
[PolarNetConfig.paper][ipclab.polarnet.presets.PolarNetConfig.paper] is that network exactly: 13,642,450
trainable parameters, its ``state_dict`` keys and shapes those of the released ``SemKITTI_PolarSeg.pt``.
[PolarNetConfig.lite][ipclab.polarnet.presets.PolarNetConfig.lite] keeps every part of it (polar grid, point
MLP, per-cell max pool, circular-padded U-Net, height-folded head) at a size that trains on a laptop CPU.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ipclab.polarnet.voxel import PolarGrid

NETWORK_CLASSES = 19  # learning classes without unlabeled: network class k is learning class k + 1
POLARNET_CONFIG_VERSION = 1
POLARNET_PRESETS = ("paper", "lite")


@dataclass(frozen=True)
class PolarNetConfig:
    """Everything that shapes a PolarNet; the defaults are the released model's.

    Attributes
    ----------
    grid : PolarGrid
        The polar volume and its (rho, phi, z) cell counts; the head predicts every z cell of a BEV cell.
    num_classes : int
        Network classes (19: unlabeled is never predicted).
    point_channels : tuple of int
        Hidden widths of the per-point MLP (each Linear, BatchNorm, ReLU), after an input BatchNorm.
    point_features : int
        Width of the MLP's last Linear (no activation), max-pooled per BEV cell.
    compressed : int
        Width of the pooled feature after Linear + ReLU: the channels of the BEV image the U-Net reads.
    unet_channels : tuple of 5 int
        Widths of the U-Net's input double conv and its four down blocks; the up blocks give
        (c3, c2, c1, c1), each reading the upsampled map concatenated with the skip.
    max_points_per_cell : int
        At most this many points per BEV cell enter the MLP, chosen at random (the rest are dropped).
    dropblock_prob, dropblock_size : float, int
        DropBlock after every up block during training (probability 0 switches it off).
    circular_padding : bool
        Pad along phi circularly (the scan closes behind the vehicle); zero padding along rho.
    """

    grid: PolarGrid = field(default_factory=PolarGrid)
    num_classes: int = NETWORK_CLASSES
    point_channels: tuple[int, ...] = (64, 128, 256)
    point_features: int = 512
    compressed: int = 32
    unet_channels: tuple[int, int, int, int, int] = (64, 128, 256, 512, 512)
    max_points_per_cell: int = 256
    dropblock_prob: float = 0.5
    dropblock_size: int = 7
    circular_padding: bool = True

    def __post_init__(self) -> None:
        if isinstance(self.grid, Mapping):
            object.__setattr__(self, "grid", PolarGrid.from_dict(dict(self.grid)))
        if not isinstance(self.grid, PolarGrid):
            raise ValueError(f"grid must be a PolarGrid, got {type(self.grid).__name__}")
        object.__setattr__(self, "point_channels", tuple(self.point_channels))
        object.__setattr__(self, "unet_channels", tuple(self.unet_channels))
        widths = (self.num_classes, *self.point_channels, self.point_features, self.compressed,
                  *self.unet_channels, self.max_points_per_cell, self.dropblock_size)
        if not all(isinstance(w, int) and not isinstance(w, bool) and w >= 1 for w in widths):
            raise ValueError(f"widths, counts and sizes must be integers >= 1, got {widths}")
        if len(self.unet_channels) != 5:
            raise ValueError(f"unet_channels must be 5 widths, got {self.unet_channels}")
        if not 0.0 <= self.dropblock_prob < 1.0:
            raise ValueError(f"dropblock_prob must be in [0, 1), got {self.dropblock_prob}")

    @property
    def num_heights(self) -> int:
        """Cells along z: the head gives ``num_classes`` logits for each of them."""
        return self.grid.size[2]

    @classmethod
    def paper(cls) -> PolarNetConfig:
        """The released SemanticKITTI PolarNet: grid 480 x 360 x 32, MLP 9-64-128-256-512, compression to
        32, U-Net 64-128-256-512-512, DropBlock(7, 0.5); 13,642,450 trainable parameters."""
        return cls()

    @classmethod
    def lite(cls) -> PolarNetConfig:
        """A CPU-sized PolarNet with the same parts.

        Grid 160 (rho, 0.30 m) x 192 (phi, 1.9 deg) x 16 (z, 0.30 m) over the same volume; point MLP
        9-32-64-64-128, compression to 16, U-Net 16-32-64-128-128, DropBlock off (short runs need no
        regulariser). On the simulated campus, labelling every point with its cell's majority class would
        score an mIoU of 0.98 on this grid (0.998 on the paper's).
        """
        return cls(grid=PolarGrid(size=(160, 192, 16)), point_channels=(32, 64, 64), point_features=128,
                   compressed=16, unet_channels=(16, 32, 64, 128, 128), dropblock_prob=0.0)

    @classmethod
    def preset(cls, name: str) -> PolarNetConfig:
        """``paper`` or ``lite`` by name."""
        if name not in POLARNET_PRESETS:
            raise ValueError(f"PolarNet preset must be one of {POLARNET_PRESETS}, got {name!r}")
        return getattr(cls, name)()

    def to_dict(self) -> dict:
        """A plain mapping (lists, numbers) that checkpoints store and
        [from_dict][ipclab.polarnet.presets.PolarNetConfig.from_dict] reads back."""
        data = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        data["grid"] = self.grid.to_dict()
        data["point_channels"] = list(self.point_channels)
        data["unet_channels"] = list(self.unet_channels)
        return {"version": POLARNET_CONFIG_VERSION, **data}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> PolarNetConfig:
        """Rebuild a config from ``to_dict`` output; unknown keys and newer versions are refused."""
        if not isinstance(data, Mapping):
            raise ValueError(f"PolarNet config must be a mapping, got {type(data).__name__}")
        data = dict(data)
        version = data.pop("version", POLARNET_CONFIG_VERSION)
        if not isinstance(version, int) or version > POLARNET_CONFIG_VERSION:
            raise ValueError(f"PolarNet config version {version!r} is newer than this ipclab reads")
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown PolarNet config keys {unknown}; expected some of {sorted(names)}")
        return cls(**data)
