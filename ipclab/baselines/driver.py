"""A trained camera-LiDAR baseline (TransFuser or late fusion) ready to drive: camera frame, scan, GNSS,
heading and wheel speeds in; steering and throttle out, as
[DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver] does for DeepIPCv2.

Every frame, [BaselineDriver.step][ipclab.baselines.driver.BaselineDriver.step] builds the network's inputs
exactly as [BaselineDataset][ipclab.baselines.dataset.BaselineDataset] builds a training sample:

- the camera frame (the simulator's uint8 RGB, [Camera.render][ipclab.sim.camera.Camera.render]) in BGR
  order, resized by nearest neighbour to 256 x 128 if it is another size, as float 0-255
  ([image_input][ipclab.baselines.dataset.image_input]);
- the authors' 2-bin LiDAR histogram of the scan ([histogram_bev][ipclab.perception.projection.histogram_bev]
  with [HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors]);
- the velocity |w_l|, |w_r| [rad/s];
- rp1, rp2 from a [RouteTracker][ipclab.route.route_points.RouteTracker] updated with the GNSS fix and the
  heading, as [index_recording][ipclab.dataset.driving.index_recording] computes them.

The network predicts 4 waypoints and the authors' two PIDs
([BaselineController][ipclab.baselines.controller.BaselineController]) turn the first two into the command;
there is no command input and no control head, so no blend: the PIDs alone drive. In the closed-loop test
([ipclab.online.campaign][]) it drives through [act][ipclab.baselines.driver.BaselineDriver.act] with the
frame's camera image, which the environment renders only for a driver with ``uses_camera``.

```python
from ipclab.baselines import BaselineDriver

driver = BaselineDriver.from_checkpoint("runs/transfuser/best.pt")
driver.set_route(route_lat, route_lon)
out = driver.step(image, points, lat, lon, heading, wheel_speeds)  # out.steering, out.throttle, out.waypoints
```
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from ipclab.baselines.controller import AUTHORS_GAINS, BaselineControl, BaselineController
from ipclab.baselines.dataset import image_input
from ipclab.baselines.latefusion import LateFusion
from ipclab.baselines.transfuser import TransFuser
from ipclab.control.pid import ControllerGains
from ipclab.deepipcv2.blend import BRANCH_PID, BRANCH_STOP
from ipclab.perception.projection import HistogramConfig, histogram_bev
from ipclab.route.route_points import RouteFollowing, RouteTracker


@dataclass(frozen=True)
class BaselineOutput:
    """Everything one [BaselineDriver.step][ipclab.baselines.driver.BaselineDriver.step] computed; the field
    names are [DriverOutput][ipclab.deepipcv2.policy.DriverOutput]'s where they mean the same.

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
        ``"PID"``, or ``"stop"`` when the stop rule set both outputs to 0 (``ipclab.deepipcv2.blend``
        constants).
    pid : BaselineControl
        Aim point, angle, heading error, desired and measured speed of the controller.
    image : ndarray, shape (3, 128, 256), float32
        The camera input (BGR, 0-255).
    bev : ndarray, shape (2, 128, 256), float32
        The LiDAR histogram fed to the network.
    front : None
        No front view: kept for [DriverOutput][ipclab.deepipcv2.policy.DriverOutput]'s shape.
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


class BaselineDriver(RouteFollowing):
    """A trained TransFuser or late fusion with the authors' PID controllers (module docstring).

    Parameters
    ----------
    model : nn.Module
        A [TransFuser][ipclab.baselines.transfuser.TransFuser] or
        [LateFusion][ipclab.baselines.latefusion.LateFusion]; it is put in eval mode on ``device``.
    histogram : HistogramConfig, optional
        LiDAR grid; the authors'
        ([HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors]), as in training,
        when None.
    gains : str or ControllerGains
        PID gains (a ``ipclab.control.pid.GAIN_PRESETS`` name); ``"reference"``, the authors', by default.
    device : str
        Where the network runs.
    clip_angle : bool
        The authors' aim-angle clip ([BaselineController][ipclab.baselines.controller.BaselineController]).
    speed_input : float, optional
        A wheel speed [rad/s] the network reads on both wheels instead of the measured ones (None, the
        default: the measured ones, as trained). The controllers always read the measured speed. Holding it
        fixed cuts the loop from the network's own speed back into its waypoints (README, "The camera and
        the camera-LiDAR baselines").
    name : str
        How the online test's reports call it (the checkpoint's folder, e.g. ``transfuser``).
    keep_bev : bool
        Keep each frame's LiDAR histogram in what [act][ipclab.baselines.driver.BaselineDriver.act] returns.
    """

    uses_camera = True  # the online test renders the front camera's frame for this driver (obs.image)

    def __init__(self, model: nn.Module, histogram: HistogramConfig | None = None,
                 gains: str | ControllerGains = AUTHORS_GAINS, device: str = "cpu",
                 clip_angle: bool = True, speed_input: float | None = None, name: str = "transfuser",
                 keep_bev: bool = False) -> None:
        if not isinstance(model, (TransFuser, LateFusion)):
            raise TypeError(f"model must be a TransFuser or LateFusion, got {type(model).__name__}")
        if speed_input is not None and not (np.isfinite(speed_input) and speed_input >= 0):
            raise ValueError(f"speed_input must be a finite wheel speed >= 0 rad/s or None, got "
                             f"{speed_input!r}")
        if speed_input is not None and not getattr(model.config, "speed_input", False):
            raise ValueError(f"speed_input is for a network that reads the wheel speeds; this "
                             f"{type(model).__name__} reads none (its config's speed_input is off)")
        self.speed_input = None if speed_input is None else float(speed_input)
        self.name, self.keep_bev = name, keep_bev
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
                        device: str = "cpu", speed_input: float | None = None, name: str = "transfuser",
                        keep_bev: bool = False) -> BaselineDriver:
        """Build a driver from an ``ipclab train --model transfuser|latefusion`` checkpoint."""
        from ipclab.baselines.train import load_baseline_checkpoint  # deferred: train loads the data pipeline

        ckpt = load_baseline_checkpoint(path, device=device)
        driver = cls(ckpt.model, gains=gains, device=device, speed_input=speed_input, name=name,
                     keep_bev=keep_bev)
        driver.sensor = ckpt.state.get("sensor")
        return driver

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
        controller (what [step][ipclab.baselines.driver.BaselineDriver.step] does in between).

        Parameters
        ----------
        image, points, wheel_speeds : as for [step][ipclab.baselines.driver.BaselineDriver.step].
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
        """[predict][ipclab.baselines.driver.BaselineDriver.predict] from the network's inputs
        ([inputs][ipclab.baselines.driver.BaselineDriver.inputs]; ``velocity`` replaced by ``speed_input``
        when set): waypoints (n, 2) [m]."""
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

    def act(self, obs) -> BaselineOutput:
        """One frame of the online test ([Driver][ipclab.online.drivers.Driver]):
        [step][ipclab.baselines.driver.BaselineDriver.step] on the observation's camera image, scan, GNSS
        fix, heading and wheel speeds; the histogram is dropped unless ``keep_bev``."""
        if obs.image is None:
            raise ValueError("the observation has no camera image: reset the environment with camera=True "
                             "(drive_route does so for a driver with uses_camera)")
        out = self.step(obs.image, obs.points, obs.latitude, obs.longitude, obs.heading, obs.wheel_speeds)
        return out if self.keep_bev else dataclasses.replace(out, bev=None)
