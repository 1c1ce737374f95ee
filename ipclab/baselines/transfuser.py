"""TransFuser (Prakash, Chitta and Geiger, "Multi-Modal Fusion Transformer for End-to-End Autonomous Driving",
CVPR 2021), the camera-LiDAR baseline of the DeepIPCv2 paper, built as the DeepIPCv2 authors' code builds it
(66,233,922 trainable parameters, the paper's Table 2: 66.23M).

Two ResNet trunks run side by side, stage by stage: a ResNet-34 on the front camera image (B, 3, 128, 256),
BGR 0-255 normalised inside the encoder ([normalize_image][ipclab.baselines.parts.normalize_image]), and a
ResNet-18 with a 2-channel stem on the LiDAR histogram (B, 2, 128, 256)
([histogram_bev][ipclab.perception.projection.histogram_bev] with
[HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors]). After each of layer1..4 a
fusion transformer ([FusionGPT][ipclab.baselines.gpt.FusionGPT]) pools both maps to 4 x 8 anchors, attends
over the 64 tokens with the velocity embedded (unless ``speed_input`` is off:
[TransFuserConfig][ipclab.baselines.config.TransFuserConfig]), and the result is upsampled bilinearly (x8,
x4, x2, x1) and added back to each branch:

| after | maps (both branches) | C | transformer parameters |
|---|---|---|---|
| layer1 | 32 x 64 | 64 | 404,288 |
| layer2 | 16 x 32 | 128 | 1,595,008 |
| layer3 | 8 x 16 | 256 | 6,335,744 |
| layer4 | 4 x 8 | 512 | 25,254,400 |

Both branches are then average-pooled to 512 and summed; the join MLP 512 -> 256 -> 128 -> 64 (ReLUs,
172,480 parameters) gives the initial state of the waypoint GRU
([WaypointDecoder][ipclab.baselines.parts.WaypointDecoder]), which predicts 4 waypoints 1-4 s ahead in the
ego frame. There are no control heads: steering and throttle come from the PIDs of
[ipclab.baselines.controller][]. Trunks: camera 21,284,672, LiDAR 11,173,376.

Where the authors' version differs from the 2021 original (which has 66,293,634 parameters): 4 x 8 instead of
8 x 8 anchors, two wheel speeds instead of one speed into the velocity embedding, and rp1, rp2 instead of
one target point into the GRU (6 inputs instead of 4). The camera trunk is ImageNet-pretrained in the
authors' code; ipclab downloads nothing and starts it from random weights (the names are torchvision's, see
[ipclab.baselines.resnet][]), which leaves the counts unchanged but makes the camera branch learn from the
driving data alone.
"""

from __future__ import annotations

import torch
from torch import nn
from torch.nn import functional as F

from ipclab.baselines.config import TransFuserConfig
from ipclab.baselines.gpt import FusionGPT
from ipclab.baselines.parts import TwoTrunkNet, check_inputs, normalize_image


class TransFuser(TwoTrunkNet):
    """TransFuser with the authors' inputs (see the module docstring).

    Parameters
    ----------
    config : TransFuserConfig, optional
        Defaults to [TransFuserConfig.paper][ipclab.baselines.config.TransFuserConfig.paper].
    seed : int, optional
        Seeds the weight initialisation without touching the global RNG; ``None`` uses the global RNG.
    """

    config_class = TransFuserConfig

    def _build(self, config: TransFuserConfig) -> None:
        # The authors replace the LiDAR ResNet's conv1 by a new 2-input conv: PyTorch's default init.
        self.lidar_encoder.conv1.reset_parameters()
        self.transformers = nn.ModuleList(
            FusionGPT(c, config.n_head, config.n_layer, config.anchors,
                      config.velocity_size if config.speed_input else 0, config.dropout)
            for c in config.stage_widths
        )
        self.anchor_pool = nn.AdaptiveAvgPool2d(config.anchors)

    def _fuse(self, stage: int, image: torch.Tensor, lidar: torch.Tensor,
              velocity: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Pool both maps to the anchors, fuse, upsample back and add (the residual of each branch)."""
        image_tokens, lidar_tokens = self.transformers[stage](
            self.anchor_pool(image), self.anchor_pool(lidar), velocity)
        return image + _upsample(image_tokens, image), lidar + _upsample(lidar_tokens, lidar)

    def features(self, image: torch.Tensor, lidar: torch.Tensor, velocity: torch.Tensor) -> torch.Tensor:
        """The fused 512-vector (sum of both branches' pooled features), inputs as
        [forward][ipclab.baselines.transfuser.TransFuser.forward], unchecked."""
        x = self.image_encoder.stem(normalize_image(image, self.config.normalize))
        y = self.lidar_encoder.stem(lidar)
        for stage, (image_stage, lidar_stage) in enumerate(zip(self.image_encoder.stages,
                                                               self.lidar_encoder.stages)):
            x, y = self._fuse(stage, image_stage(x), lidar_stage(y), velocity)
        return self.image_encoder.pool(x) + self.lidar_encoder.pool(y)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor, velocity: torch.Tensor, rp1: torch.Tensor,
                rp2: torch.Tensor) -> torch.Tensor:
        """Predict the waypoints.

        Parameters
        ----------
        image : Tensor, shape (B, 3, 128, 256)
            Front camera frame resized to 256 x 128 (W x H), BGR, values 0-255 as float.
        lidar : Tensor, shape (B, 2, 128, 256)
            The authors' 2-bin LiDAR histogram, values in [0, 1].
        velocity : Tensor, shape (B, 2)
            |w_l|, |w_r|: the rear wheels' angular speeds [rad/s], unnormalised.
        rp1, rp2 : Tensor, shape (B, 2)
            The next two route points in the ego frame (x right, y forward) [m].

        Returns
        -------
        Tensor, shape (B, 4, 2)
            Waypoints 1, 2, 3, 4 s ahead in the ego frame [m].
        """
        check_inputs(self.config, image, lidar, {"velocity": velocity, "rp1": rp1, "rp2": rp2})
        return self.waypoints(self.join(self.features(image, lidar, velocity)), rp1, rp2)

    def keep_attention(self, keep: bool = True) -> None:
        """Make every attention layer store its last weights (or stop); read them with
        [attention_maps][ipclab.baselines.transfuser.TransFuser.attention_maps]."""
        for transformer in self.transformers:
            for block in transformer.blocks:
                block.attn.keep = keep
                block.attn.last = None

    def attention_maps(self) -> list[list[torch.Tensor | None]]:
        """Last attention weights, per fusion module and block, (B, n_head, 64, 64) each: tokens 0-31 are
        the camera's 4 x 8 anchors, 32-63 the LiDAR's, row-major."""
        return [transformer.attention for transformer in self.transformers]


def _upsample(tokens: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
    """Bilinear upsampling of an anchor grid to the size of a feature map (x8, x4, x2 or none)."""
    if tokens.shape[-2:] == like.shape[-2:]:
        return tokens
    return F.interpolate(tokens, size=like.shape[-2:], mode="bilinear", align_corners=False)
