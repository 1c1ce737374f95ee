"""A toy data set in the published DeepIPCv2 layout, written without the simulator
([Conventions: layout][conventions-layout]).

[write_synthetic_recording][ipclab.dataset.synthetic.write_synthetic_recording] writes one recording of a
constant-speed, constant-yaw-rate drive through a toy scene (road, sidewalk, terrain and poles) with exact
GNSS, so its ground truth can be computed by hand;
[write_synthetic_dataset][ipclab.dataset.synthetic.write_synthetic_dataset] writes six of them (train, val and
test splits). They are meant for tests, notebooks and trying the pipeline of [ipclab.dataset.driving][]
quickly.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ipclab.dataset.driving import resolve_split
from ipclab.dataset.layout import Recording
from ipclab.route.route_points import ROUTE_SPACING

TOY_LIDAR_HEIGHT = 1.0  # [m] toy scene: ground plane below the sensor
SCAN_RADIUS = 20.0  # [m] toy scene: ground points are drawn within this range
SCAN_MIN_RANGE = 1.0  # [m] toy scene: no ground returns closer than this (the vehicle's own footprint)
TOY_ROAD_HALF_WIDTH = 2.0  # [m] toy scene: road (class 9) this close to the path, then sidewalk (11)
SIDEWALK_EDGE = 3.5  # [m] toy scene: sidewalk up to this distance from the path, terrain (17) beyond
POLE_OFFSET = 4.0  # [m] toy scene: poles (class 18) stand this far beside the path ...
POLE_SPACING = 6.0  # [m] ... every 6 m on each side, the two sides staggered by half of it
POLE_TOP = 1.0  # [m] toy scene: pole points run from the ground up to this height above the sensor
POLE_POINTS = 12  # points per pole
PATH_STEP = 0.25  # [m] sampling of the path for the class distances
_SYNTH_ROUTES = (  # split, condition, route, heading0 [rad], yaw rate [rad/s]
    ("train_routes", "noon", "route_01", 0.0, 0.0),
    ("train_routes", "night", "route_02", 0.5, 0.1),
    ("val_routes", "noon", "route_03", -0.3, -0.1),
    ("test_routes", "noon0", "route_04", 0.0, 0.05),
    ("test_routes", "noon1", "route_04", 0.02, 0.05),
    ("test_routes", "evening0", "route_04", -0.02, 0.05),
)


def _arc(heading0: float, speed: float, yaw_rate: float, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """East/north [m] after time ``t`` [s] of a unicycle at constant speed and yaw rate, from the origin."""
    if abs(yaw_rate) < 1e-12:
        return -np.sin(heading0) * speed * t, np.cos(heading0) * speed * t
    h = heading0 + yaw_rate * t
    radius = speed / yaw_rate
    return radius * (np.cos(h) - np.cos(heading0)), radius * (np.sin(h) - np.sin(heading0))


def write_synthetic_recording(root: str | Path, split: str, condition: str, route: str, n_frames: int = 20,
                              heading0: float = 0.0, yaw_rate: float = 0.0, speed: float = 1.25,
                              points: int = 1500, seed: int = 0) -> Recording:
    """Write a toy recording in the published layout: a constant-speed, constant-yaw-rate drive.

    Every file a real recording has (route YAML, meta YAML, PCD in the sensor frame, lidseg classes) is
    written through [ipclab.dataset.layout][] and [ipclab.perception.scans][], with exact GNSS (no noise) so
    that ground truth can be computed by hand: odometry starts at (0, 0) facing its x axis, ``wit_EKF_rpy``
    yaw is the heading in degrees, route points lie on the path every 12 m from 12 m ahead of the start. The
    scene is road (within 2 m of the path), sidewalk (to 3.5 m), terrain, and poles every 6 m beside the road.
    The toy expert's controls follow [ipclab.control.whill.WhillC2][]: steering = yaw rate / max_yaw_rate,
    throttle = speed / max_speed; wheel speeds from [ipclab.control.whill.body_to_wheels][].
    """
    from ipclab.control.vehicle import DT
    from ipclab.control.whill import WHILL_C2, body_to_wheels
    from ipclab.dataset.layout import frame_name, write_meta, write_route
    from ipclab.perception.scans import ego_to_kitti, write_lidseg, write_pcd
    from ipclab.route.geodesy import CAMPUS_ORIGIN, local_to_gnss

    if n_frames < 1 or points < 1:
        raise ValueError(f"n_frames and points must be >= 1, got {n_frames} and {points}")
    rec = Recording(Path(root), resolve_split(split), condition, route)
    rng = np.random.default_rng(seed)
    t = np.arange(n_frames) * DT
    heading = heading0 + yaw_rate * t
    east, north = _arc(heading0, speed, yaw_rate, t)
    n_route = int(np.ceil(speed * t[-1] / ROUTE_SPACING)) + 3
    re, rn = _arc(heading0, speed, yaw_rate, ROUTE_SPACING * np.arange(1, n_route + 1) / speed)
    write_route(rec.route_file, *local_to_gnss(re, rn, *CAMPUS_ORIGIN, 0.0))
    lat, lon = local_to_gnss(east, north, *CAMPUS_ORIGIN, 0.0)
    # dense path from 20 m behind the start to 20 m past the route's end, for road classes and poles
    s = np.arange(-SCAN_RADIUS, ROUTE_SPACING * n_route + SCAN_RADIUS, PATH_STEP)
    path = np.stack(_arc(heading0, speed, yaw_rate, s / speed), axis=1)
    tangent = np.gradient(path, axis=0)
    left = np.stack([-tangent[:, 1], tangent[:, 0]], axis=1) / np.linalg.norm(tangent, axis=1, keepdims=True)
    every = round(POLE_SPACING / PATH_STEP)
    poles = np.concatenate([path[::every] + POLE_OFFSET * left[::every],
                            path[every // 2::every] - POLE_OFFSET * left[every // 2::every]])
    pole_z = np.linspace(-TOY_LIDAR_HEIGHT, POLE_TOP, POLE_POINTS)
    w_l, w_r = body_to_wheels(speed, yaw_rate, WHILL_C2)
    for i in range(n_frames):
        radius = rng.uniform(SCAN_MIN_RANGE, SCAN_RADIUS, points)  # density ~ 1/r, as a spinning LiDAR's
        angle = rng.uniform(-np.pi, np.pi, points)
        ground = np.stack([east[i] + radius * np.cos(angle), north[i] + radius * np.sin(angle)], axis=1)
        lateral = np.min(np.linalg.norm(ground[:, None, :] - path[None, :, :], axis=2), axis=1)
        classes = np.where(lateral < TOY_ROAD_HALF_WIDTH, 9, np.where(lateral < SIDEWALK_EDGE, 11, 17))
        near = poles[np.linalg.norm(poles - [east[i], north[i]], axis=1) < SCAN_RADIUS]
        pole_xy = np.repeat(near, pole_z.size, axis=0)
        world = np.concatenate([ground, pole_xy])
        z = np.concatenate([np.full(points, -TOY_LIDAR_HEIGHT), np.tile(pole_z, len(near))])
        classes = np.concatenate([classes, np.full(len(pole_xy), 18)])  # 18 = pole
        de, dn = world[:, 0] - east[i], world[:, 1] - north[i]
        c, s_ = np.cos(heading[i]), np.sin(heading[i])
        ego = np.stack([c * de + s_ * dn, -s_ * de + c * dn, z, rng.random(len(z))], axis=1)
        ego = ego.astype(np.float32)
        frame = frame_name(i)
        write_pcd(rec.pcd_path(frame), ego_to_kitti(ego))
        write_lidseg(rec.lidseg_path(frame), classes)
        de0, dn0 = east[i] - east[0], north[i] - north[0]
        c0, s0 = np.cos(heading0), np.sin(heading0)
        write_meta(
            rec.meta_path(frame),
            {"ublox_latitude": float(lat[i]), "ublox_longitude": float(lon[i]),
             "wit_EKF_rpy": [0.0, 0.0, float(np.degrees(heading[i]))],
             "whill_local_position_xyz": [float(-s0 * de0 + c0 * dn0), float(-c0 * de0 - s0 * dn0), 0.0],
             "whill_local_orientation_rpy": [0.0, 0.0, float(heading[i] - heading0)],
             "whill_steering": float(np.clip(yaw_rate / WHILL_C2.max_yaw_rate, -1, 1)),
             "whill_throttle": float(np.clip(speed / WHILL_C2.max_speed, 0, 1)),
             "whill_LR_wheel_angular_velo": [float(w_l), float(w_r)]},
        )
    return rec


def write_synthetic_dataset(root: str | Path, n_frames: int = 20, points: int = 1500,
                            seed: int = 0) -> list[Recording]:
    """Write a tiny toy data set in the published layout: 2 train, 1 val and 3 test recordings.

    Train: straight north (noon) and a left arc (night); val: a right arc; test: the same gentle left arc
    as ``noon0``, ``noon1`` and ``evening0``. Meant for tests, notebooks and trying the pipeline without
    the simulator; see [write_synthetic_recording][ipclab.dataset.synthetic.write_synthetic_recording] for
    what is in each recording.
    """
    return [write_synthetic_recording(root, sp, cond, route, n_frames, h0, w, points=points, seed=seed + k)
            for k, (sp, cond, route, h0, w) in enumerate(_SYNTH_ROUTES)]
