"""Training epoch time on one process and on N processes under torchrun (DistributedDataParallel, gloo on the
CPU, NCCL with ``--device cuda``), side by side in one run, and what it says about 1 to 8 GPUs.

Run from the repository root::

    python benchmarks/bench_distributed.py [--preset lite|paper] [--procs 2] [--frames 60] [--device cpu]

It writes a synthetic data set (:func:`ipclab.dataset.synthetic.write_synthetic_dataset`; 2 train recordings
of ``--frames`` frames), then trains 2 epochs with ``ipclab train`` on one process and on ``--procs``
processes (``torchrun --standalone``) at the same global batch (10, the paper's), one thread each, and reads
epoch 2's time from ``log.csv`` (epoch 1 also builds the projection cache). It prints the times, the speed-up
and the parallel efficiency, the gradient volume every step all-reduces, and the resulting estimate for N GPUs
at 10 samples per GPU (global batch 10 N): an epoch takes S / (10 N) steps of t_step + t_allreduce(N), where
the ring all-reduce moves 2 (N - 1) / N of the gradient per GPU. t_step and t_allreduce are measured here on
this device only; the load average is printed because other processes on a shared machine slow everything
down.
"""

from __future__ import annotations

import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from ipclab.dataset.synthetic import write_synthetic_dataset
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config
from ipclab.runs import count_parameters

BATCH = 10


def _epoch_time(out: Path) -> float:
    with open(out / "log.csv") as f:
        rows = list(csv.DictReader(f))
    return float(rows[-1]["epoch_time_s"])


def _train(data: Path, out: Path, procs: int, preset: str, device: str) -> float:
    args = ["train", "--data", str(data), "--out", str(out), "--preset", preset, "--epochs", "2",
            "--batch-size", str(BATCH), "--device", device, "--quiet"]
    launcher = [sys.executable, "-m", "ipclab.cli"] if procs == 1 else [
        sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", str(procs),
        "-m", "ipclab.cli"]
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    subprocess.run(launcher + args, check=True, env=env, stdout=subprocess.DEVNULL)
    return _epoch_time(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--preset", choices=("lite", "paper"), default="lite")
    ap.add_argument("--procs", type=int, default=2)
    ap.add_argument("--frames", type=int, default=60, help="frames a recording (train samples = 2 (F - 12))")
    ap.add_argument("--device", default="cpu")
    args = ap.parse_args()
    root = Path(tempfile.mkdtemp(prefix="bench_ddp_"))
    try:
        data = root / "data"
        write_synthetic_dataset(data, n_frames=args.frames, points=1500, seed=0)
        samples = 2 * (args.frames - 12)
        t1 = _train(data, root / "one", 1, args.preset, args.device)
        tn = _train(data, root / "many", args.procs, args.preset, args.device)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    steps = -(-samples // BATCH)
    params = count_parameters(DeepIPCv2(getattr(DeepIPCv2Config, args.preset)()))
    grad_mb = 4 * params / 1e6
    speedup = t1 / tn
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; preset {args.preset}, "
          f"{samples} train samples, global batch {BATCH}, {steps} steps an epoch, device {args.device}")
    print(f"epoch time, 1 process:          {t1:8.2f} s   ({samples / t1:6.1f} samples/s)")
    print(f"epoch time, {args.procs} processes (DDP):  {tn:8.2f} s   ({samples / tn:6.1f} samples/s)")
    print(f"speed-up {speedup:.2f}x, parallel efficiency {speedup / args.procs:.0%}")
    t_step = t1 / steps  # one process, the whole batch
    t_ideal = t_step / args.procs
    t_comm = max(tn / steps - t_ideal, 0.0)  # what the N-process step costs beyond an even split
    print(f"per step: {1e3 * t_step:.1f} ms on one process; on {args.procs}, {1e3 * tn / steps:.1f} ms, of "
          f"which {1e3 * t_comm:.1f} ms beyond an even split (all-reduce of {grad_mb:.1f} MB of gradients, "
          "MGN's reductions, BatchNorm broadcasts, stragglers)")
    print("estimate at 10 samples per process (global batch 10 N), epoch time relative to one process:")
    for n in (1, 2, 4, 8):
        extra = t_comm * (2 * (n - 1) / n) / (2 * (args.procs - 1) / args.procs) if n > 1 else 0.0
        relative = (t_step + extra) / (n * t_step)
        print(f"  N = {n}: {relative:.3f}  (speed-up {1 / relative:.2f}x)")


if __name__ == "__main__":
    main()
