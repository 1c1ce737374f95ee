"""A procedurally generated campus like the paper's (Section III-B, Fig. 4): the static world.

The campus is a jittered grid of two-lane roads (some edges removed, some bent into gentle curves) with
sidewalks, parking lots, lawns, buildings, fences, hedges, trees (trunk and crown), street lights and traffic
signs, in an east/north metre frame whose origin is the area's GNSS origin. Two areas are recorded, as in the
paper: ``train_val`` at ``ipclab.route.geodesy.CAMPUS_ORIGIN`` and a separate ``test`` area about 1.2 km
south-east with another layout; a third, ``online_val`` about 1.4 km north-west, is where the online test's
validation drives choose epochs and gains, so that no selection ever drives the test's streets. The ground is
the plane z = 0, painted into a raster of materials (road 40, parking 44, sidewalk 48, terrain 72); everything
above it is a [Primitives][ipclab.sim.geometry.Primitives] set.

Japan drives on the left: every road has one lane per direction and each lane's centreline runs
``LANE_OFFSET`` to the left of the road centreline. Routes ([Route][ipclab.sim.roads.Route]) follow lane
centrelines and turn at intersections on Bezier connectors.

Same area, seed and config give the same world (``World.generate`` caches it, so treat it as read-only).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

from ipclab.route.geodesy import CAMPUS_ORIGIN
from ipclab.sim.geometry import MATERIAL_INDEX, MATERIAL_LABEL, Primitives
from ipclab.sim.roads import (
    LANE_OFFSET,
    ROAD_HALF_WIDTH,
    SIDEWALK_WIDTH,
    Lane,
    Route,
    build_lanes,
    build_network,
    random_route,
)
from ipclab.sim.scenery import Raster, place_scenery

BALANCE_CANDIDATES = 20  # routes drawn per wanted route when choosing a turn-balanced set
EARLY_TURN_CANDIDATES = 50  # routes drawn per wanted route when asking for an early first turn

__all__ = ["AREAS", "AREA_NAMES", "LANE_OFFSET", "ROAD_HALF_WIDTH", "SIDEWALK_WIDTH", "Area", "World",
           "WorldConfig", "area_for_split"]


@dataclass(frozen=True)
class Area:
    """Layout parameters of one campus area.

    Attributes
    ----------
    name : str
    origin : (lat, lon) degrees of the local frame's origin (the centre of the road grid).
    cols, rows : intersections east-west and north-south.
    block : (east, north) spacing of the intersections [m].
    rotation : rotation of the grid, rad CCW.
    jitter : uniform jitter of each intersection [m].
    curve_fraction : fraction of road edges bent into a curve.
    drop_fraction : fraction of road edges removed (never leaving a dead end).
    block_weights : relative frequency of building, parking, park and sports-field blocks.
    """

    name: str
    origin: tuple[float, float]
    cols: int
    rows: int
    block: tuple[float, float]
    rotation: float
    jitter: float = 5.0
    curve_fraction: float = 0.25
    drop_fraction: float = 0.12
    block_weights: tuple[float, float, float, float] = (0.5, 0.2, 0.15, 0.15)


AREAS: dict[str, Area] = {
    "train_val": Area("train_val", CAMPUS_ORIGIN, cols=5, rows=4, block=(80.0, 70.0), rotation=0.0),
    # about 1.2 km south-east of the train-val area (1035 m east, 654 m south)
    "test": Area("test", (34.6950, 137.4200), cols=4, rows=4, block=(72.0, 84.0), rotation=np.radians(17.0),
                 jitter=6.0, curve_fraction=0.35, drop_fraction=0.1, block_weights=(0.45, 0.25, 0.2, 0.1)),
    # the online test's validation drives (every selection: epochs, gains), apart from the test's streets:
    # about 1.4 km north-west of the train-val area (1150 m west, 780 m north), another grid and scenery
    "online_val": Area("online_val", (34.7079, 137.3961), cols=4, rows=5, block=(78.0, 74.0),
                       rotation=np.radians(-11.0), jitter=5.5, curve_fraction=0.3, drop_fraction=0.12,
                       block_weights=(0.4, 0.2, 0.25, 0.15)),
}
AREA_NAMES = tuple(AREAS)


def area_for_split(split: str) -> str:
    """The area a split is recorded in: ``"train_routes"``, ``"val_routes"`` (or ``"train"``, ``"val"``)
    -> ``"train_val"``; ``"test_routes"`` or ``"test"`` -> ``"test"``."""
    key = split.removesuffix("_routes")
    if key in ("train", "val"):
        return "train_val"
    if key == "test":
        return "test"
    raise ValueError(f"split must be one of train_routes, val_routes, test_routes, got {split!r}")


@dataclass(frozen=True)
class WorldConfig:
    """Generation settings that are not part of an area's layout."""

    ground_resolution: float = 0.1  # [m] ground material raster cell (finer than the 0.125 m BEV cell)
    margin: float = 45.0  # [m] lawn and trees around the outermost roads


