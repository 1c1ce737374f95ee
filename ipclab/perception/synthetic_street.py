"""A small synthetic street, ray-cast analytically with the HDL-32E's 32 lasers
([Conventions: sensors][conventions-sensors]).

This is where ipclab's bundled scans (``data_samples/scans``) come from until the simulator lands, and what
tests and benchmarks use when they need a realistic scan with exact labels. The scene is built in a fixed
*scene frame* (x right, y forward along the road, z up from the ground, metres); the LiDAR sits
``LIDAR_HEIGHT`` above the ground at a pose (x, y, yaw) and every returned point is in the ego frame
([Conventions: frames][conventions-frames]: origin at the LiDAR, x right, y forward, z up).

The street ([campus_street][ipclab.perception.synthetic_street.campus_street]): a 7 m road along y, 2.5 m
sidewalks either side, terrain beyond, a parking strip on the left, a building and a hedge on the right, a low
fence and trees on the left, two cars, a pedestrian, five poles and a traffic sign. Each surface carries a raw
SemanticKITTI label (``ipclab.perception.classes.LEARNING_MAP``) and a reflectivity that sets the intensity.

Regenerate the bundled scans with ``python -m ipclab.perception.synthetic_street --out data_samples/scans``.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ipclab.perception import classes as learning_classes
from ipclab.perception import scans
from ipclab.perception.projection import HDL32E_ELEVATIONS_DEG

LIDAR_HEIGHT = 1.8  # [m] HDL-32E above the ground on the WHILL's mast (assumed, like ipclab.sim)
MAX_RANGE = 100.0  # [m] usable range of the HDL-32E; farther surfaces give no return
RANGE_NOISE = 0.02  # [m] 1-sigma range noise (HDL-32E accuracy about +-2 cm)
AZIMUTH_STEP = math.radians(0.166)  # [rad] 10 Hz spin: 2168 azimuths x 32 lasers, about 69,400 rays
SAMPLE_AZIMUTH_STEP = math.radians(0.25)  # [rad] coarser step of the bundled scans (keeps them under 5 MB)
SAMPLE_POSES = (
    (0.0, 0.0, 0.0),
    (0.0, 5.0, 0.0),
    (1.0, 10.0, math.radians(10.0)),
)  # (x [m], y [m], yaw [rad])
INTENSITY_NOISE = 0.02  # 1-sigma noise on the [0, 1] intensity

# Reflectivity in [0, 1] of each raw label (KITTI remission scale).
REFLECTIVITY = {40: 0.12, 44: 0.18, 48: 0.30, 72: 0.25, 50: 0.45, 51: 0.35, 10: 0.60, 30: 0.30, 80: 0.50,
                81: 0.95, 70: 0.40, 71: 0.20}  # fmt: skip
DEFAULT_REFLECTIVITY = 0.3  # for labels not listed above
_REFLECTIVITY_LUT = np.full(0x10000, DEFAULT_REFLECTIVITY)
_REFLECTIVITY_LUT[list(REFLECTIVITY)] = list(REFLECTIVITY.values())


@dataclass(frozen=True)
class Scene:
    """Analytic primitives of a scene, in the scene frame [m].

    Attributes
    ----------
    boxes : ndarray, shape (B, 7)
        Axis-aligned boxes ``x0, y0, z0, x1, y1, z1, raw``.
    cylinders : ndarray, shape (C, 6)
        Upright cylinders ``cx, cy, radius, z0, z1, raw``.
    spheres : ndarray, shape (S, 5)
        ``cx, cy, cz, radius, raw``.
    ground : ndarray, shape (G, 5)
        Ground rectangles on z = 0 ``x0, x1, y0, y1, raw``; the first that contains a point labels it.
    ground_raw : int
        Raw label of the ground outside every rectangle.
    """

    boxes: np.ndarray = field(default_factory=lambda: np.zeros((0, 7)))
    cylinders: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    spheres: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    ground: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    ground_raw: int = 72  # terrain


@dataclass(frozen=True)
class SyntheticScan:
    """A ray-cast scan. ``points`` (N, 3) float32 ego frame [m]; ``intensity`` (N,) float32 in [0, 1];
    ``raw`` (N,) uint16 raw SemanticKITTI ids; ``beam`` (N,) int64 laser index into HDL32E_ELEVATIONS_DEG."""

    points: np.ndarray
    intensity: np.ndarray
    raw: np.ndarray
    beam: np.ndarray

    @property
    def classes(self) -> np.ndarray:
        """Learning classes 0..19 of the points ([ipclab.perception.classes.raw_to_class][])."""
        return learning_classes.raw_to_class(self.raw)

    @property
    def xyzi(self) -> np.ndarray:
        """(N, 4) float32 ego-frame points with intensity, as [ipclab.perception.scans.load_scan][] returns
        them."""
        return np.column_stack([self.points, self.intensity]).astype(np.float32)


def campus_street() -> Scene:
    """The documented default street (see the module docstring); raw labels in the last column."""
    car, person, pole, sign, trunk, tree, hedge = 10, 30, 80, 81, 71, 70, 70
    boxes = [
        (9.0, -10.0, 0.0, 20.0, 30.0, 8.0, 50),  # building on the right
        (-6.3, -20.0, 0.0, -6.1, 8.0, 1.2, 51),  # low fence on the left
        (0.9, 12.0, 0.0, 2.7, 16.4, 1.5, car),  # car ahead in the right lane (1.8 x 4.4 x 1.5 m)
        (-10.5, 14.0, 0.0, -8.7, 18.4, 1.5, car),  # car in the parking strip
        (5.2, 15.95, 2.2, 5.8, 16.05, 2.8, sign),  # sign on the second right pole
        (6.5, -15.0, 0.0, 7.5, 2.0, 1.0, hedge),  # hedge on the right
    ]
    poles = [(5.5, y, 0.1, 0.0, 5.0, pole) for y in (4.0, 16.0, 28.0)] + [
        (-5.5, y, 0.1, 0.0, 5.0, pole) for y in (10.0, 22.0)
    ]
    trees = ((-7.5, -5.0), (-7.5, 30.0), (-14.0, 5.0))
    cylinders = (
        poles + [(4.5, 7.0, 0.25, 0.0, 1.7, person)] + [(x, y, 0.2, 0.0, 2.5, trunk) for x, y in trees]
    )
    spheres = [(x, y, 3.8, 2.0, tree) for x, y in trees]
    ground = [
        (-3.5, 3.5, -1e9, 1e9, 40),  # road, 7 m wide
        (3.5, 6.0, -1e9, 1e9, 48),  # sidewalks
        (-6.0, -3.5, -1e9, 1e9, 48),
        (-12.0, -6.0, 10.0, 25.0, 44),  # parking strip
    ]
    return Scene(
        np.array(boxes, float), np.array(cylinders, float), np.array(spheres, float), np.array(ground)
    )


def ray_directions(azimuth_step: float = AZIMUTH_STEP) -> tuple[np.ndarray, np.ndarray]:
    """Unit ray directions of one HDL-32E revolution in the ego frame.

    Azimuth alpha runs from -pi (behind) over a full turn in steps of ``azimuth_step`` [rad]; at each azimuth
    the 32 lasers fire in the order of [Conventions: sensors][conventions-sensors].
    Direction = (-sin(alpha) cos(e), cos(alpha) cos(e), sin(e)), alpha = 0 straight ahead and positive to
    the left.

    Returns
    -------
    directions : ndarray, shape (R, 3), float64
    beam : ndarray, shape (R,), int64
        Laser index 0..31 into ``ipclab.perception.projection.HDL32E_ELEVATIONS_DEG``.
    """
    if not 0 < azimuth_step <= math.pi:
        raise ValueError(f"azimuth_step must lie in (0, pi] rad, got {azimuth_step}")
    alpha = -math.pi + azimuth_step * np.arange(int(round(2 * math.pi / azimuth_step)))
    elev = np.radians(np.array(HDL32E_ELEVATIONS_DEG))
    a, e = np.meshgrid(alpha, elev, indexing="ij")
    directions = np.stack([-np.sin(a) * np.cos(e), np.cos(a) * np.cos(e), np.sin(e)], axis=-1).reshape(-1, 3)
    return directions, np.tile(np.arange(len(elev)), len(alpha))


def _boxes(o, d, boxes):
    """Slab test: distance (R, B) to each box (inf where missed) and the hit face's axis (R, B)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d[:, None, :]
        t1 = (boxes[None, :, 0:3] - o) * inv
        t2 = (boxes[None, :, 3:6] - o) * inv
    near = np.nan_to_num(np.minimum(t1, t2), nan=-np.inf)
    far = np.nan_to_num(np.maximum(t1, t2), nan=np.inf)
    t_in, t_out = near.max(axis=2), far.min(axis=2)
    return np.where((t_in <= t_out) & (t_in > 0), t_in, np.inf), near.argmax(axis=2)


