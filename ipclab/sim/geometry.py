"""Surfaces of the simulated campus: SemanticKITTI labels, materials and 2.5-D primitives.

Everything the LiDAR can hit above the ground is a vertical prism over a 2-D footprint (an oriented box, a
segment = a box of zero width, or a circle) spanning a height interval [z0, z1]. This is the representation
that lets [ipclab.sim.lidar][] cast all 32 HDL-32E beams of one azimuth at once
([Conventions: sensors][conventions-sensors]): the 2-D ray gives where the footprint is entered and left, the
height interval says which beams hit it.

Each surface carries its SemanticKITTI raw label ([Conventions: classes][conventions-classes]) and a
[Material][ipclab.sim.geometry.Material] with a colour (for a camera added later), a LiDAR reflectivity at
905 nm and a porosity (chance that a beam passes through foliage or a mesh fence).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

# SemanticKITTI raw label ids (docs: Conventions, learning classes); the "moving-*" ids are SemanticKITTI's
# moving classes.
LABELS: dict[str, int] = {
    "unlabeled": 0, "car": 10, "bicycle": 11, "truck": 18, "person": 30, "bicyclist": 31, "road": 40,
    "parking": 44, "sidewalk": 48, "other-ground": 49, "building": 50, "fence": 51, "vegetation": 70,
    "trunk": 71, "terrain": 72, "pole": 80, "traffic-sign": 81, "moving-car": 252, "moving-bicyclist": 253,
    "moving-person": 254, "moving-truck": 258,
}


@dataclass(frozen=True)
class Material:
    """What a surface is made of.

    Attributes
    ----------
    name : str
    label : int
        SemanticKITTI raw label id of surfaces made of it.
    color : tuple of 3 int
        sRGB colour 0..255 (for a camera model).
    reflectivity : float
        Diffuse reflectivity at the LiDAR's 905 nm, 0..1 (asphalt ~0.1, foliage ~0.45, retro-reflective
        sign ~0.9).
    porosity : float
        Probability that a beam passes through the surface and goes on (foliage, chain-link fence), 0..1.
    """

    name: str
    label: int
    color: tuple[int, int, int]
    reflectivity: float
    porosity: float = 0.0


_MATERIAL_LIST = (
    Material("asphalt", LABELS["road"], (62, 62, 66), 0.10),
    Material("road-paint", LABELS["road"], (235, 235, 230), 0.55),
    Material("parking-asphalt", LABELS["parking"], (80, 80, 86), 0.12),
    Material("parking-paint", LABELS["parking"], (230, 230, 225), 0.50),
    Material("concrete-paving", LABELS["sidewalk"], (172, 170, 164), 0.25),
    Material("grass", LABELS["terrain"], (92, 140, 62), 0.38),
    Material("concrete-wall", LABELS["building"], (205, 200, 190), 0.35),
    Material("brick-wall", LABELS["building"], (150, 74, 52), 0.28),
    Material("glass-facade", LABELS["building"], (110, 140, 160), 0.08),
    Material("mesh-fence", LABELS["fence"], (120, 132, 120), 0.25, porosity=0.45),
    Material("block-fence", LABELS["fence"], (185, 180, 170), 0.30),
    Material("foliage", LABELS["vegetation"], (58, 108, 48), 0.45, porosity=0.30),
    Material("hedge", LABELS["vegetation"], (48, 98, 40), 0.42, porosity=0.08),
    Material("bark", LABELS["trunk"], (98, 74, 50), 0.30),
    Material("metal-pole", LABELS["pole"], (142, 142, 148), 0.35),
    Material("sign-face", LABELS["traffic-sign"], (240, 240, 240), 0.90),
    Material("car-white", LABELS["car"], (232, 232, 228), 0.55),
    Material("car-silver", LABELS["car"], (170, 172, 176), 0.45),
    Material("car-black", LABELS["car"], (24, 24, 28), 0.12),
    Material("car-red", LABELS["car"], (170, 30, 30), 0.35),
    Material("car-blue", LABELS["car"], (30, 60, 150), 0.25),
    Material("car-glass", LABELS["car"], (40, 50, 60), 0.06),
    Material("truck-body", LABELS["truck"], (215, 215, 210), 0.50),
    Material("bicycle-frame", LABELS["bicycle"], (40, 40, 44), 0.20, porosity=0.50),
    Material("clothing-dark", LABELS["person"], (40, 40, 50), 0.15),
    Material("clothing-light", LABELS["person"], (200, 190, 170), 0.45),
    Material("clothing-red", LABELS["person"], (180, 40, 40), 0.35),
    Material("rider", LABELS["bicyclist"], (70, 70, 90), 0.25),
)
MATERIALS: dict[str, Material] = {m.name: m for m in _MATERIAL_LIST}
MATERIAL_INDEX: dict[str, int] = {m.name: i for i, m in enumerate(_MATERIAL_LIST)}
MATERIAL_LABEL = np.array([m.label for m in _MATERIAL_LIST], dtype=np.uint32)  # (M,) raw label per material
MATERIAL_REFLECTIVITY = np.array([m.reflectivity for m in _MATERIAL_LIST])  # (M,) 0..1
MATERIAL_POROSITY = np.array([m.porosity for m in _MATERIAL_LIST])  # (M,) 0..1
MATERIAL_COLOR = np.array([m.color for m in _MATERIAL_LIST], dtype=np.uint8)  # (M, 3) sRGB

BOX, CYLINDER = 0, 1  # Primitives.kind


@dataclass
class Primitives:
    """Struct of arrays: M vertical prisms over 2-D footprints, world frame (x east, y north) [m].

    Attributes (all shape (M,))
    ---------------------------
    kind : int8, BOX (oriented rectangle; width 0 = segment) or CYLINDER.
    cx, cy : footprint centre [m].
    ux, uy : unit long axis of a box (unused for cylinders).
    hl, hw : half length along the axis and half width [m]; a cylinder's radius is ``hl``.
    z0, z1 : bottom and top above the ground [m].
    label : uint32 SemanticKITTI raw label.  material : int16 index into the material tables.
    instance : uint32 object id (0 for stuff such as buildings and vegetation).
    """

    kind: np.ndarray
    cx: np.ndarray
    cy: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    hl: np.ndarray
    hw: np.ndarray
    z0: np.ndarray
    z1: np.ndarray
    label: np.ndarray
    material: np.ndarray
    instance: np.ndarray

    _DTYPES = {"kind": np.int8, "label": np.uint32, "material": np.int16, "instance": np.uint32}

    @classmethod
    def empty(cls) -> Primitives:
        return cls(**{f.name: np.zeros(0, cls._DTYPES.get(f.name, np.float64)) for f in fields(cls)})

    @classmethod
    def from_rows(cls, rows: list[tuple]) -> Primitives:
        """Build from rows ``(kind, cx, cy, heading, hl, hw, z0, z1, material_name, instance[, label])``.

        ``heading`` is the direction of the long axis, rad CCW from north (axis = (-sin, cos)). The label
        defaults to the material's label.
        """
        if not rows:
            return cls.empty()
        cols = list(zip(*[r if len(r) == 11 else (*r, None) for r in rows]))
        heading = np.asarray(cols[3], dtype=np.float64)
        material = np.array([MATERIAL_INDEX[m] for m in cols[8]], dtype=np.int16)
        label = np.array([MATERIAL_LABEL[m] if lab is None else lab for m, lab in zip(material, cols[10])],
                         dtype=np.uint32)
        f = [np.asarray(c, float) for c in cols[:8]]
        return cls(kind=f[0].astype(np.int8), cx=f[1], cy=f[2], ux=-np.sin(heading), uy=np.cos(heading),
                   hl=f[4], hw=f[5], z0=f[6], z1=f[7], label=label, material=material,
                   instance=np.asarray(cols[9], np.uint32))

    def __len__(self) -> int:
        return int(self.kind.shape[0])

    def select(self, index: np.ndarray) -> Primitives:
        """Subset by boolean mask or integer index array."""
        return Primitives(**{f.name: getattr(self, f.name)[index] for f in fields(self)})

    @staticmethod
    def concat(*parts: Primitives) -> Primitives:
        """Concatenate primitive sets (in order)."""
        return Primitives(**{f.name: np.concatenate([getattr(p, f.name) for p in parts])
                             for f in fields(Primitives)})

    @property
    def radius(self) -> np.ndarray:
        """(M,) radius of the bounding circle of each footprint [m]."""
        return np.where(self.kind == CYLINDER, self.hl, np.hypot(self.hl, self.hw))

    def near(self, x: float, y: float, distance: float) -> Primitives:
        """Primitives whose footprint comes within ``distance`` m of (x, y) (bounding-circle test)."""
        return self.select(np.hypot(self.cx - x, self.cy - y) - self.radius <= distance)

    def distance_to(self, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """Horizontal distance from points to each footprint (0 inside).

        Parameters
        ----------
        px, py : ndarray, shape (P,), metres.

        Returns
        -------
        ndarray, shape (P, M), metres.
        """
        dx = np.asarray(px, float)[:, None] - self.cx
        dy = np.asarray(py, float)[:, None] - self.cy
        u = np.abs(dx * self.ux + dy * self.uy)
        v = np.abs(dy * self.ux - dx * self.uy)
        box = np.hypot(np.maximum(u - self.hl, 0.0), np.maximum(v - self.hw, 0.0))
        circle = np.maximum(np.hypot(dx, dy) - self.hl, 0.0)
        return np.where(self.kind == CYLINDER, circle, box)

    def overlaps_rectangle(self, x: float, y: float, heading: float, length: float,
                           width: float) -> np.ndarray:
        """Which footprints intersect an oriented rectangle (centre x, y; long axis along ``heading``).

        Boxes use the separating-axis theorem; cylinders the circle-to-rectangle distance.

        Returns
        -------
        ndarray of bool, shape (M,).
        """
        fx, fy = -np.sin(heading), np.cos(heading)
        hl, hw = 0.5 * length, 0.5 * width
        dx, dy = self.cx - x, self.cy - y
        # circle: distance from the centre to the rectangle
        cu, cv = dx * fx + dy * fy, dy * fx - dx * fy
        d_circle = np.hypot(np.maximum(np.abs(cu) - hl, 0.0), np.maximum(np.abs(cv) - hw, 0.0))
        hit_circle = d_circle <= self.hl
        # boxes: 4 candidate separating axes (2 of the rectangle, 2 of each box)
        vx, vy = -self.uy, self.ux
        sep = np.zeros(len(self), dtype=bool)
        for ax, ay in ((fx, fy), (-fy, fx), (self.ux, self.uy), (vx, vy)):
            dist = np.abs(dx * ax + dy * ay)
            r_rect = hl * np.abs(fx * ax + fy * ay) + hw * np.abs(-fy * ax + fx * ay)
            r_box = self.hl * np.abs(self.ux * ax + self.uy * ay) + self.hw * np.abs(vx * ax + vy * ay)
            sep |= dist > r_rect + r_box
        return np.where(self.kind == CYLINDER, hit_circle, ~sep)


def expand_runs(count: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unroll runs of lengths ``count`` (N,) into their entries: each entry's run (its owner, 0..N-1) and its
    place within the run (0..count-1), both (sum(count),). The sensors use it to pair every primitive with
    the azimuths, columns or rows it spans."""
    owner = np.repeat(np.arange(len(count)), count)
    return owner, np.arange(owner.size) - np.repeat(np.cumsum(count) - count, count)


