"""Median time to build both DeepIPCv2 views (segdep, 21 x 64 x 512 and 21 x 128 x 256) from 70,000 points.

Run from the repository root::

    python benchmarks/bench_projection.py [--points 70000] [--repeats 200]

The scan is the synthetic street of :mod:`ipclab.scenes` cast with a fine azimuth step and cut to exactly
``--points`` returns (float32, ego frame, learning classes), in firing order as a LiDAR driver stores them;
the same points shuffled show the cost of scattered memory writes. numpy runs these operations on one
thread; BLAS thread variables are pinned to 1 anyway, so the figures are single-core ones. CPU time is
printed beside wall-clock time because a shared machine inflates the latter. Target: under 10 ms.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from ipclab import projection, scenes  # noqa: E402

FINE_STEP = math.radians(0.1)  # [rad] dense enough for the street to return > 70,000 points


def make_scan(points: int) -> tuple[np.ndarray, np.ndarray]:
    """The street at a fine step, first ``points`` returns in firing order (as a driver writes a PCD)."""
    sample = scenes.scan(azimuth_step=FINE_STEP, seed=0)
    if len(sample.points) < points:
        raise SystemExit(f"the synthetic street gives {len(sample.points)} points, fewer than {points}")
    return sample.xyzi[:points], sample.classes[:points]


def time_calls(function, repeats: int) -> tuple[float, float]:
    """Median wall-clock and median CPU time of one call [s] (CPU time ignores waits on a busy machine)."""
    function()  # warm-up
    wall, cpu = [], []
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        function()
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return statistics.median(wall), statistics.median(cpu)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=70_000)
    parser.add_argument("--repeats", type=int, default=200)
    args = parser.parse_args()
    points, classes = make_scan(args.points)
    shuffle = np.random.default_rng(0).permutation(len(points))
    shuffled, shuffled_classes = points[shuffle], classes[shuffle]
    front = int(np.count_nonzero(points[:, 1] > 0))
    print(
        f"scan: {len(points)} points (float32, {front} ahead), numpy {np.__version__}, {os.cpu_count()} CPUs"
    )
    cases = {
        "both views, segdep (firing order)": lambda: projection.project_views(points, classes, "segdep"),
        "both views, segdep (shuffled points)": lambda: projection.project_views(
            shuffled, shuffled_classes, "segdep"
        ),
        "front view only, segdep": lambda: projection.project_front(points, classes, "segdep"),
        "BEV only, segdep": lambda: projection.project_bev(points, classes, "segdep"),
        "TransFuser histogram": lambda: projection.histogram_bev(points),
    }
    for name, function in cases.items():
        wall, cpu = time_calls(function, args.repeats)
        print(f"{name:38s} median {1e3 * wall:6.2f} ms wall, {1e3 * cpu:6.2f} ms CPU")


if __name__ == "__main__":
    main()
