"""The fusion transformer of TransFuser (Prakash, Chitta and Geiger, "Multi-Modal Fusion Transformer for
End-to-End Autonomous Driving", CVPR 2021, Sec. 3.2), as the DeepIPCv2 authors' code builds it.

One [FusionGPT][ipclab.baselines.gpt.FusionGPT] module sits after each ResNet stage of both branches. Each
branch's feature map (B, C, h, w) is average-pooled to a grid of anchors (4 x 8 in the authors' code), which
gives 32 image tokens and 32 LiDAR tokens of C numbers each, image first, row-major. To every token it adds a
learnable positional embedding (64 x C, zero at the start) and a velocity embedding (a linear map of the two
wheel angular speeds to C), then applies dropout, ``n_layer`` pre-LayerNorm transformer blocks and a final
LayerNorm. The 64 output tokens are reshaped back to the two (B, C, 4, 8) grids, which the model upsamples and
adds to its feature maps ([ipclab.baselines.transfuser][]).

A block is x + Attn(LN(x)) then x + MLP(LN(x)); the attention has ``n_head`` heads with separate query, key,
value and output projections and no mask; the MLP is C -> 4C -> C with a ReLU (not GPT's GELU), as in the
authors' code. All dropouts are 0.1. Linear weights start N(0, 0.02) with zero biases, LayerNorms at 1 and 0.

Parameters of one module: 8 blocks of 12 C^2 + 13 C, plus 64 C (positions), 3 C (velocity) and 2 C (final
LayerNorm): 96 C^2 + 173 C for 8 blocks, that is 404,288 / 1,595,008 / 6,335,744 / 25,254,400 for
C = 64 / 128 / 256 / 512.
"""

from __future__ import annotations

import math

import torch
from torch import nn
from torch.nn import functional as F

INIT_STD = 0.02  # std of the normal init of every Linear weight (GPT-2's, kept by TransFuser)
MLP_RATIO = 4  # hidden width of the block MLP, C -> 4C -> C


