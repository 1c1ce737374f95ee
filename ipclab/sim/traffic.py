"""Traffic of the simulated campus: what changes between the paper's noon, evening and night recordings.

LiDAR does not care about light, so the conditions differ by traffic (paper Section III-B; its model did best
at night, with the fewest road users): ``DENSITY`` sets how many cars, pedestrians and bicyclists move
and how full the parking lots and bicycle racks are, dense at noon, medium in the evening, sparse at night.
The numbers live in [ipclab.sim.density][].

Behaviour, kept simple and safe for the ego vehicle (the WHILL):

- Cars and trucks follow lane centrelines through intersections (random turns, no U-turns) at campus speeds.
  They brake for whatever is on their path ahead (the ego, other vehicles, crossing pedestrians) and never
  move into the ego's clearance circle, so a collision can only be the ego's own doing.
- Pedestrians and bicyclists go back and forth along sidewalks (Japanese bicyclists ride there too).
- Crossing pedestrians wait beside a zebra crossing and start across only while the ego is more than
  ``CROSS_CLEARANCE`` away; once on the road they keep walking, so the ego has to wait for them. Half of
  them (``CROSS_EAGER``) step out as soon as the ego comes within ``CROSS_EAGER_RANGE``, as people
  do at a zebra crossing where they have the right of way: that is when the expert has to stop.

Shapes and labels of the actors live in [ipclab.sim.actors][] (moving labels while they move).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, fields

import numpy as np

from ipclab.sim.actors import MOVING_SPEED, SHAPES, Actor, footprints, pose_on, shapes
from ipclab.sim.density import DENSITY, TrafficDensity
from ipclab.sim.geometry import Primitives, polyline_arclength, resample
from ipclab.sim.roads import ROAD_HALF_WIDTH, SIDEWALK_WIDTH, TRIM, connector, next_lanes, offset_polyline

CAR_SPEED = (4.0, 7.0)  # [m/s] campus driving, 15-25 km/h
WALK_SPEED = (1.0, 1.5)  # [m/s]
BIKE_SPEED = (2.5, 4.0)  # [m/s]
CAR_ACCEL, CAR_DECEL = 1.5, 3.0  # [m/s^2]
CAR_GAP = 3.0  # [m] bumper gap a car keeps to what is ahead on its path
CAR_LOOKAHEAD = 25.0  # [m] how far along its path a car looks
EGO_OFFSET, EGO_RADIUS = 0.25, 0.75  # [m] ego clearance circle: centre ahead of the pose point, radius
SPAWN_CLEARANCE = 15.0  # [m] no moving actor starts this close to the ego
CROSS_CLEARANCE = 4.5  # [m] a crossing pedestrian starts only while the ego is farther than this
CROSS_WAIT = (4.0, 15.0)  # [s] a crossing pedestrian's wait on the kerb
CROSS_EAGER = 0.5  # probability that a waiting pedestrian steps out when the ego approaches
CROSS_EAGER_RANGE = 9.0  # [m] ... closer than this (and farther than CROSS_CLEARANCE)
SIDEWALK_CENTRE = ROAD_HALF_WIDTH + SIDEWALK_WIDTH / 2  # [m] from the road centreline
__all__ = ["DENSITY", "MOVING_SPEED", "SHAPES", "Actor", "PathObstacle", "Traffic", "TrafficDensity",
           "path_obstacle"]


class Traffic:
    """All actors of one recording. ``Traffic(world, "noon", seed, ego=pose)``; then
    [step][ipclab.sim.traffic.Traffic.step] at 4 Hz."""

    def __init__(self, world, condition: str = "noon", seed: int = 0, ego=None):
        group = condition.rstrip("0123456789")
        if group not in DENSITY:
            raise ValueError(f"condition must be noon, evening or night (optionally + digit), "
                             f"got {condition!r}")
        self.world, self.condition, self.seed, self.time = world, condition, int(seed), 0.0
        self._rng = np.random.default_rng([world.seed, self.seed, list(DENSITY).index(group), 17])
        dens, rng = DENSITY[group], self._rng
        km = world.road_length / 1000.0
        self.actors: list[Actor] = []
        self._shapes: tuple | None = None  # (actors' state, their Primitives): the LiDAR and camera share it
        ego_xy = None if ego is None else np.asarray(ego, float)[:2]
        for x, y, h in world.parking_slots:
            if rng.random() < dens.parking_occupancy:
                self._add("car", x, y, h)
        for x, y, h in world.bicycle_slots:
            if rng.random() < dens.bicycle_occupancy:
                self._add("bicycle", x, y, h)
        for _ in range(rng.poisson(dens.cars_per_km * km)):
            self._spawn_car(rng, ego_xy, "truck" if rng.random() < dens.truck_fraction else "car")
        for kind, n, speed in (("person", dens.pedestrians_per_km, WALK_SPEED),
                               ("bicyclist", dens.bicyclists_per_km, BIKE_SPEED)):
            for _ in range(rng.poisson(n * km)):
                self._spawn_sidewalk(rng, ego_xy, kind, speed)
        for x, y, h, _ in world.crossings:
            if rng.random() < dens.crossing_fraction:
                side = rng.choice([-1.0, 1.0])
                left = np.array([-np.cos(h), -np.sin(h)])
                across = side * SIDEWALK_CENTRE * left
                track = np.array([[x, y] - across, [x, y] + across])
                a = self._add("person", *track[0], 0.0, "crossing", track, rng.uniform(*WALK_SPEED))
                a.heading = pose_on(track, a.s_track, 0.0)[2]
                a.wait, a.eager = rng.uniform(*CROSS_WAIT), bool(rng.random() < CROSS_EAGER)

    # -- construction ----------------------------------------------------------------------------------------
    def _add(self, kind, x, y, h, role="parked", track=None, v_des=0.0) -> Actor:
        length, width, height, _, _, materials = SHAPES[kind]
        rng = self._rng
        if kind == "car":
            length, width = length + rng.uniform(-0.4, 0.4), width + rng.uniform(-0.1, 0.1)
        a = Actor(kind, float(x), float(y), float(h), 0.0, length, width, height,
                  materials[int(rng.integers(len(materials)))], len(self.actors) + 1, role, track,
                  v_des=v_des)
        self.actors.append(a)
        return a

    def add_parked(self, kind: str, x: float, y: float, heading: float) -> Actor:
        """Add a standing vehicle or object of ``kind`` (a ``ipclab.sim.actors.SHAPES`` key).

        Centred at (x, y) [m], long axis along ``heading`` [rad CCW from north]; it never moves (a stopped
        truck, a parked car).
        """
        if kind not in SHAPES:
            raise ValueError(f"kind must be one of {sorted(SHAPES)}, got {kind!r}")
        return self._add(kind, x, y, heading)

    def add_crossing(self, start: np.ndarray, end: np.ndarray, speed: float, eager: bool = True,
                     wait: float = 1e9) -> Actor:
        """Add a pedestrian who waits at ``start`` (x, y) [m] and walks to ``end`` at ``speed`` [m/s].

        With ``eager`` the pedestrian steps out as soon as the ego comes within ``CROSS_EAGER_RANGE`` (and is
        farther than ``CROSS_CLEARANCE``); otherwise after ``wait`` seconds.
        """
        track = np.array([start, end], dtype=np.float64)
        if track.shape != (2, 2) or not np.all(np.isfinite(track)) or not speed > 0:
            raise ValueError(f"start and end must be finite (x, y) points and speed > 0, got {track}, "
                             f"{speed}")
        a = self._add("person", *track[0], 0.0, "crossing", track, float(speed))
        a.heading = pose_on(track, a.s_track, 0.0)[2]
        a.wait, a.eager = float(wait), bool(eager)
        return a

    def _spawn_car(self, rng, ego_xy, kind) -> None:
        lanes = self.world.lanes
        for _ in range(20):
            lane = lanes[int(rng.integers(len(lanes)))]
            s = rng.uniform(0.0, lane.length)
            x, y, h = pose_on(lane.xy, lane.s, s)
            if ego_xy is not None and np.hypot(x - ego_xy[0], y - ego_xy[1]) < SPAWN_CLEARANCE:
                continue
            if any(not b.parked and b.kind in ("car", "truck") and np.hypot(b.x - x, b.y - y) < 12.0
                   for b in self.actors):
                continue
            a = self._add(kind, x, y, h, "lane", lane.xy.copy(), rng.uniform(*CAR_SPEED))
            a.lane, a.s, a.speed = lane.index, s, a.v_des
            return

    def _spawn_sidewalk(self, rng, ego_xy, kind, speed) -> None:
        k = int(rng.integers(len(self.world.road_polylines)))
        line = self.world.road_polylines[k]
        side = rng.choice([-1.0, 1.0])
        walk = resample(offset_polyline(line, side * SIDEWALK_CENTRE), 1.0)
        s_walk = polyline_arclength(walk)
        end = TRIM + SIDEWALK_WIDTH
        keep = (s_walk > end) & (s_walk < s_walk[-1] - end)
        if keep.sum() < 4:
            return
        walk = walk[keep]
        s_walk = polyline_arclength(walk)
        s = rng.uniform(0.0, s_walk[-1])
        direction = rng.choice([-1.0, 1.0])
        x, y, h = pose_on(walk, s_walk, s, direction)
        if ego_xy is not None and np.hypot(x - ego_xy[0], y - ego_xy[1]) < 3.0:
            return
        a = self._add(kind, x, y, h, "sidewalk", walk, rng.uniform(*speed))
        a.s, a.direction, a.speed = s, direction, a.v_des

    def copy(self) -> Traffic:
        """An independent copy (same world object)."""
        world, self.world = self.world, None
        try:
            out = copy.deepcopy(self)
        finally:
            self.world = world
        out.world = world
        return out

    # -- stepping --------------------------------------------------------------------------------------------
    def step(self, dt: float = 0.25, ego=None) -> None:
        """Advance every moving actor by ``dt`` seconds; ``ego`` = (x, y, heading) of the WHILL or None."""
        if not (dt > 0 and np.isfinite(dt)):
            raise ValueError(f"dt must be a positive number of seconds, got {dt}")
        ego_c = None
        if ego is not None:
            ex, ey, eh = (float(v) for v in ego)
            ego_c = np.array([ex - EGO_OFFSET * np.sin(eh), ey + EGO_OFFSET * np.cos(eh)])
        vehicles = [a for a in self.actors if a.role == "lane"]
        crossers = [a for a in self.actors if a.role == "crossing"]
        for a in vehicles:
            self._drive(a, dt, ego_c, vehicles, crossers)
        for a in crossers:
            self._cross(a, dt, ego_c)
        for a in self.actors:
            if a.role == "sidewalk":
                self._walk(a, dt)
        self.time += dt

    def _extend(self, a: Actor) -> None:
        lanes = self.world.lanes
        lane = lanes[a.lane]
        options = next_lanes(lanes, lane)
        nxt = options[int(self._rng.integers(len(options)))]
        xy, _ = connector(lane, nxt)
        keep = a.s_track >= a.s - 10.0
        a.s -= a.s_track[np.argmax(keep)]
        a.track = np.vstack([a.track[keep], xy, nxt.xy])
        a.s_track = polyline_arclength(a.track)
        a.lane = nxt.index

    def _drive(self, a: Actor, dt: float, ego_c, vehicles, crossers) -> None:
        while a.s_track[-1] - a.s < CAR_LOOKAHEAD + 10.0:
            self._extend(a)
        s_tr = a.s_track
        # only the path beyond the bumper counts: what is beside the car's body is not in its way
        ahead = (s_tr > a.s + 0.5 * a.length - 0.2) & (s_tr <= a.s + CAR_LOOKAHEAD)
        pts, s_pts = a.track[ahead], s_tr[ahead]
        gap = np.inf
        obstacles = [b for b in vehicles if b is not a] + [c for c in crossers if c.moving]
        if obstacles:
            prims = footprints(obstacles)
            near = np.hypot(prims.cx - a.x, prims.cy - a.y) < CAR_LOOKAHEAD + 5.0
            obstacles = [b for b, keep in zip(obstacles, near) if keep]
            prims = prims.select(near)
        if obstacles:
            dist = prims.distance_to(pts[:, 0], pts[:, 1])  # (S, M)
            blocked = dist < 0.5 * a.width + 0.3
            for j in np.flatnonzero(blocked.any(axis=0)):
                b = obstacles[j]
                if b.kind in ("car", "truck") and self._yields_to(b, a):
                    continue  # mutual: the other one waits
                gap = min(gap, s_pts[np.argmax(blocked[:, j])] - a.s - 0.5 * a.length)
        if ego_c is not None:
            d_ego = np.hypot(pts[:, 0] - ego_c[0], pts[:, 1] - ego_c[1])
            hit = d_ego < 0.5 * a.width + EGO_RADIUS + 0.5
            if hit.any():
                gap = min(gap, s_pts[np.argmax(hit)] - a.s - 0.5 * a.length)
        v_cap = np.sqrt(2.0 * CAR_DECEL * max(gap - CAR_GAP, 0.0)) if np.isfinite(gap) else a.v_des
        v = float(np.clip(min(a.v_des, v_cap), 0.0, a.speed + CAR_ACCEL * dt))
        s_new = a.s + v * dt
        x, y, h = pose_on(a.track, s_tr, s_new)
        if ego_c is not None and v > 0:
            probe = footprints([a], np.array([x, y, h]))
            if probe.distance_to(ego_c[:1], ego_c[1:])[0, 0] < EGO_RADIUS + 0.2:
                v, s_new, (x, y, h) = 0.0, a.s, (a.x, a.y, a.heading)  # never drive into the ego
        a.s, a.speed, a.x, a.y, a.heading = s_new, v, x, y, h

    def _yields_to(self, b: Actor, a: Actor) -> bool:
        """Tie-break for two vehicles that see each other on their paths: the later-created one waits."""
        if b.instance > a.instance:
            return False
        s_b = b.s_track
        ahead = (s_b > b.s + 0.5 * b.length - 0.2) & (s_b <= b.s + CAR_LOOKAHEAD)
        d = footprints([a]).distance_to(b.track[ahead, 0], b.track[ahead, 1])
        return bool(np.any(d < 0.5 * b.width + 0.3))

    def _walk(self, a: Actor, dt: float) -> None:
        s_tr = a.s_track
        s = a.s + a.direction * a.v_des * dt
        if s < 0.0 or s > s_tr[-1]:
            a.direction = -a.direction
            s = float(np.clip(s, 0.0, s_tr[-1]))
        a.s, a.speed = s, a.v_des
        a.x, a.y, a.heading = pose_on(a.track, s_tr, s, a.direction)

    def _cross(self, a: Actor, dt: float, ego_c) -> None:
        s_tr = a.s_track
        at_kerb = a.s <= 0.0 or a.s >= s_tr[-1]
        if at_kerb and a.speed == 0.0:
            a.wait -= dt
            d_ego = np.inf if ego_c is None else float(np.hypot(*(ego_c - a.track.mean(axis=0))))
            go = a.wait <= 0 or (a.eager and d_ego < CROSS_EAGER_RANGE)
            if not go or d_ego <= CROSS_CLEARANCE:
                return
            a.direction = 1.0 if a.s <= 0.0 else -1.0
        s = a.s + a.direction * a.v_des * dt
        if s <= 0.0 or s >= s_tr[-1]:  # arrived: wait on this kerb
            s, a.speed, a.wait = float(np.clip(s, 0.0, s_tr[-1])), 0.0, self._rng.uniform(*CROSS_WAIT)
            a.eager = bool(self._rng.random() < CROSS_EAGER)
        else:
            a.speed = a.v_des
        a.s = s
        a.x, a.y, a.heading = pose_on(a.track, s_tr, s, a.direction)

    # -- queries ---------------------------------------------------------------------------------------------
    def predict(self, t: float, index: np.ndarray | None = None) -> np.ndarray:
        """(n, 3) x, y, heading of the actors ``index`` (default all) after ``t`` s at their current speed
        along their tracks."""
        index = np.arange(len(self.actors)) if index is None else np.asarray(index, dtype=np.intp)
        out = np.empty((len(index), 3))
        for row, i in enumerate(index):
            a = self.actors[i]
            if a.track is None or a.speed <= MOVING_SPEED or t == 0:
                out[row] = a.x, a.y, a.heading
                continue
            s = float(np.clip(a.s + a.direction * a.speed * t, 0.0, a.s_track[-1]))
            out[row] = pose_on(a.track, a.s_track, s, a.direction)
        return out

    def state_arrays(self) -> dict[str, np.ndarray]:
        """Actor states as arrays (n,): x, y, heading, speed, length, width, height, label, moving."""
        keys = ("x", "y", "heading", "speed", "length", "width", "height")
        out = {k: np.array([getattr(a, k) for a in self.actors], dtype=float) for k in keys}
        out["label"] = np.array([a.label for a in self.actors], dtype=np.uint32)
        out["moving"] = out["speed"] > MOVING_SPEED
        return out

    def primitives(self) -> Primitives:
        """Current footprints of every actor for the LiDAR and the camera (cars: body + cabin; trucks: cab +
        box). The same read-only arrays come back until an actor moves, is added or changes."""
        state = tuple((a.kind, a.x, a.y, a.heading, a.length, a.width, a.height, a.material, a.instance,
                       a.label) for a in self.actors)
        cached = getattr(self, "_shapes", None)  # None also for a Traffic made without __init__
        if cached is None or cached[0] != state:
            prims = shapes(self.actors)
            for f in fields(prims):
                getattr(prims, f.name).setflags(write=False)
            self._shapes = (state, prims)
        return self._shapes[1]

    def collides(self, x: float, y: float, heading: float, length: float, width: float) -> bool:
        """Whether an oriented rectangle (centre x, y [m]) touches any actor."""
        if not self.actors:
            return False
        return bool(np.any(footprints(self.actors).overlaps_rectangle(x, y, heading, length, width)))

    def counts(self) -> dict[str, int]:
        """Number of actors per kind, parked ones as "parked-<kind>"."""
        out: dict[str, int] = {}
        for a in self.actors:
            key = f"parked-{a.kind}" if a.parked else a.kind
            out[key] = out.get(key, 0) + 1
        return out


@dataclass(frozen=True)
class PathObstacle:
    """The first obstacle on a path: ``distance`` along the path [m], its kind, raw label, speed [m/s] and
    index in ``traffic.actors`` (-1 for a static object)."""

    distance: float
    kind: str
    label: int
    speed: float
    index: int


def path_obstacle(world, traffic: Traffic | None, path: np.ndarray, half_width: float,
                  max_distance: float = 20.0, horizon: float = 3.0,
                  height: float = 1.9) -> PathObstacle | None:
    """First obstacle in a corridor of ``half_width`` m around ``path`` (K >= 2, 2) world xy, from its start.

    Counted: static objects whose bottom is below ``height`` m, parked actors, and moving actors where they
    are now and where they will be after 0.5, 1, ..., ``horizon`` s moving along their own tracks
    ([Traffic.predict][ipclab.sim.traffic.Traffic.predict]). Actors behind the start of the path (more than
    0.5 m back along its initial direction) are ignored: they follow the ego, they are not in its way.

    Returns
    -------
    PathObstacle or None
    """
    path = np.asarray(path, float)
    if path.ndim != 2 or path.shape[1] != 2 or len(path) < 2 or not np.all(np.isfinite(path)):
        raise ValueError(f"path must be a finite (K >= 2, 2) array, got shape {path.shape}")
    s = polyline_arclength(path)
    pts = resample(path[s <= max_distance + 1e-9] if np.sum(s <= max_distance) >= 2 else path[:2], 0.25)
    s_pts = polyline_arclength(pts)
    best: PathObstacle | None = None
    centre = pts.mean(axis=0)
    reach = 0.5 * s_pts[-1] + half_width + 1.0
    static = world.static_primitives.near(centre[0], centre[1], reach + 10.0)
    static = static.select(static.z0 < height)
    if len(static):
        hit = static.distance_to(pts[:, 0], pts[:, 1]) < half_width
        if hit.any():
            rows = np.flatnonzero(hit.any(axis=1))
            j = int(np.argmax(hit[rows[0]]))
            best = PathObstacle(float(s_pts[rows[0]]), "static", int(static.label[j]), 0.0, -1)
    if traffic is None or not traffic.actors:
        return best
    d0 = pts[min(2, len(pts) - 1)] - pts[0]
    d0 = d0 / max(np.hypot(*d0), 1e-9)
    actors = traffic.actors
    st = traffic.state_arrays()
    ahead = (st["x"] - pts[0, 0]) * d0[0] + (st["y"] - pts[0, 1]) * d0[1] > -0.5
    near = np.hypot(st["x"] - centre[0], st["y"] - centre[1]) < reach + 5.0 + st["speed"] * horizon
    for t in np.arange(0.0, horizon + 1e-9, 0.5):
        idx = np.flatnonzero(ahead & near & (st["moving"] | (t == 0)))
        if idx.size == 0:
            continue
        poses = traffic.predict(t, idx)
        hit = footprints([actors[i] for i in idx], poses).distance_to(pts[:, 0], pts[:, 1]) < half_width
        if hit.any():
            row = int(np.flatnonzero(hit.any(axis=1))[0])
            if best is None or s_pts[row] < best.distance:
                a_i = int(idx[np.argmax(hit[row])])
                a = actors[a_i]
                best = PathObstacle(float(s_pts[row]), a.kind, a.label, a.speed, a_i)
    return best
