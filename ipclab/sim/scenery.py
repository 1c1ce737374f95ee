"""Ground painting and object placement for the campus of [ipclab.sim.world][].

The ground is a raster of material indices (0.1 m cells by default): lawn everywhere, then parking lots,
sidewalks, roads with a dashed centre line, edge lines and zebra crossings. Objects are placed by rejection:
a footprint (inflated by a margin) is accepted only on allowed ground and away from everything placed
before, so nothing ever stands on a road. Blocks between roads become building, parking, park or sports-field
blocks; streets get lights, traffic signs on the left of each approach, street trees, hedges and fences.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ipclab.sim.geometry import BOX, CYLINDER, MATERIAL_INDEX, Primitives
from ipclab.sim.roads import ROAD_HALF_WIDTH, SIDEWALK_WIDTH, TRIM

HW, SW = ROAD_HALF_WIDTH, SIDEWALK_WIDTH
GRASS, SIDEWALK, PARKING = (MATERIAL_INDEX[m] for m in ("grass", "concrete-paving", "parking-asphalt"))
STALL = (2.5, 5.0)  # [m] parking stall width, depth
AISLE = 6.5  # [m] parking lot aisle
LIGHT_SPACING = 30.0  # [m] street lights along a road
CROSSING_PROBABILITY = 0.55  # per road edge longer than 40 m
BUILDING_MATERIALS = ("concrete-wall", "brick-wall", "glass-facade")
MARGIN_BUILDINGS = 14  # attempts to place a building on the lawn around and between the blocks
TREE_DENSITY = 0.003  # [1/m^2] attempts to plant a tree on any free lawn


class Raster:
    """A north-up grid over the world: ``codes`` (material index, uint8) and ``occupied`` (bool) per cell."""

    def __init__(self, lo: np.ndarray, hi: np.ndarray, res: float, fill: int):
        self.x0, self.y0, self.res, self.fill = float(lo[0]), float(lo[1]), float(res), int(fill)
        self.shape = (int(np.ceil((hi[1] - lo[1]) / res)), int(np.ceil((hi[0] - lo[0]) / res)))
        self.codes = np.full(self.shape, fill, dtype=np.uint8)
        self.occupied = np.zeros(self.shape, dtype=bool)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        return (self.x0, self.y0, self.x0 + self.shape[1] * self.res, self.y0 + self.shape[0] * self.res)

    def lookup(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Material index at world points; ``fill`` outside the raster."""
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise ValueError("ground query points x, y must be finite (metres east, north), got NaN or inf")
        ix = np.floor((x - self.x0) / self.res)
        iy = np.floor((y - self.y0) / self.res)
        ok = (ix >= 0) & (iy >= 0) & (ix < self.shape[1]) & (iy < self.shape[0])
        out = np.full(x.shape, self.fill, dtype=np.int64)
        out[ok] = self.codes[iy[ok].astype(np.intp), ix[ok].astype(np.intp)]
        return out

    def window(self, xmin: float, ymin: float, xmax: float, ymax: float):
        """Cell indices and centre coordinates of the raster cells in a world-frame box (clipped)."""
        i0 = max(int((xmin - self.x0) / self.res), 0)
        i1 = min(int((xmax - self.x0) / self.res) + 1, self.shape[1])
        j0 = max(int((ymin - self.y0) / self.res), 0)
        j1 = min(int((ymax - self.y0) / self.res) + 1, self.shape[0])
        jj, ii = np.mgrid[j0:max(j1, j0), i0:max(i1, i0)]
        jj, ii = jj.ravel(), ii.ravel()
        return jj, ii, self.x0 + (ii + 0.5) * self.res, self.y0 + (jj + 0.5) * self.res

    def rect(self, cx: float, cy: float, heading: float, hl: float, hw: float):
        """(j, i) cells whose centres lie in an oriented rectangle (long axis along ``heading``)."""
        r = np.hypot(hl, hw)
        jj, ii, x, y = self.window(cx - r, cy - r, cx + r, cy + r)
        u = (x - cx) * -np.sin(heading) + (y - cy) * np.cos(heading)
        v = (x - cx) * np.cos(heading) + (y - cy) * np.sin(heading)
        keep = (np.abs(u) <= hl) & (np.abs(v) <= hw)
        return jj[keep], ii[keep]


