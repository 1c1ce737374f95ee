"""Staged situations along a route: what the paper's online-test footage shows on top of everyday traffic.

The paper's online test (Section IV, Table 5) drives six campus routes where the WHILL meets a stopped truck
narrowing its path, pedestrians crossing in front of it and cars parked along the road. The background
traffic of [`ipclab.sim.traffic`][ipclab.sim.traffic] has parked cars in lots and pedestrians at zebra
crossings, but nothing guarantees that a given route meets them. A
[`Situation`][ipclab.sim.situations.Situation] places one such encounter at an arc length of the route, so
every drive of a test route meets the same ones:

- ``"stopped-truck"``: a truck standing at the left kerb (Japan drives on the left), half on the sidewalk,
  its near side ``TRUCK_CLEARANCE`` from the lane centre: a WHILL on
  its lane centre passes with room to spare, one that drifts left by more than a few decimetres comes within
  the safety driver's clearance.
- ``"parked-car"``: the same with a car, ``CAR_CLEARANCE`` from the lane
  centre.
- ``"crossing"``: a pedestrian waiting on the far (right) sidewalk who steps out across the road as the
  WHILL approaches ([`ipclab.sim.traffic.Traffic.add_crossing`][ipclab.sim.traffic.Traffic.add_crossing],
  eager), so the vehicle has to stop.

[`draw_situations`][ipclab.sim.situations.draw_situations] picks their places on the straight stretches of a
route (away from intersections, the start and the end) from a seeded generator.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ipclab.sim.actors import SHAPES, pose_on
from ipclab.sim.roads import LANE_OFFSET, ROAD_HALF_WIDTH, SIDEWALK_WIDTH, Route

SITUATION_KINDS = ("stopped-truck", "parked-car", "crossing")
TRUCK_CLEARANCE = 1.1  # [m] lane centre to the truck's near side (0.28 m WHILL half width + 0.82 m)
CAR_CLEARANCE = 1.2  # [m] lane centre to a kerb-parked car's near side
CROSS_SPEED = 1.0  # [m/s] walking speed of a staged crossing pedestrian (an unhurried walker)
LANE_TO_KERB = ROAD_HALF_WIDTH - LANE_OFFSET  # [m] lane centre to the left road edge
TURN_MARGIN = 14.0  # [m] no situation this close (along the route) to an intersection crossing
START_MARGIN, END_MARGIN = 18.0, 12.0  # [m] none this close to the route's start and end
SPACING = 15.0  # [m] at least this far apart along the route


@dataclass(frozen=True)
class Situation:
    """One staged encounter.

    Attributes
    ----------
    kind : str
        One of ``SITUATION_KINDS``.
    s : float
        Arc length along the route's lane-centre path where it stands [m].
    """

    kind: str
    s: float

    def __post_init__(self) -> None:
        if self.kind not in SITUATION_KINDS:
            raise ValueError(f"situation kind must be one of {SITUATION_KINDS}, got {self.kind!r}")
        if not (math.isfinite(self.s) and self.s >= 0):
            raise ValueError(f"situation arc length s must be a finite number >= 0 m, got {self.s}")

    def to_dict(self) -> dict:
        return {"kind": self.kind, "s": round(float(self.s), 3)}


def _left(route: Route, s: float) -> tuple[np.ndarray, float, np.ndarray]:
    """Point of the route at ``s``, its heading and the unit normal to its left."""
    x, y, h = pose_on(route.xy, route.s, s)
    return np.array([x, y]), float(h), np.array([-math.cos(h), -math.sin(h)])


def place_situations(traffic, route: Route, situations: Sequence[Situation]) -> list:
    """Add the actors of ``situations`` to ``traffic`` (a [`Traffic`][ipclab.sim.traffic.Traffic]).

    Returns
    -------
    list of ipclab.sim.actors.Actor
        The added actors, in order.
    """
    added = []
    for sit in situations:
        if sit.s > route.length:
            raise ValueError(f"situation at s = {sit.s:.1f} m lies beyond the route's {route.length:.1f} m")
        p, h, left = _left(route, sit.s)
        if sit.kind == "crossing":
            # from the far sidewalk: the pedestrian crosses the opposite lane first and is in the WHILL's
            # lane just as it arrives
            start = p - left * (2 * ROAD_HALF_WIDTH - LANE_TO_KERB + SIDEWALK_WIDTH / 2)
            end = p + left * (LANE_TO_KERB + SIDEWALK_WIDTH / 2)
            added.append(traffic.add_crossing(start, end, CROSS_SPEED, eager=True))
            continue
        kind = "truck" if sit.kind == "stopped-truck" else "car"
        near = TRUCK_CLEARANCE if kind == "truck" else CAR_CLEARANCE
        centre = p + left * (near + SHAPES[kind][1] / 2)
        added.append(traffic.add_parked(kind, *centre, h))
    return added


def draw_situations(route: Route, rng: np.random.Generator,
                    kinds: Sequence[str] = SITUATION_KINDS) -> tuple[Situation, ...]:
    """One situation of each of ``kinds`` on the straight stretches of ``route``, in random order.

    Places are drawn uniformly from the arc lengths at least
    ``TURN_MARGIN`` from every intersection the route crosses,
    ``START_MARGIN`` from its start,
    ``END_MARGIN`` from its end and
    ``SPACING`` from each other; a kind that finds no room is left out.

    Returns
    -------
    tuple of Situation
        Sorted by arc length.
    """
    s = np.arange(START_MARGIN, route.length - END_MARGIN, 0.5)
    free = np.ones(len(s), dtype=bool)
    for s_turn, _ in route.turns:
        free &= np.abs(s - s_turn) >= TURN_MARGIN
    out = []
    for kind in rng.permutation(np.asarray(kinds, dtype=object)):
        options = np.flatnonzero(free)
        if options.size == 0:
            continue
        pick = float(s[int(rng.choice(options))])
        out.append(Situation(str(kind), pick))
        free &= np.abs(s - pick) >= SPACING
    return tuple(sorted(out, key=lambda x: x.s))
