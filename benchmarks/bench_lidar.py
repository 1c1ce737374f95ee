"""Scans per second of the simulated HDL-32E on the default campus, one core.

Run: ``.venv/bin/python benchmarks/bench_lidar.py [--scans 40] [--azimuth-step 0.4] [--repeat 3]``.
Prints the rate for the static world and with noon traffic (the densest condition) along a route, points
per scan, and the time of one traffic step. The target is 20 scans/s: twice the real sensor's 10 Hz, so
data generation is never the bottleneck. Numpy runs single-threaded here (no BLAS-heavy step).
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from ipclab.sim.lidar import Lidar, LidarConfig  # noqa: E402
from ipclab.sim.traffic import Traffic  # noqa: E402
from ipclab.sim.world import World  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scans", type=int, default=40)
    ap.add_argument("--azimuth-step", type=float, default=LidarConfig.azimuth_step_deg)
    ap.add_argument("--repeat", type=int, default=3, help="report the best of this many runs")
    args = ap.parse_args()
    t0 = time.perf_counter()
    world = World.generate("train_val", 0)
    t_world = time.perf_counter() - t0
    route = world.make_routes(1, 0.5 * args.scans * 1.25 + 20.0, seed=0)[0]
    lidar = Lidar(LidarConfig(azimuth_step_deg=args.azimuth_step), seed=0)
    k = np.linspace(0, len(route.xy) - 2, args.scans).astype(int)
    poses = [(*route.xy[i], route.headings[i]) for i in k]
    print(f"world: {world}  generated in {t_world:.2f} s")
    print(f"lidar: azimuth step {args.azimuth_step} deg, {lidar.config.n_azimuth * 32} rays a scan")
    lidar.scan(world, poses[0], frame=0)  # warm-up
    for name, with_traffic in (("static world", False), ("noon traffic", True)):
        best, n_pts, t_step = np.inf, 0, 0.0
        for _ in range(args.repeat):  # best of several runs: the machine is shared
            traffic = Traffic(world, "noon", 0, ego=poses[0]) if with_traffic else None
            n_pts, t_step, t_scan = 0, 0.0, 0.0
            for f, pose in enumerate(poses):
                if traffic is not None:
                    ts = time.perf_counter()
                    traffic.step(0.25, pose)
                    t_step += time.perf_counter() - ts
                ts = time.perf_counter()
                n_pts += len(lidar.scan(world, pose, traffic, frame=f))
                t_scan += time.perf_counter() - ts
            best = min(best, t_scan)
        extra = f", traffic step {1e3 * t_step / len(poses):.1f} ms" if with_traffic else ""
        rate = len(poses) / best
        print(f"{name:13s}: {rate:6.1f} scans/s  ({n_pts / len(poses):,.0f} points a scan{extra})")


if __name__ == "__main__":
    main()