def paint_roads(world) -> None:
    """Paint sidewalks, roads and lane markings of every road into ``world.ground`` (in that order)."""
    g = world.ground
    for mat, half in ((SIDEWALK, HW + SW), (MATERIAL_INDEX["asphalt"], HW)):
        for line in world.road_polylines:
            _paint_band(g, line, -half, half, mat, extend=half)
    paint = MATERIAL_INDEX["road-paint"]
    for line in world.road_polylines:
        _paint_band(g, line, -0.075, 0.075, paint, skip=TRIM + 1.0, dash=3.0)
        for side in (-1, 1):
            _paint_band(g, line, *sorted((side * (HW - 0.35), side * (HW - 0.2))), paint, skip=TRIM + 1.0)


def _paint_band(g: Raster, line: np.ndarray, lo: float, hi: float, material: int, extend: float = 0.0,
                skip: float = 0.0, dash: float = 0.0) -> None:
    """Paint cells whose left offset from ``line`` is in [lo, hi]; ``extend`` m past both ends, ``skip``
    m left unpainted at both ends, dashes of ``dash`` m on / off when > 0."""
    seg = np.diff(line, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    s_start = np.concatenate([[0.0], np.cumsum(seg_len)])
    total = s_start[-1]
    reach = max(abs(lo), abs(hi))
    for k, (p0, d, length) in enumerate(zip(line[:-1], seg, seg_len)):
        t = d / length
        pad0 = extend if k == 0 else 0.3
        pad1 = extend if k == len(seg) - 1 else 0.3
        p1 = p0 + d
        jj, ii, x, y = g.window(min(p0[0], p1[0]) - reach - 1, min(p0[1], p1[1]) - reach - 1,
                                max(p0[0], p1[0]) + reach + 1, max(p0[1], p1[1]) + reach + 1)
        u = (x - p0[0]) * t[0] + (y - p0[1]) * t[1]
        v = (y - p0[1]) * t[0] - (x - p0[0]) * t[1]
        s = s_start[k] + u
        keep = (u >= -pad0) & (u <= length + pad1) & (v >= lo) & (v <= hi)
        if skip > 0:
            keep &= (s >= skip) & (s <= total - skip)
        if dash > 0:
            keep &= np.floor(s / dash) % 2 == 0
        g.codes[jj[keep], ii[keep]] = material


@dataclass
class Scenery:
    primitives: Primitives
    parking_slots: np.ndarray  # (S, 3) x, y, heading
    bicycle_slots: np.ndarray  # (B, 3) x, y, heading
    crossings: np.ndarray  # (C, 4) x, y, road heading, edge index


class _Placer:
    """Rejection placement: footprints must lie on allowed ground and off every occupied cell."""

    def __init__(self, ground: Raster):
        self.g, self.rows = ground, []

    def free(self, cells, allowed: tuple[int, ...]) -> bool:
        jj, ii = cells
        if jj.size == 0 or self.g.occupied[jj, ii].any():
            return False
        return bool(np.all(np.isin(self.g.codes[jj, ii], allowed)))

    def reserve(self, cx, cy, heading, hl, hw, allowed=(GRASS,), margin=0.5) -> bool:
        """Occupy an oriented rectangle (inflated by ``margin``) if it is free; no object is added."""
        cells = self.g.rect(cx, cy, heading, hl + margin, hw + margin)
        if not self.free(cells, allowed):
            return False
        self.g.occupied[cells] = True
        return True

    def box(self, cx, cy, heading, hl, hw, z0, z1, material, allowed=(GRASS,), margin=0.5) -> bool:
        if not self.reserve(cx, cy, heading, hl, hw, allowed, margin):
            return False
        self.rows.append((BOX, cx, cy, heading, hl, hw, z0, z1, material, 0))
        return True

    def pole(self, cx, cy, r, z1, allowed=(GRASS, SIDEWALK), material="metal-pole", margin=0.3) -> bool:
        cells = self.g.rect(cx, cy, 0.0, r + margin, r + margin)
        if not self.free(cells, allowed):
            return False
        self.g.occupied[cells] = True
        self.rows.append((CYLINDER, cx, cy, 0.0, r, r, 0.0, z1, material, 0))
        return True

    def tree(self, cx, cy, rng: np.random.Generator, allowed=(GRASS,)) -> bool:
        trunk = rng.uniform(0.12, 0.28)
        base, depth, crown = rng.uniform(2.3, 3.2), rng.uniform(3.0, 7.0), rng.uniform(1.4, 3.2)
        cells = self.g.rect(cx, cy, 0.0, 0.9, 0.9)
        if not self.free(cells, allowed):
            return False
        self.g.occupied[cells] = True
        self.rows.append((CYLINDER, cx, cy, 0.0, trunk, trunk, 0.0, base + 1.0, "bark", 0))
        self.rows.append((CYLINDER, cx, cy, 0.0, crown, crown, base, base + depth, "foliage", 0))
        return True


def _frame(heading: float) -> tuple[np.ndarray, np.ndarray]:
    """Forward and left unit vectors of a heading (rad CCW from north)."""
    return np.array([-np.sin(heading), np.cos(heading)]), np.array([-np.cos(heading), -np.sin(heading)])


def place_scenery(world, rng: np.random.Generator) -> Scenery:
    """Paint the ground and place every static object of ``world`` (deterministic in ``rng``)."""
    paint_roads(world)
    p = _Placer(world.ground)
    crossings = _crossings(world, rng)
    slots: list = []
    bikes: list = []
    _street_furniture(world, p, rng)
    area = world.area
    idx = np.arange(area.cols * area.rows).reshape(area.rows, area.cols)
    kinds = ("building", "parking", "park", "field")
    w = np.asarray(area.block_weights, float)
    for j in range(area.rows - 1):
        for i in range(area.cols - 1):
            corners = world.nodes[[idx[j, i], idx[j, i + 1], idx[j + 1, i], idx[j + 1, i + 1]]]
            kind = kinds[int(rng.choice(4, p=w / w.sum()))]
            _block(p, rng, kind, corners.mean(axis=0), area, slots, bikes)
    x0, y0, x1, y1 = world.ground.bounds
    for _ in range(MARGIN_BUILDINGS):  # the campus goes on beyond its outer roads
        hl, hw = rng.uniform(8, 25), rng.uniform(6, 14)
        p.box(rng.uniform(x0 + hl, x1 - hl), rng.uniform(y0 + hl, y1 - hl), area.rotation - np.pi / 2, hl, hw,
              0.0, rng.uniform(6, 25), BUILDING_MATERIALS[int(rng.integers(3))], margin=3.0)
    for _ in range(int(TREE_DENSITY * (x1 - x0) * (y1 - y0))):
        p.tree(rng.uniform(x0 + 2, x1 - 2), rng.uniform(y0 + 2, y1 - 2), rng)
    return Scenery(Primitives.from_rows(p.rows), np.asarray(slots, float).reshape(-1, 3),
                   np.asarray(bikes, float).reshape(-1, 3), crossings)


def _crossings(world, rng: np.random.Generator) -> np.ndarray:
    """Zebra crossings on some roads (painted); returns (C, 4) x, y, road heading, edge index."""
    out = []
    paint = MATERIAL_INDEX["road-paint"]
    for k, line in enumerate(world.road_polylines):
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(line, axis=0).T))])
        if s[-1] < 40.0 or rng.random() > CROSSING_PROBABILITY:
            continue
        at = rng.uniform(15.0, s[-1] - 15.0)
        x, y = np.interp(at, s, line[:, 0]), np.interp(at, s, line[:, 1])
        n = min(int(np.searchsorted(s, at)), len(line) - 1)
        d = line[n] - line[n - 1]
        h = float(np.arctan2(-d[0], d[1]))
        jj, ii = world.ground.rect(x, y, h, 1.5, HW - 0.3)
        g = world.ground
        cx, cy = g.x0 + (ii + 0.5) * g.res, g.y0 + (jj + 0.5) * g.res
        v = (cx - x) * np.cos(h) + (cy - y) * np.sin(h)
        stripe = np.floor((v + HW) / 0.45) % 2 == 0
        world.ground.codes[jj[stripe], ii[stripe]] = paint
        out.append((x, y, h, k))
    return np.asarray(out, float).reshape(-1, 4)


