"""Pieces both camera-LiDAR baselines share: the camera normalisation, the join MLP, the waypoint GRU and the
input checks (TransFuser: Prakash, Chitta and Geiger, CVPR 2021, Sec. 3.3; as the DeepIPCv2 authors' code
has them).

The decoder is TransFuser's autoregressive GRU: the join's output is the initial hidden state; each of the 4
steps reads the current waypoint (starting at the ego origin) with the route points rp1 and rp2, and a
linear layer gives (dx, dy) added to the waypoint. Everything is in ipclab's ego frame, x right and y
forward ([Conventions: frames][conventions-frames]): the authors' route points are given in that frame, and
their steering reads 90 deg = straight ahead from atan2(y, x) of the waypoints, which puts the GRU's output
in it too. No conversion is needed.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import torch
from torch import nn

from ipclab.baselines.config import NORMALIZATIONS, BaselineConfig
from ipclab.baselines.resnet import ResNet

IMAGENET_MEAN = (0.485, 0.456, 0.406)  # ImageNet channel means, RGB order, for values in [0, 1]
IMAGENET_STD = (0.229, 0.224, 0.225)  # ImageNet channel standard deviations, RGB order
PIXEL_MAX = 255.0  # 8-bit image values


def normalize_image(image: torch.Tensor, mode: str = "authors") -> torch.Tensor:
    """Normalise a camera image as the baselines' encoder does, once, before the ResNet.

    The input is what the authors' loader gives: an OpenCV frame, so channels in BGR order, values 0-255
    as float.

    - ``"authors"`` (their quirk, kept from TransFuser's 2021 code): channel c minus ``IMAGENET_MEAN[c]``,
      divided by ``IMAGENET_STD[c]``, on the 0-255 values and in BGR order, so the means shift almost
      nothing and the blue channel gets the red channel's statistics. Values span about -2 to +1,130.
    - ``"imagenet"`` (the correct form, what ImageNet-trained weights expect): reorder to RGB, divide by
      255, then subtract the mean and divide by the std of the matching colour. Values span about -2.1 to
      +2.6.

    Parameters
    ----------
    image : Tensor, shape (B, 3, H, W)
        BGR, 0-255.
    mode : {"authors", "imagenet"}

    Returns
    -------
    Tensor, shape (B, 3, H, W)
        ``authors``: still BGR; ``imagenet``: RGB.
    """
    if mode not in NORMALIZATIONS:
        raise ValueError(f"normalize must be one of {NORMALIZATIONS}, got {mode!r}")
    mean = image.new_tensor(IMAGENET_MEAN).view(1, 3, 1, 1)
    std = image.new_tensor(IMAGENET_STD).view(1, 3, 1, 1)
    if mode == "imagenet":
        image = image.flip(1) / PIXEL_MAX  # BGR -> RGB, 0-255 -> 0-1
    return (image - mean) / std


def join_mlp(in_features: int, widths: tuple[int, ...], relu: bool) -> nn.Sequential:
    """Linear layers in_features -> widths[0] -> ... (512 -> 256 -> 128 -> 64), each followed by a ReLU when
    ``relu``."""
    layers: list[nn.Module] = []
    for width in widths:
        layers.append(nn.Linear(in_features, width))
        if relu:
            layers.append(nn.ReLU(inplace=True))
        in_features = width
    return nn.Sequential(*layers)


class WaypointDecoder(nn.Module):
    """TransFuser's GRU decoder: ``num_waypoints`` steps of GRUCell(6, hidden) and a Linear(hidden, 2) whose
    (dx, dy) accumulate into the waypoints.

    Parameter names are the authors' (``decoder`` the GRU cell, ``output`` the linear layer): 13,824 and 130
    parameters at hidden size 64.
    """

    def __init__(self, hidden: int, num_waypoints: int, inputs: int = 6) -> None:
        super().__init__()
        self.decoder = nn.GRUCell(inputs, hidden)
        self.output = nn.Linear(hidden, 2)
        self.num_waypoints = num_waypoints

    def forward(self, h: torch.Tensor, rp1: torch.Tensor, rp2: torch.Tensor) -> torch.Tensor:
        """Waypoints from the initial state.

        Parameters
        ----------
        h : Tensor, shape (B, hidden)
            Initial GRU state (the join's output).
        rp1, rp2 : Tensor, shape (B, 2)
            Route points in the ego frame [m].

        Returns
        -------
        Tensor, shape (B, num_waypoints, 2)
            Ego-frame waypoints (x right, y forward) [m].
        """
        wp = h.new_zeros(h.shape[0], 2)  # the vehicle is at the ego origin
        waypoints = []
        for _ in range(self.num_waypoints):
            h = self.decoder(torch.cat([wp, rp1, rp2], dim=1), h)
            wp = wp + self.output(h)
            waypoints.append(wp)
        return torch.stack(waypoints, dim=1)


def check_inputs(config: BaselineConfig, image: torch.Tensor, lidar: torch.Tensor,
                 vectors: dict[str, torch.Tensor]) -> int:
    """Check the shapes (and finiteness) of a baseline's inputs; return the batch size.

    Raises ValueError naming the input, the expected shape and the one that came.
    """
    if not isinstance(image, torch.Tensor) or image.ndim != 4:
        got = tuple(image.shape) if isinstance(image, torch.Tensor) else type(image).__name__
        raise ValueError(f"image must have shape (B, 3, {config.image_size[0]}, {config.image_size[1]}) "
                         f"(BGR, 0-255), got {got}")
    batch = image.shape[0]
    if batch == 0:
        raise ValueError("image is empty: batch size must be at least 1")
    expected = {"image": (batch, 3, *config.image_size),
                "lidar": (batch, config.lidar_channels, *config.lidar_size)}
    for name, x in (("image", image), ("lidar", lidar)):
        got = tuple(x.shape) if isinstance(x, torch.Tensor) else type(x).__name__
        if got != expected[name]:
            raise ValueError(f"{name} must have shape {expected[name]}, got {got}")
        if not bool(torch.isfinite(x.sum())):  # one reduction: NaN/inf anywhere make the sum non-finite
            raise ValueError(f"{name} contains NaN or inf")
    for name, x in vectors.items():
        got = tuple(x.shape) if isinstance(x, torch.Tensor) else type(x).__name__
        if got != (batch, 2):
            raise ValueError(f"{name} must have shape ({batch}, 2) like the image's batch, got {got}")
        if not bool(torch.isfinite(x).all()):
            raise ValueError(f"{name} contains NaN or inf: {x.tolist()}")
    return batch


class TwoTrunkNet(nn.Module):
    """What both baselines share: the config, a seeded initialisation, the camera ResNet and the LiDAR ResNet,
    the join MLP, the waypoint GRU and the plain-dict round trip. A subclass names its ``config_class`` and
    builds its own parts in ``_build`` (called between the trunks and the join, in that order, so the
    initial weights follow the authors' construction order).

    Parameters
    ----------
    config : BaselineConfig, optional
        The subclass's ``config_class``; its ``paper()`` preset when None.
    seed : int, optional
        Seeds the weight initialisation without touching the global RNG; ``None`` uses the global RNG.
    """

    config_class: type = BaselineConfig

    def __init__(self, config: BaselineConfig | None = None, seed: int | None = None) -> None:
        super().__init__()
        self.config = config = config if config is not None else self.config_class.paper()
        if not isinstance(config, self.config_class):
            raise TypeError(f"config must be a {self.config_class.__name__}, got {type(config).__name__}")
        with torch.random.fork_rng(devices=[], enabled=seed is not None):
            if seed is not None:
                torch.manual_seed(seed)
            self.image_encoder = ResNet(config.image_layers, None, 3, config.width)
            self.lidar_encoder = ResNet(config.lidar_layers, None, config.lidar_channels, config.width)
            self._build(config)
            self.join = join_mlp(config.features, config.join, config.join_relu)
            self.waypoints = WaypointDecoder(config.join[-1], config.num_waypoints, config.gru_inputs)

    def _build(self, config: BaselineConfig) -> None:
        """The subclass's own modules."""

    def to_dict(self) -> dict[str, Any]:
        """The config as a plain dict, enough (with ``state_dict()``) to rebuild this model."""
        return self.config.to_dict()

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], state_dict: Mapping[str, torch.Tensor] | None = None):
        """Rebuild a model from ``to_dict`` output and optionally load its ``state_dict``."""
        model = cls(cls.config_class.from_dict(data))
        if state_dict is not None:
            model.load_state_dict(state_dict)
        return model
