"""Recording speed of ``ipclab simulate`` with one process and with ``--workers N``, side by side.

Records the same small cut of the ``campus`` preset (its first two training routes in all three conditions,
each cut to ``--frames`` frames: the same world, traffic, LiDAR and expert as the full preset) once with one
process and once with ``--workers N``, checks that both wrote the same bytes, and prints frames per second
and their ratio. The issue's target on a 2-core machine: ``--workers 2`` at least 1.7 times the frames per
second of one. The load average is printed because other processes on a shared machine slow everything
down, the parallel run most.

    python benchmarks/bench_simulate.py               # about a minute on a 2-core CPU
    python benchmarks/bench_simulate.py --workers 4 --frames 200
"""

from __future__ import annotations

import argparse
import hashlib
import os
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from ipclab.sim.presets import SIM_PRESETS
from ipclab.sim.record import simulate

TARGET_RATIO = 1.7  # the floor for --workers 2 on a 2-core machine


def _digest(root: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(root.rglob("*")):
        if p.is_file():
            h.update(str(p.relative_to(root)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--frames", type=int, default=120, help="frames per recording (default 120)")
    args = parser.parse_args()
    preset = replace(SIM_PRESETS["campus"], name="bench", train_routes=2, val_routes=0, test_routes=0,
                     max_frames=args.frames, situations=())
    print(f"load average before: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    rates, digests = {}, {}
    with tempfile.TemporaryDirectory(prefix="ipclab_bench_sim_") as tmp:
        for workers in (1, args.workers):
            out = Path(tmp) / f"w{workers}"
            start = time.perf_counter()
            report = simulate(preset, out, seed=0, progress=False, check_space=False, workers=workers)
            seconds = time.perf_counter() - start
            frames = sum(r.frames for r in report.results)
            rates[workers], digests[workers] = frames / seconds, _digest(out)
            print(f"workers {workers}: {len(report.results)} recordings, {frames} frames in {seconds:.1f} s "
                  f"= {rates[workers]:.1f} frames/s")
    ratio = rates[args.workers] / rates[1]
    same = digests[1] == digests[args.workers]
    print(f"--workers {args.workers} / --workers 1: {ratio:.2f}x frames per second (target >= "
          f"{TARGET_RATIO} for 2 workers on 2 cores); same bytes: {same}")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
