"""A Velodyne HDL-32E model over the 2.5-D campus (the paper's LiDAR, Table 2;
[Conventions: sensors][conventions-sensors]).

How a scan is cast: everything above the ground is a vertical prism (box, segment or cylinder over a 2-D
footprint, with a height interval [z0, z1]). For one azimuth the horizontal ray enters a footprint at
horizontal distance d_in and leaves it at d_out; beam b of elevation e_b is at height H + d tan(e_b) there,
so it hits the prism at the smallest d in [d_in, d_out] where that height lies in [z0, z1]: on its side, or
on its top or bottom when the beam passes over or under the entry point. All 32 beams of all azimuths are
resolved at once as one (pairs x 32) array, where a pair is an (azimuth, prism) combination the prism's
angular extent allows; the nearest hit per (azimuth, beam) wins against the ground plane z = 0 (hit at
d = H / tan(-e)).

Sensor effects: Gaussian range noise, dropouts that grow with range and fall with reflectivity (the received
power of a diffuse target goes as reflectivity / range^2, so the range at which a target of reflectivity rho
is lost scales as sqrt(rho)), beams passing through porous materials (foliage, mesh fences), intensity from
reflectivity and incidence angle, and sunlight: at noon the solar background at 905 nm raises the detector's
noise floor, which widens the range noise and shortens the detection range (SUN_EFFECT; evening weaker,
night none). The rotation during a 0.1 s sweep (motion distortion) is not modelled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ipclab.perception.projection import HDL32E_ELEVATIONS_DEG
from ipclab.route.geodesy import wrap_angle
from ipclab.sim.geometry import (
    CYLINDER,
    MATERIAL_LABEL,
    MATERIAL_POROSITY,
    MATERIAL_REFLECTIVITY,
    Primitives,
    expand_runs,
)

REAL_AZIMUTH_STEP_DEG = 0.166  # [deg] the real sensor at 10 Hz: about 69,400 points a revolution
# condition -> (range-noise factor, detection-range factor): solar background raising the noise floor
SUN_EFFECT = {"noon": (1.5, 0.85), "evening": (1.15, 0.95), "night": (1.0, 1.0)}
SORT_KEY_BITS = 24  # pair index bits in the packed (distance, pair) sort key
SORT_KEY_SCALE = 1e4  # distance quantum of the sort key: 0.1 mm
NO_HIT = np.iinfo(np.int64).max


@dataclass(frozen=True)
class LidarConfig:
    """HDL-32E settings.

    Attributes
    ----------
    azimuth_step_deg : float
        Horizontal step. 0.4 deg (900 azimuths, 28,800 rays) instead of the real 0.166 deg (2,170 azimuths,
        69,400 rays): the same 32 beams, 2.4x fewer points, so a scan casts 2.4x faster and a PCD is 2.4x
        smaller, while the BEV (0.125 m cells) still gets a point per cell out to ~18 m across each ring.
    height : LiDAR height above the ground on the WHILL's mast [m] (seat ~0.5 m, mast top ~1.8 m).
    mount_forward : LiDAR position ahead of the pose point (the wheel axle centre) [m].
    min_range, max_range : returns outside are discarded [m]; 100 m is the HDL-32E's usable range.
    range_sigma : range noise, 1 sigma [m] (the HDL-32E datasheet: < 2 cm).
    dropout_base : dropout probability of a strong, near return.
    reference_reflectivity : a target of this reflectivity is lost at ``max_range`` [0..1].
    intensity_sigma : relative noise of the intensity.
    sunlight : apply SUN_EFFECT for the scan's condition.
    """

    azimuth_step_deg: float = 0.4
    height: float = 1.80
    mount_forward: float = 0.0
    min_range: float = 1.0
    max_range: float = 100.0
    range_sigma: float = 0.02
    dropout_base: float = 0.02
    reference_reflectivity: float = 0.2
    intensity_sigma: float = 0.05
    sunlight: bool = True

    def __post_init__(self):
        if not (0.05 <= self.azimuth_step_deg <= 10.0):
            raise ValueError(f"azimuth_step_deg must lie in [0.05, 10], got {self.azimuth_step_deg}")
        if not (0 < self.min_range < self.max_range) or self.height <= 0:
            raise ValueError(f"need 0 < min_range < max_range and height > 0, got min_range="
                             f"{self.min_range}, max_range={self.max_range}, height={self.height}")

    @property
    def n_azimuth(self) -> int:
        """Azimuths a revolution: round(360 / azimuth_step_deg); the step used is 360 / n_azimuth."""
        return int(round(360.0 / self.azimuth_step_deg))

    @property
    def step_rad(self) -> float:
        """Effective azimuth step [rad] (2 pi / n_azimuth)."""
        return 2.0 * np.pi / self.n_azimuth


@dataclass
class LidarScan:
    """One revolution, ego frame (x right, y forward, z up, origin at the LiDAR).

    Attributes
    ----------
    points : float32 (N, 4) x, y, z [m], intensity [0..1] (like SemanticKITTI remission).
    labels : uint32 (N,) SemanticKITTI raw labels.  classes : int64 (N,) learning classes 0..19.
    instances : uint32 (N,) object ids (0 = stuff).  ring : uint8 (N,) laser index in firing order.
    azimuth : uint16 (N,) azimuth index; the azimuth is index * 360 / n_azimuth deg, clockwise from forward.
    """

    points: np.ndarray
    labels: np.ndarray
    classes: np.ndarray
    instances: np.ndarray
    ring: np.ndarray
    azimuth: np.ndarray

    def __len__(self) -> int:
        return int(self.points.shape[0])


def _condition_group(condition: str) -> str:
    return condition.rstrip("0123456789")


class Lidar:
    """The HDL-32E: ``Lidar(config, seed).scan(world, pose, traffic)``."""

    def __init__(self, config: LidarConfig | None = None, seed: int = 0):
        self.config = config or LidarConfig()
        self.seed = int(seed)
        self._rng = np.random.default_rng([self.seed, 31])
        c = self.config
        self._psi = np.arange(c.n_azimuth) * c.step_rad  # clockwise from forward
        self._tan = np.tan(np.radians(HDL32E_ELEVATIONS_DEG))
        self._cos_e = np.cos(np.radians(HDL32E_ELEVATIONS_DEG))
        with np.errstate(divide="ignore"):
            self._d_ground = np.where(self._tan < 0, c.height / -self._tan, np.inf)  # horizontal [m]

    def ray_directions(self) -> np.ndarray:
        """(n_azimuth * 32, 3) unit ray directions in the ego frame, azimuth-major, firing order inside."""
        e = np.radians(HDL32E_ELEVATIONS_DEG)
        sp, cp = np.sin(self._psi)[:, None], np.cos(self._psi)[:, None]
        return np.stack([sp * np.cos(e), cp * np.cos(e), np.broadcast_to(np.sin(e), (len(self._psi), 32))],
                        axis=-1).reshape(-1, 3)

    def scan(self, world, pose, traffic=None, frame: int | None = None,
             condition: str | None = None) -> LidarScan:
        """Cast one revolution from ``pose`` = (x, y, heading) of the vehicle in the world frame.

        Parameters
        ----------
        world : ipclab.sim.world.World
        pose : (x [m], y [m], heading [rad CCW from north]); the LiDAR sits ``mount_forward`` ahead of it.
        traffic : ipclab.sim.traffic.Traffic or None (then only the static world is seen).
        frame : with an int the noise depends only on (seed, frame); None draws from the Lidar's own stream.
        condition : "noon" / "evening" / "night" (digits stripped) for SUN_EFFECT; default traffic.condition.

        Returns
        -------
        LidarScan with points ordered azimuth-major, laser firing order within an azimuth.
        """
        pose = np.asarray(pose, dtype=float)
        if pose.shape != (3,) or not np.all(np.isfinite(pose)):
            raise ValueError(f"pose must be finite (x, y, heading), got {pose!r}")
        cfg = self.config
        rng = self._rng if frame is None else np.random.default_rng([self.seed, 31, int(frame)])
        if condition is None:
            condition = traffic.condition if traffic is not None else "night"
        group = _condition_group(condition)
        if group not in SUN_EFFECT:
            raise ValueError(f"condition must be noon, evening or night (optionally + digit), "
                             f"got {condition!r}")
        noise_k, range_k = SUN_EFFECT[group] if cfg.sunlight else (1.0, 1.0)
        x, y, h = pose
        fwd, right = np.array([-np.sin(h), np.cos(h)]), np.array([np.cos(h), np.sin(h)])
        sx, sy = np.array([x, y]) + cfg.mount_forward * fwd
        prims = world.static_primitives.near(sx, sy, cfg.max_range)
        if traffic is not None:
            prims = Primitives.concat(prims, traffic.primitives().near(sx, sy, cfg.max_range))
        d_best, pair_prim, pair_cos, pair_top = self._cast(prims, sx, sy, fwd, right, rng)
        # ground plane wins where nothing nearer was hit
        ground = self._d_ground[None, :] < d_best
        d = np.where(ground, self._d_ground[None, :], d_best)  # (A, 32) horizontal distance
        rng3 = d / self._cos_e[None, :]
        valid = np.isfinite(d) & (rng3 >= cfg.min_range) & (rng3 <= cfg.max_range)
        ia, ib = np.nonzero(valid)
        dh, r3, is_ground = d[ia, ib], rng3[ia, ib], ground[ia, ib]
        sp, cp = np.sin(self._psi[ia]), np.cos(self._psi[ia])
        gx, gy = sx + dh * (sp * right[0] + cp * fwd[0]), sy + dh * (sp * right[1] + cp * fwd[1])
        prim = np.where(is_ground, 0, pair_prim[ia, ib])
        has = len(prims) > 0
        material = np.where(is_ground, world.ground_material(gx, gy), prims.material[prim] if has else 0)
        labels = np.where(is_ground, MATERIAL_LABEL[material], prims.label[prim] if has else 0)
        instances = np.where(is_ground, 0, prims.instance[prim] if has else 0).astype(np.uint32)
        sin_e = np.abs(np.sin(np.radians(HDL32E_ELEVATIONS_DEG)))[ib]
        cos_inc = np.where(is_ground | pair_top[ia, ib], sin_e, pair_cos[ia, ib] * self._cos_e[ib])
        rho = MATERIAL_REFLECTIVITY[material]
        r_lost = cfg.max_range * range_k * np.sqrt(rho / cfg.reference_reflectivity)
        p_drop = cfg.dropout_base + (1 - cfg.dropout_base) * np.clip(r3 / r_lost, 0.0, 1.0) ** 2
        keep = rng.random(r3.shape) >= p_drop
        noisy = r3 + rng.normal(0.0, cfg.range_sigma * noise_k, r3.shape)
        keep &= (noisy >= cfg.min_range) & (noisy <= cfg.max_range)
        scale = (noisy / r3)[keep]
        ia, ib, dh = ia[keep], ib[keep], dh[keep]
        inten = rho[keep] * (0.5 + 0.5 * np.clip(cos_inc[keep], 0.0, 1.0))
        inten = np.clip(inten * (1.0 + rng.normal(0.0, cfg.intensity_sigma, inten.shape)), 0.0, 1.0)
        pts = np.stack([dh * np.sin(self._psi[ia]) * scale, dh * np.cos(self._psi[ia]) * scale,
                        dh * self._tan[ib] * scale, inten], axis=1).astype(np.float32)
        labels = labels[keep].astype(np.uint32)
        return LidarScan(pts, labels, _raw_to_class(labels), instances[keep], ib.astype(np.uint8),
                         ia.astype(np.uint16))

    def _cast(self, prims: Primitives, sx: float, sy: float, fwd: np.ndarray, right: np.ndarray,
              rng: np.random.Generator):
        """Nearest prism hit per (azimuth, beam): horizontal distance (inf = none), primitive index, cosine of
        the 2-D incidence on a side face, and whether the top or bottom face was hit; each (A, 32)."""
        cfg = self.config
        n_az, step = cfg.n_azimuth, cfg.step_rad
        shape = (n_az, 32)
        nothing = np.full(shape, np.inf), np.zeros(shape, np.intp), np.zeros(shape), np.zeros(shape, bool)
        if len(prims) == 0:
            return nothing
        # primitives in the ego frame
        dx, dy = prims.cx - sx, prims.cy - sy
        cx, cy = dx * right[0] + dy * right[1], dx * fwd[0] + dy * fwd[1]
        ux, uy = prims.ux * right[0] + prims.uy * right[1], prims.ux * fwd[0] + prims.uy * fwd[1]
        is_cyl = prims.kind == CYLINDER
        # azimuth span of each footprint (clockwise from forward: psi = atan2(x, y))
        psi_c = np.arctan2(cx, cy)
        dist = np.hypot(cx, cy)
        half = np.arcsin(np.clip(prims.hl / np.maximum(dist, 1e-9), 0.0, 1.0))
        lo, hi = -half, half
        inside = is_cyl & (dist <= prims.hl)
        corners = np.array([[1, 1], [1, -1], [-1, 1], [-1, -1]], float)
        vx, vy = -uy, ux
        kx = cx[:, None] + corners[:, 0] * (prims.hl * ux)[:, None] + corners[:, 1] * (prims.hw * vx)[:, None]
        ky = cy[:, None] + corners[:, 0] * (prims.hl * uy)[:, None] + corners[:, 1] * (prims.hw * vy)[:, None]
        rel = wrap_angle(np.arctan2(kx, ky) - psi_c[:, None])
        ou, ov = -(cx * ux + cy * uy), -(cx * vx + cy * vy)  # sensor in box coordinates
        box_inside = ~is_cyl & (np.abs(ou) <= prims.hl) & (np.abs(ov) <= prims.hw)
        lo = np.where(is_cyl, lo, rel.min(axis=1))
        hi = np.where(is_cyl, hi, rel.max(axis=1))
        full = inside | box_inside
        k_lo = np.where(full, 0, np.ceil((psi_c + lo) / step)).astype(np.int64)
        k_hi = np.where(full, n_az - 1, np.floor((psi_c + hi) / step)).astype(np.int64)
        count = np.maximum(k_hi - k_lo + 1, 0)
        pidx, k = expand_runs(count)
        k = (k_lo[pidx] + k) % n_az
        # 2-D ray vs footprint for every pair
        sa, ca = np.sin(k * step), np.cos(k * step)
        d_in, d_out, cos2d = ray_footprint(sa, ca, cx[pidx], cy[pidx], ux[pidx], uy[pidx], prims.hl[pidx],
                                            prims.hw[pidx], is_cyl[pidx])
        ok = (d_out >= 0) & (d_in <= cfg.max_range) & (d_in <= d_out)
        pidx, k, d_in, d_out, cos2d = pidx[ok], k[ok], np.maximum(d_in[ok], 0.0), d_out[ok], cos2d[ok]
        if pidx.size == 0:
            return nothing
        # height slab per beam: the d-interval where H + d tan(e) lies in [z0, z1]
        a0 = (prims.z0[pidx] - cfg.height)[:, None]
        a1 = (prims.z1[pidx] - cfg.height)[:, None]
        t = self._tan[None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            q0, q1 = a0 / t, a1 / t
        flat = t == 0
        level = (a0 <= 0) & (a1 >= 0)
        zlo = np.where(flat, np.where(level, -np.inf, np.inf), np.where(t > 0, q0, q1))
        zhi = np.where(flat, np.where(level, np.inf, -np.inf), np.where(t > 0, q1, q0))
        d_hit = np.maximum(d_in[:, None], zlo)
        hit = d_hit <= np.minimum(d_out[:, None], zhi)
        porous = MATERIAL_POROSITY[prims.material[pidx]]
        if np.any(porous > 0):
            sel = np.flatnonzero(porous > 0)
            hit[sel] &= rng.random((sel.size, 32)) >= porous[sel, None]
        key = np.where(hit, (np.minimum(d_hit, 1e5) * SORT_KEY_SCALE).astype(np.int64) << SORT_KEY_BITS,
                       NO_HIT)
        key = np.where(hit, key | np.arange(pidx.size)[:, None], NO_HIT)
        order = np.argsort(k, kind="stable")
        ks = k[order]
        az, start = np.unique(ks, return_index=True)
        best = np.full(shape, NO_HIT, dtype=np.int64)
        best[az] = np.minimum.reduceat(key[order], start, axis=0)
        got = best != NO_HIT
        pair = np.where(got, best & ((1 << SORT_KEY_BITS) - 1), 0)
        d_best = np.where(got, d_hit[pair, np.arange(32)[None, :]], np.inf)
        top = got & (d_best > d_in[pair] + 1e-9)
        return d_best, pidx[pair], cos2d[pair], top


def ray_footprint(sa, ca, cx, cy, ux, uy, hl, hw, is_cyl, cos: bool = True):
    """Horizontal ray from the origin along (sa, ca) against footprints; returns d_in, d_out (d_out < d_in or
    d_out < 0 = miss) and |cos| of the 2-D incidence angle on the entry face (None when ``cos`` is False).
    ``is_cyl`` is per footprint, or one bool when all share a shape (the other shape's work is skipped)."""
    if np.ndim(is_cyl) == 0:
        return (_ray_cylinder(sa, ca, cx, cy, hl, cos) if is_cyl
                else _ray_box(sa, ca, cx, cy, ux, uy, hl, hw, cos))
    c_in, c_out, c_cos = _ray_cylinder(sa, ca, cx, cy, hl, cos)
    b_in, b_out, b_cos = _ray_box(sa, ca, cx, cy, ux, uy, hl, hw, cos)
    return (np.where(is_cyl, c_in, b_in), np.where(is_cyl, c_out, b_out),
            np.where(is_cyl, c_cos, b_cos) if cos else None)


def _ray_cylinder(sa, ca, cx, cy, r, cos: bool):
    b = cx * sa + cy * ca  # distance along the ray to the closest approach
    disc = b * b - (cx * cx + cy * cy - r * r)
    root = np.sqrt(np.maximum(disc, 0.0))
    c_in, c_out = np.where(disc >= 0, b - root, np.inf), np.where(disc >= 0, b + root, -np.inf)
    return c_in, c_out, (np.where(disc >= 0, root / np.maximum(r, 1e-12), 0.0) if cos else None)


def _ray_box(sa, ca, cx, cy, ux, uy, hl, hw, cos: bool):
    # slab method in box coordinates; a segment is a box of zero width
    vx, vy = -uy, ux
    ou, ov = -(cx * ux + cy * uy), -(cx * vx + cy * vy)
    du, dv = sa * ux + ca * uy, sa * vx + ca * vy
    du = np.where(np.abs(du) < 1e-12, 1e-12, du)
    dv = np.where(np.abs(dv) < 1e-12, 1e-12, dv)
    tu0, tu1 = (-hl - ou) / du, (hl - ou) / du
    tv0, tv1 = (-hw - ov) / dv, (hw - ov) / dv
    u_in, v_in = np.minimum(tu0, tu1), np.minimum(tv0, tv1)
    b_in = np.maximum(u_in, v_in)
    b_out = np.minimum(np.maximum(tu0, tu1), np.maximum(tv0, tv1))
    return b_in, b_out, (np.where(u_in >= v_in, np.abs(du), np.abs(dv)) if cos else None)


def _raw_to_class(labels: np.ndarray) -> np.ndarray:
    """Learning classes via [ipclab.perception.classes.raw_to_class][] ([Conventions:
    classes][conventions-classes])."""
    from ipclab.perception.classes import raw_to_class

    return np.asarray(raw_to_class(labels), dtype=np.int64)
