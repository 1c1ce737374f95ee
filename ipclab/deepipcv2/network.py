"""The DeepIPCv2 network (paper Section III-A, Fig. 2-3, Eq. 7; sizes in
[Conventions: network][conventions-network]).

Perception: two convolutional encoders with their own weights, one for the bird's-eye view (BEV,
C x 128 x 256) and one for the front view (C x 64 x 512). Each has four blocks of (conv, BatchNorm, ReLU)
twice, then pooling. The first two blocks are atrous (dilated by 2): a 32-beam LiDAR fills only every other
row of the 64-row front view, and a dilation of 2 puts all of a kernel's taps on rows of one parity, so a
5x5 kernel reads 5 beams instead of 3 beams and 2 vacant rows
([conv_taps][ipclab.deepipcv2.network.conv_taps], notebook 06). Both encoders end at 384 x 3 x 7.

Control: the two feature maps are concatenated (768 channels), fused by a 1x1 convolution to 384 channels,
averaged over space and mapped to a 192-element latent by a linear layer (no activation). That latent is the
initial state h0 of a GRU cell, which runs three times; each step reads [current waypoint, rp1, rp2, w_l, w_r]
(8 numbers), and a linear head gives (dx, dy) accumulated into the next waypoint (Eq. 7,
x_{i+1} = x_i + dx). On the final GRU state, one MLP per command (straight, left, right) gives
(o0, o1) >= 0; steering = 2 o0 - 1 and throttle = o1. Each sample uses its own command's MLP, picked by
indexing.

Presets: [DeepIPCv2Config.paper][ipclab.deepipcv2.network.DeepIPCv2Config.paper] is the paper's network
exactly (5,957,768 trainable parameters for ``seg``);
[DeepIPCv2Config.lite][ipclab.deepipcv2.network.DeepIPCv2Config.lite] is a CPU-sized network of the same shape
for laptops, notebooks and CI. The config lives beside the network it shapes, at the top of this module.
[fuse_for_inference][ipclab.deepipcv2.network.fuse_for_inference] folds BatchNorm into the convolutions for
deployment.
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import torch
from torch import nn

from ipclab.deepipcv2.sparse import SparseInputConv2d
from ipclab.perception.projection import INPUT_SETS, VIEWS, input_channels

POOL_TYPES = ("avg", "max")
PRECISIONS = ("fp32", "bf16")  # float32 throughout, or the forward pass under bfloat16 autocast
ACTIVATIONS = ("relu", "sigmoid")  # last layer of the command MLPs
DEEPIPCV2_CONFIG_VERSION = 1  # bump when a field changes meaning; from_dict refuses newer versions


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
    control_bias : float, optional
        The starting bias of the command MLPs' last layer (both outputs); None keeps PyTorch's default
        (uniform within 1/sqrt(fan_in)). 0.5 starts every head at steering 0 and throttle 0.5 with its output
        ReLU well inside its live side: a head whose ReLU is off for every sample early in training gets no
        gradient again and stays at steering -1 (``segdep_both``'s straight head did, in the study's first
        try). The paper does not say how its heads start; the layers are the paper's either way. Written by
        [to_dict][ipclab.deepipcv2.network.DeepIPCv2Config.to_dict] only when set, so a config without it
        reads as it always did.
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
    control_bias: float | None = None
    bev_size: tuple[int, int] = (128, 256)
    front_size: tuple[int, int] = (64, 512)

    def __post_init__(self) -> None:
        for name, allowed in (("inputs", INPUT_SETS), ("views", VIEWS), ("control_activation", ACTIVATIONS)):
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name} must be one of {allowed}, got {getattr(self, name)!r}")
        if self.control_bias is not None and not (isinstance(self.control_bias, (int, float))
                                                  and not isinstance(self.control_bias, bool)
                                                  and np.isfinite(self.control_bias)):
            raise ValueError(f"control_bias must be a finite number or None, got {self.control_bias!r}")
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
    def paper(cls, inputs: str = "seg", views: str = "both",
              control_bias: float | None = None) -> DeepIPCv2Config:
        """The network of the paper, exactly as in [Conventions: network][conventions-network] (5,957,768
        parameters for ``seg``, both views)."""
        return cls(inputs=inputs, views=views, control_bias=control_bias)

    @classmethod
    def lite(cls, inputs: str = "seg", views: str = "both",
             control_bias: float | None = None) -> DeepIPCv2Config:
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
                   head_hidden=32, control_bias=control_bias)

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
        [from_dict][ipclab.deepipcv2.network.DeepIPCv2Config.from_dict] reads."""
        def plain(v: Any) -> Any:
            return [plain(x) for x in v] if isinstance(v, tuple) else v

        fields = {f.name: plain(getattr(self, f.name)) for f in dataclasses.fields(self)
                  if not (f.name == "control_bias" and self.control_bias is None)}
        return {"version": DEEPIPCV2_CONFIG_VERSION, **fields}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> DeepIPCv2Config:
        """Rebuild a config from [to_dict][ipclab.deepipcv2.network.DeepIPCv2Config.to_dict] output; unknown
        keys and newer versions are refused."""
        if not isinstance(data, Mapping):
            raise ValueError(f"config must be a mapping, got {type(data).__name__}")
        data = dict(data)
        version = data.pop("version", DEEPIPCV2_CONFIG_VERSION)
        if not isinstance(version, int) or version > DEEPIPCV2_CONFIG_VERSION:
            raise ValueError(f"config version {version!r} is newer than this ipclab reads "
                             f"({DEEPIPCV2_CONFIG_VERSION})")
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown DeepIPCv2Config keys {unknown}; expected some of {sorted(names)}")
        def tuples(v: Any) -> Any:
            return tuple(tuples(x) for x in v) if isinstance(v, (list, tuple)) else v

        return cls(**{k: tuples(v) for k, v in data.items()})


