"""DeepIPCv2's control policy (paper Algorithm 1, lower half; [Conventions: control][conventions-control]) and
a deployable driver.

Two controllers answer at every frame: the command-specific MLP of the network (steering, throttle
directly) and two PIDs driving towards the predicted waypoints ([ipclab.control.pid][]). Algorithm 1 blends
them ([ipclab.deepipcv2.blend][]: the control weights beta from the MGN loss weights, and how ipclab reads the
printed algorithm's nesting); [ControlPolicy][ipclab.deepipcv2.policy.ControlPolicy] runs both and the blend
every frame, and [DeepIPCv2Driver][ipclab.deepipcv2.policy.DeepIPCv2Driver] adds the route tracking, the
projections and the network.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ipclab.control.gains import controllers
from ipclab.control.pid import WHEEL_RADIUS, ControllerGains, PIDControl, waypoints_to_control
from ipclab.dataset.labels import resolve_labels
from ipclab.deepipcv2.blend import (
    BRANCH_MLP,
    BRANCH_PID,
    MODES,
    STEERING_LIMITS,
    THROTTLE_LIMITS,
    Blend,
    Blender,
    BlendRule,
    blend_betas,
)
from ipclab.deepipcv2.network import PRECISIONS, DeepIPCv2, fuse_for_inference
from ipclab.perception.projection import ProjectionConfig, project_bev, project_front, project_views
from ipclab.route.route_points import RouteFollowing, RouteTracker, route_command

# what runs DeepIPCv2Driver's network: PyTorch, or ONNX Runtime (the extra "onnx")
BACKENDS = ("torch", "onnx")


@dataclass(frozen=True)
class PolicyOutput:
    """One frame of [ControlPolicy][ipclab.deepipcv2.policy.ControlPolicy]: final control, both controllers'
    outputs and the case taken.

    ``steering`` and ``throttle`` are clipped to [-1, 1] and [0, 1] (the MLP's ReLU head is unbounded above).
    """

    steering: float
    throttle: float
    mlp_steering: float
    mlp_throttle: float
    pid_steering: float
    pid_throttle: float
    branch: str
    pid: PIDControl = field(repr=False)


class ControlPolicy:
    """The control half of Algorithm 1: PIDs on the waypoints, then the MLP/PID blend.

    Parameters
    ----------
    loss_weights : array_like, shape (3,)
        MGN loss weights (a0, a1, a2) of the trained model; they set the betas.
    gains : str or ControllerGains
        PID gains: a ``ipclab.control.pid.GAIN_PRESETS`` name, a Ziegler-Nichols rule or ``"tuned"``
        ([`controllers`][ipclab.control.gains.controllers]); "paper" by default.
    blend : BlendRule or str
        How the steering cases are told apart ([BlendRule][ipclab.deepipcv2.blend.BlendRule]): ``"literal"``
        (Algorithm 1's hard 0.1, the default), ``"hysteresis"`` or ``"smooth"``.
    wheel_radius : float
        r [m] for the measured speed nu.
    mode : str
        ``"blend"`` (Algorithm 1), ``"mlp"`` (the command MLP alone) or ``"pid"`` (the waypoint PIDs alone);
        the PIDs step in every mode, so their memories are the same when the mode changes.
    """

    def __init__(self, loss_weights: Any, gains: str | ControllerGains = "paper",
                 blend: BlendRule | str = "literal", wheel_radius: float = WHEEL_RADIUS,
                 mode: str = "blend") -> None:
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        self.mode = mode
        self.betas = blend_betas(loss_weights)
        self.blender = Blender(self.betas, blend)
        self.loss_weights = np.asarray(loss_weights, dtype=np.float64).copy()
        self.steer_pid, self.throttle_pid = controllers(gains)
        self.wheel_radius = float(wheel_radius)

    def reset(self) -> None:
        """Clear both PIDs' memories and the blend's (start of a recording or a drive)."""
        self.steer_pid.reset()
        self.throttle_pid.reset()
        self.blender.reset()

    def act(self, waypoints: np.ndarray, mlp_steering: float, mlp_throttle: float,
            wheel_speeds: np.ndarray) -> PolicyOutput:
        """One control step.

        Parameters
        ----------
        waypoints : ndarray, shape (3, 2)
            Predicted waypoints, ego frame [m].
        mlp_steering, mlp_throttle : float
            The network's command-MLP outputs.
        wheel_speeds : ndarray, shape (2,)
            Measured (w_l, w_r) [rad/s].
        """
        pid = waypoints_to_control(waypoints, wheel_speeds, self.steer_pid, self.throttle_pid,
                                   wheel_radius=self.wheel_radius)
        if self.mode == "mlp":
            out = Blend(float(mlp_steering), float(mlp_throttle), BRANCH_MLP)
        elif self.mode == "pid":
            out = Blend(pid.steering, pid.throttle, BRANCH_PID)
        else:
            out = self.blender(mlp_steering, mlp_throttle, pid.steering, pid.throttle)
        steering = min(max(out.steering, STEERING_LIMITS[0]), STEERING_LIMITS[1])
        throttle = min(max(out.throttle, THROTTLE_LIMITS[0]), THROTTLE_LIMITS[1])
        return PolicyOutput(steering, throttle, float(mlp_steering), float(mlp_throttle), pid.steering,
                            pid.throttle, out.branch, pid)


@dataclass(frozen=True)
class DriverOutput:
    """Everything one [DeepIPCv2Driver.step][ipclab.deepipcv2.policy.DeepIPCv2Driver.step] computed, for
    driving and for plotting.

    Attributes
    ----------
    steering, throttle : float
        Final control: steering in [-1, 1] (positive left), throttle in [0, 1].
    waypoints : ndarray, shape (3, 2)
        Predicted waypoints 1, 2, 3 s ahead, ego frame [m].
    command : int
        0 straight, 1 left, 2 right (Algorithm 1, from rp1 and rp2).
    rp1, rp2 : ndarray, shape (2,)
        Next two route points, ego frame [m].
    route_index : int
        Route index of rp1.
    route_finished : bool
        The route's last point has been reached.
    mlp_steering, mlp_throttle, pid_steering, pid_throttle : float
        Both controllers' outputs before blending.
    branch : str
        The case of Algorithm 1 taken (a ``BRANCH_*`` constant of this module).
    pid : PIDControl
        Aim point, heading error, desired and measured speed of the PID branch.
    front, bev : ndarray or None
        The projections fed to the network, (C, 64, 512) and (C, 128, 256); None for an unused view.
    """

    steering: float
    throttle: float
    waypoints: np.ndarray
    command: int
    rp1: np.ndarray
    rp2: np.ndarray
    route_index: int
    route_finished: bool
    mlp_steering: float
    mlp_throttle: float
    pid_steering: float
    pid_throttle: float
    branch: str
    pid: PIDControl = field(repr=False)
    front: np.ndarray | None = field(default=None, repr=False)
    bev: np.ndarray | None = field(default=None, repr=False)


class DeepIPCv2Driver(RouteFollowing):
    """A trained DeepIPCv2 ready to drive: raw frame in, steering and throttle out (paper Fig. 2, Alg. 1).

    Parameters
    ----------
    model : DeepIPCv2
        The trained network. A BatchNorm-folded, channels-last copy is used
        ([fuse_for_inference][ipclab.deepipcv2.network.fuse_for_inference]) unless ``fuse`` is False;
        ``model`` itself is left as it is.
    loss_weights : array_like, shape (3,)
        Its MGN loss weights (set the blending betas).
    projection : ProjectionConfig, optional
        Projection geometry; must match the one the model was trained with. The paper's by default.
    gains : str or ControllerGains
        PID gains preset.
    device : str
        Where the network runs ("cpu", "cuda", "mps").
    fuse : bool
        Fold BatchNorm for faster inference.
    mode : str
        Which controller drives: ``"blend"`` (Algorithm 1), ``"mlp"`` or ``"pid"``
        ([`ControlPolicy`][ipclab.deepipcv2.policy.ControlPolicy]).
    segmenter : str, Path, Segmenter or Labels
        ``"oracle"`` (default) projects the classes given to ``step``; a PolarNet checkpoint (run on
        ``device``) replaces them by its prediction ([resolve_labels][ipclab.dataset.labels.resolve_labels]).
    backend : {"torch", "onnx"}
        ``"onnx"`` exports the deployment network in memory and runs it with ONNX Runtime on the CPU
        ([OnnxRunner][ipclab.deepipcv2.export.OnnxRunner], the optional extra ``onnx``); its outputs equal
        PyTorch's within 1e-5.
    precision : {"fp32", "bf16"}
        ``"bf16"`` runs the torch backend under bfloat16 autocast: on CPUs with bfloat16 matrix units (Intel
        AMX) about 4x faster for the paper preset at batch 1 (``benchmarks/bench_model.py``), at the price of
        outputs rounded to bfloat16's 8 significant bits (the bundled ``seg_both``'s waypoints move by up to
        about 2 cm). Not available with ``backend="onnx"``.
    name : str
        How the online test's reports call it (e.g. the checkpoint's variant).
    keep_bev : bool
        Keep each frame's projected views in what [act][ipclab.deepipcv2.policy.DeepIPCv2Driver.act]
        returns (for animations; costs memory); [step][ipclab.deepipcv2.policy.DeepIPCv2Driver.step] always
        returns them.
    blend : BlendRule or str
        How Algorithm 1 tells its steering cases apart ([BlendRule][ipclab.deepipcv2.blend.BlendRule]).
    """

    def __init__(self, model: DeepIPCv2, loss_weights: Any, projection: ProjectionConfig | None = None,
                 gains: str | ControllerGains = "paper", device: str = "cpu", fuse: bool = True,
                 mode: str = "blend", segmenter=None, backend: str = "torch",
                 precision: str = "fp32", name: str = "deepipcv2", keep_bev: bool = False,
                 blend: BlendRule | str = "literal") -> None:
        if not isinstance(model, DeepIPCv2):
            raise TypeError(f"model must be a DeepIPCv2, got {type(model).__name__}")
        if backend not in BACKENDS or (backend == "onnx" and torch.device(device).type != "cpu"):
            raise ValueError(f"backend must be one of {BACKENDS} ('onnx' on device 'cpu'), got {backend!r} "
                             f"on {device!r}")
        if precision not in PRECISIONS or (precision == "bf16" and backend != "torch"):
            raise ValueError(f"precision must be one of {PRECISIONS} ('bf16' with backend 'torch'), got "
                             f"{precision!r} with backend {backend!r}")
        self.precision = precision
        self.name, self.keep_bev = name, keep_bev
        self.config = model.config
        self.projection = projection if projection is not None else ProjectionConfig()
        p = self.projection
        grids = ((p.front_rows, p.front_cols), (p.bev_rows, p.bev_cols))
        if grids != (tuple(self.config.front_size), tuple(self.config.bev_size)):
            raise ValueError(f"projection grids (front, bev) {grids} do not match the model's inputs "
                             f"{(self.config.front_size, self.config.bev_size)}")
        self.device = torch.device(device)
        self.model = (fuse_for_inference(model) if fuse else model.eval()).to(self.device)
        if backend == "onnx":
            from ipclab.deepipcv2.export import (
                OnnxRunner,  # deferred: onnxruntime loads only for this backend
            )

            self.model = OnnxRunner.from_model(self.model)
        self.policy = ControlPolicy(loss_weights, gains, blend=blend, mode=mode)
        self.labels = resolve_labels(segmenter, device)
        self.tracker: RouteTracker | None = None

    @classmethod
    def from_checkpoint(cls, path: str | Path, gains: str | ControllerGains = "paper", device: str = "cpu",
                        projection: ProjectionConfig | None = None, mode: str = "blend",
                        segmenter=None, backend: str = "torch", precision: str = "fp32",
                        name: str = "deepipcv2", keep_bev: bool = False,
                        blend: BlendRule | str = "literal") -> DeepIPCv2Driver:
        """Build a driver from an ``ipclab train`` checkpoint (model, loss weights and projection config)."""
        from ipclab.deepipcv2.training import load_checkpoint

        ckpt = load_checkpoint(path, device=device)
        return cls(ckpt.model, ckpt.loss_weights, projection if projection is not None else ckpt.projection,
                   gains=gains, device=device, mode=mode, segmenter=segmenter, backend=backend,
                   precision=precision, name=name, keep_bev=keep_bev, blend=blend)

    def _restart_controllers(self) -> None:
        self.policy.reset()

    def project(self, points: np.ndarray, classes: np.ndarray | None) -> tuple[np.ndarray | None, ...]:
        """The (front, bev) projections the network needs for a scan (None for an unused view); with a
        segmenter, ``classes`` are replaced by its prediction for ``points`` (ego frame) first."""
        inputs, views = self.config.inputs, self.config.view_names
        if not self.labels.oracle and inputs != "dep":
            classes = self.labels.classify_ego(points)
        if classes is None and inputs != "dep":
            raise ValueError(f"classes (per-point labels 0..19) are required for inputs={inputs!r}")
        if views == ("front", "bev"):
            return tuple(project_views(points, classes, inputs, self.projection))
        if views == ("front",):
            return project_front(points, classes, inputs, self.projection), None
        return None, project_bev(points, classes, inputs, self.projection)

    def predict(self, points: np.ndarray, classes: np.ndarray | None, rp1: np.ndarray, rp2: np.ndarray,
                wheel_speeds: Any) -> np.ndarray:
        """The network's waypoints for one frame and given route points, without the tracker or the
        controller (what [step][ipclab.deepipcv2.policy.DeepIPCv2Driver.step] does in between; the same
        backend and precision).

        Parameters
        ----------
        points, classes, wheel_speeds : as for [step][ipclab.deepipcv2.policy.DeepIPCv2Driver.step].
        rp1, rp2 : ndarray, shape (2,)
            The next two route points in the ego frame [m] (the command follows from them, Algorithm 1).

        Returns
        -------
        ndarray, shape (3, 2)
            Waypoints in the ego frame [m].
        """
        wheels = self.wheel_speeds(wheel_speeds)
        front, bev = self.project(points, classes)
        return self.predict_views(front, bev, rp1, rp2, wheels).waypoints[0].double().cpu().numpy()

    def predict_views(self, front: np.ndarray | None, bev: np.ndarray | None, rp1: np.ndarray,
                      rp2: np.ndarray, wheels: np.ndarray):
        """One forward pass from the projected views
        ([project][ipclab.deepipcv2.policy.DeepIPCv2Driver.project]):
        the model's output for a batch of one (waypoints, steering, throttle)."""
        def tensor(x: np.ndarray | None) -> torch.Tensor | None:
            return None if x is None else torch.as_tensor(x, dtype=torch.float32, device=self.device)[None]

        command = route_command(rp1, rp2)
        bf16 = self.precision == "bf16"
        with torch.inference_mode(), torch.autocast(self.device.type, dtype=torch.bfloat16, enabled=bf16):
            return self.model(tensor(front), tensor(bev), tensor(rp1), tensor(rp2), tensor(wheels),
                              torch.tensor([command], device=self.device))

    def step(self, points: np.ndarray, classes: np.ndarray | None, lat: float, lon: float, heading: float,
             wheel_speeds: Any) -> DriverOutput:
        """Drive one frame.

        Parameters
        ----------
        points : ndarray, shape (N, 3) or (N, 4)
            The LiDAR scan in the ego frame (x right, y forward, z up) [m]
            ([ipclab.perception.scans.load_scan][]).
        classes : ndarray, shape (N,), or None
            Per-point learning classes 0..19 (recorded lidseg, or the simulator's); None only for ``dep``
            models or a driver with a segmenter, which labels the scan itself.
        lat, lon : float
            GNSS fix [deg].
        heading : float
            Vehicle heading [rad], counter-clockwise from north.
        wheel_speeds : array_like, shape (2,)
            (w_l, w_r) [rad/s].
        """
        if self.tracker is None:
            raise RuntimeError("no route: call set_route(lat, lon) before step()")
        wheels = self.wheel_speeds(wheel_speeds)
        rp1, rp2 = self.tracker.update(lat, lon, heading)
        command = route_command(rp1, rp2)
        front, bev = self.project(points, classes)
        out = self.predict_views(front, bev, rp1, rp2, wheels)
        waypoints = out.waypoints[0].double().cpu().numpy()
        act = self.policy.act(waypoints, float(out.steering[0]), float(out.throttle[0]), wheels)
        return DriverOutput(act.steering, act.throttle, waypoints, command, rp1, rp2, self.tracker.index,
                           self.tracker.finished, act.mlp_steering, act.mlp_throttle, act.pid_steering,
                           act.pid_throttle, act.branch, act.pid, front, bev)

    def act(self, obs) -> DriverOutput:
        """One frame of the online test ([Driver][ipclab.online.drivers.Driver]):
        [step][ipclab.deepipcv2.policy.DeepIPCv2Driver.step] on the observation's scan, classes, GNSS fix,
        heading and wheel speeds ([Observation][ipclab.sim.env.Observation]); the views are dropped unless
        ``keep_bev``."""
        out = self.step(obs.points, obs.classes, obs.latitude, obs.longitude, obs.heading, obs.wheel_speeds)
        return out if self.keep_bev else dataclasses.replace(out, front=None, bev=None)
