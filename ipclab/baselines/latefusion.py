"""Late fusion, the simpler camera-LiDAR baseline of TransFuser's paper (Prakash, Chitta and Geiger,
CVPR 2021, Sec. 4) and of the DeepIPCv2 paper, as the DeepIPCv2 authors' code has it (32,644,482 trainable
parameters, the paper's Table 2: 32.64M).

No transformers and no velocity input: the full ResNet-34 on the camera image (normalised as in
[TransFuser][ipclab.baselines.transfuser.TransFuser]) and the ResNet-18 on the 2-bin LiDAR histogram each pool
to 512, the two vectors are summed element-wise, and the join MLP 512 -> 256 -> 128 -> 64 gives the initial
state of the same waypoint GRU ([WaypointDecoder][ipclab.baselines.parts.WaypointDecoder]): 4 waypoints in
the ego frame.

The authors' late-fusion module is missing from their code; the only copy is a commented-out class in their
TransFuser file. ipclab follows it and names where it differs from the original late fusion (whose count,
32,644,098, differs only by the GRU's 6 inputs):

- its join has no ReLUs between the linear layers (the original has them): ``join_relu=False`` by default,
  ``True`` restores them;
- its ResNet-18 is re-initialised Kaiming-normal (``lidar_kaiming``). ipclab reads this as torchvision's own
  init (fan-out, ReLU), which the trunk already has except the replaced 2-channel ``conv1``, so the flag
  decides whether that stem keeps it (True) or gets PyTorch's default conv init like TransFuser's (False).
"""

from __future__ import annotations

import torch

from ipclab.baselines.config import LateFusionConfig
from ipclab.baselines.parts import TwoTrunkNet, check_inputs, normalize_image


class LateFusion(TwoTrunkNet):
    """Late fusion with the authors' inputs (see the module docstring).

    Parameters
    ----------
    config : LateFusionConfig, optional
        Defaults to [LateFusionConfig.paper][ipclab.baselines.config.LateFusionConfig.paper].
    seed : int, optional
        Seeds the weight initialisation without touching the global RNG; ``None`` uses the global RNG.
    """

    config_class = LateFusionConfig

    def _build(self, config: LateFusionConfig) -> None:
        if not config.lidar_kaiming:
            self.lidar_encoder.conv1.reset_parameters()

    def features(self, image: torch.Tensor, lidar: torch.Tensor) -> torch.Tensor:
        """The fused 512-vector: the sum of both trunks' pooled features (unchecked inputs)."""
        return self.image_encoder(normalize_image(image, self.config.normalize)) + self.lidar_encoder(lidar)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor, velocity: torch.Tensor | None,
                rp1: torch.Tensor, rp2: torch.Tensor) -> torch.Tensor:
        """Predict the waypoints; arguments as
        [TransFuser.forward][ipclab.baselines.transfuser.TransFuser.forward].

        ``velocity`` (B, 2) is accepted for a common signature and not used (late fusion has no velocity
        input); it may be None.

        Returns
        -------
        Tensor, shape (B, 4, 2)
            Waypoints 1, 2, 3, 4 s ahead in the ego frame (x right, y forward) [m].
        """
        vectors = {"rp1": rp1, "rp2": rp2, **({} if velocity is None else {"velocity": velocity})}
        check_inputs(self.config, image, lidar, vectors)
        return self.waypoints(self.join(self.features(image, lidar)), rp1, rp2)