GRU_INPUTS = 8  # GRU input: current waypoint xy, rp1 xy, rp2 xy, w_l, w_r


class DeepIPCv2Output(NamedTuple):
    """What [DeepIPCv2.forward][ipclab.deepipcv2.network.DeepIPCv2.forward] returns.

    Attributes
    ----------
    waypoints : Tensor, shape (B, 3, 2)
        Ego-frame (x right, y forward) waypoints 1, 2, 3 s ahead [m].
    steering : Tensor, shape (B,)
        MLP steering of each sample's command, 2 o0 - 1 (positive = left).
    throttle : Tensor, shape (B,)
        MLP throttle of each sample's command, o1.
    """

    waypoints: torch.Tensor
    steering: torch.Tensor
    throttle: torch.Tensor



class Encoder(nn.Sequential):
    """One view's encoder: per block (conv, BN, ReLU) x 2 then pooling. (B, C, H, W) -> (B, 384, 3, 7).

    The first conv is a [SparseInputConv2d][ipclab.deepipcv2.sparse.SparseInputConv2d]: ``nn.Conv2d`` with a
    training gradient that skips the view's empty pixels.
    """

    def __init__(self, config: DeepIPCv2Config, view: str) -> None:
        pools = config.front_pools if view == "front" else config.bev_pools
        blocks = []
        c_in = config.in_channels
        specs = zip(config.channels, config.kernel_sizes, config.dilations, config.paddings,
                    config.convs_per_block, config.pool_types, pools)
        for c_out, k, d, p, n, kind, pool in specs:
            layers: list[nn.Module] = []
            for _ in range(n):
                # the first conv reads the sparse view: its weight gradient skips the empty pixels
                conv_type = SparseInputConv2d if not blocks and not layers else nn.Conv2d
                conv = conv_type(c_in, c_out, k, padding=p, dilation=d)
                layers += [conv, nn.BatchNorm2d(c_out), nn.ReLU(inplace=True)]
                c_in = c_out
            layers.append(nn.AvgPool2d(pool) if kind == "avg" else nn.MaxPool2d(pool))
            blocks.append(nn.Sequential(*layers))
        super().__init__(*blocks)


def _mlp(config: DeepIPCv2Config, activation: nn.Module | None) -> nn.Sequential:
    """Linear latent -> head_hidden -> 2, no activation between (the paper's two linear layers, Sec. III-A),
    optionally one at the end."""
    layers = [nn.Linear(config.latent_size, config.head_hidden), nn.Linear(config.head_hidden, 2)]
    return nn.Sequential(*layers, *([activation] if activation is not None else []))


