"""The campus road network: intersections, roads, left-hand lanes and routes along them.

Roads are two-lane (one lane per direction) with ``ROAD_HALF_WIDTH``; Japan drives on the left, so each
lane centreline runs ``LANE_OFFSET`` to the left of the road centreline. Lanes stop ``TRIM`` metres
before an intersection centre; crossing an intersection follows a cubic Bezier connector from the end of the
incoming lane to the start of the outgoing one (a tight curve for a left turn, a wide one across the opposite
lane for a right turn, as in left-hand traffic).

A [Route][ipclab.sim.roads.Route] is the lane-centre polyline the expert drives; its GNSS route points are
12 m apart (paper Sec. III-B) via [ipclab.route.route_points.route_from_polyline][].
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ipclab.route.geodesy import wrap_angle
from ipclab.sim.geometry import polyline_arclength, polyline_headings, resample

ROAD_HALF_WIDTH = 3.0  # [m] two 3 m lanes, a typical Japanese campus road
LANE_OFFSET = 1.5  # [m] lane centreline left of the road centreline (left-hand traffic)
SIDEWALK_WIDTH = 2.0  # [m] on both sides of every road
TRIM = 4.5  # [m] lanes end this far from an intersection centre; connectors cross the intersection
PATH_SPACING = 0.5  # [m] vertex spacing of lane and route polylines
TURN_ANGLE = np.radians(30.0)  # heading change above which crossing an intersection counts as a turn
CURVE_AMPLITUDE = (5.0, 10.0)  # [m] sideways bulge of a curved road
CURVE_STEP = 2.0  # [m] vertex spacing of curved road centrelines (straight roads have just their two ends)
TURN_WEIGHTS = {"straight": 0.4, "left": 0.3, "right": 0.3}  # route random walk at intersections



def build_network(area, rng: np.random.Generator
                  ) -> tuple[np.ndarray, list[tuple[int, int]], list[np.ndarray]]:
    """Intersections, roads and road centrelines of an [Area][ipclab.sim.world.Area].

    Returns
    -------
    nodes : ndarray (N, 2) [m]; edges : list of (i, j); polylines : list of (K, 2) centrelines from i to j.
    Every node keeps at least two roads, so a route never meets a dead end.
    """
    cols, rows = area.cols, area.rows
    if cols < 2 or rows < 2:
        raise ValueError(f"an area needs at least 2 x 2 intersections, got {cols} x {rows}")
    gx, gy = np.meshgrid((np.arange(cols) - (cols - 1) / 2) * area.block[0],
                         (np.arange(rows) - (rows - 1) / 2) * area.block[1])
    local = np.stack([gx.ravel(), gy.ravel()], axis=1)
    local = local + rng.uniform(-area.jitter, area.jitter, local.shape)
    c, s = np.cos(area.rotation), np.sin(area.rotation)
    nodes = local @ np.array([[c, s], [-s, c]])
    idx = np.arange(cols * rows).reshape(rows, cols)
    edges = [(int(idx[j, i]), int(idx[j, i + 1])) for j in range(rows) for i in range(cols - 1)]
    edges += [(int(idx[j, i]), int(idx[j + 1, i])) for j in range(rows - 1) for i in range(cols)]
    n_drop = int(round(area.drop_fraction * len(edges)))
    for e in rng.permutation(len(edges)):
        if n_drop == 0:
            break
        trial = [edges[k] for k in range(len(edges)) if k != e and edges[k] is not None]
        deg = np.bincount(np.array(trial).ravel(), minlength=len(nodes))
        if deg.min() >= 2 and _connected(len(nodes), trial):
            edges[e] = None
            n_drop -= 1
    edges = [e for e in edges if e is not None]
    polylines = []
    for i, j in edges:
        a, b = nodes[i], nodes[j]
        length = float(np.hypot(*(b - a)))
        if rng.random() < area.curve_fraction:
            t = np.linspace(0.0, 1.0, max(int(length / CURVE_STEP), 2) + 1)
            normal = np.array([-(b - a)[1], (b - a)[0]]) / length
            amp = rng.uniform(*CURVE_AMPLITUDE) * rng.choice([-1.0, 1.0])
            # sin^2 bulge: zero slope at both intersections, so lanes meet them straight
            polylines.append(a + t[:, None] * (b - a) + (amp * np.sin(np.pi * t) ** 2)[:, None] * normal)
        else:
            polylines.append(np.stack([a, b]))
    return nodes, edges, polylines


def _connected(n: int, edges: list[tuple[int, int]]) -> bool:
    adj: dict[int, list[int]] = {k: [] for k in range(n)}
    for i, j in edges:
        adj[i].append(j)
        adj[j].append(i)
    seen, todo = {0}, [0]
    while todo:
        for m in adj[todo.pop()]:
            if m not in seen:
                seen.add(m)
                todo.append(m)
    return len(seen) == n


@dataclass(eq=False)
class Lane:
    """One driving direction of one road: the left-lane centreline from node ``start`` to node ``end``.

    Attributes
    ----------
    index, edge : indices into ``World.lanes`` and ``World.edges``; reverse : index of the opposite lane.
    xy : ndarray (K, 2) centreline, PATH_SPACING apart, trimmed TRIM m short of both intersections [m].
    s : ndarray (K,) arc length [m].
    """

    index: int
    edge: int
    start: int
    end: int
    reverse: int
    xy: np.ndarray
    s: np.ndarray = field(repr=False)

    @property
    def length(self) -> float:
        return float(self.s[-1])


def offset_polyline(xy: np.ndarray, offset: float) -> np.ndarray:
    """Shift a polyline ``offset`` m to its left (negative: right)."""
    h = polyline_headings(xy)
    return xy + offset * np.stack([-np.cos(h), -np.sin(h)], axis=1)


def _cut(xy: np.ndarray, s0: float, s1: float) -> np.ndarray:
    s = polyline_arclength(xy)
    inner = (s > s0) & (s < s1)
    ends = [np.array([[np.interp(v, s, xy[:, 0]), np.interp(v, s, xy[:, 1])]]) for v in (s0, s1)]
    return np.concatenate([ends[0], xy[inner], ends[1]])


def build_lanes(nodes: np.ndarray, edges: list[tuple[int, int]], polylines: list[np.ndarray]) -> list[Lane]:
    """Both lanes of every road (lane 2k runs i->j along edge k, lane 2k+1 runs j->i)."""
    lanes = []
    for k, ((i, j), line) in enumerate(zip(edges, polylines)):
        for d, (a, b, pl) in enumerate(((i, j, line), (j, i, line[::-1]))):
            off = offset_polyline(pl, LANE_OFFSET)
            cut = resample(_cut(off, TRIM, polyline_arclength(off)[-1] - TRIM), PATH_SPACING)
            lanes.append(Lane(2 * k + d, k, a, b, 2 * k + 1 - d, cut, polyline_arclength(cut)))
    return lanes


def connector(a: Lane, b: Lane) -> tuple[np.ndarray, str]:
    """Cubic Bezier from the end of lane ``a`` to the start of lane ``b`` across their intersection.

    Returns
    -------
    xy : ndarray (K, 2) points PATH_SPACING apart, excluding both lane end points [m].
    turn : "left", "right" or "straight" (heading change beyond +-30 deg; positive = left, CCW).
    """
    p0, p3 = a.xy[-1], b.xy[0]
    h0 = np.arctan2(-(a.xy[-1] - a.xy[-2])[0], (a.xy[-1] - a.xy[-2])[1])
    h3 = np.arctan2(-(b.xy[1] - b.xy[0])[0], (b.xy[1] - b.xy[0])[1])
    t0, t3 = np.array([-np.sin(h0), np.cos(h0)]), np.array([-np.sin(h3), np.cos(h3)])
    k = 0.4 * float(np.hypot(*(p3 - p0)))
    u = np.linspace(0.0, 1.0, 60)[:, None]
    bez = ((1 - u) ** 3 * p0 + 3 * (1 - u) ** 2 * u * (p0 + k * t0) + 3 * (1 - u) * u**2 * (p3 - k * t3)
           + u**3 * p3)
    xy = resample(bez, PATH_SPACING)[1:-1]
    dh = float(wrap_angle(h3 - h0))
    turn = "left" if dh > TURN_ANGLE else "right" if dh < -TURN_ANGLE else "straight"
    return xy, turn


def next_lanes(lanes: list[Lane], lane: Lane) -> list[Lane]:
    """Lanes leaving the end node of ``lane``, U-turn excluded."""
    return [m for m in lanes if m.start == lane.end and m.index != lane.reverse]


@dataclass(frozen=True)
class Route:
    """A drivable route: the lane-centre polyline of the expert.

    Attributes
    ----------
    name : str
    xy : ndarray (K, 2) lane-centre points PATH_SPACING (0.5 m) apart, world frame [m].
    turns : tuple of (s [m], "left" | "right" | "straight") for each intersection crossed (s at its middle).
    lanes : tuple of lane indices in driving order.
    origin : (lat, lon) degrees of the world frame.
    """

    name: str
    xy: np.ndarray
    turns: tuple[tuple[float, str], ...]
    lanes: tuple[int, ...]
    origin: tuple[float, float]

    @property
    def start_lane(self) -> int:
        return self.lanes[0]

    @property
    def s(self) -> np.ndarray:
        """(K,) arc length of each point [m]."""
        return polyline_arclength(self.xy)

    @property
    def length(self) -> float:
        return float(self.s[-1])

    @property
    def headings(self) -> np.ndarray:
        """(K,) path heading at each point, rad CCW from north."""
        return polyline_headings(self.xy)

    @property
    def start_pose(self) -> tuple[float, float, float]:
        """(x, y, heading) at the start of the route."""
        return float(self.xy[0, 0]), float(self.xy[0, 1]), float(self.headings[0])

    def route_points(self, spacing: float = 12.0) -> np.ndarray:
        """(M, 2) route points every ``spacing`` m of arc length, plus the end point
        ([ipclab.route.route_points.resample_polyline][])."""
        from ipclab.route.route_points import resample_polyline

        return resample_polyline(self.xy, spacing)

    def gnss(self, spacing: float = 12.0, method: str = "wgs84") -> tuple[np.ndarray, np.ndarray]:
        """GNSS route points (lat (M,), lon (M,)) degrees, ``spacing`` m apart (the paper's 12 m)."""
        from ipclab.route.route_points import route_from_polyline

        return route_from_polyline(self.xy, origin=self.origin, spacing=spacing, method=method)


def random_route(lanes: list[Lane], length: float, rng: np.random.Generator, name: str = "route",
                 origin: tuple[float, float] = (0.0, 0.0)) -> Route:
    """A random walk of ``length`` m over lanes: straight/left/right chosen with TURN_WEIGHTS at each
    intersection, no U-turns, lanes not repeated while an unused one is available. Starts at a random point
    of a random lane (at least 2 m before its end)."""
    if length <= 0:
        raise ValueError(f"length must be > 0 m, got {length}")
    lane = lanes[int(rng.integers(len(lanes)))]
    s0 = float(rng.uniform(0.0, max(lane.length - 2.0, 0.0)))
    parts = [lane.xy[lane.s >= s0]]
    total = lane.length - s0
    turns, used = [], [lane.index]
    while total < length:
        options = next_lanes(lanes, lane)
        fresh = [m for m in options if m.index not in used] or options
        conn = [connector(lane, m) for m in fresh]
        w = np.array([TURN_WEIGHTS[t] for _, t in conn])
        pick = int(rng.choice(len(fresh), p=w / w.sum()))
        xy, turn = conn[pick]
        turns.append((total + 0.5 * float(polyline_arclength(np.vstack([parts[-1][-1:], xy]))[-1]), turn))
        lane = fresh[pick]
        used.append(lane.index)
        parts += [xy, lane.xy]
        total = float(polyline_arclength(np.vstack(parts))[-1])
    path = np.vstack(parts)
    path = resample(_cut(path, 0.0, length), PATH_SPACING)
    return Route(name, path, tuple((s, t) for s, t in turns if s < length), tuple(used), tuple(origin))
