"""PolarNet speed per scan on one CPU thread, and (with --data) the mIoU of a checkpoint on a test split.

Timed for both presets (``paper`` = the released SemanticKITTI model, ``lite``), in eval mode under
``torch.no_grad``, as medians after warm-up:

- ``segment``: what [ipclab.polarnet.segment.Segmenter][] does for one scan: polar voxelisation, the network
  with the 1x1 head applied at the scan's own cells only, argmax, labels;
- ``full``: the released model's forward, voxel logits for the whole grid (1, 19, R, P, Z), and the argmax
  over it (the paper preset's "forward pass of one scan").

Two scans: one of the simulated campus (1 deg azimuth, about 9,000 points) from the bundled test split, and
one of an HDL-32E's size (69,400 points, the real sensor at 10 Hz): the 38,770-point bundled street scan
``data_samples/scans/scan_000.pcd`` and a copy of it jittered by 1 cm, cut to 69,400 points. The network's
cost hardly depends on the number of points (the U-Net works on the fixed grid); the point MLP's does.

    python benchmarks/bench_polarnet.py                                   # timings, about 1 minute
    python benchmarks/bench_polarnet.py --presets lite --checkpoint checkpoints/polarnet_lite.pt \\
        --data /path/to/campus --every 10 --figure confusion.png          # + mIoU on test_routes

The load average is printed: other processes on a shared machine slow everything down.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np
import torch

from ipclab.perception.scans import read_pcd
from ipclab.polarnet import PolarNet, PolarNetConfig, Segmenter, polar_voxelize
from ipclab.polarnet.network import collate
from ipclab.runs import count_parameters

ROOT = Path(__file__).resolve().parents[1]
HDL32E_POINTS = 69_400  # a real HDL-32E revolution at 10 Hz


def scans() -> dict[str, np.ndarray]:
    campus = sorted((ROOT / "data_samples" / "campus_test").rglob("*.pcd"))[0]
    street = read_pcd(ROOT / "data_samples" / "scans" / "scan_000.pcd")
    rng = np.random.default_rng(0)
    jittered = street + np.column_stack([rng.normal(0, 0.01, (len(street), 3)), np.zeros(len(street))])
    hdl = np.concatenate([street, jittered])[:HDL32E_POINTS].astype(np.float32)
    return {f"campus scan ({len(read_pcd(campus))} points)": read_pcd(campus),
            f"HDL-32E-sized scan ({len(hdl)} points)": hdl}


def median_ms(fn, repeats: int, warmup: int = 1) -> float:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return 1000 * statistics.median(times)


def bench(preset: str, model: PolarNet, repeats: int) -> None:
    print(f"\n{preset}: {count_parameters(model):,} parameters, grid {model.config.grid.size}")
    segmenter = Segmenter(model)
    for name, points in scans().items():
        segment = median_ms(lambda p=points: segmenter(p), repeats)
        batch = collate([polar_voxelize(points, model.config.grid)])

        @torch.no_grad()
        def full(b=batch):
            return model(b).argmax(dim=1)

        full_ms = median_ms(full, max(1, repeats // 2))
        voxel = median_ms(lambda p=points: polar_voxelize(p, model.config.grid), repeats)
        print(f"  {name:36s} segment {segment:8.1f} ms   full forward + argmax {full_ms:8.1f} ms   "
              f"(voxelisation {voxel:.1f} ms)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presets", nargs="+", default=["lite", "paper"], choices=["lite", "paper"])
    parser.add_argument("--checkpoint", type=Path,
                        help="weights for the lite preset (random weights otherwise)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--data", type=Path, help="score --checkpoint on <DATA>/test_routes")
    parser.add_argument("--split", default="test_routes")
    parser.add_argument("--every", type=int, default=10, help="every N-th frame of each recording")
    parser.add_argument("--figure", type=Path, help="save the confusion matrix here")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    print(f"torch {torch.__version__}, {platform.processor() or platform.machine()}, {args.threads} "
          f"thread(s), load average {os.getloadavg()[0]:.2f}")
    torch.manual_seed(0)
    models = {}
    for preset in args.presets:
        if preset == "lite" and args.checkpoint:
            models[preset] = Segmenter.from_checkpoint(args.checkpoint).model
        else:
            models[preset] = PolarNet(PolarNetConfig.preset(preset)).eval()
        bench(preset, models[preset], args.repeats)
    if args.data:
        from ipclab.polarnet.evaluate import evaluate_segmenter
        from ipclab.polarnet.figures import plot_confusion

        if "lite" not in models:
            raise SystemExit("--data scores the lite preset: include it in --presets")
        score = evaluate_segmenter(Segmenter(models["lite"]), args.data, args.split, args.every)
        print(f"\n{args.split}, every {args.every}th frame: {score.frames} scans, {score.points:,} points, "
              f"{score.ms_per_scan:.1f} ms a scan")
        print(score.table())
        print("accuracy by distance:", ", ".join(f"{a:.3f}" for a in score.range_accuracy))
        if args.figure:
            ax = plot_confusion(score.confusion, title=f"PolarNet lite, {args.split}: mIoU {score.miou:.3f}")
            ax.figure.savefig(args.figure, dpi=150, bbox_inches="tight")
            np.save(args.figure.with_suffix(".npy"), score.confusion)
            print(f"wrote {args.figure} and its counts {args.figure.with_suffix('.npy')}")
    print(f"load average at the end {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
