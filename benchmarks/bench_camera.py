"""Render time of the simulated front camera, and what it adds to recording the ``campus`` preset, one core.

Run: ``python benchmarks/bench_camera.py [--frames 24] [--record-frames 0]``.

Prints (1) milliseconds a 256 x 128 frame per condition along a campus route with that condition's traffic
(cast, shading with the sun's shadow rays or the lamps, sensor), the best of ``--repeat`` runs, and mean
luma of the frames; (2) the PNG writer of the frames (``ipclab.sim.png``) against Pillow's encoder at its
default level, the plain way and the writer ipclab used before, with the same pixels decoded from both; (3)
the CPU time a frame of ``ipclab simulate`` takes with and without ``--camera`` on the ``campus`` preset's
val split (2 routes x 3 conditions, about 5,100 frames, PNG writing included; recording by recording, the
two ways in alternating order; ``--record-frames N`` cuts each recording to N frames instead) and, from it,
the estimated time of the whole ``campus`` preset both ways. The issue's target: with images under twice
the time without. A short cut misleads: its per-recording costs (world, traffic, routes) weigh on the frames
without the camera, and 40 frames a recording gave 1.5x where whole recordings gave 2.7x (before the camera
was made faster). CPU time (not wall time) is reported because the machine may be shared; numpy runs
single-threaded.
"""

from __future__ import annotations

import argparse
import io
import os
import tempfile
import time
from dataclasses import replace
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from ipclab.sim.camera import Camera  # noqa: E402
from ipclab.sim.camera_light import luma  # noqa: E402
from ipclab.sim.lidar import LidarConfig  # noqa: E402
from ipclab.sim.png import encode_png  # noqa: E402
from ipclab.sim.presets import SIM_PRESETS  # noqa: E402
from ipclab.sim.record import plan_recordings, record_one  # noqa: E402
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
                lum += float(luma(img).mean())
            best = min(best, spent)
        total.append(best / frames)
        print(f"  {cond:8s}: {1e3 * best / frames:6.1f} ms a frame, mean luminance {lum / frames:6.1f} "
              "of 255")
    print(f"  average : {1e3 * np.mean(total):6.1f} ms a frame")


def _png_times(frames: int, repeat: int) -> None:
    """ipclab's PNG writer against Pillow's at its default level 6 (the plain way), on rendered frames."""
    from PIL import Image

    world = World.generate("train_val", 0)
    route = world.make_routes(1, 0.5 * frames * 1.25 + 20.0, seed=1)[0]
    cam = Camera(seed=0)
    k = np.linspace(0, len(route.xy) - 2, frames).astype(int)
    conditions = ("noon", "evening", "night")
    images = [cam.render(world, (*route.xy[i], route.headings[i]), None, conditions[j % 3], j)
              for j, i in enumerate(k)]

    def pillow(image: np.ndarray) -> bytes:
        buffer = io.BytesIO()
        Image.fromarray(image, "RGB").save(buffer, format="PNG", compress_level=6)
        return buffer.getvalue()

    spent, size = {}, {}
    for name, encode in (("ipclab.sim.png", encode_png), ("Pillow, level 6", pillow)):
        best = np.inf
        for _ in range(repeat):
            t0 = time.process_time()
            files = [encode(image) for image in images]
            best = min(best, time.process_time() - t0)
        spent[name], size[name] = best / frames, sum(map(len, files)) / frames
        assert all(np.array_equal(np.asarray(Image.open(io.BytesIO(f))), im) for f, im in zip(files, images))
    print(f"PNG of a frame ({frames} frames, the same pixels decoded from both):")
    for name in spent:
        print(f"  {name:16s}: {1e3 * spent[name]:5.2f} ms CPU, {size[name] / 1e3:5.1f} kB")
    fast, plain = spent["ipclab.sim.png"], spent["Pillow, level 6"]
    print(f"  ratio {plain / fast:.1f}x faster, files {size['ipclab.sim.png'] / size['Pillow, level 6']:.3f} "
          "of the size")


def _record_times(frames: int) -> None:
    """CPU time of recording the campus preset's val split without and with the camera, recording by
    recording in alternating order (a shared machine's drift falls on both alike)."""
    campus = replace(SIM_PRESETS["campus"], max_frames=frames or None)
    modes = {False: campus, True: replace(campus, camera=True)}
    lidar = LidarConfig(azimuth_step_deg=campus.azimuth_step_deg)
    plans = [plan for plan in plan_recordings(campus, 0) if plan.split == "val_routes"]
    spent, n, ratios = {False: 0.0, True: 0.0}, 0, []
    with tempfile.TemporaryDirectory() as tmp:
        for k, plan in enumerate(plans):
            t = {}
            for camera in (False, True) if k % 2 == 0 else (True, False):
                t0 = time.process_time()
                result = record_one(plan, Path(tmp) / str(camera), modes[camera], lidar)
                t[camera] = time.process_time() - t0
                spent[camera] += t[camera]
            n += result.frames
            ratios.append(t[True] / t[False])
    per_frame = {camera: spent[camera] / n for camera in spent}
    n_campus = sum(SIM_PRESETS["campus"].estimated_frames().values())
    ratio = per_frame[True] / per_frame[False]
    print(f"recording (the campus preset's val split: {len(plans)} recordings, {n:,} frames, PNG writing "
          "included):")
    for camera, name in ((False, "without camera"), (True, "with camera   ")):
        t = per_frame[camera]
        print(f"  {name}: {1e3 * t:6.1f} ms CPU a frame -> campus ({n_campus:,} frames) ~ "
              f"{n_campus * t / 60:5.1f} min on one core")
    verdict = "meets" if ratio < TARGET_RATIO else "misses"
    with_images = replace(SIM_PRESETS["campus"], camera=True).estimated_bytes()
    size = SIM_PRESETS["campus"].estimated_bytes()
    print(f"  ratio {ratio:.2f} ({verdict} the target < {TARGET_RATIO:.0f}x; per recording "
          f"{min(ratios):.2f}-{max(ratios):.2f}); campus size ~ {size / 1e9:.1f} GB, with images ~ "
          f"{with_images / 1e9:.1f} GB")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=24, help="poses rendered per condition")
    ap.add_argument("--repeat", type=int, default=3, help="report the best of this many runs")
    ap.add_argument("--record-frames", type=int, default=0,
                    help="frames per recording of the campus cut (default 0: whole recordings)")
    args = ap.parse_args()
    _render_times(args.frames, args.repeat)
    _png_times(args.frames, args.repeat)
    _record_times(args.record_frames)


if __name__ == "__main__":
    main()