class SelfAttention(nn.Module):
    """Multi-head self-attention without mask (every token sees every token of both modalities).

    Set ``keep = True`` to store the last attention weights in ``last`` (B, n_head, T, T), detached.
    """

    def __init__(self, n_embd: int, n_head: int, dropout: float) -> None:
        super().__init__()
        if n_embd % n_head:
            raise ValueError(f"embedding width {n_embd} must be divisible by n_head={n_head}")
        self.key = nn.Linear(n_embd, n_embd)
        self.query = nn.Linear(n_embd, n_embd)
        self.value = nn.Linear(n_embd, n_embd)
        self.attn_drop = nn.Dropout(dropout)
        self.resid_drop = nn.Dropout(dropout)
        self.proj = nn.Linear(n_embd, n_embd)
        self.n_head = n_head
        self.keep = False
        self.last: torch.Tensor | None = None

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, t, c = x.shape
        h = self.n_head

        def heads(layer: nn.Linear) -> torch.Tensor:  # (B, T, C) -> (B, heads, T, C / heads)
            return layer(x).view(b, t, h, c // h).transpose(1, 2)

        q, k, v = heads(self.query), heads(self.key), heads(self.value)
        att = F.softmax(q @ k.transpose(-2, -1) / math.sqrt(c // h), dim=-1)  # (B, heads, T, T)
        if self.keep:
            self.last = att.detach()
        y = self.attn_drop(att) @ v  # (B, heads, T, C / heads)
        y = y.transpose(1, 2).contiguous().view(b, t, c)
        return self.resid_drop(self.proj(y))


class Block(nn.Module):
    """Pre-LayerNorm transformer block: x + attn(ln1(x)), then x + mlp(ln2(x)); MLP C -> 4C -> C with ReLU."""

    def __init__(self, n_embd: int, n_head: int, dropout: float) -> None:
        super().__init__()
        self.ln1 = nn.LayerNorm(n_embd)
        self.ln2 = nn.LayerNorm(n_embd)
        self.attn = SelfAttention(n_embd, n_head, dropout)
        self.mlp = nn.Sequential(
            nn.Linear(n_embd, MLP_RATIO * n_embd), nn.ReLU(inplace=True),
            nn.Linear(MLP_RATIO * n_embd, n_embd), nn.Dropout(dropout),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = x + self.attn(self.ln1(x))
        return x + self.mlp(self.ln2(x))


class FusionGPT(nn.Module):
    """One fusion transformer between an image and a LiDAR feature map (see the module docstring).

    Parameters
    ----------
    n_embd : int
        Token width C = channels of the feature maps it fuses (64, 128, 256, 512 in the paper preset).
    n_head : int
        Attention heads (4).
    n_layer : int
        Transformer blocks (8).
    anchors : (int, int)
        (vertical, horizontal) token grid per modality (4, 8).
    velocity_size : int
        Inputs of the velocity embedding (2: the wheel angular speeds); 0 leaves the embedding out, so the
        tokens do not depend on the speed (TransFuser without a speed input,
        [TransFuserConfig][ipclab.baselines.config.TransFuserConfig]'s ``speed_input``).
    dropout : float
        Embedding, attention, residual and MLP dropout (0.1).
    """

    def __init__(self, n_embd: int, n_head: int = 4, n_layer: int = 8, anchors: tuple[int, int] = (4, 8),
                 velocity_size: int = 2, dropout: float = 0.1) -> None:
        super().__init__()
        self.n_embd, self.anchors = n_embd, tuple(anchors)
        tokens = 2 * self.anchors[0] * self.anchors[1]  # image then LiDAR
        self.pos_emb = nn.Parameter(torch.zeros(1, tokens, n_embd))
        if not isinstance(velocity_size, int) or velocity_size < 0:
            raise ValueError(f"velocity_size must be an integer >= 0, got {velocity_size!r}")
        self.vel_emb = nn.Linear(velocity_size, n_embd) if velocity_size else None
        self.drop = nn.Dropout(dropout)
        self.blocks = nn.Sequential(*(Block(n_embd, n_head, dropout) for _ in range(n_layer)))
        self.ln_f = nn.LayerNorm(n_embd)
        self.apply(self._init_weights)

    @staticmethod
    def _init_weights(module: nn.Module) -> None:
        if isinstance(module, nn.Linear):
            nn.init.normal_(module.weight, mean=0.0, std=INIT_STD)
            nn.init.zeros_(module.bias)
        elif isinstance(module, nn.LayerNorm):
            nn.init.ones_(module.weight)
            nn.init.zeros_(module.bias)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor,
                velocity: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Fuse two anchor grids.

        Parameters
        ----------
        image, lidar : Tensor, shape (B, C, 4, 8)
            The average-pooled feature maps of the two branches.
        velocity : Tensor, shape (B, 2)
            Wheel angular speeds [rad/s].

        Returns
        -------
        image, lidar : Tensor, shape (B, C, 4, 8)
            The fused tokens, back on their grids.
        """
        b, c, h, w = image.shape
        if (h, w) != self.anchors or lidar.shape != image.shape or c != self.n_embd:
            raise ValueError(f"image and lidar anchors must both have shape (B, {self.n_embd}, "
                             f"{self.anchors[0]}, {self.anchors[1]}), got {tuple(image.shape)} and "
                             f"{tuple(lidar.shape)}")
        tokens = torch.cat([image.flatten(2), lidar.flatten(2)], dim=2).transpose(1, 2)  # (B, 2hw, C)
        x = self.pos_emb + tokens
        if self.vel_emb is not None:
            x = x + self.vel_emb(velocity).unsqueeze(1)
        x = self.drop(x)
        x = self.ln_f(self.blocks(x))  # (B, 2hw, C)
        grids = x.transpose(1, 2).reshape(b, c, 2, h, w)
        return grids[:, :, 0], grids[:, :, 1]

    @property
    def attention(self) -> list[torch.Tensor | None]:
        """Last attention weights of each block, (B, n_head, 64, 64) each (None until a forward pass with
        ``keep`` set on the blocks; see
        [TransFuser.keep_attention][ipclab.baselines.transfuser.TransFuser.keep_attention])."""
        return [block.attn.last for block in self.blocks]