class World:
    """The static campus. Build with [World.generate][ipclab.sim.world.World.generate].

    Attributes
    ----------
    area : Area
    seed : int
    nodes : ndarray (N, 2) intersection centres [m].
    edges : list of (i, j) node pairs, one per road.
    road_polylines : list of (K, 2) road centrelines from node i to node j [m].
    lanes : list of Lane, one per driving direction of every road (left-lane centrelines).
    static_primitives : Primitives of every static object.
    parking_slots : ndarray (S, 3) x, y, heading of every parking stall (filled by the traffic).
    bicycle_slots : ndarray (B, 3) x, y, heading of bicycle rack places.
    ground : Raster of material indices.
    """

    def __init__(self, area: Area, seed: int, config: WorldConfig):
        self.area, self.seed, self.config = area, int(seed), config
        area_id = AREA_NAMES.index(area.name) if area.name in AREAS else len(AREAS)
        rng = np.random.default_rng([self.seed, 104729, area_id])
        self.nodes, self.edges, self.road_polylines = build_network(area, rng)
        self.lanes: list[Lane] = build_lanes(self.nodes, self.edges, self.road_polylines)
        lo = self.nodes.min(axis=0) - config.margin
        hi = self.nodes.max(axis=0) + config.margin
        self.ground = Raster(lo, hi, config.ground_resolution, fill=MATERIAL_INDEX["grass"])
        scenery = place_scenery(self, rng)
        self.static_primitives: Primitives = scenery.primitives
        self.parking_slots: np.ndarray = scenery.parking_slots
        self.bicycle_slots: np.ndarray = scenery.bicycle_slots
        self.crossings: np.ndarray = scenery.crossings

    @staticmethod
    def generate(area: str | Area = "train_val", seed: int = 0, config: WorldConfig | None = None) -> World:
        """The campus of ``area`` generated from ``seed`` (cached: the same object for the same arguments)."""
        if isinstance(area, str):
            if area not in AREAS:
                raise ValueError(f"area must be one of {AREA_NAMES}, got {area!r}")
            area = AREAS[area]
        if not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
        return _generate(area, int(seed), config or WorldConfig())

    @classmethod
    def custom(cls, primitives: Primitives | None = None, ground: str = "asphalt", extent: float = 150.0,
               origin: tuple[float, float] = AREAS["train_val"].origin) -> World:
        """A hand-built world: the given primitives over a uniform ground of one material, no roads.

        For experiments and tests ("a wall 10 m ahead"): ``ground`` is a material name of
        ``ipclab.sim.geometry.MATERIALS``, ``extent`` the half size of the ground square [m].
        """
        if ground not in MATERIAL_INDEX:
            raise ValueError(f"ground must be a material name such as 'asphalt', got {ground!r}")
        self = cls.__new__(cls)
        self.area = Area("custom", tuple(origin), 2, 2, (extent, extent), 0.0)
        self.seed, self.config = 0, WorldConfig(ground_resolution=0.5)
        self.nodes, self.edges, self.road_polylines, self.lanes = np.zeros((0, 2)), [], [], []
        self.ground = Raster(np.array([-extent, -extent]), np.array([extent, extent]), 0.5,
                             fill=MATERIAL_INDEX[ground])
        self.static_primitives = primitives if primitives is not None else Primitives.empty()
        self.parking_slots, self.bicycle_slots = np.zeros((0, 3)), np.zeros((0, 3))
        self.crossings = np.zeros((0, 4))
        return self

    # -- queries -------------------------------------------------------------------------------------------
    @property
    def origin(self) -> tuple[float, float]:
        """(lat, lon) degrees of the frame origin."""
        return self.area.origin

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the generated ground [m]."""
        return self.ground.bounds

    def ground_material(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Material index of the ground at world points (grass outside the campus), broadcasting shape."""
        return self.ground.lookup(x, y)

    def ground_label(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """SemanticKITTI raw label (uint32: 40 road, 44 parking, 48 sidewalk, 72 terrain) of the ground."""
        return MATERIAL_LABEL[self.ground.lookup(x, y)]

    def on_road(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """True where the ground is road (raw label 40)."""
        return self.ground_label(x, y) == 40

    def collides(self, x: float, y: float, heading: float, length: float, width: float,
                 height: float = 1.9) -> bool:
        """Whether an oriented rectangle (centre x, y [m], long axis along ``heading``) touches a static
        object.

        Only objects whose bottom is below ``height`` [m] count (a tree crown at 2.5 m is no collision).
        """
        near = self.static_primitives.near(x, y, 0.5 * np.hypot(length, width))
        near = near.select(near.z0 < height)
        return bool(np.any(near.overlaps_rectangle(x, y, heading, length, width)))

    def to_gnss(self, x: np.ndarray, y: np.ndarray, method: str = "wgs84") -> tuple[np.ndarray, np.ndarray]:
        """World east/north [m] to (lat, lon) degrees ([ipclab.route.geodesy.local_to_gnss][], heading 0)."""
        from ipclab.route.geodesy import local_to_gnss

        return local_to_gnss(x, y, self.origin[0], self.origin[1], 0.0, method=method)

    def from_gnss(self, lat: np.ndarray, lon: np.ndarray,
                  method: str = "wgs84") -> tuple[np.ndarray, np.ndarray]:
        """(lat, lon) degrees to world east/north [m] ([ipclab.route.geodesy.gnss_to_local][], heading 0)."""
        from ipclab.route.geodesy import gnss_to_local

        return gnss_to_local(lat, lon, self.origin[0], self.origin[1], 0.0, method=method)

    # -- routes --------------------------------------------------------------------------------------------
    def random_route(self, length: float, rng: np.random.Generator, name: str = "route") -> Route:
        """One route of ``length`` m along lane centrelines from a random start
        ([ipclab.sim.roads.random_route][])."""
        return random_route(self.lanes, length, rng, name=name, origin=self.origin)

    def make_routes(self, count: int, length: float, seed: int = 0, min_turns: int = 1) -> list[Route]:
        """``count`` routes of ``length`` m, named ``route00``, ``route01``, ..., deterministic in ``seed``.

        Each route has at least ``min_turns`` turns at intersections and starts on a different lane where the
        network has enough lanes.
        """
        if count < 0 or length <= 0:
            raise ValueError(f"count must be >= 0 and length > 0, got count={count}, length={length}")
        rng = np.random.default_rng([self.seed, int(seed), 7919])
        routes: list[Route] = []
        used: set[int] = set()
        for i in range(count):
            best = None
            for _ in range(200):
                r = self.random_route(length, rng, name=f"route{i:02d}")
                n_turns = sum(t != "straight" for _, t in r.turns)
                if n_turns >= min_turns and (r.start_lane not in used or len(used) >= len(self.lanes)):
                    best = r
                    break
                best = best or r
            used.add(best.start_lane)
            routes.append(best)
        return routes

    def select_routes(self, count: int, length: float, seed: int = 0, first_turn_within: float | None = None,
                      balance_turns: bool = False) -> list[Route]:
        """The routes a recording preset asks for ([ipclab.sim.presets.Preset][]).

        Plain [make_routes][ipclab.sim.world.World.make_routes]; with ``balance_turns``
        [make_balanced_routes][ipclab.sim.world.World.make_balanced_routes]; with ``first_turn_within`` [m]
        the first ``count`` of ``count * EARLY_TURN_CANDIDATES`` drawn routes that turn at an intersection
        that soon after their start.

        Raises
        ------
        ValueError
            If too few drawn routes turn within ``first_turn_within``.
        """
        if not count:
            return []
        if balance_turns:
            return self.make_balanced_routes(count, length, seed=seed)
        if first_turn_within is None:
            return self.make_routes(count, length, seed=seed)
        candidates = self.make_routes(count * EARLY_TURN_CANDIDATES, length, seed=seed)
        early = [r for r in candidates if any(t != "straight" and s <= first_turn_within for s, t in r.turns)]
        if len(early) < count:
            raise ValueError(f"only {len(early)} of {len(candidates)} routes turn within "
                             f"{first_turn_within} m of their start, {count} needed")
        return [replace(r, name=f"route{i:02d}") for i, r in enumerate(early[:count])]

    def make_balanced_routes(self, count: int, length: float, seed: int = 0,
                             candidates: int = BALANCE_CANDIDATES) -> list[Route]:
        """``count`` routes of ``length`` m whose left and right turns balance over the set.

        Draws ``count * candidates`` routes with [make_routes][ipclab.sim.world.World.make_routes] (random
        walks that turn with the grid's ``ipclab.sim.roads.TURN_WEIGHTS``), then picks greedily: each
        pick is the candidate that leaves the set's left and right counts closest, then one starting on a
        lane not used yet, then one with both kinds of turn, then the first drawn. Deterministic in ``seed``;
        the picks are renamed ``route00``, ``route01``, ... in pick order, so every prefix of the set is
        balanced too (the train routes come before the val routes).

        Returns
        -------
        list of Route
        """
        if count < 0 or candidates < 1:
            raise ValueError(f"count must be >= 0 and candidates >= 1, got count={count}, "
                             f"candidates={candidates}")
        pool = self.make_routes(count * candidates, length, seed=seed) if count else []
        turns = [(sum(t == "left" for _, t in r.turns), sum(t == "right" for _, t in r.turns)) for r in pool]
        picked: list[int] = []
        left = right = 0
        lanes: set[int] = set()
        for _ in range(count):
            imbalance = left - right
            free = [k for k in range(len(pool)) if k not in picked]
            k = min(free, key=lambda k: (abs(imbalance + turns[k][0] - turns[k][1]),
                                         pool[k].start_lane in lanes, -min(turns[k]), k))
            picked.append(k)
            left, right = left + turns[k][0], right + turns[k][1]
            lanes.add(pool[k].start_lane)
        return [replace(pool[k], name=f"route{i:02d}") for i, k in enumerate(picked)]

    def lane_near(self, x: float, y: float) -> tuple[int, float, float]:
        """Nearest lane to a point: (lane index, arc position s [m], distance [m])."""
        best = (-1, 0.0, np.inf)
        for lane in self.lanes:
            d = np.hypot(lane.xy[:, 0] - x, lane.xy[:, 1] - y)
            k = int(np.argmin(d))
            if d[k] < best[2]:
                best = (lane.index, float(lane.s[k]), float(d[k]))
        return best

    @property
    def road_length(self) -> float:
        """Total length of road centrelines [m]."""
        return float(sum(np.sum(np.hypot(*np.diff(p, axis=0).T)) for p in self.road_polylines))

    def __repr__(self) -> str:
        return (f"World(area={self.area.name!r}, seed={self.seed}, roads={len(self.edges)}, "
                f"road_length={self.road_length:.0f} m, primitives={len(self.static_primitives)})")


@functools.lru_cache(maxsize=8)
def _generate(area: Area, seed: int, config: WorldConfig) -> World:
    return World(area, seed, config)

