"""Both DeepIPCv2 views (segdep, 21 x 64 x 512 and 21 x 128 x 256) of a 70,000-point scan, timed side by side
with semantic-kitti-api's ``LaserScan`` range projection (64 x 1024) of the same points.

Run from the repository root::

    python benchmarks/bench_projection.py [--points 70000] [--repeats 300]

The scan is the synthetic street of `ipclab.perception.synthetic_street` cast with a fine azimuth step and cut
to exactly ``--points`` returns (float32, ego frame, learning classes), in firing order as a LiDAR driver
stores them, and the same points in a random order (what a shuffled or merged cloud looks like; it defeats the
CPU's branch prediction and caches). numpy runs these operations on one thread; BLAS thread variables are
pinned to 1 anyway, so all figures are single-core ones.

The comparison, `LaserScanRecreation`, is **a re-creation of the published algorithm, not the package**:
semantic-kitti-api (github.com/PRBonn/semantic-kitti-api, ``auxiliary/laserscan.py``) is not on pip, so its
``LaserScan.reset``, ``set_points`` and ``do_range_projection`` are re-typed here operation for operation,
with its defaults (H = 64, W = 1024, fov_up = 3 deg, fov_down = -25 deg). It gets the same points in the
KITTI sensor frame (x forward, y left), as ``points = scan[:, 0:3]`` and ``remissions = scan[:, 3]`` views of
one (N, 4) array, exactly as its ``open_scan`` passes them; its timed call is ``set_points`` (reset of the
image buffers plus the range projection).

Every repeat runs every case once, in turn, so a load spike on this shared machine hits all cases alike; the
medians over repeats are printed, CPU time (``time.process_time``, which ignores waiting for the core)
beside wall-clock time, with the load average before and after. When the load average exceeds the two
cores, the 6-7 ms LaserScan call is preempted far more often than the 2 ms ipclab one, so its wall time
swells and the wall-time ratio flatters ipclab; the CPU-time ratio is the fair one. Target (issue:
projection speed): both views of the shuffled scan in at most 0.5x the LaserScan time.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402

import numpy as np  # noqa: E402

from ipclab.perception import projection, scans, synthetic_street  # noqa: E402

FINE_STEP = math.radians(0.1)  # [rad] dense enough for the street to return > 70,000 points


class LaserScanRecreation:
    """Re-creation of semantic-kitti-api's ``LaserScan`` range projection (published code, not the package).

    Only what ``set_points`` with ``project=True`` runs: ``reset`` (fresh image buffers filled with -1) and
    ``do_range_projection``: ``depth = ||p||``, ``yaw = -arctan2(y, x)``, ``pitch = arcsin(z / depth)``,
    ``proj_x = 0.5 (yaw / pi + 1)``, ``proj_y = 1 - (pitch + |fov_down|) / fov``, scaled to W x H, floored,
    clipped to the image, then the points ordered by decreasing depth and scattered so that the nearest
    point of each pixel is written last and wins. Range, xyz, remission, index and mask images, as there.
    """

    def __init__(self, H: int = 64, W: int = 1024, fov_up: float = 3.0, fov_down: float = -25.0) -> None:
        self.proj_H, self.proj_W = H, W
        self.proj_fov_up, self.proj_fov_down = fov_up, fov_down  # [deg]
        self.reset()

    def reset(self) -> None:
        self.points = np.zeros((0, 3), dtype=np.float32)
        self.remissions = np.zeros((0, 1), dtype=np.float32)
        self.proj_range = np.full((self.proj_H, self.proj_W), -1, dtype=np.float32)
        self.unproj_range = np.zeros((0, 1), dtype=np.float32)
        self.proj_xyz = np.full((self.proj_H, self.proj_W, 3), -1, dtype=np.float32)
        self.proj_remission = np.full((self.proj_H, self.proj_W), -1, dtype=np.float32)
        self.proj_idx = np.full((self.proj_H, self.proj_W), -1, dtype=np.int32)
        self.proj_x = np.zeros((0, 1), dtype=np.float32)
        self.proj_y = np.zeros((0, 1), dtype=np.float32)
        self.proj_mask = np.zeros((self.proj_H, self.proj_W), dtype=np.int32)

    def set_points(self, points: np.ndarray, remissions: np.ndarray | None = None) -> None:
        """Points (N, 3) in the sensor frame [m] and remissions (N,); projects them at once."""
        self.reset()
        if not isinstance(points, np.ndarray):
            raise TypeError("Scan should be numpy array")
        if remissions is not None and not isinstance(remissions, np.ndarray):
            raise TypeError("Remissions should be numpy array")
        self.points = points
        if remissions is not None:
            self.remissions = remissions
        else:
            self.remissions = np.zeros((points.shape[0]), dtype=np.float32)
        self.do_range_projection()

    def do_range_projection(self) -> None:
        fov_up = self.proj_fov_up / 180.0 * np.pi  # [rad]
        fov_down = self.proj_fov_down / 180.0 * np.pi  # [rad]
        fov = abs(fov_down) + abs(fov_up)

        depth = np.linalg.norm(self.points, 2, axis=1)
        scan_x = self.points[:, 0]
        scan_y = self.points[:, 1]
        scan_z = self.points[:, 2]

        yaw = -np.arctan2(scan_y, scan_x)
        pitch = np.arcsin(scan_z / depth)

        proj_x = 0.5 * (yaw / np.pi + 1.0)  # in [0, 1]
        proj_y = 1.0 - (pitch + abs(fov_down)) / fov  # in [0, 1]
        proj_x *= self.proj_W  # in [0, W]
        proj_y *= self.proj_H  # in [0, H]

        proj_x = np.floor(proj_x)
        proj_x = np.minimum(self.proj_W - 1, proj_x)
        proj_x = np.maximum(0, proj_x).astype(np.int32)  # in [0, W - 1]
        self.proj_x = np.copy(proj_x)  # a copy in the original order

        proj_y = np.floor(proj_y)
        proj_y = np.minimum(self.proj_H - 1, proj_y)
        proj_y = np.maximum(0, proj_y).astype(np.int32)  # in [0, H - 1]
        self.proj_y = np.copy(proj_y)

        self.unproj_range = np.copy(depth)

        indices = np.arange(depth.shape[0])  # order by decreasing depth: the nearest point is written last
        order = np.argsort(depth)[::-1]
        depth = depth[order]
        indices = indices[order]
        points = self.points[order]
        remission = self.remissions[order]
        proj_y = proj_y[order]
        proj_x = proj_x[order]

        self.proj_range[proj_y, proj_x] = depth
        self.proj_xyz[proj_y, proj_x] = points
        self.proj_remission[proj_y, proj_x] = remission
        self.proj_idx[proj_y, proj_x] = indices
        self.proj_mask = (self.proj_idx > 0).astype(np.int32)


def make_scan(points: int) -> tuple[np.ndarray, np.ndarray]:
    """The street at a fine step, first ``points`` returns in firing order (as a driver writes a PCD)."""
    sample = synthetic_street.scan_street(azimuth_step=FINE_STEP, seed=0)
    if len(sample.points) < points:
        raise SystemExit(f"the synthetic street gives {len(sample.points)} points, fewer than {points}")
    return sample.xyzi[:points], sample.classes[:points]


def time_interleaved(cases: dict[str, Callable[[], object]], repeats: int) -> dict[str, tuple[float, float]]:
    """Median wall-clock and CPU time of one call of each case [s]; every repeat runs every case once."""
    for function in cases.values():
        function()  # warm-up
    wall: dict[str, list[float]] = {name: [] for name in cases}
    cpu: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(repeats):
        for name, function in cases.items():
            start, start_cpu = time.perf_counter(), time.process_time()
            function()
            wall[name].append(time.perf_counter() - start)
            cpu[name].append(time.process_time() - start_cpu)
    return {name: (statistics.median(wall[name]), statistics.median(cpu[name])) for name in cases}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=70_000)
    parser.add_argument("--repeats", type=int, default=300)
    args = parser.parse_args()
    points, classes = make_scan(args.points)
    shuffle = np.random.default_rng(0).permutation(len(points))
    orders = {"firing order": (points, classes), "shuffled": (points[shuffle], classes[shuffle])}
    kitti = {name: scans.ego_to_kitti(xyzi) for name, (xyzi, _) in orders.items()}  # sensor frame, (N, 4)
    laser = LaserScanRecreation()
    front = int(np.count_nonzero(points[:, 1] > 0))
    print(
        f"scan: {len(points)} points (float32, {front} ahead), numpy {np.__version__}, "
        f"{os.cpu_count()} CPUs, {args.repeats} repeats"
    )
    cases: dict[str, Callable[[], object]] = {}
    for name, (xyzi, labels) in orders.items():
        cases[f"ipclab both views, segdep ({name})"] = lambda p=xyzi, c=labels: projection.project_views(p, c)
        sensor = kitti[name]
        cases[f"LaserScan range projection ({name})"] = lambda s=sensor: laser.set_points(s[:, 0:3], s[:, 3])
    cases["ipclab front view only, segdep (firing order)"] = lambda: projection.project_front(points, classes)
    cases["ipclab BEV only, segdep (firing order)"] = lambda: projection.project_bev(points, classes)
    cases["TransFuser histogram (firing order)"] = lambda: projection.histogram_bev(points)
    load_before = os.getloadavg()
    results = time_interleaved(cases, args.repeats)
    load_after = os.getloadavg()
    print("load average (1, 5, 15 min): before " + ", ".join(f"{v:.2f}" for v in load_before)
          + "; after " + ", ".join(f"{v:.2f}" for v in load_after))  # fmt: skip
    for name, (wall, cpu) in results.items():
        print(f"{name:48s} median {1e3 * wall:6.2f} ms wall, {1e3 * cpu:6.2f} ms CPU")
    for name in orders:
        ours = results[f"ipclab both views, segdep ({name})"]
        theirs = results[f"LaserScan range projection ({name})"]
        print(
            f"ratio ipclab both views / LaserScan ({name}): {ours[0] / theirs[0]:.2f} wall, "
            f"{ours[1] / theirs[1]:.2f} CPU (target <= 0.50 shuffled)"
        )


if __name__ == "__main__":
    main()
