"""Render time of the simulated front camera, and what it adds to recording the ``campus`` preset, one core.

Run: ``python benchmarks/bench_camera.py [--frames 24] [--record-frames 0]``.

Prints (1) milliseconds a 256 x 128 frame per condition along a campus route with that condition's traffic
(cast, shading with the sun's shadow rays or the lamps, sensor), the best of ``--repeat`` runs, and mean
luminance of the frames; (2) the CPU time a frame of ``ipclab simulate`` takes with and without
``--camera`` on a cut of the ``campus`` preset (its whole val split, about 5,100 frames, PNG writing included;
``--record-frames N`` cuts each recording to N frames instead) and, from it, the estimated time of the whole
``campus`` preset both ways. The issue's target: with images under twice the time without. A short cut
misleads: its per-recording costs (world, traffic, routes) weigh on the frames without the camera, and 40
frames a recording gave 1.5x where whole recordings give 2.7x. CPU time (not wall time) is reported because
the machine may be shared; numpy runs single-threaded.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from dataclasses import replace

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from ipclab.sim.camera import Camera  # noqa: E402
from ipclab.sim.presets import PRESETS  # noqa: E402
from ipclab.sim.record import simulate  # noqa: E402
from ipclab.sim.traffic import Traffic  # noqa: E402
from ipclab.sim.world import World  # noqa: E402

TARGET_RATIO = 2.0  # the ceiling: recording campus with images under twice the time without


def _render_times(frames: int, repeat: int) -> None:
    world = World.generate("train_val", 0)
    route = world.make_routes(1, 0.5 * frames * 1.25 + 20.0, seed=0)[0]
    k = np.linspace(0, len(route.xy) - 2, frames).astype(int)
    poses = [(*route.xy[i], route.headings[i]) for i in k]
    cam = Camera(seed=0)
    cam.render(world, poses[0], None, "noon", 0)  # warm-up
    print(f"camera: {cam.config.width} x {cam.config.height} px, hfov {cam.config.hfov_deg} deg, "
          f"vfov {cam.config.vfov_deg:.1f} deg; {frames} poses along a route of the train_val campus")
    total = []
    for cond in ("noon", "evening", "night"):
        best, lum = np.inf, 0.0
        for _ in range(repeat):  # best of several runs: the machine is shared
            traffic = Traffic(world, cond, 0, ego=poses[0])
            spent, lum = 0.0, 0.0
            for f, pose in enumerate(poses):
                traffic.step(0.25, pose)
                t0 = time.process_time()
                img = cam.render(world, pose, traffic, cond, f)
                spent += time.process_time() - t0
                lum += float((img @ np.array([0.299, 0.587, 0.114])).mean())
            best = min(best, spent)
        total.append(best / frames)
        print(f"  {cond:8s}: {1e3 * best / frames:6.1f} ms a frame, mean luminance {lum / frames:6.1f} "
              "of 255")
    print(f"  average : {1e3 * np.mean(total):6.1f} ms a frame")


def _record_times(frames: int) -> None:
    cut = replace(PRESETS["campus"], train_routes=0, test_routes=0, max_frames=frames or None)
    per_frame = {}
    with tempfile.TemporaryDirectory() as tmp:
        for camera in (False, True):
            t0 = time.process_time()
            report = simulate(cut, f"{tmp}/{camera}", progress=False, check_space=False, camera=camera)
            n = sum(report.frames.values())
            per_frame[camera] = (time.process_time() - t0) / n
    campus = PRESETS["campus"]
    n_campus = sum(campus.estimated_frames().values())
    ratio = per_frame[True] / per_frame[False]
    n_cut = sum(report.frames.values())
    print(f"recording (the campus val split, {n_cut:,} frames, PNG writing included):")
    for camera, name in ((False, "without camera"), (True, "with camera   ")):
        t = per_frame[camera]
        print(f"  {name}: {1e3 * t:6.1f} ms CPU a frame -> campus ({n_campus:,} frames) ~ "
              f"{n_campus * t / 60:5.1f} min on one core")
    verdict = "meets" if ratio < TARGET_RATIO else "misses"
    with_images = replace(campus, camera=True).estimated_bytes()
    print(f"  ratio {ratio:.2f} ({verdict} the target < {TARGET_RATIO:.0f}x); campus size "
          f"~ {campus.estimated_bytes() / 1e9:.1f} GB, with images ~ {with_images / 1e9:.1f} GB")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=24, help="poses rendered per condition")
    ap.add_argument("--repeat", type=int, default=3, help="report the best of this many runs")
    ap.add_argument("--record-frames", type=int, default=0,
                    help="frames per recording of the campus cut (default 0: whole recordings)")
    args = ap.parse_args()
    _render_times(args.frames, args.repeat)
    _record_times(args.record_frames)


if __name__ == "__main__":
    main()