class DeepIPCv2(nn.Module):
    """DeepIPCv2 (paper Fig. 2-3, Eq. 7). Build with a
    [DeepIPCv2Config][ipclab.deepipcv2.network.DeepIPCv2Config]; see the module docstring.

    Parameters
    ----------
    config : DeepIPCv2Config, optional
        Defaults to [DeepIPCv2Config.paper][ipclab.deepipcv2.network.DeepIPCv2Config.paper].
    seed : int, optional
        Seeds the weight initialisation without touching the global RNG; ``None`` uses the global RNG.
    channels_last : bool
        Keep conv weights and view inputs in channels-last (NHWC) memory, which oneDNN on CPU runs about
        25% faster for training and inference. Numerics are unchanged; ``False`` keeps NCHW.
    """

    def __init__(self, config: DeepIPCv2Config | None = None, seed: int | None = None,
                 channels_last: bool = True) -> None:
        super().__init__()
        self.config = config = config if config is not None else DeepIPCv2Config.paper()
        if not isinstance(config, DeepIPCv2Config):
            raise TypeError(f"config must be a DeepIPCv2Config, got {type(config).__name__}")
        self.inference_only = False  # set by fuse_for_inference: BN folded, no training
        self.channels_last = channels_last
        with torch.random.fork_rng(devices=[], enabled=seed is not None):
            if seed is not None:
                torch.manual_seed(seed)
            self.front_encoder = Encoder(config, "front") if "front" in config.view_names else None
            self.bev_encoder = Encoder(config, "bev") if "bev" in config.view_names else None
            fused_in = config.channels[-1] * len(config.view_names)
            self.fusion_conv = nn.Conv2d(fused_in, config.fusion_channels, kernel_size=1)
            self.fusion_fc = nn.Linear(config.fusion_channels, config.latent_size)
            self.gru = nn.GRUCell(GRU_INPUTS, config.latent_size)
            self.waypoint_head = _mlp(config, None)
            act = nn.ReLU() if config.control_activation == "relu" else nn.Sigmoid()
            self.control_heads = nn.ModuleList(_mlp(config, act) for _ in range(config.num_commands))
            for m in self.modules():
                # Kaiming-normal (He et al. 2015) for ReLU nets (docs: Conventions, network)
                if isinstance(m, nn.Conv2d):
                    nn.init.kaiming_normal_(m.weight, nonlinearity="relu")
                    nn.init.zeros_(m.bias)
            if config.control_bias is not None:  # after every draw: the weights are those of None's
                for head in self.control_heads:
                    nn.init.constant_(head[1].bias, float(config.control_bias))
        if channels_last:
            self.to(memory_format=torch.channels_last)

    @property
    def shared_layer(self) -> nn.Parameter:
        """The fusion 1x1 conv weight, (fusion_channels, 384 * views, 1, 1): MGN's shared layer
        ([Conventions: training][conventions-training])."""
        return self.fusion_conv.weight

    def to_dict(self) -> dict[str, Any]:
        """The config as a plain dict, enough (with ``state_dict()``) to rebuild this model."""
        return self.config.to_dict()

    @classmethod
    def from_dict(cls, data: Mapping[str, Any],
                  state_dict: Mapping[str, torch.Tensor] | None = None) -> DeepIPCv2:
        """Rebuild a model from [to_dict][ipclab.deepipcv2.network.DeepIPCv2.to_dict] output and optionally
        load its ``state_dict``."""
        model = cls(DeepIPCv2Config.from_dict(data))
        if state_dict is not None:
            model.load_state_dict(state_dict)
        return model

    def train(self, mode: bool = True) -> DeepIPCv2:
        if mode and self.inference_only:
            raise RuntimeError("this model was fused for inference (BatchNorm folded) and cannot be trained")
        return super().train(mode)

    def forward(self, front: torch.Tensor | None, bev: torch.Tensor | None, rp1: torch.Tensor,
                rp2: torch.Tensor, wheels: torch.Tensor, command: torch.Tensor) -> DeepIPCv2Output:
        """Predict waypoints and the command MLP's steering and throttle.

        Parameters
        ----------
        front : Tensor (B, C, 64, 512) or None
            Front-view projection; None only when ``config.views == "bev"``.
        bev : Tensor (B, C, 128, 256) or None
            BEV projection; None only when ``config.views == "front"``.
        rp1, rp2 : Tensor (B, 2)
            Next two route points in the ego frame [m].
        wheels : Tensor (B, 2)
            Wheel angular speeds (w_l, w_r) [rad/s].
        command : Tensor (B,) int64
            0 straight, 1 left, 2 right (Algorithm 1).

        Returns
        -------
        DeepIPCv2Output
            waypoints (B, 3, 2) [m], steering (B,), throttle (B,).

        Shapes inside (paper preset, both views): encoders -> (B, 384, 3, 7) each; concat (B, 768, 3, 7);
        fusion conv (B, 384, 3, 7); global average pool (B, 384); linear -> h0 (B, 192); per GRU step input
        (B, 8), state (B, 192), (dx, dy) (B, 2); control heads (B, 3, 2) -> indexed (B, 2).
        """
        cfg = self.config
        views = {"front": front, "bev": bev}
        batch = _check_vector(rp1, "rp1", 2).shape[0]
        _check_vector(rp2, "rp2", 2, batch)
        _check_vector(wheels, "wheels", 2, batch)
        if command.shape != (batch,) or command.dtype not in (torch.int64, torch.int32):
            raise ValueError(f"command must be an int64 tensor of shape ({batch},), got {command.dtype} "
                             f"{tuple(command.shape)}")
        if bool(((command < 0) | (command >= cfg.num_commands)).any()):
            raise ValueError(f"command values must be in 0..{cfg.num_commands - 1}, got {command.tolist()}")
        features = []
        for name in cfg.view_names:
            x = views[name]
            size = cfg.front_size if name == "front" else cfg.bev_size
            expected = (batch, cfg.in_channels, *size)
            if x is None or tuple(x.shape) != expected:
                got = None if x is None else tuple(x.shape)
                raise ValueError(f"{name} must have shape {expected} for inputs={cfg.inputs!r}, got {got}")
            if not bool(torch.isfinite(x.sum())):  # one reduction: NaN/inf anywhere make the sum non-finite
                raise ValueError(f"{name} contains NaN or inf")
            if self.channels_last:
                x = x.contiguous(memory_format=torch.channels_last)
            encoder = self.front_encoder if name == "front" else self.bev_encoder
            features.append(encoder(x))
        fused = self.fusion_conv(torch.cat(features, dim=1))  # (B, fusion_channels, 3, 7)
        h = self.fusion_fc(fused.mean(dim=(2, 3)))  # (B, latent)
        wp = rp1.new_zeros(batch, 2)  # the vehicle is at the ego origin
        route = torch.cat([rp1, rp2, wheels], dim=1)  # (B, 6)
        waypoints = []
        for _ in range(cfg.num_waypoints):
            h = self.gru(torch.cat([wp, route], dim=1), h)
            wp = wp + self.waypoint_head(h)  # Eq. 7
            waypoints.append(wp)
        heads = torch.stack([head(h) for head in self.control_heads], dim=1)  # (B, num_commands, 2)
        chosen = heads[torch.arange(batch, device=heads.device), command.long()]  # (B, 2)
        return DeepIPCv2Output(torch.stack(waypoints, dim=1), 2.0 * chosen[:, 0] - 1.0, chosen[:, 1])