def rectangle_corners(x: float, y: float, heading: float, length: float, width: float) -> np.ndarray:
    """(4, 2) corners of an oriented rectangle, counter-clockwise from front-left, world frame [m]."""
    f = np.array([-np.sin(heading), np.cos(heading)])
    r = np.array([np.cos(heading), np.sin(heading)])
    c = np.array([x, y], dtype=float)
    return np.stack([c + 0.5 * length * f - 0.5 * width * r, c - 0.5 * length * f - 0.5 * width * r,
                     c - 0.5 * length * f + 0.5 * width * r, c + 0.5 * length * f + 0.5 * width * r])


def polyline_arclength(xy: np.ndarray) -> np.ndarray:
    """(K,) cumulative arc length of a (K, 2) polyline [m]."""
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])


def resample(xy: np.ndarray, spacing: float) -> np.ndarray:
    """Resample a polyline at constant arc-length spacing, keeping both ends: (K', 2)."""
    s = polyline_arclength(xy)
    n = max(int(np.ceil(s[-1] / spacing)), 1)
    t = np.linspace(0.0, s[-1], n + 1)
    return np.stack([np.interp(t, s, xy[:, 0]), np.interp(t, s, xy[:, 1])], axis=1)


def polyline_headings(xy: np.ndarray) -> np.ndarray:
    """(K,) heading of a polyline at each vertex (rad CCW from north), from central differences."""
    d = np.gradient(xy, axis=0)
    return np.arctan2(-d[:, 0], d[:, 1])
