"""Closed-loop drives of the WHILL C2 along a route, and its two PID loops tuned (paper Sec. III-A, Alg. 1).

The maths lives in [ipclab.control.vehicle][] (the unicycle and its plants), [ipclab.control.pid][] (Algorithm
1's PID branch) and [ipclab.control.tuning][] (Ziegler-Nichols); this module applies them to the WHILL
(notebook 04):

- [whill_ultimate_gains][ipclab.control.gains.whill_ultimate_gains],
  [whill_zn_gains][ipclab.control.gains.whill_zn_gains],
  [whill_gain_table][ipclab.control.gains.whill_gain_table] (in [ipclab.control.gains][]): Ku, Tu and the
  tuned gains of the sampled steering and throttle loops, next to the paper's, the reference code's and
  TransFuser's;
- [turn_route][ipclab.control.tracking.turn_route],
  [cross_track_error][ipclab.control.tracking.cross_track_error],
  [route_waypoints][ipclab.control.tracking.route_waypoints]: a route with a 90 deg turn and the waypoints a
  perfect DeepIPCv2 would predict on it;
- [track_route][ipclab.control.tracking.track_route]: Algorithm 1's PID branch closed around
  [ipclab.control.vehicle.step][] along a route, with its cross-track error;
  [compare_gains][ipclab.control.tracking.compare_gains] runs it per gain set
  ([controllers][ipclab.control.gains.controllers]).

Frames as in [ipclab.control.vehicle][]: world x east, y north [m], heading counter-clockwise from north
[rad]; waypoints in the ego frame, x right, y forward [m].
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from ipclab.control.gains import (
    TUNING_RULES,
    Controller,
    controllers,
)
from ipclab.control.pid import GAIN_PRESETS, waypoints_to_control
from ipclab.control.vehicle import CRUISE_SPEED, DT, VehicleState, step
from ipclab.control.whill import WHILL_C2, WhillC2
from ipclab.route.geodesy import direction_to_heading, east_north_to_ego

WAYPOINT_PERIOD = 1.0  # the model's waypoints are 1, 2 and 3 s ahead (paper Sec. III-B) [s]
WAYPOINT_COUNT = 3  # waypoints per prediction (paper Sec. III-A, Fig. 2) [-]
ROUTE_STRAIGHT = 20.0  # straight legs of the test route before and after the turn [m]
ROUTE_TURN_RADIUS = 4.0  # radius of its 90 deg left turn, a campus path corner [m]
ROUTE_POINT_SPACING = 0.05  # distance between the points of the route polyline [m]

# --- The route ----------------------------------------------------------------------------------------------


def turn_route(straight: float = ROUTE_STRAIGHT, radius: float = ROUTE_TURN_RADIUS,
               spacing: float = ROUTE_POINT_SPACING) -> np.ndarray:
    """The test route: north from the origin, a 90 deg left turn, then west, as a dense polyline.

    Parameters
    ----------
    straight : float
        Length of each straight leg [m], > 0.
    radius : float
        Radius of the turn [m]; 0 = a sharp corner.
    spacing : float
        Distance between consecutive points [m] (about; the legs and the arc are divided evenly).

    Returns
    -------
    ndarray, shape (M, 2)
        East, north [m]; it ends at (-(straight + radius), straight + radius).
    """
    if not (straight > 0 and radius >= 0 and spacing > 0):
        raise ValueError(f"need straight > 0, radius >= 0, spacing > 0; got {straight}, {radius}, {spacing}")
    leg = np.linspace(0.0, straight, max(2, math.ceil(straight / spacing) + 1))
    first = np.stack([np.zeros_like(leg), leg], axis=1)
    angle = np.linspace(0.0, math.pi / 2, max(2, math.ceil(radius * math.pi / 2 / spacing) + 1))[1:]
    arc = np.stack([-radius * (1 - np.cos(angle)), straight + radius * np.sin(angle)], axis=1)
    corner = np.array([-radius, straight + radius])
    second = corner + np.stack([-leg[1:], np.zeros(leg.size - 1)], axis=1)
    return np.concatenate([first, arc, second]) if radius > 0 else np.concatenate([first, second])


def _segments(route: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distinct nodes (K, 2), segment vectors (K-1, 2) and lengths (K-1,) of a route polyline."""
    route = np.asarray(route, dtype=float)
    if route.ndim != 2 or route.shape[1] != 2 or route.shape[0] < 2 or not np.isfinite(route).all():
        raise ValueError(f"route must be a finite polyline of shape (M, 2) with M >= 2, got {route.shape}")
    keep = np.concatenate([[True], np.linalg.norm(np.diff(route, axis=0), axis=1) > 0])
    nodes = route[keep]  # repeated points dropped
    if nodes.shape[0] < 2:
        raise ValueError("route must contain at least two distinct points")
    vec = np.diff(nodes, axis=0)
    return nodes, vec, np.linalg.norm(vec, axis=1)