def _check_vector(x: torch.Tensor, name: str, width: int, batch: int | None = None) -> torch.Tensor:
    if not isinstance(x, torch.Tensor) or x.ndim != 2 or x.shape[1] != width or (
            batch is not None and x.shape[0] != batch):
        shape = tuple(x.shape) if isinstance(x, torch.Tensor) else type(x).__name__
        raise ValueError(f"{name} must have shape ({'B' if batch is None else batch}, {width}), got {shape}")
    if x.shape[0] == 0:
        raise ValueError(f"{name} is empty: batch size must be at least 1")
    if not bool(torch.isfinite(x).all()):
        raise ValueError(f"{name} contains NaN or inf: {x.tolist()}")
    return x


def fold_batchnorm(conv: nn.Conv2d, bn: nn.BatchNorm2d) -> nn.Conv2d:
    """A conv equal to ``bn(conv(x))`` in eval mode.

    W' = W s and b' = (b - mu) s + beta per output channel, with s = gamma / sqrt(var + eps).

    Parameters
    ----------
    conv : nn.Conv2d with C_out output channels
    bn : nn.BatchNorm2d over C_out channels (its running statistics are used)
    """
    if bn.running_mean is None or bn.running_var is None:
        raise ValueError("fold_batchnorm needs BatchNorm running statistics, got track_running_stats=False")
    fused = copy.deepcopy(conv)
    with torch.no_grad():
        gamma = bn.weight if bn.affine else torch.ones_like(bn.running_var)
        scale = gamma / torch.sqrt(bn.running_var + bn.eps)
        shift = bn.bias if bn.affine else torch.zeros_like(bn.running_mean)
        bias = conv.bias if conv.bias is not None else torch.zeros_like(bn.running_mean)
        fused.weight.copy_(conv.weight * scale.view(-1, 1, 1, 1))
        if fused.bias is None:
            fused.bias = nn.Parameter(torch.empty_like(bias))
        fused.bias.copy_((bias - bn.running_mean) * scale + shift)
    return fused


