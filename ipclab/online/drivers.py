"""Who drives in the online test: one small protocol, four drivers.

A driver is told the route as GNSS points (the paper's route points, 12 m apart) and then sees one
[`ipclab.sim.env.Observation`][ipclab.sim.env.Observation] a frame; it answers with a
[`DriverAction`][ipclab.online.drivers.DriverAction]. It must use only what the real vehicle has: the scan and
its labels, the GNSS fix, the EKF heading and the wheel speeds. (The expert is the exception that proves the
test: it drives from the true pose, like the person who recorded the data.)

- [`DeepIPCv2Driver`][ipclab.deepipcv2.policy.DeepIPCv2Driver]: a trained DeepIPCv2, with Algorithm 1's
  MLP/PID blend or one half of it alone (``mode``); one with a segmenter ([ipclab.dataset.labels][])
  projects PolarNet's labels of each scan instead of the simulator's exact ones.
- [`BaselineDriver`][ipclab.baselines.driver.BaselineDriver]: a trained camera-LiDAR baseline (TransFuser or
  late fusion): the front camera's image, the scan's histogram, GNSS, heading and wheel speeds in, the
  authors' PIDs out.
- [`ExpertDriver`][ipclab.online.drivers.ExpertDriver]: the recorder's expert
  ([`ipclab.sim.expert.Expert`][ipclab.sim.expert.Expert]): the sanity check, it should need no intervention
  at all.
- [`RouteFollower`][ipclab.online.drivers.RouteFollower]: no LiDAR, no learning: Algorithm 1's PIDs steering
  at the next route point from GNSS and heading alone, to show what perception adds.
- [`ScriptedDriver`][ipclab.online.drivers.ScriptedDriver]: a driver that cheats, keeping its lane from the
  true pose, with a scripted swerve and a fixed throttle: the worked examples of the safety driver's rule
  (a swerve across the centreline, a crawl, a drive that runs out of time).

The two learned drivers live with their networks and implement the protocol themselves; this module holds
the protocol and the two drivers that need no network. Any object with ``name``, ``start_route(lat, lon, env,
seed)`` and ``act(obs)`` drives
([`Driver`][ipclab.online.drivers.Driver]); one whose ``uses_camera`` is True also gets the front camera's
frame in ``obs.image``, which the drive renders for it alone.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from ipclab.control.gains import controllers
from ipclab.control.pid import ControllerGains, waypoints_to_control
from ipclab.control.vehicle import CRUISE_SPEED
from ipclab.route.route_points import RouteTracker, route_command
from ipclab.sim.expert import Expert

FOLLOWER_HORIZON = (1.0, 2.0, 3.0)  # [s] the route follower's waypoints, as the network's (1, 2, 3 s ahead)


@dataclass(frozen=True)
class DriverAction:
    """A driver's answer to one frame.

    Attributes
    ----------
    steering, throttle : float
        [-1, 1] positive left, [0, 1].
    waypoints : ndarray, shape (3, 2) (a baseline's (4, 2)), or None
        Waypoints it aims along, 1, 2, 3 (4) s ahead, ego frame (x right, y forward) [m]; the drive log
        keeps the first three.
    command : int
        Algorithm 1's command (0 straight, 1 left, 2 right), -1 when it has none.
    branch : str
        Which controller produced the command (Algorithm 1's case for a model).
    bev : ndarray, shape (C, 128, 256), or None
        The BEV input of a model (a baseline's: its LiDAR histogram), kept only when the driver is asked to
        (animations).
    """

    steering: float
    throttle: float
    waypoints: np.ndarray | None = field(default=None, repr=False)
    command: int = -1
    branch: str = ""
    bev: np.ndarray | None = field(default=None, repr=False)


class Driver(Protocol):
    """What the online test drives with."""

    name: str

    def start_route(self, lat: np.ndarray, lon: np.ndarray, env, seed: np.random.SeedSequence) -> None:
        """Start a route given as GNSS points [deg], (M,) each; ``env`` is the reset environment."""

    def act(self, obs) -> DriverAction:
        """The command for the frame ``obs`` ([`Observation`][ipclab.sim.env.Observation]): a
        [DriverAction][ipclab.online.drivers.DriverAction], or an object with the same attributes (the
        learned drivers' outputs)."""


class ExpertDriver:
    """The recorder's expert: route from GNSS points, obstacles from the world as it is."""

    name = "expert"

    def __init__(self) -> None:
        self.expert: Expert | None = None

    def start_route(self, lat, lon, env, seed=0) -> None:
        self.env = env
        self.expert = Expert.from_gnss(env.world, lat, lon, params=env.params, seed=seed)

    def act(self, obs) -> DriverAction:
        a = self.expert.act(obs.state, self.env.world, self.env.traffic)
        return DriverAction(a.steering, a.throttle, branch="expert")


class RouteFollower:
    """Algorithm 1's PID branch on the route points alone: GNSS and heading in, no LiDAR.

    Its waypoints lie on the line to rp1 at the cruise speed
    (``FOLLOWER_HORIZON``), so the PIDs aim at rp1 and ask for the
    cruise speed; it stops once the route is finished. It sees no obstacle.

    Parameters
    ----------
    gains : str or ControllerGains
        PID gains preset (``ipclab.control.pid.GAIN_PRESETS``).
    """

    name = "route-follower"

    def __init__(self, gains: str | ControllerGains = "paper") -> None:
        self.gains = gains
        self.steer_pid, self.throttle_pid = controllers(gains)
        self.tracker: RouteTracker | None = None

    def start_route(self, lat, lon, env=None, seed=None) -> None:
        self.tracker = RouteTracker(lat, lon)
        self.steer_pid.reset()
        self.throttle_pid.reset()

    def act(self, obs) -> DriverAction:
        rp1, rp2 = self.tracker.update(obs.latitude, obs.longitude, obs.heading)
        direction = rp1 / max(float(np.hypot(*rp1)), 1e-6)
        waypoints = np.array([t * CRUISE_SPEED * direction for t in FOLLOWER_HORIZON])
        pid = waypoints_to_control(waypoints, obs.wheel_speeds, self.steer_pid, self.throttle_pid)
        if self.tracker.finished:
            return DriverAction(0.0, 0.0, waypoints, route_command(rp1, rp2), "stop")
        return DriverAction(pid.steering, pid.throttle, waypoints, route_command(rp1, rp2), "PID")


class ScriptedDriver:
    """A lane keeper that reads the true pose (no sensor, no learning), for the safety rule's worked examples.

    It steers ``-gain_offset * lateral offset - gain_heading * heading error`` (clipped to [-1, 1]) at a
    fixed throttle, except on the frames of ``swerve``, where it holds ``swerve_steering``: a swerve to the
    right (negative) crosses the centreline, one to the left reaches the kerb; a small throttle crawls.

    Parameters
    ----------
    swerve : collection of int
        Frames (counted from the start of the route) of the scripted swerve.
    swerve_steering : float
        Steering held on those frames, [-1, 1] positive left.
    throttle : float
        Throttle of every frame, [0, 1].
    gain_offset, gain_heading : float
        Lane keeping's gains [1/m], [1/rad].
    """

    name = "scripted"

    def __init__(self, swerve=(), swerve_steering: float = -0.4, throttle: float = 1.0,
                 gain_offset: float = 1.5, gain_heading: float = 2.0) -> None:
        if not (-1.0 <= swerve_steering <= 1.0 and 0.0 <= throttle <= 1.0):
            raise ValueError(f"swerve_steering must lie in [-1, 1] and throttle in [0, 1], got "
                             f"{swerve_steering} and {throttle}")
        self.swerve, self.swerve_steering, self.throttle = frozenset(swerve), swerve_steering, throttle
        self.gain_offset, self.gain_heading = gain_offset, gain_heading
        self.frame = 0

    def start_route(self, lat, lon, env=None, seed=None) -> None:
        self.frame = 0

    def act(self, obs) -> DriverAction:
        k, self.frame = self.frame, self.frame + 1
        if k in self.swerve:
            return DriverAction(self.swerve_steering, self.throttle, branch="swerve")
        steer = -self.gain_offset * obs.lateral_offset - self.gain_heading * obs.heading_error
        return DriverAction(float(np.clip(steer, -1.0, 1.0)), self.throttle, branch="lane")
