"""Which driver the online test drives, built from words a manifest can hold, and the LiDAR it drives with.

[`DriverSpec`][ipclab.online.spec.DriverSpec] names a driver (a checkpoint with its controller and gains, the
expert, or the GNSS route follower; a TransFuser or late-fusion checkpoint is recognised by its ``model`` key
and drives as a [`BaselineDriver`][ipclab.baselines.driver.BaselineDriver]);
[`load_driver`][ipclab.online.spec.load_driver] builds it ([`ipclab.online.drivers`][ipclab.online.drivers])
and [`sensor_setup`][ipclab.online.spec.sensor_setup] chooses the LiDAR a checkpoint was trained with.
[`ipclab.online.campaign`][ipclab.online.campaign] runs them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ipclab.control.gains import check_gains
from ipclab.dataset.labels import ORACLE
from ipclab.deepipcv2.blend import BLEND_KINDS
from ipclab.online.drivers import ExpertDriver, RouteFollower
from ipclab.sim.lidar import LidarConfig

DRIVER_KINDS = ("checkpoint", "expert", "route-follower")


@dataclass(frozen=True)
class DriverSpec:
    """Which driver, in words a manifest can hold.

    Attributes
    ----------
    kind : str
        ``checkpoint`` (a DeepIPCv2 run's ``best.pt``, or a TransFuser / late-fusion one), ``expert`` or
        ``route-follower``.
    checkpoint : str
        Path of the checkpoint (``kind="checkpoint"``).
    mode : str
        ``blend``, ``mlp`` or ``pid`` (``ipclab.deepipcv2.blend.MODES``); a baseline has only its PIDs:
        ``blend``.
    gains : str
        PID gain preset of the policy, the baseline's controller or the route follower (a baseline's authors
        drive it with ``"reference"``, the default of ``ipclab online`` for a baseline checkpoint).
    name : str
        How the report calls it (default: the checkpoint's folder name, or the kind).
    segmenter : str
        Where a checkpoint driver's per-point classes come from: ``"oracle"`` (the simulator's, exact) or a
        PolarNet checkpoint that labels every scan ([resolve_labels][ipclab.dataset.labels.resolve_labels]).
    speed_input : float or None
        A camera-LiDAR baseline only: the wheel speed [rad/s] its network reads instead of the measured one
        ([BaselineDriver][ipclab.baselines.driver.BaselineDriver]); None (default) for the measured one.
    blend : str
        A DeepIPCv2 checkpoint in ``blend`` mode only: how Algorithm 1 tells its steering cases apart
        (``ipclab.deepipcv2.blend.BLEND_KINDS``; [BlendRule][ipclab.deepipcv2.blend.BlendRule]).
    """

    kind: str = "checkpoint"
    checkpoint: str = ""
    mode: str = "blend"
    gains: str = "paper"
    name: str = ""
    segmenter: str = ORACLE
    speed_input: float | None = None
    blend: str = "literal"

    def __post_init__(self) -> None:
        if self.blend not in BLEND_KINDS:
            raise ValueError(f"blend must be one of {BLEND_KINDS}, got {self.blend!r}")
        if self.blend != "literal" and (self.kind != "checkpoint" or self.mode != "blend"):
            raise ValueError(f"a blend rule applies to a checkpoint driving Algorithm 1's blend (mode "
                             f"'blend'); got blend {self.blend!r} for a {self.kind} driver in mode "
                             f"{self.mode!r}")
        if self.kind not in DRIVER_KINDS:
            raise ValueError(f"driver kind must be one of {DRIVER_KINDS}, got {self.kind!r}")
        if self.kind == "checkpoint" and not self.checkpoint:
            raise ValueError("a checkpoint driver needs the checkpoint's path")
        if self.kind != "checkpoint" and self.segmenter != ORACLE:
            raise ValueError(f"the {self.kind} driver sees no scan: a segmenter applies to a checkpoint only")
        if self.speed_input is not None and (self.kind != "checkpoint" or not math.isfinite(self.speed_input)
                                             or self.speed_input < 0):
            raise ValueError(f"speed_input must be a finite wheel speed >= 0 rad/s of a checkpoint driver, "
                             f"got {self.speed_input!r} for a {self.kind} driver")

    @property
    def label(self) -> str:
        if self.name:
            return self.name
        if self.kind == "checkpoint":
            stem = Path(self.checkpoint).parent.name or Path(self.checkpoint).stem
            notes = ([] if self.mode == "blend" else [f"{self.mode} only"]) + (
                [] if self.gains in ("paper", "reference") else [f"{self.gains} gains"]) + (
                [] if self.blend == "literal" else [f"{self.blend} blend"]) + (
                [] if self.segmenter == ORACLE else ["PolarNet labels"]) + (
                [] if self.speed_input is None else [f"speed input {self.speed_input:g} rad/s"])
            return f"{stem} ({', '.join(notes)})" if notes else stem
        return self.kind


def load_driver(spec: DriverSpec, device: str = "cpu", keep_bev: bool = False):
    """Build the driver of ``spec`` ([`ipclab.online.drivers`][ipclab.online.drivers]) and its checkpoint's
    sensor settings (None for drivers without a checkpoint).

    Raises
    ------
    FileNotFoundError, ValueError
        A missing or foreign checkpoint, or segmenter checkpoint.
    """
    if spec.kind == "expert":
        return ExpertDriver(), None
    if spec.kind == "route-follower":
        return RouteFollower(spec.gains), None
    from ipclab.baselines.train import is_baseline_checkpoint
    from ipclab.deepipcv2.policy import DeepIPCv2Driver
    from ipclab.deepipcv2.training import load_checkpoint

    if is_baseline_checkpoint(spec.checkpoint):
        return _baseline_driver(spec, device, keep_bev)
    if spec.speed_input is not None:
        raise ValueError(f"speed_input is for a camera-LiDAR baseline; {spec.checkpoint} is a DeepIPCv2 "
                         "checkpoint")
    ckpt = load_checkpoint(spec.checkpoint, device=device)
    driver = DeepIPCv2Driver(ckpt.model, ckpt.loss_weights, ckpt.projection, gains=spec.gains, device=device,
                             mode=spec.mode, segmenter=spec.segmenter, name=spec.label, keep_bev=keep_bev,
                             blend=spec.blend)
    return driver, ckpt.sensor


def _baseline_driver(spec: DriverSpec, device: str, keep_bev: bool):
    from ipclab.baselines.driver import BaselineDriver

    if spec.mode != "blend" or spec.segmenter != ORACLE:
        raise ValueError(f"{spec.checkpoint} is a camera-LiDAR baseline: it has no MLP to choose a mode of "
                         "and reads no per-point classes, so mode and segmenter do not apply")
    try:
        check_gains(spec.gains, presets_only=True)
    except ValueError as exc:
        raise ValueError(f"a camera-LiDAR baseline drives with window PIDs (its authors': 'reference'): "
                         f"{exc}") from None
    driver = BaselineDriver.from_checkpoint(spec.checkpoint, gains=spec.gains, device=device,
                                            speed_input=spec.speed_input, name=spec.label, keep_bev=keep_bev)
    return driver, driver.sensor


def sensor_setup(sensor: dict | None, azimuth_step_deg: float | None) -> tuple[LidarConfig, list[str]]:
    """The LiDAR the test drives with: the checkpoint's unless overridden, and notes saying which."""
    notes = []
    trained = None if not sensor else sensor.get("azimuth_step_deg")
    if azimuth_step_deg is not None:
        step = float(azimuth_step_deg)
        if trained is not None and abs(step - float(trained)) > 1e-9:
            notes.append(f"the checkpoint was trained on scans with a {trained:g} deg azimuth step; this "
                         f"test drives with {step:g} deg as asked, so its scans differ from the training "
                         "data")
    elif trained is not None:
        step = float(trained)
        notes.append(f"LiDAR azimuth step {step:g} deg, as in the checkpoint's training data")
    else:
        step = LidarConfig().azimuth_step_deg
        if sensor is not None or azimuth_step_deg is None:
            notes.append(f"the driver records no LiDAR settings; driving with the simulator's default "
                         f"{step:g} deg azimuth step")
    if not (np.isfinite(step) and step > 0):
        raise ValueError(f"azimuth step must be a finite number of degrees > 0, got {step}")
    return LidarConfig(azimuth_step_deg=step), notes
