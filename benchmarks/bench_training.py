"""Training speed of DeepIPCv2, where a step's time goes, against the plain pipeline run side by side.

A training step of ``ipclab train`` is: fetch a batch of 10 samples, the forward pass, the three L1 losses,
MGN's per-task gradients at the shared layer, the backward pass of the weighted loss, the AdamW step. Two
pipelines do it on the same samples, in the same process, timed round-robin (one step of each per round,
medians over the rounds), so that other load on the machine falls on both alike:

- plain: what ipclab did before (and what a first implementation does): each view cached as a compressed
  float32 ``.npz`` per sample, read one item at a time and stacked by the ``DataLoader``'s default collation;
  every convolution with its dense backward pass;
- ipclab: the views cached as packed class bits and float32 depth, a whole batch unpacked at once into
  channels-last memory ([ipclab.dataset.driving.DrivingDataset.batch][]), and the first convolution's
  weight gradient summed over the filled pixels only ([ipclab.deepipcv2.sparse][]).

It prints the profile (milliseconds per step: data, forward, MGN's backward, optimiser; and MGN's extra pass,
the per-task gradients at the shared layer, alone),
samples per second with and without the data pipeline, and the ratios. Then both pipelines train from the
same initial weights on the same batches for ``--steps`` steps and the largest relative difference of their
losses is printed: the speed-up must not change the results beyond float rounding.

    python benchmarks/bench_training.py                            # bundled split, lite seg both, ~2 min
    python benchmarks/bench_training.py --data data/campus --split train --inputs segdep

One thread by default (``--threads``), as ``ipclab train`` runs beside other jobs on the 2-core machine.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader, Dataset

from ipclab.dataset.driving import DrivingDataset
from ipclab.deepipcv2.mgn import MGN, multitask_losses
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config
from ipclab.deepipcv2.sparse import SparseInputConv2d

PHASES = ("data", "forward + losses", "MGN backward", "optimiser")


class PlainViews(Dataset):
    """The plain cache: one compressed float32 ``.npz`` per sample and view, read per item."""

    def __init__(self, data: DrivingDataset, folder: Path) -> None:
        self.data, self.folder = data, folder
        for i in range(len(data)):
            item = data[i]
            for v in data.view_names:
                np.savez_compressed(folder / f"{v}-{i}.npz", x=item[v].numpy())

    def __len__(self) -> int:
        return len(self.data)

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        item = {k: v for k, v in self.data[i].items() if k not in self.data.view_names}
        for v in self.data.view_names:
            with np.load(self.folder / f"{v}-{i}.npz") as z:
                item[v] = torch.from_numpy(z["x"])
        return item


class Pipeline:
    """One way to train: how batches are fetched, and whether the first conv's gradient is sparse."""

    def __init__(self, name: str, fetch: Callable[[list[int]], dict], sparse: bool, config: DeepIPCv2Config):
        self.name, self.fetch, self.sparse = name, fetch, sparse
        self.model = DeepIPCv2(config, seed=0).train()
        self.opt = torch.optim.AdamW(self.model.parameters(), lr=1e-4, weight_decay=1e-3)
        self.mgn = MGN()

    def task_grads_s(self, indices: list[int]) -> float:
        """Seconds of MGN's extra pass alone: the three task gradients at the shared layer."""
        b = self.fetch(indices)
        out = self.model(b.get("front"), b.get("bev"), b["rp1"], b["rp2"], b["wheels"], b["command"])
        losses = multitask_losses(out, b)
        start = time.perf_counter()
        for loss in losses:
            torch.autograd.grad(loss, self.model.shared_layer, retain_graph=True)
        return time.perf_counter() - start

    def step(self, indices: list[int]) -> tuple[list[float], list[float]]:
        """One training step; returns the seconds of each phase and the three losses."""
        SparseInputConv2d.sparse_grad = self.sparse
        t = [time.perf_counter()]
        b = self.fetch(indices)
        t.append(time.perf_counter())
        out = self.model(b.get("front"), b.get("bev"), b["rp1"], b["rp2"], b["wheels"], b["command"])
        losses = multitask_losses(out, b)
        t.append(time.perf_counter())
        self.opt.zero_grad(set_to_none=True)
        self.mgn.backward(losses, self.model.shared_layer)
        t.append(time.perf_counter())
        self.opt.step()
        t.append(time.perf_counter())
        return [b - a for a, b in zip(t, t[1:])], [float(x.detach()) for x in losses]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data_samples/campus_test", help="data set root")
    parser.add_argument("--split", default="test", help="split whose samples are timed (no result is kept)")
    parser.add_argument("--inputs", default="seg", choices=("seg", "dep", "segdep"))
    parser.add_argument("--views", default="both", choices=("front", "bev", "both"))
    parser.add_argument("--preset", default="lite", choices=("lite", "paper"))
    parser.add_argument("--batch", type=int, default=10)
    parser.add_argument("--rounds", type=int, default=12, help="timed steps of each pipeline")
    parser.add_argument("--steps", type=int, default=20, help="steps of the loss comparison")
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    print(f"torch {torch.__version__}, {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"{torch.get_num_threads()} thread(s); load average {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory() as tmp:
        data = DrivingDataset(args.data, args.split, inputs=args.inputs, views=args.views,
                              cache_dir=Path(tmp) / "cache", progress=False)
        plain_views = PlainViews(data, Path(tmp))
        filled = {v: float((data[0][v] != 0).any(dim=0).float().mean()) for v in data.view_names}
        print(f"{len(data)} samples of {args.data} ({args.split}), {args.inputs} {args.views}, "
              f"{args.preset}, batch {args.batch}; filled pixels "
              + ", ".join(f"{v} {f:.1%}" for v, f in filled.items()))
        config = getattr(DeepIPCv2Config, args.preset)(inputs=args.inputs, views=args.views)

        def plain_fetch(indices: list[int]) -> dict:
            loader = DataLoader(plain_views, batch_size=len(indices), sampler=indices)
            return next(iter(loader))

        pipelines = [Pipeline("plain", plain_fetch, False, config),
                     Pipeline("ipclab", data.batch, True, config)]
        rng = np.random.default_rng(0)
        batches = [rng.choice(len(data), args.batch, replace=False).tolist() for _ in range(args.rounds + 2)]
        times = {p.name: [] for p in pipelines}
        for r, indices in enumerate(batches):
            for p in pipelines:
                phase_s, _ = p.step(indices)
                if r >= 2:  # two warm-up rounds
                    times[p.name].append(phase_s)
        print(f"\nper step [ms], median of {args.rounds} (round-robin):")
        print(f"  {'phase':<16s}" + "".join(f"{p.name:>10s}" for p in pipelines) + f"{'ratio':>10s}")
        med = {n: [statistics.median(col) for col in zip(*rows)] for n, rows in times.items()}
        for k, phase in enumerate(PHASES):
            a, b = med["plain"][k], med["ipclab"][k]
            print(f"  {phase:<16s}{a * 1e3:10.1f}{b * 1e3:10.1f}{a / b:9.2f}x")
        extra = statistics.median(pipelines[1].task_grads_s(i) for i in batches[:5])
        print(f"  (inside MGN backward: the three task gradients at the shared layer, {extra * 1e3:.1f} ms)")
        totals = {n: statistics.median(sum(row) for row in rows) for n, rows in times.items()}
        compute = {n: statistics.median(sum(row[1:]) for row in rows) for n, rows in times.items()}
        print(f"  {'step':<16s}{totals['plain'] * 1e3:10.1f}{totals['ipclab'] * 1e3:10.1f}"
              f"{totals['plain'] / totals['ipclab']:9.2f}x")
        print("\nsamples per second:")
        for label, t in (("with the data pipeline", totals), ("compute only", compute)):
            print(f"  {label:<24s} plain {args.batch / t['plain']:6.1f}   "
                  f"ipclab {args.batch / t['ipclab']:6.1f}   {t['plain'] / t['ipclab']:.2f}x")
        print(f"\nrough epoch of 22,500 samples (a campus training split): plain "
              f"{22_500 / args.batch * totals['plain'] / 60:.1f} min, ipclab "
              f"{22_500 / args.batch * totals['ipclab'] / 60:.1f} min")
        # the same training, step for step: the losses agree to float rounding
        fresh = [Pipeline(p.name, p.fetch, p.sparse, config) for p in pipelines]
        worst = np.zeros(3)
        for _ in range(args.steps):
            indices = rng.choice(len(data), args.batch, replace=False).tolist()
            (_, la), (_, lb) = (p.step(indices) for p in fresh)
            worst = np.maximum(worst, np.abs(np.array(lb) / np.array(la) - 1))
        print(f"losses over {args.steps} steps from the same weights, largest relative difference: "
              + ", ".join(f"{t} {w:.1e}" for t, w in zip(("waypoints", "steering", "throttle"), worst)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