def _nearest(points: np.ndarray, route: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance (positive = left of the route) and arc length of each point's nearest route point."""
    nodes, vec, lengths = _segments(route)
    start = nodes[:-1]
    rel = points[:, None, :] - start[None, :, :]  # (N, S, 2)
    t = np.clip(np.einsum("nsk,sk->ns", rel, vec) / lengths**2, 0.0, 1.0)
    offset = rel - t[..., None] * vec[None]
    dist = np.linalg.norm(offset, axis=2)
    best = np.argmin(dist, axis=1)
    rows = np.arange(points.shape[0])
    cross = vec[best, 0] * offset[rows, best, 1] - vec[best, 1] * offset[rows, best, 0]
    arc = np.concatenate([[0.0], np.cumsum(lengths)])
    return np.where(cross >= 0, 1.0, -1.0) * dist[rows, best], arc[best] + t[rows, best] * lengths[best]


def cross_track_error(points: np.ndarray, route: np.ndarray) -> np.ndarray:
    """Signed distance of each point to the nearest point of the route polyline.

    Parameters
    ----------
    points : ndarray, shape (N, 2)
        East, north [m].
    route : ndarray, shape (M, 2)
        Route polyline, east, north [m], in driving order.

    Returns
    -------
    ndarray, shape (N,)
        Cross-track error [m], positive = left of the driving direction.
    """
    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 2 or not np.isfinite(points).all():
        raise ValueError(f"points must be finite with shape (N, 2), got {points.shape}")
    return _nearest(points, route)[0]


def route_waypoints(route: np.ndarray, state: VehicleState, spacing: float,
                    count: int = WAYPOINT_COUNT) -> np.ndarray:
    """The route points ``spacing``, 2 ``spacing``, ... further along than the vehicle, in its ego frame.

    These are the waypoints a perfect DeepIPCv2 would predict: where the vehicle should be 1, 2, 3 s ahead
    (``spacing`` = speed x 1 s), measured along the route from the vehicle's nearest point on it and clamped
    to its end.

    Parameters
    ----------
    route : ndarray, shape (M, 2)
        Route polyline, east, north [m].
    state : VehicleState
        Pose of the vehicle.
    spacing : float
        Arc length between waypoints [m], > 0.
    count : int
        Number of waypoints, >= 1.

    Returns
    -------
    ndarray, shape (count, 2)
        Ego frame, x right, y forward [m].
    """
    if not (math.isfinite(spacing) and spacing > 0) or int(count) != count or count < 1:
        raise ValueError(f"need spacing > 0 [m] and an integer count >= 1, got {spacing=}, {count=}")
    nodes, _, lengths = _segments(route)
    s0 = _nearest(state.position[None], nodes)[1][0]
    arc = np.concatenate([[0.0], np.cumsum(lengths)])
    s = np.minimum(s0 + spacing * np.arange(1, int(count) + 1), arc[-1])
    world = np.stack([np.interp(s, arc, nodes[:, 0]), np.interp(s, arc, nodes[:, 1])], axis=1)
    rel = world - state.position
    return np.stack(east_north_to_ego(rel[:, 0], rel[:, 1], state.heading), axis=1)  # Eq. 12


# --- The closed-loop drive ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class TrackingResult:
    """Trajectory of a closed-loop drive, one row per control period.

    Attributes
    ----------
    time, xy : ndarray, shape (N,) and (N, 2)
        Time since the start [s] and position east, north [m].
    heading, speed : ndarray, shape (N,)
        Heading counter-clockwise from north [rad] and forward speed v [m/s].
    steering, throttle : ndarray, shape (N,)
        Commands applied from that instant, in [-1, 1] and [0, 1].
    cross_track : ndarray, shape (N,)
        Signed cross-track error [m], positive = left of the route.
    """

    time: np.ndarray
    xy: np.ndarray
    heading: np.ndarray
    steering: np.ndarray
    throttle: np.ndarray
    speed: np.ndarray
    cross_track: np.ndarray

    @property
    def rms(self) -> float:
        """Root-mean-square cross-track error [m]."""
        return float(np.sqrt(np.mean(self.cross_track**2)))

    @property
    def max(self) -> float:
        """Largest absolute cross-track error [m]."""
        return float(np.max(np.abs(self.cross_track)))


def track_route(steer_pid: Controller, throttle_pid: Controller, route: np.ndarray | None = None,
                params: WhillC2 = WHILL_C2, dt: float = DT, speed: float = CRUISE_SPEED,
                lateral_offset: float = 0.0, delay_frames: int = 0) -> TrackingResult:
    """Drive the nonlinear unicycle along ``route`` with the PID branch of Algorithm 1.

    Every ``dt`` the waypoints are the route points 1, 2 and 3 s ahead at ``speed``
    ([route_waypoints][ipclab.control.tracking.route_waypoints]), [ipclab.control.pid.waypoints_to_control][]
    turns them into steering and throttle, and [ipclab.control.vehicle.step][] holds them for ``dt``. The
    vehicle starts at the route's first point, ``lateral_offset`` m to its right, facing along it at
    ``speed``; the drive ends when the last waypoint would run past the end of the route (or after 4 times the
    nominal driving time).

    Parameters
    ----------
    steer_pid, throttle_pid : WindowPID or StandardPID
        Fresh controllers (they are stepped, and keep their state).
    route : ndarray, shape (M, 2), optional
        East, north [m]; default [turn_route][ipclab.control.tracking.turn_route].
    params : WhillC2
    dt : float
        Control period [s].
    speed : float
        Speed the waypoints are spaced for, and the initial speed [m/s].
    lateral_offset : float
        Start this far right of the route [m].
    delay_frames : int
        Control periods between a measurement and its command acting (0: the simulator's loop; 1: a robot
        whose network needs most of a period); the first ``delay_frames`` periods hold steering 0 and the
        initial throttle 1.

    Returns
    -------
    TrackingResult
        The trajectory and its cross-track error (``.rms``, ``.max`` [m]).
    """
    route = turn_route() if route is None else np.asarray(route, dtype=float)
    if int(delay_frames) != delay_frames or delay_frames < 0:
        raise ValueError(f"delay_frames must be an integer >= 0, got {delay_frames!r}")
    if not (np.isfinite([dt, speed, lateral_offset]).all() and dt > 0 and speed > 0):
        raise ValueError(f"need finite dt > 0 [s], speed > 0 [m/s] and lateral_offset [m]; "
                         f"got {dt=}, {speed=}, {lateral_offset=}")
    nodes, vec, lengths = _segments(route)
    spacing = speed * WAYPOINT_PERIOD
    total = float(np.sum(lengths))
    if total <= WAYPOINT_COUNT * spacing:
        raise ValueError(f"route is {total:.3g} m long; a drive at {speed} m/s needs more than "
                         f"{WAYPOINT_COUNT * spacing:.3g} m (its waypoints reach {WAYPOINT_COUNT} s ahead)")
    direction = vec[0] / lengths[0]
    start = nodes[0] + lateral_offset * np.array([direction[1], -direction[0]])
    w = speed / params.wheel_radius
    state = VehicleState(start[0], start[1], float(direction_to_heading(*direction)), w, w, params)
    rows = []
    pending = deque([(0.0, 1.0)] * int(delay_frames))  # commands computed, not yet acting
    for k in range(int(4 * total / (speed * dt))):
        s0 = _nearest(state.position[None], nodes)[1][0]
        if s0 + WAYPOINT_COUNT * spacing > total:
            break
        waypoints = route_waypoints(nodes, state, spacing)
        control = waypoints_to_control(waypoints, np.array([state.w_l, state.w_r]), steer_pid, throttle_pid,
                                       params.wheel_radius)
        pending.append((control.steering, control.throttle))
        steering, throttle = pending.popleft()
        rows.append((k * dt, state.x, state.y, state.heading, steering, throttle, state.v))
        state = step(state, steering, throttle, dt, params)
    data = np.array(rows)
    return TrackingResult(data[:, 0], data[:, 1:3], data[:, 3], data[:, 4], data[:, 5], data[:, 6],
                       cross_track_error(data[:, 1:3], nodes))


def compare_gains(names: tuple[str, ...] | None = None, params: WhillC2 = WHILL_C2,
                   route: np.ndarray | None = None, lateral_offset: float = 0.0,
                   dt: float = DT) -> dict[str, TrackingResult]:
    """Drive the nonlinear WHILL along the route ([track_route][ipclab.control.tracking.track_route]) once per
    gain set.

    Parameters
    ----------
    names : tuple of str, optional
        Presets and Ziegler-Nichols rules ([controllers][ipclab.control.gains.controllers]); default
        all presets and ``TUNING_RULES``.
    params, route, lateral_offset, dt
        As in [track_route][ipclab.control.tracking.track_route] (default route:
        [turn_route][ipclab.control.tracking.turn_route], the 90 deg turn).

    Returns
    -------
    dict
        name -> [TrackingResult][ipclab.control.tracking.TrackingResult] (``.rms``, ``.max`` cross-track error
        [m]).
    """
    names = tuple(GAIN_PRESETS) + TUNING_RULES if names is None else names
    pairs = {name: controllers(name, params, dt) for name in names}  # unknown names fail first
    return {name: track_route(*pids, route=route, params=params, dt=dt, lateral_offset=lateral_offset)
            for name, pids in pairs.items()}