def _cylinders(o, d, cyl):
    """Distance (R, C) to each upright cylinder's side or top cap (inf where missed)."""
    dx, dy = d[:, 0:1], d[:, 1:2]
    ox, oy = o[0] - cyl[None, :, 0], o[1] - cyl[None, :, 1]
    a = dx * dx + dy * dy
    b = dx * ox + dy * oy
    c = ox * ox + oy * oy - cyl[None, :, 2] ** 2
    disc = b * b - a * c
    with np.errstate(invalid="ignore", divide="ignore"):
        t_side = (-b - np.sqrt(disc)) / a
    z = o[2] + t_side * d[:, 2:3]
    side = (disc >= 0) & (t_side > 0) & (z >= cyl[None, :, 3]) & (z <= cyl[None, :, 4])
    with np.errstate(divide="ignore", invalid="ignore"):
        t_cap = (cyl[None, :, 4] - o[2]) / d[:, 2:3]
        rx, ry = ox + t_cap * dx, oy + t_cap * dy
    cap = (t_cap > 0) & (rx * rx + ry * ry <= cyl[None, :, 2] ** 2)
    return np.minimum(np.where(side, t_side, np.inf), np.where(cap, t_cap, np.inf))


def _spheres(o, d, sph):
    """Distance (R, S) to each sphere (inf where missed)."""
    oc = o[None, None, :] - sph[None, :, 0:3]
    b = np.einsum("rk,rsk->rs", d, oc)
    disc = b * b - (np.einsum("rsk,rsk->rs", oc, oc) - sph[None, :, 3] ** 2)
    with np.errstate(invalid="ignore"):
        t = -b - np.sqrt(disc)
    return np.where((disc >= 0) & (t > 0), t, np.inf)


