"""Road users of the simulated campus: shapes, labels and footprints (used by [ipclab.sim.traffic][]).

An [Actor][ipclab.sim.actors.Actor] is a car, truck, person, bicyclist or parked bicycle with a pose, a speed
and the track it moves along. For the LiDAR a car is a body box up to 0.95 m with a glass cabin on top, a
truck a cab and a cargo box, a person a cylinder, a bicycle or bicyclist a box. The raw label switches to
SemanticKITTI's moving class (252 car, 258 truck, 254 person, 253 bicyclist) while the actor moves faster than
``MOVING_SPEED``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ipclab.sim.geometry import (
    BOX,
    CYLINDER,
    LABELS,
    MATERIAL_INDEX,
    Primitives,
    polyline_arclength,
    rectangle_corners,
)

MOVING_SPEED = 0.1  # [m/s] faster than this counts as moving (SemanticKITTI's moving classes)

# kind -> length, width, height [m], static label, moving label, materials to pick from
SHAPES = {
    "car": (4.3, 1.75, 1.5, "car", "moving-car",
            ("car-white", "car-silver", "car-black", "car-red", "car-blue")),
    "truck": (6.2, 2.1, 3.0, "truck", "moving-truck", ("truck-body",)),
    "person": (0.5, 0.5, 1.7, "person", "moving-person", ("clothing-dark", "clothing-light", "clothing-red")),
    "bicyclist": (1.7, 0.6, 1.75, "bicyclist", "moving-bicyclist", ("rider",)),
    "bicycle": (1.7, 0.5, 1.0, "bicycle", "bicycle", ("bicycle-frame",)),
}


@dataclass
class Actor:
    """A road user or parked vehicle. ``x, y`` centre [m], ``heading`` rad CCW from north, ``speed`` [m/s]."""

    kind: str
    x: float
    y: float
    heading: float
    speed: float
    length: float
    width: float
    height: float
    material: str
    instance: int
    role: str = "parked"  # "parked", "lane" (cars), "sidewalk" (walkers, bicyclists), "crossing"
    track: np.ndarray | None = field(default=None, repr=False)  # (K, 2) path it moves along
    s_track: np.ndarray | None = field(default=None, repr=False)  # (K,) arc length of the track [m]
    s: float = 0.0  # arc position on the track [m]
    direction: float = 1.0  # +1 / -1 along the track (sidewalk actors turn around at its ends)
    v_des: float = 0.0  # desired speed [m/s]
    lane: int = -1  # cars: lane index of the track's last lane
    wait: float = 0.0  # crossing pedestrians: kerb time left [s]
    eager: bool = False  # crossing pedestrians: step out as soon as an approaching ego is near (not too near)

    def __post_init__(self):
        if self.track is not None and self.s_track is None:
            self.s_track = polyline_arclength(self.track)

    @property
    def parked(self) -> bool:
        return self.role == "parked"

    @property
    def moving(self) -> bool:
        return self.speed > MOVING_SPEED

    @property
    def label(self) -> int:
        shape = SHAPES[self.kind]
        return LABELS[shape[4] if self.moving else shape[3]]

    def corners(self) -> np.ndarray:
        """(4, 2) footprint corners [m]."""
        return rectangle_corners(self.x, self.y, self.heading, self.length, self.width)


def pose_on(track: np.ndarray, s_track: np.ndarray, s: float, direction: float = 1.0):
    x, y = np.interp(s, s_track, track[:, 0]), np.interp(s, s_track, track[:, 1])
    k = int(np.clip(np.searchsorted(s_track, s), 1, len(track) - 1))
    d = (track[k] - track[k - 1]) * direction
    return float(x), float(y), float(np.arctan2(-d[0], d[1]))


def footprints(actors: list[Actor], poses: np.ndarray | None = None) -> Primitives:
    """One full-height footprint per actor (a cylinder for a person), at ``poses`` (n, 3) when given."""
    if not actors:
        return Primitives.empty()
    if poses is None:
        poses = np.array([(a.x, a.y, a.heading) for a in actors], float)
    poses = np.asarray(poses, float).reshape(-1, 3)
    person = np.array([a.kind == "person" for a in actors])
    ln = np.array([a.length for a in actors], float)
    wd = np.array([a.width for a in actors], float)
    return Primitives(kind=np.where(person, CYLINDER, BOX).astype(np.int8), cx=poses[:, 0].copy(),
                      cy=poses[:, 1].copy(), ux=-np.sin(poses[:, 2]), uy=np.cos(poses[:, 2]),
                      hl=np.where(person, 0.5 * wd, 0.5 * ln), hw=0.5 * wd, z0=np.zeros(len(actors)),
                      z1=np.array([a.height for a in actors], float),
                      label=np.array([a.label for a in actors], np.uint32),
                      material=np.array([MATERIAL_INDEX[a.material] for a in actors], np.int16),
                      instance=np.array([a.instance for a in actors], np.uint32))


def shapes(actors: list[Actor]) -> Primitives:
    """LiDAR shapes of all actors, vectorised: cars are a body (to 0.95 m) and a glass cabin set 0.3 m back,
    trucks a 1.8 m cab (to 2.4 m) and a cargo box; people cylinders; bicyclists and bicycles boxes."""
    if not actors:
        return Primitives.empty()
    kind = np.array([a.kind for a in actors])
    x, y, h = (np.array([getattr(a, k) for a in actors], float) for k in ("x", "y", "heading"))
    ln, wd, ht = (np.array([getattr(a, k) for a in actors], float) for k in ("length", "width", "height"))
    mat = np.array([MATERIAL_INDEX[a.material] for a in actors], np.int16)
    inst = np.array([a.instance for a in actors], np.uint32)
    lab = np.array([a.label for a in actors], np.uint32)
    fx, fy = -np.sin(h), np.cos(h)
    car, truck, person = kind == "car", kind == "truck", kind == "person"
    plain = ~(car | truck)
    # columns: mask, forward shift of the centre [m], hl, hw, z0, z1, material
    parts = [
        (plain, 0.0, np.where(person, 0.5 * wd, 0.5 * ln), 0.5 * wd, 0.0, ht, mat),
        (car, 0.0, 0.5 * ln, 0.5 * wd, 0.0, 0.95, mat),
        (car, -0.3, 1.2, 0.5 * wd - 0.08, 0.95, ht, np.full_like(mat, MATERIAL_INDEX["car-glass"])),
        (truck, 0.5 * ln - 0.9, 0.9, 0.5 * wd, 0.0, 2.4, mat),
        (truck, -0.95, 0.5 * ln - 0.95, 0.5 * wd, 0.0, ht, mat),
    ]
    cols: dict[str, list] = {f: [] for f in ("kind", "cx", "cy", "ux", "uy", "hl", "hw", "z0", "z1", "label",
                                             "material", "instance")}
    for m, shift, hl, hw, z0, z1, mt in parts:
        n = int(m.sum())
        if n == 0:
            continue
        shift = np.broadcast_to(shift, x.shape)[m]
        cols["kind"].append(np.where(person[m], CYLINDER, BOX).astype(np.int8))
        cols["cx"].append(x[m] + shift * fx[m])
        cols["cy"].append(y[m] + shift * fy[m])
        cols["ux"].append(fx[m])
        cols["uy"].append(fy[m])
        for name, v in (("hl", hl), ("hw", hw), ("z0", z0), ("z1", z1)):
            cols[name].append(np.broadcast_to(np.asarray(v, float), x.shape)[m].copy())
        cols["label"].append(lab[m])
        cols["material"].append(mt[m])
        cols["instance"].append(inst[m])
    return Primitives(**{k: np.concatenate(v) for k, v in cols.items()})