def fuse_for_inference(model: DeepIPCv2) -> DeepIPCv2:
    """A deployment copy of ``model``: eval mode, BatchNorm folded into the convs, channels-last memory.

    Outputs equal ``model.eval()``'s to float rounding (about 1e-6). Run it under ``torch.inference_mode()``.
    The copy refuses ``.train()``; ``model`` itself is left untouched.
    """
    fused = copy.deepcopy(model).eval()
    for encoder in (fused.front_encoder, fused.bev_encoder):
        if encoder is None:
            continue
        for block in encoder:
            for i in range(len(block) - 1):
                if isinstance(block[i], nn.Conv2d) and isinstance(block[i + 1], nn.BatchNorm2d):
                    block[i] = fold_batchnorm(block[i], block[i + 1])
                    block[i + 1] = nn.Identity()
    fused.inference_only, fused.channels_last = True, True
    for p in fused.parameters():
        p.requires_grad_(False)
    return fused.to(memory_format=torch.channels_last)


# ------------------------------------------------------------------ looking inside (notebook 06, tests)
def conv_taps(kernel_size: int, dilation: int) -> np.ndarray:
    """Offsets [pixels] of a dilated kernel's taps from its centre along one axis: d * (-(k//2) .. k//2).

    5x5 at dilation 2 gives (-4, -2, 0, 2, 4): five taps, all on rows of the centre's parity.
    """
    if kernel_size < 1 or dilation < 1:
        raise ValueError(f"kernel_size and dilation must be >= 1, got {kernel_size}, {dilation}")
    return dilation * (np.arange(kernel_size) - kernel_size // 2)


def receptive_fields(config: DeepIPCv2Config, view: str) -> list[tuple[int, int]]:
    """Receptive field (rows, cols) [input pixels] of one output cell after each encoder block.

    The usual recurrence: a conv adds d (k - 1) times the current stride, a p-window pooling adds
    (p - 1) times it and multiplies the stride by p. Paper front view: (18, 20), (36, 64), (56, 144),
    (96, 304) -- after block 4 one cell sees every row and 107 deg of azimuth.
    """
    pools = config.front_pools if view == "front" else config.bev_pools
    field, stride, out = np.ones(2, dtype=np.int64), np.ones(2, dtype=np.int64), []
    for k, d, n, pool in zip(config.kernel_sizes, config.dilations, config.convs_per_block, pools):
        field += n * d * (k - 1) * stride
        field += (np.asarray(pool) - 1) * stride
        stride *= np.asarray(pool)
        out.append((int(field[0]), int(field[1])))
    return out


def shape_trace(model: DeepIPCv2, *inputs: Any) -> list[tuple[str, tuple[int, ...]]]:
    """Run ``model(*inputs)`` once (no gradient) and list (stage, output shape) in call order.

    Stages: each encoder block, the concatenation, fusion conv, fused latent, each GRU step and waypoint
    head call, and the command heads.
    """
    trace: list[tuple[str, tuple[int, ...]]] = []
    named = [(f"{v} block {i + 1}", blk) for v in ("front", "bev")
             for i, blk in enumerate(getattr(model, f"{v}_encoder") or [])]
    named += [("fusion conv (1x1)", model.fusion_conv), ("global avg pool + linear = h0", model.fusion_fc),
              ("GRU step", model.gru), ("waypoint head (dx, dy)", model.waypoint_head)]
    named += [(f"control head {k}", head) for k, head in enumerate(model.control_heads)]
    hooks = [model.fusion_conv.register_forward_pre_hook(
        lambda _m, args: trace.append(("concat", tuple(args[0].shape))))]
    for name, module in named:
        hooks.append(module.register_forward_hook(
            lambda _m, _i, out, name=name: trace.append((name, tuple(out.shape)))))
    try:
        with torch.no_grad():
            model(*inputs)
    finally:
        for h in hooks:
            h.remove()
    return trace
