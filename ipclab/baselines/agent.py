"""A trained camera-LiDAR baseline (TransFuser or late fusion) ready to drive: camera frame, scan, GNSS,
heading and wheel speeds in; steering and throttle out, as [DrivingAgent][ipclab.policy.DrivingAgent] does
for DeepIPCv2.

Every frame, [BaselineAgent.step][ipclab.baselines.agent.BaselineAgent.step] builds the network's inputs
exactly as [BaselineDataset][ipclab.baselines.dataset.BaselineDataset] builds a training sample:

- the camera frame (the simulator's uint8 RGB, [Camera.render][ipclab.sim.camera.Camera.render]) in BGR
  order, resized by nearest neighbour to 256 x 128 if it is another size, as float 0-255
  ([image_input][ipclab.baselines.dataset.image_input]);
- the authors' 2-bin LiDAR histogram of the scan ([histogram_bev][ipclab.projection.histogram_bev] with
  [HistogramConfig.authors][ipclab.projection.HistogramConfig.authors]);
- the velocity |w_l|, |w_r| [rad/s];
- rp1, rp2 from a [RouteTracker][ipclab.geo.RouteTracker] updated with the GNSS fix and the heading, as
  [index_recording][ipclab.dataset.index_recording] computes them.

The network predicts 4 waypoints and the authors' two PIDs
([BaselineController][ipclab.baselines.controller.BaselineController]) turn the first two into the command;
there is no command input and no control head, so no blend: the PIDs alone drive. In the closed-loop test
([ipclab.online.campaign][]) a [BaselineDriver][ipclab.online.drivers.BaselineDriver] steps it with the
frame's camera image, which the environment renders only for such a driver.

```python
from ipclab.baselines.agent import BaselineAgent

agent = BaselineAgent.from_checkpoint("runs/transfuser/best.pt")
agent.set_route(route_lat, route_lon)
out = agent.step(image, points, lat, lon, heading, wheel_speeds)  # out.steering, out.throttle, out.waypoints
```
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from ipclab.baselines.controller import BaselineControl, BaselineController
from ipclab.baselines.dataset import image_input  # noqa: F401  (re-exported: its first home)
from ipclab.baselines.latefusion import LateFusion
from ipclab.baselines.transfuser import TransFuser
from ipclab.blend import BRANCH_PID, BRANCH_STOP
from ipclab.geo import RouteFollowing, RouteTracker
from ipclab.pid import ControllerGains
from ipclab.projection import HistogramConfig, histogram_bev

BASELINE_FORMAT = "ipclab.baseline"  # the format word of a baseline checkpoint (ipclab.baselines.train)
AUTHORS_GAINS = "reference"  # the gains the DeepIPCv2 authors' code drives its baselines with


def checkpoint_model(path: str | Path) -> str | None:
    """The network a baseline checkpoint holds (its ``model`` key: ``"transfuser"`` or ``"latefusion"``),
    or None for any other file (a DeepIPCv2 or PolarNet checkpoint, a foreign or unreadable one).

    The file is memory-mapped, so the weights are not read: a cheap look before the right loader runs.
    """
    path = Path(path)
    if not path.is_file():
        return None
    try:
        state = torch.load(path, map_location="cpu", weights_only=True, mmap=True)
    except Exception:  # not a zip checkpoint, a foreign pickle, ...: not a baseline; its loader will say why
        return None
    if isinstance(state, dict) and state.get("format") == BASELINE_FORMAT and isinstance(state.get("model"),
                                                                                          str):
        return state["model"]
    return None


@dataclass(frozen=True)
class BaselineOutput:
    """Everything one [BaselineAgent.step][ipclab.baselines.agent.BaselineAgent.step] computed; the field
    names are [AgentOutput][ipclab.policy.AgentOutput]'s where they mean the same.

    Attributes
    ----------
    steering, throttle : float
        Final control: steering in [-1, 1] (positive left), throttle in [0, 1]; both 0 when the PID
        throttle was below 0.1.
    waypoints : ndarray, shape (4, 2)
        Predicted waypoints 1, 2, 3, 4 s ahead, ego frame [m].
    command : int
        Always -1: the baselines take no command.
    rp1, rp2 : ndarray, shape (2,)
        Next two route points, ego frame [m].
    route_index : int
        Route index of rp1.
    route_finished : bool
        The route's last point has been reached.
    mlp_steering, mlp_throttle : None
        The baselines have no control MLP.
    pid_steering, pid_throttle : float
        The PIDs' outputs: the final control (the PIDs alone drive).
    branch : str
        ``"PID"``, or ``"stop"`` when the stop rule set both outputs to 0 (``ipclab.blend`` constants).
    pid : BaselineControl
        Aim point, angle, heading error, desired and measured speed of the controller.
    image : ndarray, shape (3, 128, 256), float32
        The camera input (BGR, 0-255).
    bev : ndarray, shape (2, 128, 256), float32
        The LiDAR histogram fed to the network.
    front : None
        No front view: kept for [AgentOutput][ipclab.policy.AgentOutput]'s shape.
    """

    steering: float
    throttle: float
    waypoints: np.ndarray
    command: int
    rp1: np.ndarray
    rp2: np.ndarray
    route_index: int
    route_finished: bool
    mlp_steering: None
    mlp_throttle: None
    pid_steering: float
    pid_throttle: float
    branch: str
    pid: BaselineControl = field(repr=False)
    image: np.ndarray = field(repr=False)
    bev: np.ndarray = field(repr=False)
    front: None = field(default=None, repr=False)


class BaselineAgent(RouteFollowing):
    """A trained TransFuser or late fusion with the authors' PID controllers (module docstring).

    Parameters
    ----------
    model : nn.Module
        A [TransFuser][ipclab.baselines.transfuser.TransFuser] or
        [LateFusion][ipclab.baselines.latefusion.LateFusion]; it is put in eval mode on ``device``.
    histogram : HistogramConfig, optional
        LiDAR grid; the authors' ([HistogramConfig.authors][ipclab.projection.HistogramConfig.authors]), as
        in training, when None.
    gains : str or ControllerGains
        PID gains (a ``ipclab.pid.GAIN_PRESETS`` name); ``"reference"``, the authors', by default.
    device : str
        Where the network runs.
    clip_angle : bool
        The authors' aim-angle clip ([BaselineController][ipclab.baselines.controller.BaselineController]).
    speed_input : float, optional
        A wheel speed [rad/s] the network reads on both wheels instead of the measured ones (None, the
        default: the measured ones, as trained). The controllers always read the measured speed. Holding it
        fixed cuts the loop from the network's own speed back into its waypoints (README, "The camera and
        the camera-LiDAR baselines").
    """

    def __init__(self, model: nn.Module, histogram: HistogramConfig | None = None,
                 gains: str | ControllerGains = AUTHORS_GAINS, device: str = "cpu",
                 clip_angle: bool = True, speed_input: float | None = None) -> None:
        if not isinstance(model, (TransFuser, LateFusion)):
            raise TypeError(f"model must be a TransFuser or LateFusion, got {type(model).__name__}")
        if speed_input is not None and not (np.isfinite(speed_input) and speed_input >= 0):
            raise ValueError(f"speed_input must be a finite wheel speed >= 0 rad/s or None, got "
                             f"{speed_input!r}")
        self.speed_input = None if speed_input is None else float(speed_input)
        self.histogram = histogram if histogram is not None else HistogramConfig.authors()
        grid = histogram_bev(np.zeros((0, 3)), self.histogram).shape[1:]
        if grid != tuple(model.config.lidar_size):
            raise ValueError(f"histogram grid {grid} does not match the model's LiDAR input "
                             f"{tuple(model.config.lidar_size)}")
        self.config = model.config
        self.network = "transfuser" if isinstance(model, TransFuser) else "latefusion"  # a checkpoint's model
        self.device = torch.device(device)
        self.model = model.eval().to(self.device)
        self.controller = BaselineController(gains, clip_angle=clip_angle)
        self.tracker: RouteTracker | None = None
        self.sensor: dict | None = None  # the training data's LiDAR settings, from a checkpoint

    @classmethod
    def from_checkpoint(cls, path: str | Path, gains: str | ControllerGains = AUTHORS_GAINS,
                        device: str = "cpu", speed_input: float | None = None) -> BaselineAgent:
        """Build an agent from an ``ipclab train --model transfuser|latefusion`` checkpoint."""
        from ipclab.baselines.train import load_baseline_checkpoint  # deferred: train loads the data pipeline

        ckpt = load_baseline_checkpoint(path, device=device)
        agent = cls(ckpt.model, gains=gains, device=device, speed_input=speed_input)
        agent.sensor = ckpt.state.get("sensor")
        return agent

    def _restart_controllers(self) -> None:
        self.controller.reset()

    def inputs(self, image: np.ndarray, points: np.ndarray,
               wheel_speeds: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The camera, LiDAR and velocity inputs of one frame, as a training sample has them.

        Returns
        -------
        image : ndarray, shape (3, 128, 256), float32
            BGR 0-255 ([image_input][ipclab.baselines.dataset.image_input]).
        lidar : ndarray, shape (2, 128, 256), float32
            The histogram of ``points`` (ego frame [m]).
        velocity : ndarray, shape (2,)
            |w_l|, |w_r| [rad/s].
        """
        wheels = self.wheel_speeds(wheel_speeds)
        return (image_input(image, tuple(self.config.image_size)), histogram_bev(points, self.histogram),
                np.abs(wheels))

    def predict(self, image: np.ndarray, points: np.ndarray, rp1: np.ndarray, rp2: np.ndarray,
                wheel_speeds: Any) -> np.ndarray:
        """The network's waypoints for one frame and given route points, without the tracker or the
        controller (what [step][ipclab.baselines.agent.BaselineAgent.step] does in between).

        Parameters
        ----------
        image, points, wheel_speeds : as for [step][ipclab.baselines.agent.BaselineAgent.step].
        rp1, rp2 : ndarray, shape (2,)
            The next two route points in the ego frame [m].

        Returns
        -------
        ndarray, shape (n, 2)
            Waypoints in the ego frame [m] (n = 4 for the authors' networks).
        """
        return self.predict_inputs(*self.inputs(image, points, wheel_speeds), rp1, rp2)

    def predict_inputs(self, camera: np.ndarray, lidar: np.ndarray, velocity: np.ndarray, rp1: np.ndarray,
                       rp2: np.ndarray) -> np.ndarray:
        """[predict][ipclab.baselines.agent.BaselineAgent.predict] from the network's inputs
        ([inputs][ipclab.baselines.agent.BaselineAgent.inputs]; ``velocity`` replaced by ``speed_input`` when
        set): waypoints (n, 2) [m]."""
        def tensor(x: np.ndarray) -> torch.Tensor:
            return torch.as_tensor(np.asarray(x), dtype=torch.float32, device=self.device)[None]

        if self.speed_input is not None:
            velocity = np.full(2, self.speed_input)

        with torch.inference_mode():
            out = self.model(tensor(camera), tensor(lidar), tensor(velocity), tensor(rp1), tensor(rp2))
        return out[0].double().cpu().numpy()

    def step(self, image: np.ndarray, points: np.ndarray, lat: float, lon: float, heading: float,
             wheel_speeds: Any) -> BaselineOutput:
        """Drive one frame.

        Parameters
        ----------
        image : ndarray, shape (H, W, 3), uint8
            The front camera's RGB frame (resized to 256 x 128 if another size).
        points : ndarray, shape (N, 3) or (N, 4)
            The LiDAR scan in the ego frame (x right, y forward, z up) [m].
        lat, lon : float
            GNSS fix [deg].
        heading : float
            Vehicle heading [rad], counter-clockwise from north.
        wheel_speeds : array_like, shape (2,)
            (w_l, w_r) [rad/s].
        """
        if self.tracker is None:
            raise RuntimeError("no route: call set_route(lat, lon) before step()")
        camera, lidar, velocity = self.inputs(image, points, wheel_speeds)  # checked before the tracker moves
        rp1, rp2 = self.tracker.update(lat, lon, heading)
        waypoints = self.predict_inputs(camera, lidar, velocity, rp1, rp2)
        control = self.controller.step(waypoints, velocity)
        return BaselineOutput(control.steering, control.throttle, waypoints, -1, rp1, rp2, self.tracker.index,
                              self.tracker.finished, None, None, control.steering, control.throttle,
                              BRANCH_STOP if control.stopped else BRANCH_PID, control, camera, lidar)
