"""The expert driver whose joystick the data set records (paper Section III-B: "expert driving records").

The paper's expert is a person with a joystick who follows GNSS route points 12 m apart (Section III-B),
keeps to the left lane (Japan), turns at intersections and waits for pedestrians and cars. This one does the
same with textbook parts:

1. [plan_path][ipclab.sim.expert.plan_path] recovers the lane-level path from the route points alone: each
   stretch of the piecewise-linear route is matched to the lane it runs along (close and parallel), and
   consecutive lanes are joined by the world's intersection connectors, so the expert knows the route only as
   the model does.
2. Lateral control is pure pursuit (Coulter, CMU-RI-TR-92-01, 1992): aim at the path point a lookahead
   L_d ahead; the arc through it has curvature kappa = 2 x_left / L_d^2, commanded as the yaw rate
   omega = v* kappa, i.e. steering = omega / max_yaw_rate (the WHILL's joystick x axis is a turn rate).
   Both wheels share one motor lag, so v and omega lag together and the commanded curvature holds while
   the speed changes.
3. Speed: the cruise speed, capped by the lateral acceleration on the path ahead (v = sqrt(a_lat / kappa)),
   by a comfortable stop before the first obstacle in a corridor around the path
   (`ipclab.sim.traffic.path_obstacle`: v = sqrt(2 a (d - gap))), and by a stop at the route's end. A car
   or truck only predicted to come where the WHILL already stands (closer than `COMMITTED_DISTANCE`)
   does not stop it: halted there, in the middle of a turn across the other lane, it would block that
   vehicle, which waits for it (`ipclab.sim.traffic`), for ever; a driver clears the crossing instead.
4. The hand on the stick: a first-order lag, rate limits, slow Ornstein-Uhlenbeck wander on both axes
   (seeded), and the joystick's quantisation to 1/100.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ipclab.control.vehicle import DT, VehicleState
from ipclab.control.whill import WHILL_C2, WhillC2
from ipclab.route.geodesy import east_north_to_ego, wrap_angle
from ipclab.sim.geometry import polyline_arclength, polyline_headings, resample
from ipclab.sim.roads import PATH_SPACING, connector, next_lanes
from ipclab.sim.traffic import path_obstacle

LANE_MATCH_DISTANCE = 1.0  # [m] a route sample belongs to a lane within this distance ...
LANE_MATCH_ANGLE = math.radians(25.0)  # ... and running within this angle of the route's direction
ROUTE_SAMPLE_STEP = 1.0  # [m] spacing of the samples taken along the route-point polyline
EGO_FRONT = 0.75  # [m] from the pose point (between the rear wheels) to the WHILL's front edge
EGO_HALF_WIDTH = 0.28  # [m] half the WHILL C2's 0.554 m width
COMMITTED_DISTANCE = EGO_FRONT  # [m] a vehicle predicted to cross the path this close is where the WHILL is
YIELDING_KINDS = ("car", "truck")  # road vehicles that stop for the WHILL in their way (ipclab.sim.traffic)


@dataclass(frozen=True)
class ExpertConfig:
    """How the expert drives; every number a comfortable wheelchair driver would choose.

    Attributes
    ----------
    cruise_speed : float
        Target speed on a free straight [m/s] (the paper's 1.25 m/s).
    lookahead_min, lookahead_time : float
        Pure-pursuit lookahead L_d = max(lookahead_min, lookahead_time * v) [m], [s].
    max_lateral_accel : float
        Speed cap in curves, v^2 kappa <= this [m/s^2].
    decel : float
        Comfortable deceleration for stops [m/s^2].
    stop_gap : float
        Clearance left in front of the WHILL when it stops for an obstacle [m].
    corridor_margin : float
        Clearance beside the WHILL an obstacle must leave to be passed without stopping [m].
    look_distance : float
        How far along the path obstacles are looked for [m].
    smoothing : float
        Time constant of the hand on the stick [s].
    steer_rate, throttle_rate_up, throttle_rate_down : float
        Largest change of each axis per second [1/s].
    steer_wander, throttle_wander : float
        Standard deviation of the Ornstein-Uhlenbeck wander on each axis [-].
    wander_time : float
        Correlation time of the wander [s].
    resolution : float
        Joystick step (the WHILL SDK takes integers -100..100).
    """

    cruise_speed: float = 1.25  # [m/s]
    lookahead_min: float = 2.0  # [m]
    lookahead_time: float = 1.6  # [s]
    max_lateral_accel: float = 0.35  # [m/s^2]
    decel: float = 0.5  # [m/s^2]
    stop_gap: float = 2.0  # [m]
    corridor_margin: float = 0.5  # [m]
    look_distance: float = 20.0  # [m]
    smoothing: float = 0.2  # [s]
    steer_rate: float = 2.0  # [1/s]
    throttle_rate_up: float = 0.8  # [1/s]
    throttle_rate_down: float = 2.0  # [1/s]
    steer_wander: float = 0.015  # [-]
    throttle_wander: float = 0.015  # [-]
    wander_time: float = 2.0  # [s]
    resolution: float = 0.01  # [-]


@dataclass(frozen=True)
class ExpertAction:
    """One decision of the expert.

    Attributes
    ----------
    steering, throttle : float
        Joystick output, [-1, 1] positive left and [0, 1].
    target_speed : float
        Speed the expert aims for [m/s].
    target : ndarray, shape (2,)
        The pure-pursuit aim point in the ego frame (x right, y forward) [m].
    obstacle : object or None
        The [ipclab.sim.traffic.PathObstacle][] it is slowing for, if any.
    progress : float
        Arc length of the path at the vehicle [m].
    """

    steering: float
    throttle: float
    target_speed: float
    target: np.ndarray
    obstacle: object
    progress: float


def _lane_match(world, samples: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """Index of the lane each route sample runs along, or -1 (intersections, corners cut by the chords)."""
    best = np.full(len(samples), -1)
    best_d = np.full(len(samples), LANE_MATCH_DISTANCE)
    for lane in world.lanes:
        d = np.hypot(samples[:, None, 0] - lane.xy[None, :, 0], samples[:, None, 1] - lane.xy[None, :, 1])
        k = np.argmin(d, axis=1)
        dist = d[np.arange(len(samples)), k]
        lane_dir = polyline_headings(lane.xy)[k]
        parallel = np.abs(wrap_angle(lane_dir - directions)) < LANE_MATCH_ANGLE
        better = parallel & (dist < best_d)
        best[better], best_d[better] = lane.index, dist[better]
    return best


def plan_path(world, lat: np.ndarray, lon: np.ndarray) -> np.ndarray:
    """The lane-centre path a driver reads from GNSS route points (module docstring, step 1).

    Parameters
    ----------
    world : ipclab.sim.world.World
    lat, lon : ndarray, shape (M,), M >= 2
        Route points [deg], in driving order.

    Returns
    -------
    ndarray, shape (K, 2)
        Path in the world frame [m], points ``ipclab.sim.roads.PATH_SPACING`` apart, from the lane point
        nearest the first route point to the one nearest the last.

    Raises
    ------
    ValueError
        If fewer than 2 points are given, or the points do not follow the lanes of this world.
    """
    lat, lon = np.asarray(lat, float), np.asarray(lon, float)
    if lat.ndim != 1 or lat.shape != lon.shape or len(lat) < 2:
        raise ValueError(f"route needs >= 2 points as equal-length 1-D lat/lon, got {lat.shape}, {lon.shape}")
    x, y = world.from_gnss(lat, lon)
    points = np.column_stack([np.atleast_1d(x), np.atleast_1d(y)])
    samples = resample(points, ROUTE_SAMPLE_STEP)
    seg = np.diff(samples, axis=0)
    directions = np.arctan2(-seg[:, 0], seg[:, 1])
    match = _lane_match(world, samples[:-1], directions)
    order = [int(m) for i, m in enumerate(match) if m >= 0 and (i == 0 or m != match[i - 1])]
    lanes = []
    for m in order:  # collapse repeats, keep lanes that were matched by at least two samples
        if (not lanes or lanes[-1] != m) and np.count_nonzero(match == m) >= 2:
            lanes.append(m)
    if not lanes:
        raise ValueError("route points do not run along any lane of this world (wrong area or origin?)")
    first, last = world.lanes[lanes[0]], world.lanes[lanes[-1]]
    head = tail = None
    if np.min(np.hypot(*(first.xy - points[0]).T)) > LANE_MATCH_DISTANCE:
        # The route starts at the end of a lane, just before an intersection: come in from the lane that
        # passes nearest its first point.
        entries = [np.vstack([m.xy, connector(m, first)[0]]) for m in world.lanes
                   if first in next_lanes(world.lanes, m)]
        if entries:
            head = min(entries, key=lambda e: np.min(np.hypot(*(e - points[0]).T)))
    if np.min(np.hypot(*(last.xy - points[-1]).T)) > LANE_MATCH_DISTANCE:
        # The route ends inside or just past an intersection: leave it the way that passes nearest its end.
        exits = [np.vstack([connector(last, n)[0], n.xy]) for n in next_lanes(world.lanes, last)]
        if exits:
            tail = min(exits, key=lambda e: np.min(np.hypot(*(e - points[-1]).T)))
    parts = []
    if head is not None:
        parts.append(head[np.argmin(np.hypot(*(head - points[0]).T)):])
    for i, m in enumerate(lanes):
        lane = world.lanes[m]
        xy = lane.xy
        if i == 0 and head is None:
            xy = xy[np.argmin(np.hypot(*(xy - points[0]).T)):]
        if i == len(lanes) - 1 and tail is None:
            xy = xy[: np.argmin(np.hypot(*(xy - points[-1]).T)) + 1]
        if i > 0:
            prev = world.lanes[lanes[i - 1]]
            if lane not in next_lanes(world.lanes, prev):
                raise ValueError(f"route points jump from lane {prev.index} to lane {m}, which do not meet "
                                 "at an intersection")
            parts.append(connector(prev, lane)[0])
        parts.append(xy)
    if tail is not None:
        parts.append(tail[: np.argmin(np.hypot(*(tail - points[-1]).T)) + 1])
    path = np.vstack([p for p in parts if len(p)])
    if len(path) < 2:
        raise ValueError("route points cover less than one path point")
    return resample(path, PATH_SPACING)


class Expert:
    """Drives a path with pure pursuit and a human hand on the joystick (see the module docstring).

    Parameters
    ----------
    path : ndarray, shape (K, 2)
        Lane-centre path in the world frame [m] ([plan_path][ipclab.sim.expert.plan_path], or a route's
        ``xy``).
    params : WhillC2
    config : ExpertConfig, optional
    seed : int or numpy.random.SeedSequence
        Seeds the wander: same seed, same joystick trace.
    """

    def __init__(self, path: np.ndarray, params: WhillC2 = WHILL_C2, config: ExpertConfig | None = None,
                 seed: int | np.random.SeedSequence = 0) -> None:
        path = np.asarray(path, dtype=np.float64)
        if path.ndim != 2 or path.shape[1] != 2 or len(path) < 2 or not np.all(np.isfinite(path)):
            raise ValueError(f"path must be a finite (K, 2) array with K >= 2, got shape {path.shape}")
        self.path = path
        self.s = polyline_arclength(path)
        headings = polyline_headings(path)
        ds = np.gradient(self.s)
        self.curvature = np.abs(np.gradient(np.unwrap(headings)) / np.maximum(ds, 1e-6))  # [1/m]
        self.params = params
        self.config = ExpertConfig() if config is None else config
        self._seed = seed
        self.reset()

    @classmethod
    def from_gnss(cls, world, lat: np.ndarray, lon: np.ndarray, **kwargs) -> Expert:
        """An expert for route points [deg] of ``world`` ([plan_path][ipclab.sim.expert.plan_path])."""
        return cls(plan_path(world, lat, lon), **kwargs)

    @property
    def length(self) -> float:
        """Path length [m]."""
        return float(self.s[-1])

    def reset(self) -> None:
        """Back to the start of the path with the stick centred."""
        seq = self._seed if isinstance(self._seed, np.random.SeedSequence) else np.random.SeedSequence(
            int(self._seed))
        self._rng = np.random.default_rng(seq)
        self._k = 0
        self.steering = 0.0
        self.throttle = 0.0
        self._wander = np.zeros(2)

    def _project(self, x: float, y: float) -> int:
        """Path index nearest (x, y), searched in a window ahead of the last one (paths may cross)."""
        lo, hi = max(self._k - 8, 0), min(self._k + 80, len(self.path))
        d = np.hypot(self.path[lo:hi, 0] - x, self.path[lo:hi, 1] - y)
        self._k = lo + int(np.argmin(d))
        return self._k

    def _point_at(self, s: float) -> np.ndarray:
        s = min(max(s, 0.0), self.length)
        return np.array([np.interp(s, self.s, self.path[:, 0]), np.interp(s, self.s, self.path[:, 1])])

    def target_speed(self, progress: float, obstacle) -> float:
        """Speed cap [m/s] from the curvature ahead, the obstacle (distance along the path) and the end."""
        c = self.config
        ahead = (self.s >= progress - 0.5) & (self.s <= progress + 3.0 + c.lookahead_time * c.cruise_speed)
        kappa = float(self.curvature[ahead].max()) if np.any(ahead) else 0.0
        v = min(c.cruise_speed, math.sqrt(c.max_lateral_accel / kappa) if kappa > 1e-6 else math.inf,
                self.params.max_yaw_rate * 0.8 / kappa if kappa > 1e-6 else math.inf)
        remaining = self.length - progress
        v = min(v, math.sqrt(2.0 * c.decel * max(remaining - 0.2, 0.0)))
        if obstacle is not None:
            free = obstacle.distance - EGO_FRONT - c.stop_gap
            v = min(v, math.sqrt(2.0 * c.decel * max(free, 0.0)))
        return v

    def act(self, state: VehicleState, world=None, traffic=None, dt: float = DT) -> ExpertAction:
        """Joystick output for the true state; looks for obstacles when ``world`` is given.

        Parameters
        ----------
        state : VehicleState
            The vehicle now (the expert sees the world as it is).
        world : World, optional
        traffic : Traffic, optional
            Actors to slow down for (``None``: only static objects count).
        dt : float
            Time until the next decision [s].

        Returns
        -------
        ExpertAction
        """
        c = self.config
        k = self._project(state.x, state.y)
        progress = float(self.s[k])
        obstacle = None
        if world is not None:
            ahead = self.path[(self.s >= progress) & (self.s <= progress + c.look_distance)]
            if len(ahead) >= 2:
                obstacle = path_obstacle(world, traffic, ahead, EGO_HALF_WIDTH + c.corridor_margin,
                                         max_distance=c.look_distance)
            if (obstacle is not None and obstacle.kind in YIELDING_KINDS
                    and obstacle.distance < COMMITTED_DISTANCE):  # module docstring, step 3
                obstacle = path_obstacle(world, traffic, ahead, EGO_HALF_WIDTH + c.corridor_margin,
                                         max_distance=c.look_distance, horizon=0.0)
        v_target = self.target_speed(progress, obstacle)
        lookahead = max(c.lookahead_min, c.lookahead_time * max(state.v, v_target))
        aim = self._point_at(progress + lookahead)
        ax, ay = east_north_to_ego(aim[0] - state.x, aim[1] - state.y, state.heading)
        ax, ay = float(ax), float(ay)
        dist2 = max(ax * ax + ay * ay, 1e-6)
        kappa = -2.0 * ax / dist2  # left of the vehicle is -x in the ego frame; positive = turn left
        v_ref = v_target if v_target > 0.05 else 0.0
        raw_steer = v_ref * kappa / self.params.max_yaw_rate
        if ay < 0.0 and v_ref > 0.0:  # aim point behind: turn towards it on the spot's tightest arc
            raw_steer = math.copysign(0.5, kappa)
        raw_throttle = v_target / self.params.max_speed

        phi = math.exp(-dt / c.wander_time)
        sigma = np.array([c.steer_wander, c.throttle_wander])
        self._wander = phi * self._wander + math.sqrt(1.0 - phi * phi) * sigma * self._rng.standard_normal(2)
        moving = v_target > 0.05
        raw_steer += self._wander[0] if moving else 0.0
        raw_throttle -= abs(self._wander[1]) if moving else 0.0

        alpha = 1.0 - math.exp(-dt / c.smoothing) if c.smoothing > 0 else 1.0
        self.steering = _approach(self.steering, raw_steer, alpha, c.steer_rate * dt, c.steer_rate * dt)
        self.throttle = _approach(self.throttle, raw_throttle, alpha, c.throttle_rate_up * dt,
                                  c.throttle_rate_down * dt)
        self.steering = float(np.clip(self.steering, -1.0, 1.0))
        self.throttle = float(np.clip(self.throttle, 0.0, 1.0))
        if not moving and self.throttle < 0.05:
            self.throttle = 0.0
        q = c.resolution
        steering = round(self.steering / q) * q if q > 0 else self.steering
        throttle = round(self.throttle / q) * q if q > 0 else self.throttle
        return ExpertAction(round(steering, 6), round(throttle, 6), v_target, np.array([ax, ay]), obstacle,
                            progress)


def _approach(value: float, target: float, alpha: float, up: float, down: float) -> float:
    """One step of a rate-limited first-order lag from ``value`` towards ``target``."""
    step = alpha * (target - value)
    return value + min(max(step, -down), up)