def _street_furniture(world, p: _Placer, rng: np.random.Generator) -> None:
    for line in world.road_polylines:
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(line, axis=0).T))])
        head = np.arctan2(-np.gradient(line[:, 0]), np.gradient(line[:, 1]))

        def at(v, _s=s, _line=line, _head=head):
            return (np.interp(v, _s, _line[:, 0]), np.interp(v, _s, _line[:, 1]),
                    float(np.interp(v, _s, _head)))

        light_side = rng.choice([-1.0, 1.0])
        for v in np.arange(rng.uniform(8.0, 8.0 + LIGHT_SPACING), s[-1] - 8.0, LIGHT_SPACING):
            x, y, h = at(v)
            _, left = _frame(h)
            off = light_side * (HW + SW - 0.3)
            p.pole(x + off * left[0], y + off * left[1], 0.08, 6.5)
        for v, direction in ((s[-1] - 8.0, 1.0), (8.0, -1.0)):  # a sign on the left of each approach
            if rng.random() < 0.6 and s[-1] > 24.0:
                x, y, h = at(v)
                h = h if direction > 0 else h + np.pi
                fwd, left = _frame(h)
                px, py = x + (HW + 0.45) * left[0], y + (HW + 0.45) * left[1]
                if p.pole(px, py, 0.04, 2.55, allowed=(SIDEWALK,)):
                    p.rows.append((BOX, px - 0.07 * fwd[0], py - 0.07 * fwd[1], h + np.pi / 2, 0.3, 0.015,
                                   1.95, 2.55, "sign-face", 0))
        for side in (-1.0, 1.0):
            u = rng.random()
            if u < 0.35:  # a row of street trees
                for v in np.arange(rng.uniform(6, 12), s[-1] - 6, rng.uniform(9, 13)):
                    x, y, h = at(v)
                    _, left = _frame(h)
                    p.tree(x + side * (HW + SW + 1.8) * left[0], y + side * (HW + SW + 1.8) * left[1], rng)
            elif u < 0.6:  # hedges or a fence along the frontage
                fence = rng.random() < 0.4
                mat, half_w, z1 = (("block-fence", 0.08, 1.2) if fence
                                   else ("hedge", 0.4, rng.uniform(0.8, 1.3)))
                for v in np.arange(rng.uniform(8, 14), s[-1] - 10, rng.uniform(9, 13)):
                    x, y, h = at(v)
                    _, left = _frame(h)
                    off = side * (HW + SW + 0.4 + half_w)
                    p.box(x + off * left[0], y + off * left[1], h, 3.5, half_w, 0.0, z1, mat, margin=0.2)