def cast(
    scene: Scene, origin: np.ndarray, directions: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ray-cast every direction against the scene at once.

    Parameters
    ----------
    scene : Scene
    origin : ndarray, shape (3,)
        Ray origin in the scene frame [m] (above the ground).
    directions : ndarray, shape (R, 3)
        Unit directions in the scene frame.

    Returns
    -------
    distance : ndarray, shape (R,)
        [m] to the first surface, inf where the ray hits nothing.
    raw : ndarray, shape (R,), uint16
        Raw SemanticKITTI label of the surface hit (0 where nothing).
    cos_incidence : ndarray, shape (R,)
        |cos| of the angle between the ray and the surface normal (1 head-on).
    """
    o = np.asarray(origin, dtype=float)
    d = np.asarray(directions, dtype=float)
    with np.errstate(divide="ignore"):
        t_ground = np.where(d[:, 2] < 0, -o[2] / d[:, 2], np.inf)
    t_box, box_axis = _boxes(o, d, scene.boxes)
    t_cyl = _cylinders(o, d, scene.cylinders)
    t_sph = _spheres(o, d, scene.spheres)
    t_all = np.column_stack([t_ground, t_box, t_cyl, t_sph])
    labels = np.concatenate(
        [[scene.ground_raw], scene.boxes[:, 6], scene.cylinders[:, 5], scene.spheres[:, 4]]
    )
    first = t_all.argmin(axis=1)
    rows = np.arange(len(d))
    distance = t_all[rows, first]
    raw = labels[first].astype(np.uint16)
    hit = o + np.where(np.isfinite(distance), distance, 0.0)[:, None] * d
    # Ground label by rectangle (first match wins).
    on_ground = first == 0
    gx, gy = hit[on_ground, 0], hit[on_ground, 1]
    ground_raw = np.full(len(gx), scene.ground_raw, dtype=np.uint16)
    for x0, x1, y0, y1, label in scene.ground[::-1]:  # reversed so the first rectangle is painted last
        ground_raw[(gx >= x0) & (gx < x1) & (gy >= y0) & (gy < y1)] = label
    raw[on_ground] = ground_raw
    # Surface normals for the intensity model.
    normal = np.zeros_like(d)
    normal[on_ground, 2] = 1.0
    nb = len(scene.boxes)
    in_box = (first >= 1) & (first <= nb)
    normal[in_box, box_axis[in_box, first[in_box] - 1]] = 1.0
    nc = len(scene.cylinders)
    in_cyl = (first > nb) & (first <= nb + nc)
    centre = scene.cylinders[first[in_cyl] - 1 - nb]
    normal[in_cyl, :2] = hit[in_cyl, :2] - centre[:, :2]
    in_sph = first > nb + nc
    normal[in_sph] = hit[in_sph] - scene.spheres[first[in_sph] - 1 - nb - nc, :3]
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    cos_incidence = np.abs(np.einsum("rk,rk->r", normal, d))
    raw[~np.isfinite(distance)] = 0
    return distance, raw, cos_incidence


def scan_street(
    scene: Scene | None = None,
    pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
    azimuth_step: float = AZIMUTH_STEP,
    seed: int = 0,
    range_noise: float = RANGE_NOISE,
) -> SyntheticScan:
    """One HDL-32E revolution of ``scene`` from the LiDAR at ``pose``.

    Parameters
    ----------
    scene : Scene, optional
        [campus_street][ipclab.perception.synthetic_street.campus_street] by default.
    pose : (x, y, yaw)
        LiDAR position on the ground plane [m] and heading [rad] counter-clockwise, in the scene frame
        (yaw 0 faces +y, along the road).
    azimuth_step : float
        [rad] between firings; the default gives about 69,400 rays.
    seed : int
        Seed of the range and intensity noise (same seed, same scan).
    range_noise : float
        [m] 1-sigma Gaussian noise along each ray; elevations stay exact, so every beam keeps its row.

    Returns
    -------
    SyntheticScan
        Returns only (rays within ``MAX_RANGE``), points in the ego frame.
    """
    scene = scene or campus_street()
    px, py, yaw = pose
    d_ego, beam = ray_directions(azimuth_step)
    c, s = math.cos(yaw), math.sin(yaw)
    d_scene = np.column_stack(
        [c * d_ego[:, 0] - s * d_ego[:, 1], s * d_ego[:, 0] + c * d_ego[:, 1], d_ego[:, 2]]
    )
    distance, raw, cos_inc = cast(scene, np.array([px, py, LIDAR_HEIGHT]), d_scene)
    keep = distance <= MAX_RANGE
    rng = np.random.default_rng(seed)
    distance = distance[keep] + rng.normal(0.0, range_noise, int(keep.sum()))
    raw = raw[keep]
    intensity = _REFLECTIVITY_LUT[raw] * (0.5 + 0.5 * cos_inc[keep]) + rng.normal(
        0.0, INTENSITY_NOISE, len(raw)
    )
    points = (distance[:, None] * d_ego[keep]).astype(np.float32)
    return SyntheticScan(points, np.clip(intensity, 0, 1).astype(np.float32), raw, beam[keep])


def write_samples(out: Path, azimuth_step: float = SAMPLE_AZIMUTH_STEP) -> list[Path]:
    """Write the bundled scans: ``scan_00K.{pcd,npy,bin,label}`` for each pose of ``SAMPLE_POSES``.

    PCD (binary_compressed) and ``.bin`` hold the points in the sensor frame (x forward, y left, z up);
    ``.npy`` holds lidseg learning classes, ``.label`` raw SemanticKITTI ids.
    """
    written = []
    for k, pose in enumerate(SAMPLE_POSES):
        sample = scan_street(pose=pose, azimuth_step=azimuth_step, seed=k)
        sensor = scans.ego_to_kitti(sample.xyzi)
        stem = Path(out) / f"scan_{k:03d}"
        scans.write_pcd(stem.with_suffix(".pcd"), sensor, compression="binary_compressed")
        scans.write_lidseg(stem.with_suffix(".npy"), sample.classes)
        scans.write_kitti_bin(stem.with_suffix(".bin"), sensor)
        scans.write_label(stem.with_suffix(".label"), sample.raw)
        written += [stem.with_suffix(s) for s in (".pcd", ".npy", ".bin", ".label")]
    return written


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m ipclab.perception.synthetic_street",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="folder for the scans")
    parser.add_argument("--azimuth-step", type=float, default=math.degrees(SAMPLE_AZIMUTH_STEP), help="[deg]")
    args = parser.parse_args(argv)
    for path in write_samples(args.out, math.radians(args.azimuth_step)):
        print(path)
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
