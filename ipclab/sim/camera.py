"""The front camera of the paper's vehicle (a Stereolabs ZED, Table 2) as a pinhole camera over the campus.

Model. The baselines read each 1280x720 frame resized to 256x128 (W x H) without a crop, so the camera renders
that image directly: the horizontal field of view ``hfov_deg`` spans the 256 columns (ipclab's choice: 85 deg,
a focal length of 698 px at 1280 px, close to a ZED's at 720p; its datasheet's 90 deg is the lens maximum)
and the 16:9 frame's vertical field of view (54.5 deg) the 128 rows, so a pixel is not square (fx = 139.7 px,
fy = 124.2 px at 256x128). The paper gives no mount; ipclab puts the camera ``mount_forward`` = 0.5 m ahead
of the pose point (the WHILL's front edge is at 0.75 m) and ``mount_height`` = 1.2 m above the ground, with
the optical axis level (pitch 0, roll 0), as TransFuser's own camera is mounted
([Conventions: frames][conventions-frames]); a level camera keeps vertical edges vertical, which the casting
below relies on.

Frames. The camera frame has the ego frame's axes (x right, y forward along the optical axis, z up), its
origin at the camera's centre of projection. Pixel (row v, column u) has its centre at (u + 0.5, v + 0.5)
from the image's top-left corner and the principal point is the image centre (W/2, H/2), so a point (X, Y,
Z) of the camera frame with Y > 0 lands at

    u = W/2 + fx X / Y,    v = H/2 - fy Z / Y      ([project][ipclab.sim.camera.Camera.project]).

Casting. A level pinhole camera sees every image column in one vertical plane through its centre: column u
is one azimuth (tan psi = x_u = (u + 0.5 - W/2) / fx) and, measured by the depth Y along the optical axis,
row v rises with slope z_v = (H/2 - v - 0.5) / fy. That is the structure of the HDL-32E's scan
([ipclab.sim.lidar][]: one azimuth, 32 elevations), so the same 2-D ray-footprint intersection serves: for
each (column, prism) pair the column's horizontal ray enters and leaves the footprint, and the rows whose
slope meets the prism's height interval inside that depth range hit it (side, top or bottom). The nearest
hit per pixel wins against the ground plane (Y = -mount_height / z_v) and the sky. A porous surface (foliage,
mesh fence) lets a pixel through with probability porosity^2, in a pattern fixed on the surface
(``HOLE_CELLS``), so a crown looks nearly solid and a fence partly see-through.

Shading and the sensor live in [ipclab.sim.camera_light][]: the hit material's colour lit by sun and sky
(with shadows) at noon and in the evening, by street lamps and the vehicle's own light at night, then
exposure, noise, blur and black level. Same seed and frame, same bytes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ipclab.sim.camera_light import LIGHT_CONDITIONS, sensor_image, shade, sky_gradient
from ipclab.sim.geometry import CYLINDER, MATERIAL_POROSITY, Primitives, expand_runs
from ipclab.sim.lidar import NO_HIT, SORT_KEY_BITS, SORT_KEY_SCALE, ray_footprint

CAMERA_STREAM = 7_003  # spawn-key word of a recording's camera noise stream (situations' is 7_002)
NOISE_BANK = 1 << 20  # standard normal deviates a camera's sensor noise is read from (Camera.noise)
HOLE_CELLS = 12.0  # [1/m] cells a metre of the see-through pattern on porous surfaces
ZED_ASPECT = 1280 / 720  # the recorded frame the baselines resize to 256 x 128


@dataclass(frozen=True)
class CameraConfig:
    """Intrinsics and mount of the front camera (module docstring).

    Attributes
    ----------
    width, height : image size [px] (256 x 128, the baselines' input).
    hfov_deg : horizontal field of view [deg] across ``width``.
    sensor_aspect : width / height of the recorded frame resized to ``width`` x ``height`` (16:9): it sets
        the vertical field of view, 2 atan(tan(hfov / 2) / sensor_aspect).
    mount_forward : camera ahead of the pose point (the rear axle centre) [m].
    mount_height : camera above the ground [m].
    max_range : objects farther than this are not cast (the ground and sky still are) [m].
    """

    width: int = 256
    height: int = 128
    hfov_deg: float = 85.0
    sensor_aspect: float = ZED_ASPECT
    mount_forward: float = 0.5
    mount_height: float = 1.2
    max_range: float = 120.0

    def __post_init__(self):
        if not (isinstance(self.width, int) and isinstance(self.height, int) and 8 <= self.width <= 4096
                and 8 <= self.height <= 4096):
            raise ValueError(f"width and height must be integers in [8, 4096] px, got {self.width!r} x "
                             f"{self.height!r}")
        if not (10.0 <= self.hfov_deg <= 150.0):
            raise ValueError(f"hfov_deg must lie in [10, 150] deg, got {self.hfov_deg}")
        if not (self.sensor_aspect > 0 and self.mount_height > 0 and self.max_range > 1.0):
            raise ValueError(f"need sensor_aspect > 0, mount_height > 0 and max_range > 1 m, got "
                             f"{self.sensor_aspect}, {self.mount_height}, {self.max_range}")

    @property
    def fx(self) -> float:
        """Horizontal focal length [px]: (W / 2) / tan(hfov / 2)."""
        return 0.5 * self.width / math.tan(math.radians(0.5 * self.hfov_deg))

    @property
    def fy(self) -> float:
        """Vertical focal length [px]: (H / 2) / (tan(hfov / 2) / sensor_aspect)."""
        return 0.5 * self.height * self.sensor_aspect / math.tan(math.radians(0.5 * self.hfov_deg))

    @property
    def vfov_deg(self) -> float:
        """Vertical field of view [deg]."""
        return math.degrees(2.0 * math.atan(0.5 * self.height / self.fy))


@dataclass
class CameraHits:
    """What each pixel's ray hit (shape (H, W) unless stated; camera frame, metres).

    Attributes
    ----------
    depth : depth Y along the optical axis (inf: sky).  point : (H, W, 3) hit point.
    normal : (H, W, 3) unit surface normal (float32).  material : material index (-1: sky).
    prim : index into ``prims`` (-1: ground or sky).  prims : Primitives in the camera frame's axes
        (centre and axis rotated, heights above the ground kept).
    """

    depth: np.ndarray
    point: np.ndarray
    normal: np.ndarray
    material: np.ndarray
    prim: np.ndarray
    prims: Primitives


class Camera:
    """The front camera: ``Camera(config, seed).render(world, pose, traffic, condition, frame)``."""

    def __init__(self, config: CameraConfig | None = None, seed: int = 0):
        self.config = c = config or CameraConfig()
        self.seed = int(seed)
        self._x = (np.arange(c.width) + 0.5 - 0.5 * c.width) / c.fx  # (W,) tan of each column's azimuth
        self._z = (0.5 * c.height - np.arange(c.height) - 0.5) / c.fy  # (H,) slope of each row
        self._z = np.where(self._z == 0.0, 1e-12, self._z)  # a level row counts as rising, barely
        rays = np.stack(np.broadcast_arrays(self._x[None, :], 1.0, self._z[:, None]), axis=-1)
        self._rays = (rays / np.linalg.norm(rays, axis=-1, keepdims=True)).astype(np.float32)  # (H, W, 3)
        self._sky = {group: sky_gradient(group, self._rays) for group in LIGHT_CONDITIONS}  # (H, W, 3) each
        z = self._z[:, None]
        self._t_ground = np.where(z < 0, -c.mount_height / z, np.inf)  # (H, 1) depth of the ground per row
        self._bank: np.ndarray | None = None  # the sensor noise's deviates, drawn on first use

    def pose(self, pose) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World (x, y) of the camera and its right and forward unit vectors, for a vehicle ``pose``."""
        pose = np.asarray(pose, dtype=float)
        if pose.shape != (3,) or not np.all(np.isfinite(pose)):
            raise ValueError(f"pose must be finite (x [m], y [m], heading [rad]), got {pose!r}")
        h = pose[2]
        fwd, right = np.array([-np.sin(h), np.cos(h)]), np.array([np.cos(h), np.sin(h)])
        return pose[:2] + self.config.mount_forward * fwd, right, fwd

    def project(self, points: np.ndarray) -> np.ndarray:
        """Pixel coordinates (u, v) of camera-frame points, shape (N, 3) -> (N, 2) [px]; NaN behind."""
        p = np.asarray(points, dtype=float)
        if p.ndim != 2 or p.shape[1] != 3:
            raise ValueError(f"points must have shape (N, 3) (x right, y forward, z up), got {p.shape}")
        c = self.config
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = np.stack([0.5 * c.width + c.fx * p[:, 0] / p[:, 1],
                           0.5 * c.height - c.fy * p[:, 2] / p[:, 1]], axis=1)
        uv[p[:, 1] <= 0] = np.nan
        return uv

    def cast(self, world, pose, traffic=None) -> CameraHits:
        """Nearest surface per pixel: prisms of the world (and traffic), the ground plane, the sky.

        Parameters
        ----------
        world : ipclab.sim.world.World
        pose : (x [m], y [m], heading [rad CCW from north]) of the vehicle's pose point, world frame.
        traffic : ipclab.sim.traffic.Traffic or None.
        """
        c = self.config
        (sx, sy), right, fwd = self.pose(pose)
        prims = world.static_primitives.near(sx, sy, c.max_range)
        if traffic is not None:
            prims = Primitives.concat(prims, traffic.primitives().near(sx, sy, c.max_range))
        dx, dy = prims.cx - sx, prims.cy - sy
        ux, uy = prims.ux, prims.uy
        local = replace(prims, cx=dx * right[0] + dy * right[1], cy=dx * fwd[0] + dy * fwd[1],
                        ux=ux * right[0] + uy * right[1], uy=ux * fwd[0] + uy * fwd[1])
        h, w = c.height, c.width
        col, pidx, t_in, e, v, t = self._pairs(local)
        # the nearest hit per pixel: the least (depth, entry) key; entries run in pair order, so a tie goes to
        # the earlier pair
        key = np.full(h * w, NO_HIT)
        np.minimum.at(key, v * w + col[e],
                      ((np.minimum(t, 1e5) * SORT_KEY_SCALE).astype(np.int64) << SORT_KEY_BITS)
                      | np.arange(e.size))
        got = key != NO_HIT
        win = key[got] & ((1 << SORT_KEY_BITS) - 1)
        pair, depth = np.zeros(h * w, np.int64), np.full(h * w, np.inf)
        pair[got], depth[got] = e[win], t[win]
        got, pair, depth = got.reshape(h, w), pair.reshape(h, w), depth.reshape(h, w)
        z = self._z[:, None]
        t_ground = self._t_ground
        ground = ~got & np.isfinite(t_ground)
        depth = np.where(ground, t_ground, depth)
        d0 = np.where(np.isfinite(depth), depth, 0.0)  # the sky's point is the origin
        point = np.empty((h, w, 3))
        np.multiply(self._x[None, :], d0, out=point[..., 0])
        point[..., 1] = d0
        np.multiply(z, d0, out=point[..., 2])
        prim = np.where(got, pidx[pair] if col.size else 0, -1)
        material = np.full((h, w), -1, dtype=np.int64)
        material[got] = local.material[prim[got]]
        g = np.flatnonzero(ground)
        pg = point.reshape(-1, 3)[g]  # the ground's points, to world coordinates for its material
        material.reshape(-1)[g] = world.ground_material(sx + pg[:, 0] * right[0] + pg[:, 1] * fwd[0],
                                                        sy + pg[:, 0] * right[1] + pg[:, 1] * fwd[1])
        normal = np.zeros((h, w, 3), np.float32)
        normal[..., 2] = np.where(got | ground, 1.0, 0.0)
        if col.size:
            side = got & (depth <= t_in[pair] + 1e-9)
            k = np.flatnonzero(side)
            normal.reshape(-1, 3)[k] = _side_normal(local, prim.reshape(-1)[k], point.reshape(-1, 3)[k])
            normal[got & ~side & (z > 0)] = (0.0, 0.0, -1.0)
        return CameraHits(depth, point, normal, material, prim, local)

    def _pairs(self, local: Primitives):
        """(column, prism) pairs whose ray meets the footprint, column-sorted (column, prism index, entry
        depth), and their hits in pair order: pair, row and depth of each."""
        c = self.config
        half_fov = math.radians(0.5 * c.hfov_deg)
        dist, radius = np.hypot(local.cx, local.cy), local.radius
        psi = np.arctan2(local.cx, local.cy)
        half = np.arcsin(np.clip(radius / np.maximum(dist, 1e-9), 0.0, 1.0))
        inside = dist <= radius
        lo = np.where(inside, -half_fov, np.clip(psi - half, -half_fov, half_fov))
        hi = np.where(inside, half_fov, np.clip(psi + half, -half_fov, half_fov))
        u_lo = np.ceil(0.5 * c.width + c.fx * np.tan(lo) - 0.5).astype(np.int64)
        u_hi = np.floor(0.5 * c.width + c.fx * np.tan(hi) - 0.5).astype(np.int64)
        seen = inside | ((psi + half > -half_fov) & (psi - half < half_fov))
        count = np.where(seen, np.clip(u_hi, -1, c.width - 1) - np.clip(u_lo, 0, c.width) + 1, 0)
        count = np.maximum(count, 0)
        p, k = expand_runs(count)
        col = np.clip(u_lo, 0, c.width)[p] + k
        order = np.argsort(col, kind="stable")
        p, col = p[order], col[order]
        norm = np.hypot(self._x[col], 1.0)
        d_in, d_out, _ = ray_footprint(self._x[col] / norm, 1.0 / norm, local.cx[p], local.cy[p],
                                        local.ux[p], local.uy[p], local.hl[p], local.hw[p],
                                        local.kind[p] == CYLINDER, cos=False)
        ok = (d_out >= 0) & (d_in <= d_out) & (d_in <= c.max_range)
        p, col = p[ok], col[ok]
        t_in, t_out = np.maximum(d_in[ok], 0.0) / norm[ok], d_out[ok] / norm[ok]
        a0, a1 = local.z0[p] - c.mount_height, local.z1[p] - c.mount_height  # the prism's heights, camera
        # only rows whose slope z = a / t can meet a height a in [a0, a1] at a depth t in [t_in, t_out] are
        # tested, a row of margin either side (t_in = 0, inside the footprint: every row of one side)
        with np.errstate(divide="ignore", invalid="ignore"):
            z_lo, z_hi = np.minimum(a0 / t_in, a0 / t_out), np.maximum(a1 / t_in, a1 / t_out)
        z_lo[np.isnan(z_lo)], z_hi[np.isnan(z_hi)] = -np.inf, np.inf  # 0 / 0: a height at the camera's
        h = c.height
        v_top = np.clip(np.floor(0.5 * h - 0.5 - c.fy * z_hi) - 1, 0, h).astype(np.int64)
        v_bot = np.clip(np.ceil(0.5 * h - 0.5 - c.fy * z_lo) + 1, -1, h - 1).astype(np.int64)
        e, v = expand_runs(np.maximum(v_bot - v_top + 1, 0))  # (pair, row) entries of the bands
        v += v_top[e]
        z = self._z[v]
        q0, q1 = a0[e] / z, a1[e] / z
        t = np.maximum(t_in[e], np.minimum(q0, q1))
        hit = ~(t > np.minimum(t_out[e], np.maximum(q0, q1)))
        porous = MATERIAL_POROSITY[local.material[p]] ** 2  # a pixel sees through porosity^2 of a surface
        k = np.flatnonzero(hit & (porous[e] > 0))  # a pattern of holes fixed on the surface, not noise
        if k.size:
            i, ps, tk = e[k], p[e[k]], t[k]
            with np.errstate(invalid="ignore", over="ignore"):
                rx, ry = self._x[col[i]] * tk - local.cx[ps], tk - local.cy[ps]
                along = np.floor(HOLE_CELLS * (rx * local.ux[ps] + ry * local.uy[ps]))
                across = np.floor(HOLE_CELLS * (ry * local.ux[ps] - rx * local.uy[ps]))
                up = np.floor(HOLE_CELLS * (z[k] * tk))
                cell = (along * 73856093 + across * 19349663 + up * 83492791
                        + np.floor(HOLE_CELLS * local.z1[ps]))
            hit[k] = _hash01(np.nan_to_num(cell)) >= porous[i]
        return col, p, t_in, e[hit], v[hit], t[hit]

    def render(self, world, pose, traffic=None, condition: str = "noon",
               frame: int | None = None) -> np.ndarray:
        """The image of ``pose`` under ``condition``: uint8 RGB, shape (H, W, 3).

        Parameters
        ----------
        world, pose, traffic : as for [cast][ipclab.sim.camera.Camera.cast].
        condition : ``noon``, ``evening`` or ``night`` (a test recording's digit is stripped).
        frame : the sensor noise depends only on (seed, frame); None uses frame 0.
        """
        group = str(condition).rstrip("0123456789")
        if group not in LIGHT_CONDITIONS:
            raise ValueError(f"condition must be noon, evening or night (optionally + digit), "
                             f"got {condition!r}")
        hits = self.cast(world, pose, traffic)
        (sx, sy), right, fwd = self.pose(pose)
        radiance = shade(hits, world, group, (sx, sy), right, fwd, self.config.mount_height,
                         self.config.mount_forward, self._rays, self._sky[group])
        return sensor_image(radiance, group, self.noise(0 if frame is None else frame))

    def noise(self, frame: int) -> np.ndarray:
        """Standard normal deviates (H, W, 3), float32, of the sensor noise of ``frame``.

        They are ``NOISE_BANK`` deviates drawn once from the camera's seed, read from an offset drawn from
        (seed, frame): each pixel's noise has the statistics of fresh noise, and two frames' patterns are
        the same sequence shifted (drawing 98,304 fresh deviates a frame took a tenth of the render).
        """
        c = self.config
        n = c.height * c.width * 3
        if self._bank is None:
            seq = np.random.SeedSequence([self.seed, CAMERA_STREAM], spawn_key=(1,))
            self._bank = np.random.default_rng(seq).standard_normal(max(NOISE_BANK, 2 * n), dtype=np.float32)
            self._bank.flags.writeable = False  # frames are views into it
        rng = np.random.default_rng([self.seed, CAMERA_STREAM, int(frame)])
        start = int(rng.integers(len(self._bank) - n + 1))
        return self._bank[start:start + n].reshape(c.height, c.width, 3)


def _side_normal(local: Primitives, prim: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Outward normals (N, 3) of side-face hits ``point`` (N, 3) on prisms ``prim`` (camera frame)."""
    out = np.zeros((len(prim), 3))
    cyl = local.kind[prim] == CYLINDER
    k = np.flatnonzero(cyl)  # a cylinder's normal points away from its axis
    rx, ry = point[k, 0] - local.cx[prim[k]], point[k, 1] - local.cy[prim[k]]
    r = np.maximum(np.hypot(rx, ry), 1e-12)
    out[k, 0], out[k, 1] = rx / r, ry / r
    k = np.flatnonzero(~cyl)  # a box's is that of the face nearest the point
    q = prim[k]
    rx, ry = point[k, 0] - local.cx[q], point[k, 1] - local.cy[q]
    ux, uy = local.ux[q], local.uy[q]
    a, b = rx * ux + ry * uy, rx * -uy + ry * ux  # along the long axis and across it
    across = np.abs(a) - local.hl[q] < np.abs(b) - local.hw[q]  # nearer a long face than an end face
    cx, cy = local.cx[q], local.cy[q]  # the camera (origin) lies outside the face it sees
    sa = np.where(across, 0.0, np.sign(-(cx * ux + cy * uy)))
    sb = np.where(across, np.sign(cx * uy - cy * ux), 0.0)
    out[k, 0], out[k, 1] = sa * ux - sb * uy, sa * uy + sb * ux
    return out


def _hash01(cell: np.ndarray) -> np.ndarray:
    """A deterministic uniform number in [0, 1) per integer-valued cell id (float array of any shape)."""
    k = np.asarray(cell, dtype=np.float64).astype(np.int64).view(np.uint64)
    k = (k ^ (k >> np.uint64(33))) * np.uint64(0xFF51AFD7ED558CCD)
    k = (k ^ (k >> np.uint64(33))) * np.uint64(0xC4CEB9FE1A85EC53)
    return ((k ^ (k >> np.uint64(33))) >> np.uint64(11)).astype(np.float64) / float(1 << 53)
