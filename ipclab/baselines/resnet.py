"""ResNet-18 and ResNet-34 (He, Zhang, Ren and Sun, "Deep Residual Learning for Image Recognition", CVPR 2016)
in plain PyTorch, the image and LiDAR trunks of the camera-LiDAR baselines.

Only the BasicBlock variants are here (two 3x3 convolutions per block): ResNet-18 has (2, 2, 2, 2) blocks in
its four stages, ResNet-34 (3, 4, 6, 3). Module and parameter names are torchvision's (``conv1``, ``bn1``,
``relu``, ``maxpool``, ``layer1`` .. ``layer4`` with ``0.conv1``, ``0.bn1``, ``0.downsample.0`` ..., then
``avgpool`` and ``fc``), and so is the weight initialisation (Kaiming-normal, fan-out, for the convolutions;
BatchNorm 1 and 0). A user who has torchvision can therefore copy ImageNet weights into a trunk, or into
a baseline's ``image_encoder``:

```python
import torchvision
weights = torchvision.models.resnet34(weights="IMAGENET1K_V1").state_dict()
trunk = resnet34(num_classes=None)  # fc is an identity, as in the baselines
trunk.load_state_dict({k: v for k, v in weights.items() if not k.startswith("fc.")})
```

ipclab itself downloads nothing, so its trunks start from random weights (see [ipclab.baselines][]).

Trainable parameters: ResNet-18 11,689,512 and ResNet-34 21,797,672 with the 1000-class ``fc``; without it
(``num_classes=None``) 11,176,512 and 21,284,672, and 11,173,376 for a ResNet-18 with a 2-channel ``conv1``.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

RESNET18_LAYERS = (2, 2, 2, 2)  # BasicBlocks per stage
RESNET34_LAYERS = (3, 4, 6, 3)
STEM_WIDTH = 64  # channels of conv1 and layer1; layer2..4 double it (128, 256, 512)


def conv3x3(in_planes: int, out_planes: int, stride: int = 1) -> nn.Conv2d:
    """3x3 convolution, padding 1, no bias (a BatchNorm follows)."""
    return nn.Conv2d(in_planes, out_planes, kernel_size=3, stride=stride, padding=1, bias=False)


class BasicBlock(nn.Module):
    """Two 3x3 conv-BN layers and an identity (or 1x1 conv-BN ``downsample``) shortcut, ReLU after the sum.

    Parameters
    ----------
    inplanes, planes : int
        Input and output channels.
    stride : int
        Stride of the first conv (2 at the start of layer2..4).
    """

    expansion = 1

    def __init__(self, inplanes: int, planes: int, stride: int = 1) -> None:
        super().__init__()
        self.conv1 = conv3x3(inplanes, planes, stride)
        self.bn1 = nn.BatchNorm2d(planes)
        self.relu = nn.ReLU(inplace=True)
        self.conv2 = conv3x3(planes, planes)
        self.bn2 = nn.BatchNorm2d(planes)
        self.downsample: nn.Module | None = None
        if stride != 1 or inplanes != planes:
            self.downsample = nn.Sequential(
                nn.Conv2d(inplanes, planes, kernel_size=1, stride=stride, bias=False), nn.BatchNorm2d(planes)
            )
        self.stride = stride

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        shortcut = x if self.downsample is None else self.downsample(x)
        return self.relu(out + shortcut)


class ResNet(nn.Module):
    """A BasicBlock ResNet with torchvision's names.

    Shapes: (B, in_channels, H, W) -> stem (conv1 stride 2, maxpool stride 2) (B, w, H/4, W/4) -> layer1
    (same) -> layer2 (B, 2w, H/8, W/8) -> layer3 (B, 4w, H/16, W/16) -> layer4 (B, 8w, H/32, W/32) ->
    avgpool and flatten (B, 8w) -> fc.

    Parameters
    ----------
    layers : sequence of 4 int
        BasicBlocks per stage: (2, 2, 2, 2) is ResNet-18, (3, 4, 6, 3) ResNet-34.
    num_classes : int or None
        Width of the final ``fc`` layer; ``None`` makes ``fc`` an identity, so the network returns the
        pooled (B, 8 width) features (the baselines' trunks).
    in_channels : int
        Input channels of ``conv1`` (3 for an image, 2 for the LiDAR histogram).
    width : int
        Channels of the stem and layer1 (64 in every standard ResNet); the stages have width x (1, 2, 4, 8).
    """

    def __init__(self, layers: Sequence[int] = RESNET18_LAYERS, num_classes: int | None = 1000,
                 in_channels: int = 3, width: int = STEM_WIDTH) -> None:
        super().__init__()
        layers = tuple(layers)
        if len(layers) != 4 or any(not isinstance(n, int) or n < 1 for n in layers):
            raise ValueError(f"layers must be 4 positive block counts, got {layers!r}")
        for name, value in (("in_channels", in_channels), ("width", width)):
            if not isinstance(value, int) or value < 1:
                raise ValueError(f"{name} must be a positive integer, got {value!r}")
        self.inplanes = width
        self.conv1 = nn.Conv2d(in_channels, width, kernel_size=7, stride=2, padding=3, bias=False)
        self.bn1 = nn.BatchNorm2d(width)
        self.relu = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(kernel_size=3, stride=2, padding=1)
        self.layer1 = self._make_layer(width, layers[0], stride=1)
        self.layer2 = self._make_layer(2 * width, layers[1], stride=2)
        self.layer3 = self._make_layer(4 * width, layers[2], stride=2)
        self.layer4 = self._make_layer(8 * width, layers[3], stride=2)
        self.avgpool = nn.AdaptiveAvgPool2d((1, 1))
        self.fc: nn.Module = nn.Identity() if num_classes is None else nn.Linear(8 * width, num_classes)
        self.out_features = 8 * width if num_classes is None else num_classes
        for m in self.modules():
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.ones_(m.weight)
                nn.init.zeros_(m.bias)

    def _make_layer(self, planes: int, blocks: int, stride: int) -> nn.Sequential:
        stage = [BasicBlock(self.inplanes, planes, stride)]
        self.inplanes = planes
        stage += [BasicBlock(planes, planes) for _ in range(1, blocks)]
        return nn.Sequential(*stage)

    @property
    def stages(self) -> tuple[nn.Sequential, ...]:
        """(layer1, layer2, layer3, layer4), for models that fuse between the stages."""
        return self.layer1, self.layer2, self.layer3, self.layer4

    def stem(self, x: torch.Tensor) -> torch.Tensor:
        """conv1, bn1, relu, maxpool: (B, C, H, W) -> (B, width, H/4, W/4)."""
        return self.maxpool(self.relu(self.bn1(self.conv1(x))))

    def pool(self, x: torch.Tensor) -> torch.Tensor:
        """Global average pool and flatten: (B, C, h, w) -> (B, C)."""
        return torch.flatten(self.avgpool(x), 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = self.stem(x)
        for stage in self.stages:
            x = stage(x)
        return self.fc(self.pool(x))


def resnet18(num_classes: int | None = 1000, in_channels: int = 3, width: int = STEM_WIDTH) -> ResNet:
    """ResNet-18, (2, 2, 2, 2) blocks: 11,689,512 parameters with the 1000-class fc. Arguments as
    [ResNet][ipclab.baselines.resnet.ResNet]."""
    return ResNet(RESNET18_LAYERS, num_classes, in_channels, width)


def resnet34(num_classes: int | None = 1000, in_channels: int = 3, width: int = STEM_WIDTH) -> ResNet:
    """ResNet-34, (3, 4, 6, 3) blocks: 21,797,672 parameters with the 1000-class fc. Arguments as
    [ResNet][ipclab.baselines.resnet.ResNet]."""
    return ResNet(RESNET34_LAYERS, num_classes, in_channels, width)