def _block(p: _Placer, rng: np.random.Generator, kind: str, centre: np.ndarray, area, slots: list,
           bikes: list) -> None:
    """Fill one block between four intersections."""
    inset = HW + SW + 1.5
    ex, ey = area.block[0] / 2 - inset, area.block[1] / 2 - inset
    rot = area.rotation
    east = np.array([np.cos(rot), np.sin(rot)])
    north = np.array([-np.sin(rot), np.cos(rot)])
    h_east = rot - np.pi / 2  # heading whose forward is the block's east axis

    def world_xy(a, b):
        q = centre + a * east + b * north
        return float(q[0]), float(q[1])

    if kind == "building":
        for _ in range(rng.integers(2, 5)):
            for _ in range(12):
                hl, hw = rng.uniform(7, min(22, ex)), rng.uniform(5, min(14, ey))
                a, b = rng.uniform(-ex + hl, ex - hl), rng.uniform(-ey + hw, ey - hw)
                if p.box(*world_xy(a, b), h_east, hl, hw, 0.0, rng.uniform(6, 22),
                         BUILDING_MATERIALS[int(rng.integers(3))], margin=2.0):
                    side = rng.choice([-1.0, 1.0])
                    for q in np.arange(-min(hl - 1, 3.0), min(hl - 1, 3.0) + 1e-9, 0.75):
                        x, y = world_xy(a + q, b + side * (hw + 3.2))
                        if p.reserve(x, y, rot, 0.85, 0.25, margin=0.1):  # the traffic parks a bicycle or not
                            bikes.append((x, y, rot))
                    break
        n_trees = int(rng.integers(3, 9))
    elif kind == "parking":
        depth = 2 * STALL[1] + AISLE
        for attempt in range(8):  # shrink and move inwards until the lot fits between the sidewalks
            hl = ex * rng.uniform(0.6, 0.95) * (1.0 - 0.08 * attempt)
            b = rng.choice([-1.0, 1.0]) * (ey - depth / 2 - 0.5 - 1.5 * attempt)
            cx, cy = world_xy(0.0, b)
            jj, ii = p.g.rect(cx, cy, h_east, hl + 0.5, depth / 2 + 0.5)
            if p.free((jj, ii), (GRASS,)):
                break
        if p.free((jj, ii), (GRASS,)):
            p.g.codes[p.g.rect(cx, cy, h_east, hl, depth / 2)] = PARKING
            p.g.occupied[jj, ii] = True
            n = int(2 * hl // STALL[0])
            for k in range(n):
                a = -hl + (k + 0.5) * STALL[0]
                for row in (-1.0, 1.0):
                    bb = b + row * (AISLE / 2 + STALL[1] / 2)
                    x, y = world_xy(a, bb)
                    slots.append((x, y, rot if row > 0 else rot + np.pi))
                    lx, ly = world_xy(a - STALL[0] / 2, bb)
                    p.g.codes[p.g.rect(lx, ly, rot, STALL[1] / 2, 0.06)] = MATERIAL_INDEX["parking-paint"]
            for a in (-hl - 1.2, hl + 1.2):
                p.pole(*world_xy(a, b), 0.08, 7.0, allowed=(GRASS,))
        n_trees = int(rng.integers(4, 10))
    elif kind == "field":
        fx, fy = ex - 2.0, ey - 2.0
        gate = rng.uniform(-fx + 4, fx - 4)
        for a0, a1, bb, vertical in ((-fx, fx, -fy, False), (-fx, fx, fy, False), (-fy, fy, -fx, True),
                                     (-fy, fy, fx, True)):
            edges = np.arange(a0, a1 + 1e-9, 8.0)
            for lo, hi in zip(edges[:-1], edges[1:]):
                if not vertical and bb < 0 and lo <= gate <= hi:
                    continue
                mid = 0.5 * (lo + hi)
                x, y = world_xy(bb, mid) if vertical else world_xy(mid, bb)
                p.box(x, y, rot if vertical else h_east, 0.5 * (hi - lo) - 0.05, 0.03, 0.0, 3.0, "mesh-fence",
                      margin=0.1)
        n_trees = int(rng.integers(2, 6))
    else:  # park
        n_trees = int(ex * ey / 60)
        for _ in range(int(rng.integers(2, 5))):
            p.pole(*world_xy(rng.uniform(-ex, ex), rng.uniform(-ey, ey)), 0.06, 4.0, allowed=(GRASS,))
    for _ in range(int(rng.integers(1, 5))):
        p.box(*world_xy(rng.uniform(-ex, ex), rng.uniform(-ey, ey)), h_east + rng.choice([0, np.pi / 2]),
              rng.uniform(1.5, 5.0), 0.45, 0.0, rng.uniform(0.7, 1.3), "hedge", margin=0.3)
    for _ in range(n_trees):
        p.tree(*world_xy(rng.uniform(-ex, ex), rng.uniform(-ey, ey)), rng)
