"""What shapes a DeepIPCv2 network: [DeepIPCv2Config][ipclab.model_config.DeepIPCv2Config] and its presets
(paper Section III-A, Fig. 2-3; sizes in [Conventions: network][conventions-network]).

One frozen dataclass holds every size of the network: the input set and views, the four encoder blocks
(widths, kernels, dilations, paddings, pooling), the fusion and latent widths, the heads and the input sizes.
[DeepIPCv2Config.paper][ipclab.model_config.DeepIPCv2Config.paper] is the paper's network exactly;
[DeepIPCv2Config.lite][ipclab.model_config.DeepIPCv2Config.lite] is a CPU-sized network of the same shape.
[to_dict][ipclab.model_config.DeepIPCv2Config.to_dict] and
[from_dict][ipclab.model_config.DeepIPCv2Config.from_dict] store it in checkpoints as plain data.

The network built from it is [ipclab.model.DeepIPCv2][], in [ipclab.model][], which also re-exports every
name of this module. This module needs no torch.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ipclab.projection import INPUT_SETS, input_channels

VIEWS = ("front", "bev", "both")
POOL_TYPES = ("avg", "max")
ACTIVATIONS = ("relu", "sigmoid")  # last layer of the command MLPs
CONFIG_VERSION = 1  # bump when a field changes meaning; from_dict refuses newer versions


@dataclass(frozen=True)
class DeepIPCv2Config:
    """Everything that shapes a DeepIPCv2 network; the defaults are the paper preset
    ([Conventions: network][conventions-network]).

    Attributes
    ----------
    inputs : {"seg", "dep", "segdep"}
        Projection channels: 20 one-hot classes, 1 log depth, or both (21). The paper's best is ``seg``.
    views : {"front", "bev", "both"}
        Which encoders exist. Single-view ablations (paper Table 4) drop one encoder.
    channels : tuple of int, one per block
        Encoder widths. 48 -> 384 doubles per block as in the paper; the 4th sets the fused width.
    kernel_sizes, dilations, paddings : tuple of int, one per block
        Blocks 1-2 are atrous: 5x5 dilation 2 (a 9x9 footprint) then 3x3 dilation 2 (5x5). Dilation 2
        matches the 2-row beam pitch of the front view (every other row is vacant, see
        [Conventions: projections][conventions-projections]): all taps of a kernel fall on rows of one parity,
        so a kernel on the beam rows spends all 5 row taps on 5 beams, where a dense 5x5 would read 3 beams
        and 2 empty rows. In the BEV, where points thin out with range, the wider footprint bridges empty
        cells at no extra cost. Block 1's padding 3 is one short of 'same' (4), so each of its convs trims a
        pixel a side: the reference behaviour, kept for shapes.
    convs_per_block : tuple of int, one per block
        (conv, BN, ReLU) repeats a block: 2 everywhere in the paper. The lite preset uses 1 in block 1,
        whose full-resolution maps dominate CPU time.
    pool_types : tuple of {"avg", "max"}
        Average pooling after the two atrous blocks, max pooling after the two dense ones (the table in
        [Conventions: network][conventions-network]).
    bev_pools, front_pools : tuple of (int, int) per block
        Pooling windows (rows, cols), chosen so both encoders end at the same 3 x 7 grid:
        128x256 -> 124x252 -> 62x126 -> 15x31 -> 7x15 -> 3x7 and 64x512 -> 60x508 -> 30x127 -> 15x31 -> ...
    fusion_channels : int
        Output of the 1x1 fusion conv, the layer MGN normalises gradients at. 384 = channels[-1].
    latent_size : int
        Fused feature size = GRU hidden size. 192 in the paper (its "latent space of 192 elements").
    head_hidden : int
        Hidden width of the waypoint head and the command MLPs (192 -> 96 -> 2 in the paper).
    num_waypoints : int
        GRU steps: 3 waypoints at 1, 2, 3 s ahead (4, 8, 12 frames at 4 Hz).
    num_commands : int
        Command-specific MLPs: 0 straight, 1 left, 2 right (Algorithm 1;
        [Conventions: commands][conventions-commands]).
    control_activation : {"relu", "sigmoid"}
        Last activation of the command MLPs. ``relu`` is the paper's; ``sigmoid`` bounds o0, o1 to (0, 1)
        so steering stays in (-1, 1) and cannot die at -1, offered as a named alternative.
    bev_size, front_size : (int, int)
        Input heights and widths (Sec. III-A; [Conventions: projections][conventions-projections]):
        BEV 128 x 256 at 0.125 m, front 64 x 512.
    """

    inputs: str = "seg"
    views: str = "both"
    channels: tuple[int, ...] = (48, 96, 192, 384)
    kernel_sizes: tuple[int, ...] = (5, 3, 3, 3)
    dilations: tuple[int, ...] = (2, 2, 1, 1)
    paddings: tuple[int, ...] = (3, 2, 1, 1)
    convs_per_block: tuple[int, ...] = (2, 2, 2, 2)
    pool_types: tuple[str, ...] = ("avg", "avg", "max", "max")
    bev_pools: tuple[tuple[int, int], ...] = ((2, 2), (4, 4), (2, 2), (2, 2))
    front_pools: tuple[tuple[int, int], ...] = ((2, 4), (2, 4), (2, 2), (2, 2))
    fusion_channels: int = 384
    latent_size: int = 192
    head_hidden: int = 96
    num_waypoints: int = 3
    num_commands: int = 3
    control_activation: str = "relu"
    bev_size: tuple[int, int] = (128, 256)
    front_size: tuple[int, int] = (64, 512)

    def __post_init__(self) -> None:
        for name, allowed in (("inputs", INPUT_SETS), ("views", VIEWS), ("control_activation", ACTIVATIONS)):
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name} must be one of {allowed}, got {getattr(self, name)!r}")
        per_block = ("kernel_sizes", "dilations", "paddings", "convs_per_block", "pool_types", "bev_pools",
                     "front_pools")
        bad = [name for name in per_block if len(getattr(self, name)) != len(self.channels)]
        if not self.channels or bad:
            raise ValueError(f"{bad or 'channels'} must have one entry per block ({len(self.channels)})")
        if any(t not in POOL_TYPES for t in self.pool_types):
            raise ValueError(f"pool_types must be 'avg' or 'max', got {self.pool_types!r}")
        ints = [*self.channels, *self.kernel_sizes, *self.dilations, *self.convs_per_block, self.head_hidden,
                self.fusion_channels, self.latent_size, self.num_waypoints, self.num_commands, *self.bev_size,
                *self.front_size, *(v for pool in (*self.bev_pools, *self.front_pools) for v in pool)]
        if any(not isinstance(v, int) or v < 1 for v in ints) or any(p < 0 for p in self.paddings):
            raise ValueError(f"sizes must be positive integers (paddings >= 0), got {self}")
        front, bev = self.encoder_output("front"), self.encoder_output("bev")
        if self.views == "both" and front != bev:
            raise ValueError(f"front and BEV encoders must end on the same grid to be concatenated, got "
                             f"{front} and {bev}")

    @classmethod
    def paper(cls, inputs: str = "seg", views: str = "both") -> DeepIPCv2Config:
        """The network of the paper, exactly as in [Conventions: network][conventions-network] (5,957,768
        parameters for ``seg``, both views)."""
        return cls(inputs=inputs, views=views)

    @classmethod
    def lite(cls, inputs: str = "seg", views: str = "both") -> DeepIPCv2Config:
        """A CPU-sized DeepIPCv2: the paper's layout, inputs, pooling and 3 x 7 grid, much less work.

        Sizes: channels (8, 16, 32, 64) instead of (48, 96, 192, 384); block 1 is a single 3x3 conv at
        dilation 2, padding 0 (still atrous, same 124 x 252 / 60 x 508 output as the paper's two 5x5 convs)
        because the full-resolution maps of block 1 dominate a CPU step; fusion 64 channels, latent (GRU)
        64, heads 64 -> 32 -> 2.

        Trainable parameters, both views: seg 184,632; dep 181,896; segdep 184,776 (front or BEV alone:
        seg 105,824). Measured CPU time of a training step at batch 10 (forward, MGN backward, AdamW) on
        one core of the development machine: 0.20 s against the paper preset's 4.46 s, 1/22 (NCHW memory
        0.32 s against 5.46 s, 1/17); about 50 samples/s. ``benchmarks/bench_model.py`` measures it.
        """
        return cls(inputs=inputs, views=views, channels=(8, 16, 32, 64), kernel_sizes=(3, 3, 3, 3),
                   paddings=(0, 2, 1, 1), convs_per_block=(1, 2, 2, 2), fusion_channels=64, latent_size=64,
                   head_hidden=32)

    @property
    def in_channels(self) -> int:
        """Input channels C for ``inputs`` (20, 1 or 21)."""
        return input_channels(self.inputs)

    @property
    def view_names(self) -> tuple[str, ...]:
        """The encoders this config builds, in concatenation order: ("front", "bev") or one of them."""
        return ("front", "bev") if self.views == "both" else (self.views,)

    def encoder_output(self, view: str) -> tuple[int, int, int]:
        """Shape (channels, rows, cols) of one encoder's output for the configured input size."""
        if view not in ("front", "bev"):
            raise ValueError(f"view must be 'front' or 'bev', got {view!r}")
        h, w = self.front_size if view == "front" else self.bev_size
        pools = self.front_pools if view == "front" else self.bev_pools
        blocks = zip(self.kernel_sizes, self.dilations, self.paddings, self.convs_per_block, pools)
        for k, d, p, n, (ph, pw) in blocks:
            for _ in range(n):
                h, w = h + 2 * p - d * (k - 1), w + 2 * p - d * (k - 1)
            h, w = h // ph, w // pw
        return self.channels[-1], h, w

    def to_dict(self) -> dict[str, Any]:
        """Plain dict (lists, str, int) that ``torch.save``/YAML/JSON store and
        [from_dict][ipclab.model_config.DeepIPCv2Config.from_dict] reads."""
        def plain(v: Any) -> Any:
            return [plain(x) for x in v] if isinstance(v, tuple) else v

        fields = {f.name: plain(getattr(self, f.name)) for f in dataclasses.fields(self)}
        return {"version": CONFIG_VERSION, **fields}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> DeepIPCv2Config:
        """Rebuild a config from [to_dict][ipclab.model_config.DeepIPCv2Config.to_dict] output; unknown keys
        and newer versions are refused."""
        if not isinstance(data, Mapping):
            raise ValueError(f"config must be a mapping, got {type(data).__name__}")
        data = dict(data)
        version = data.pop("version", CONFIG_VERSION)
        if not isinstance(version, int) or version > CONFIG_VERSION:
            raise ValueError(f"config version {version!r} is newer than this ipclab reads ({CONFIG_VERSION})")
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown DeepIPCv2Config keys {unknown}; expected some of {sorted(names)}")
        def tuples(v: Any) -> Any:
            return tuple(tuples(x) for x in v) if isinstance(v, (list, tuple)) else v

        return cls(**{k: tuples(v) for k, v in data.items()})
