"""PolarNet in plain PyTorch (Zhang et al., CVPR 2020; the segmenter of the DeepIPCv2 paper, Sec. III-A).

The network, as the released SemanticKITTI model builds it:

1. **Point encoder** (``PPmodel``): BatchNorm1d(9), then Linear + BatchNorm + ReLU to 64, 128, 256, then
   Linear to 512, on each point's 9 features ([polar_voxelize][ipclab.polarnet.voxel.polar_voxelize]).
   At most 256 points per (rho, phi) cell take part, picked at random.
2. **Per-cell max pool**: the 512 features of a cell's points are max-pooled (the released code uses
   ``torch_scatter.scatter_max``; here ``Tensor.scatter_reduce(..., reduce="amax")`` does the same job),
   compressed by Linear 512 -> 32 + ReLU (``fea_compression``) and written into a 32 x 480 x 360 BEV image
   (zero where no point falls).
3. **BEV U-Net** (``BEV_model.network``): input BatchNorm; double conv (3x3, BatchNorm, LeakyReLU, twice)
   to 64; four down blocks (max pool 2, double conv) to 128, 256, 512, 512; four up blocks (bilinear x2 with
   aligned corners, concatenation with the skip, double conv) to 256, 128, 64, 64, each followed by
   DropBlock(7, 0.5) in training; circular padding along phi, zero padding along rho.
4. **Head** (``outc``): a 1x1 conv to 19 x 32 channels, channel c = h * 19 + k holding class k's logit for
   height cell h. [fold_heights][ipclab.polarnet.network.fold_heights] turns it into voxel logits
   (B, 19, rho, phi, z); a point takes the argmax of its voxel, and class k is learning class k + 1
   ([Conventions: classes][conventions-classes]).

Module and attribute names follow the released code (``PPmodel``, ``BEV_model``, ``fea_compression``, ``inc``,
``down1`` ..), so ``state_dict`` keys equal those of ``SemKITTI_PolarSeg.pt`` and the file loads strictly
([ipclab.polarnet.keymap][]).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from ipclab.polarnet.presets import PolarNetConfig
from ipclab.polarnet.voxel import NUM_FEATURES, PolarVoxels


class PolarBatch(NamedTuple):
    """Scans on the polar grid, concatenated ([collate][ipclab.polarnet.network.collate])."""

    features: torch.Tensor  # (N, 9) float32 point features
    index: torch.Tensor  # (N, 3) int64 (rho, phi, z) cell of each point
    batch: torch.Tensor  # (N,) int64 scan of each point, 0 .. size - 1
    size: int  # number of scans B

    def to(self, device: torch.device | str) -> PolarBatch:
        return PolarBatch(self.features.to(device), self.index.to(device), self.batch.to(device), self.size)


def collate(scans: list[PolarVoxels]) -> PolarBatch:
    """Concatenate voxelised scans into one [PolarBatch][ipclab.polarnet.network.PolarBatch]."""
    if not scans:
        raise ValueError("collate needs at least one scan, got none")
    features = torch.from_numpy(np.concatenate([s.features for s in scans]))
    index = torch.from_numpy(np.concatenate([s.index for s in scans]))
    batch = torch.cat([torch.full((len(s.index),), i, dtype=torch.int64) for i, s in enumerate(scans)])
    return PolarBatch(features, index, batch, len(scans))


def fold_heights(head: torch.Tensor, num_classes: int) -> torch.Tensor:
    """Head output (B, Z * K, R, P), channel h * K + k, to voxel logits (B, K, R, P, Z).

    This is the released ``BEV_Unet.forward``'s permute-view-permute: ``out[b, k, r, p, h] =
    head[b, h * K + k, r, p]``.
    """
    b, c, r, p = head.shape
    if c % num_classes:
        raise ValueError(f"head has {c} channels, not a multiple of {num_classes} classes")
    return head.permute(0, 2, 3, 1).reshape(b, r, p, c // num_classes, num_classes).permute(0, 4, 1, 2, 3)


class DropBlock2D(nn.Module):
    """DropBlock (Ghiasi et al., NeurIPS 2018) as the ``dropblock`` 0.3 package the released code uses:
    block centres drawn with probability drop_prob / block_size^2, grown to block_size squares by a max
    pool, features rescaled by (cells / kept cells). Identity in eval mode or at probability 0."""

    def __init__(self, block_size: int, drop_prob: float) -> None:
        super().__init__()
        self.block_size, self.drop_prob = block_size, drop_prob

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if not self.training or self.drop_prob == 0.0:
            return x
        gamma = self.drop_prob / self.block_size**2
        mask = (torch.rand(x.shape[0], *x.shape[2:], device=x.device) < gamma).to(x.dtype)
        block = F.max_pool2d(mask[:, None], self.block_size, stride=1, padding=self.block_size // 2)
        if self.block_size % 2 == 0:
            block = block[:, :, :-1, :-1]
        keep = 1 - block[:, 0]
        return x * keep[:, None] * (keep.numel() / keep.sum().clamp_min(1.0))


class DoubleConv(nn.Module):
    """(3x3 conv, BatchNorm, LeakyReLU) twice; padding 1 along rho (zeros) and phi (circular or zeros)."""

    def __init__(self, in_ch: int, out_ch: int, circular: bool) -> None:
        super().__init__()
        self.circular = circular
        self.conv1 = nn.Sequential(nn.Conv2d(in_ch, out_ch, 3, padding=(1, 0)), nn.BatchNorm2d(out_ch),
                                   nn.LeakyReLU(inplace=True))
        self.conv2 = nn.Sequential(nn.Conv2d(out_ch, out_ch, 3, padding=(1, 0)), nn.BatchNorm2d(out_ch),
                                   nn.LeakyReLU(inplace=True))

    def _pad(self, x: torch.Tensor) -> torch.Tensor:
        return F.pad(x, (1, 1, 0, 0), mode="circular" if self.circular else "constant")

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.conv2(self._pad(self.conv1(self._pad(x))))


class InConv(nn.Module):
    def __init__(self, in_ch: int, out_ch: int, circular: bool) -> None:
        super().__init__()
        self.conv = nn.Sequential(nn.BatchNorm2d(in_ch), DoubleConv(in_ch, out_ch, circular))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.conv(x)


class Down(nn.Module):
    def __init__(self, in_ch: int, out_ch: int, circular: bool) -> None:
        super().__init__()
        self.mpconv = nn.Sequential(nn.MaxPool2d(2), DoubleConv(in_ch, out_ch, circular))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.mpconv(x)


class Up(nn.Module):
    """Bilinear x2 (aligned corners), zero-pad to the skip's size, concatenate [skip, up], double conv,
    DropBlock."""

    def __init__(self, in_ch: int, out_ch: int, circular: bool, block: int, prob: float) -> None:
        super().__init__()
        self.up = nn.Upsample(scale_factor=2, mode="bilinear", align_corners=True)
        self.conv = DoubleConv(in_ch, out_ch, circular)
        self.dropblock = DropBlock2D(block, prob)

    def forward(self, x: torch.Tensor, skip: torch.Tensor) -> torch.Tensor:
        x = self.up(x)
        dy, dx = skip.shape[2] - x.shape[2], skip.shape[3] - x.shape[3]
        x = F.pad(x, (dx // 2, dx - dx // 2, dy // 2, dy - dy // 2))
        return self.dropblock(self.conv(torch.cat([skip, x], dim=1)))


class OutConv(nn.Module):
    def __init__(self, in_ch: int, out_ch: int) -> None:
        super().__init__()
        self.conv = nn.Conv2d(in_ch, out_ch, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.conv(x)


class UNet(nn.Module):
    """The BEV U-Net; ``forward`` gives the head output (B, Z * K, R, P), ``features`` the map before it."""

    def __init__(self, config: PolarNetConfig) -> None:
        super().__init__()
        c1, c2, c3, c4, c5 = config.unet_channels
        circ, block, prob = config.circular_padding, config.dropblock_size, config.dropblock_prob
        self.inc = InConv(config.compressed, c1, circ)
        self.down1, self.down2 = Down(c1, c2, circ), Down(c2, c3, circ)
        self.down3, self.down4 = Down(c3, c4, circ), Down(c4, c5, circ)
        self.up1 = Up(c5 + c4, c3, circ, block, prob)
        self.up2 = Up(c3 + c3, c2, circ, block, prob)
        self.up3 = Up(c2 + c2, c1, circ, block, prob)
        self.up4 = Up(c1 + c1, c1, circ, block, prob)
        self.dropout = nn.Dropout(p=0.0)  # the released model's (DropBlock replaces it)
        self.outc = OutConv(c1, config.num_classes * config.num_heights)

    def features(self, x: torch.Tensor) -> torch.Tensor:
        x1 = self.inc(x)
        x2 = self.down1(x1)
        x3 = self.down2(x2)
        x4 = self.down3(x3)
        x = self.up1(self.down4(x4), x4)
        return self.dropout(self.up4(self.up3(self.up2(x, x3), x2), x1))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.outc(self.features(x))


class BEVUNet(nn.Module):
    """Holds the U-Net as ``network`` (the released key prefix ``BEV_model.network.``)."""

    def __init__(self, config: PolarNetConfig) -> None:
        super().__init__()
        self.network = UNet(config)

    def forward(self, x: torch.Tensor, num_classes: int) -> torch.Tensor:
        return fold_heights(self.network(x), num_classes)


class PolarNet(nn.Module):
    """PolarNet: point MLP, per-cell max pool, BEV U-Net, height-folded head.

    Parameters
    ----------
    config : PolarNetConfig, optional
        Defaults to the released model ([PolarNetConfig.paper][ipclab.polarnet.presets.PolarNetConfig.paper]).
    """

    def __init__(self, config: PolarNetConfig | None = None) -> None:
        super().__init__()
        self.config = config = config or PolarNetConfig.paper()
        layers: list[nn.Module] = [nn.BatchNorm1d(NUM_FEATURES)]
        width = NUM_FEATURES
        for out in config.point_channels:
            layers += [nn.Linear(width, out), nn.BatchNorm1d(out), nn.ReLU()]
            width = out
        layers.append(nn.Linear(width, config.point_features))
        self.PPmodel = nn.Sequential(*layers)  # registration order = the released file's key order
        self.BEV_model = BEVUNet(config)
        self.fea_compression = nn.Sequential(nn.Linear(config.point_features, config.compressed), nn.ReLU())

    def bev_input(self, scans: PolarBatch, generator: torch.Generator | None = None) -> torch.Tensor:
        """Points to the compressed BEV image (B, compressed, R, P): MLP, per-cell max pool, Linear + ReLU.

        When a (rho, phi) cell holds more than ``max_points_per_cell`` points, a random subset of that many
        is kept (drawn with ``generator``, or torch's global generator); otherwise all are, and the result
        does not depend on the generator.
        """
        _check_batch(scans, self.config)
        r_cells, p_cells, _ = self.config.grid.size
        cell = (scans.batch * r_cells + scans.index[:, 0]) * p_cells + scans.index[:, 1]
        keep = _cap_per_cell(cell, self.config.max_points_per_cell, generator)
        features, cell = (scans.features, cell) if keep is None else (scans.features[keep], cell[keep])
        cells, inverse = torch.unique(cell, return_inverse=True)
        encoded = self.PPmodel(features)
        pooled = encoded.new_zeros(len(cells), encoded.shape[1]).scatter_reduce(
            0, inverse[:, None].expand_as(encoded), encoded, reduce="amax", include_self=False)
        compressed = self.fea_compression(pooled)
        image = compressed.new_zeros(scans.size * r_cells * p_cells, compressed.shape[1])
        image = image.index_copy(0, cells, compressed)
        return image.view(scans.size, r_cells, p_cells, -1).permute(0, 3, 1, 2)

    def forward(self, scans: PolarBatch, generator: torch.Generator | None = None) -> torch.Tensor:
        """Voxel logits (B, num_classes, R, P, Z), as the released model returns them."""
        return self.BEV_model(self.bev_input(scans, generator), self.config.num_classes)

    def point_logits(self, scans: PolarBatch, cells: torch.Tensor | None = None,
                     batch: torch.Tensor | None = None,
                     generator: torch.Generator | None = None) -> torch.Tensor:
        """Logits (M, num_classes) of chosen voxels only, equal to ``forward(scans)[b, :, r, p, z]``.

        The 1x1 head is applied at the chosen BEV cells instead of everywhere, which saves most of its
        work when only the scans' own points are asked for.

        Parameters
        ----------
        scans : PolarBatch
        cells : Tensor, shape (M, 3), int64, optional
            (rho, phi, z) voxels; defaults to the cell of every point of ``scans``.
        batch : Tensor, shape (M,), int64, optional
            Scan of each voxel (required with ``cells``).
        """
        if cells is None:
            cells, batch = scans.index, scans.batch
        elif batch is None or batch.shape != cells.shape[:1]:
            raise ValueError("point_logits with cells (M, 3) needs batch (M,), the scan of each cell")
        unet = self.BEV_model.network
        bev = unet.features(self.bev_input(scans, generator))  # (B, C, R, P)
        picked = bev.permute(0, 2, 3, 1)[batch, cells[:, 0], cells[:, 1]]  # (M, C)
        head = unet.outc.conv
        out = F.linear(picked, head.weight.flatten(1), head.bias)  # (M, Z * K), channel h * K + k
        k = self.config.num_classes
        return out.view(len(cells), -1, k)[torch.arange(len(cells), device=out.device), cells[:, 2]]



def _check_batch(scans: PolarBatch, config: PolarNetConfig) -> None:
    f, idx = scans.features, scans.index
    shapes_fit = idx.shape == (len(f), 3) and scans.batch.shape == (len(f),)
    if f.ndim != 2 or f.shape[1] != NUM_FEATURES or not shapes_fit:
        raise ValueError(f"scans must hold features (N, {NUM_FEATURES}), index (N, 3) and batch (N,), got "
                         f"{tuple(f.shape)}, {tuple(idx.shape)} and {tuple(scans.batch.shape)}")
    if len(f) == 0:
        raise ValueError("the batch holds no points")
    size = torch.tensor(config.grid.size, device=idx.device)
    if bool((idx < 0).any()) or bool((idx >= size).any()):
        raise ValueError(f"cell indices must lie inside the grid {config.grid.size}, got "
                         f"{idx.min(0).values.tolist()} .. {idx.max(0).values.tolist()}")


def _cap_per_cell(cell: torch.Tensor, cap: int, generator: torch.Generator | None) -> torch.Tensor | None:
    """Indices of the points kept when each cell may hold at most ``cap`` (a random subset of a full cell),
    or None when no cell is over the cap."""
    counts = torch.bincount(torch.unique(cell, return_inverse=True)[1])
    if int(counts.max()) <= cap:
        return None
    perm = torch.randperm(len(cell), generator=generator, device="cpu").to(cell.device)
    order = torch.sort(cell[perm], stable=True).indices  # grouped by cell, random order inside a group
    grouped = cell[perm][order]
    _, group_counts = torch.unique_consecutive(grouped, return_counts=True)
    starts = torch.repeat_interleave(torch.cumsum(group_counts, 0) - group_counts, group_counts)
    rank = torch.arange(len(cell), device=cell.device) - starts
    return torch.sort(perm[order[rank < cap]]).values
