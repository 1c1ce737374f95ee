"""Closed-loop speed of the online test: frames per second of a lite DeepIPCv2 driver driving on one core.

One closed-loop frame is everything the online test does per 0.25 s of simulated driving: the environment
step (vehicle, IMU and EKF, traffic, the simulated HDL-32E scan, GNSS), the driver (route tracking, both
projections, the network, the PIDs and Algorithm 1's blend) and the safety driver (a one-frame prediction and
its clearance, road and lane checks, plus the shadow expert). The issue's target is at least 10 frames per
second on one core. Side by side: the driver's deployment path (BatchNorm folded, channels-last,
``inference_mode``) against the plain eager network (``fuse=False``) in the same loop.

    python benchmarks/bench_online.py                 # about a minute on a 2-core CPU
    python benchmarks/bench_online.py --frames 400 --checkpoint checkpoints/seg_both/best.pt

The drive is the first online-test route at noon, run 0, cut to ``--frames`` frames; the load average is
printed because other processes on a shared machine slow everything down.
"""

from __future__ import annotations

import argparse
import os
import time

import torch

from ipclab.deepipcv2.policy import DeepIPCv2Driver
from ipclab.deepipcv2.training import load_checkpoint
from ipclab.online.drive import drive_route
from ipclab.online.routes import drive_seed, online_routes
from ipclab.sim.env import CampusEnv
from ipclab.sim.lidar import LidarConfig
from ipclab.sim.world import World

TARGET_FPS = 10.0  # [frames/s] the floor for a lite driver on one core
TEST_FRAMES = 54 * 540  # [frames] about the full online test: 54 drives of ~540 frames


class _Timed:
    """Wraps a driver or an environment method and adds up the seconds spent in it."""

    def __init__(self, fn):
        self.fn, self.seconds = fn, 0.0

    def __call__(self, *args, **kwargs):
        start = time.perf_counter()
        try:
            return self.fn(*args, **kwargs)
        finally:
            self.seconds += time.perf_counter() - start


def run(checkpoint: str, frames: int, fuse: bool) -> dict:
    ckpt = load_checkpoint(checkpoint)
    driver = DeepIPCv2Driver(ckpt.model, ckpt.loss_weights, ckpt.projection, fuse=fuse, name="bench")
    step = (ckpt.sensor or {}).get("azimuth_step_deg", 1.0)
    env = CampusEnv(World.generate("test", 0), lidar_config=LidarConfig(azimuth_step_deg=step))
    route = online_routes(0)[0]
    driver.act = act = _Timed(driver.act)
    env.step = env_step = _Timed(env.step)
    start = time.perf_counter()
    result, _ = drive_route(env, route.route, driver, "noon0", drive_seed(0, 0, "noon", 0), route.situations,
                            max_frames=frames)
    total = time.perf_counter() - start
    n = result.frames
    return {"frames": n, "fps": n / total, "driver_ms": 1e3 * act.seconds / n,
            "env_ms": 1e3 * env_step.seconds / n,
            "rest_ms": 1e3 * (total - act.seconds - env_step.seconds) / n}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", default="checkpoints/seg_both/best.pt")
    parser.add_argument("--frames", type=int, default=300, help="closed-loop frames per measurement")
    args = parser.parse_args()
    torch.set_num_threads(1)
    print(f"torch {torch.__version__}, 1 thread, load average {os.getloadavg()[0]:.2f}, "
          f"{args.frames} frames of route00 at noon")
    rows = {"deployment path": run(args.checkpoint, args.frames, True),
            "plain eager": run(args.checkpoint, args.frames, False)}
    print(f"{'driver':16s} {'frames/s':>9s} {'driver ms':>9s} {'env ms':>8s} {'safety+log ms':>14s}")
    for name, r in rows.items():
        print(f"{name:16s} {r['fps']:9.1f} {r['driver_ms']:9.2f} {r['env_ms']:8.2f} {r['rest_ms']:14.2f}")
    fast, plain = rows["deployment path"], rows["plain eager"]
    print(f"ratio deployment / plain frame time: {plain['fps'] / fast['fps']:.2f}; target {TARGET_FPS:.0f} "
          f"frames/s: {'met' if fast['fps'] >= TARGET_FPS else 'NOT met'}")
    minutes = TEST_FRAMES / fast["fps"] / 60
    print(f"full online test (~{TEST_FRAMES} frames) at this rate: about {minutes:.1f} min")


if __name__ == "__main__":
    main()
