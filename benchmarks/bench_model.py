"""DeepIPCv2 speed: inference milliseconds at batch 1 and training samples per second at batch 10.

Both presets (``paper``, the paper's network, and ``lite``), on the CPU and on CUDA when available.
Inference at batch 1 is timed, side by side in one run and as ratios to the plain eager model, at one and two
threads:

- eager: ``DeepIPCv2`` in eval mode, NCHW memory, under ``torch.no_grad`` (the baseline, ratio 1.00);
- eager channels-last: the same with channels-last (NHWC) memory;
- deployment: ``ipclab.deepipcv2.network.fuse_for_inference`` (BatchNorm folded, channels-last) under
  ``torch.inference_mode``, what ``DeepIPCv2Driver`` runs;
- compiled: ``torch.compile`` (inductor, C++ on the CPU) of the deployment copy;
- ONNX Runtime: the deployment copy exported by ``ipclab.deepipcv2.export`` (needs the extra ``onnx``);
- bf16 autocast: the deployment copy under ``torch.autocast("cpu", torch.bfloat16)`` (oneDNN runs the convs
  on AMX/AVX-512 bf16 where the CPU has them). Not exact: its largest output difference from the float32
  deployment path is printed beside it.

The variants are timed round-robin (one call of each per round, medians over the rounds), so that the load of
other processes on a shared machine falls on all of them alike; the load average is printed at the start and
the end. A training step is what ``ipclab train`` does: forward, the three L1 losses, MGN's backward
(``ipclab.deepipcv2.mgn.MGN``) and an AdamW step.

    python benchmarks/bench_model.py                   # about 3 minutes on a 2-core CPU
    python benchmarks/bench_model.py --no-training     # the inference table only
    python benchmarks/bench_model.py --device cuda
"""

from __future__ import annotations

import argparse
import logging
import os
import platform
import statistics
import time
import warnings
from collections.abc import Callable

import torch

from ipclab.deepipcv2.mgn import MGN, multitask_losses
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config, fuse_for_inference
from ipclab.runs import count_parameters

BASELINE = "eager"


def _batch(config: DeepIPCv2Config, size: int, device: torch.device) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    c = config.in_channels
    out = {
        "front": (torch.rand(size, c, *config.front_size, generator=g) < 0.05).float(),
        "bev": (torch.rand(size, c, *config.bev_size, generator=g) < 0.05).float(),
        "rp1": torch.randn(size, 2, generator=g), "rp2": torch.randn(size, 2, generator=g),
        "wheels": torch.rand(size, 2, generator=g) * 8, "command": torch.arange(size) % 3,
        "waypoints": torch.randn(size, 3, 2, generator=g), "steering": torch.rand(size, generator=g) * 2 - 1,
        "throttle": torch.rand(size, generator=g),
    }
    return {k: v.to(device) for k, v in out.items()}


def _args(model: DeepIPCv2, b: dict[str, torch.Tensor]) -> tuple:
    views = model.config.view_names
    front = b["front"] if "front" in views else None
    bev = b["bev"] if "bev" in views else None
    return front, bev, b["rp1"], b["rp2"], b["wheels"], b["command"]


def _median_time(fn: Callable[[], object], repeats: int, warmup: int, device: torch.device) -> float:
    """Median wall time [s] of ``fn`` over ``repeats`` calls after ``warmup`` untimed ones."""
    return _round_robin({"fn": fn}, repeats, warmup, device)["fn"]


def _round_robin(fns: dict[str, Callable[[], object]], repeats: int, warmup: int,
                 device: torch.device) -> dict[str, float]:
    """Median wall time [s] of each function, timed one call of each per round."""
    def sync() -> None:
        if device.type == "cuda":
            torch.cuda.synchronize(device)

    for fn in fns.values():
        for _ in range(warmup):
            fn()
    sync()
    times: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeats):
        for name, fn in fns.items():
            t0 = time.perf_counter()
            fn()
            sync()
            times[name].append(time.perf_counter() - t0)
    return {name: statistics.median(t) for name, t in times.items()}


def _no_grad(fn: Callable[[], object], inference: bool = False) -> Callable[[], object]:
    def call() -> object:
        with torch.inference_mode() if inference else torch.no_grad():
            return fn()
    return call


def _bf16(fn: Callable[[], object]) -> Callable[[], object]:
    def call() -> object:
        with torch.inference_mode(), torch.autocast("cpu", dtype=torch.bfloat16):
            return fn()
    return call


def inference_variants(config: DeepIPCv2Config, device: torch.device,
                       threads: int) -> tuple[dict[str, Callable[[], object]], dict[str, str]]:
    """The batch-1 forwards to time (name -> call) and notes per name (skipped variants, bf16's error)."""
    b = _batch(config, 1, device)
    eager = DeepIPCv2(config, seed=0, channels_last=False).to(device).eval()
    eager_cl = DeepIPCv2(config, seed=0, channels_last=True).to(device).eval()
    fused = fuse_for_inference(eager_cl).to(device)
    args = _args(fused, b)
    fns: dict[str, Callable[[], object]] = {
        BASELINE: _no_grad(lambda: eager(*args)),
        "eager channels-last": _no_grad(lambda: eager_cl(*args)),
        "deployment (fused)": _no_grad(lambda: fused(*args), inference=True),
    }
    notes: dict[str, str] = {}
    compiled = torch.compile(fused)
    t0 = time.perf_counter()
    try:
        _no_grad(lambda: compiled(*args), inference=True)()
        fns["compiled"] = _no_grad(lambda: compiled(*args), inference=True)
        notes["compiled"] = f"first call {time.perf_counter() - t0:.1f} s"
    except Exception as exc:  # no C++ compiler, an inductor bug: report and go on
        notes["compiled"] = f"skipped: {str(exc).strip().splitlines()[0][:80]}"
    if device.type == "cpu":
        try:
            from ipclab.deepipcv2.export import OnnxRunner, max_deviation

            runner = OnnxRunner.from_model(fused, threads=threads)
            fns["ONNX Runtime"] = lambda: runner(*args)
            notes["ONNX Runtime"] = f"max |ORT - torch| {max_deviation(fused, runner):.1e}"
        except ModuleNotFoundError as exc:
            notes["ONNX Runtime"] = f"skipped: {exc}"
        with torch.inference_mode():
            ref = fused(*args)
        out = _bf16(lambda: fused(*args))()
        error = max(float((o.float() - r).abs().max()) for o, r in zip(out, ref))
        fns["bf16 autocast"] = _bf16(lambda: fused(*args))
        notes["bf16 autocast"] = f"not exact: max |bf16 - float32| {error:.1e}"
    return fns, notes


def inference_table(device: torch.device, inputs: str, repeats: int, thread_counts: list[int]) -> None:
    """Print batch-1 inference ms and ratios to the eager model for both presets and each thread count."""
    for preset in ("paper", "lite"):
        config = getattr(DeepIPCv2Config, preset)(inputs)
        results: dict[int, dict[str, float]] = {}
        notes: dict[str, str] = {}
        for threads in thread_counts:
            torch.set_num_threads(threads)
            torch._dynamo.reset()  # inductor builds its C++ kernels for the thread count of the compile
            fns, notes_here = inference_variants(config, device, threads)
            for key, note in notes_here.items():
                notes.setdefault(key, note)  # the first thread count's note (a skip at a later one too)
                if note.startswith("skipped"):
                    notes[key] = note
            results[threads] = _round_robin(fns, repeats, 3, device)
        names = list(dict.fromkeys(n for r in results.values() for n in r))
        head = "".join(f"{f'{t} thread' + ('s' if t > 1 else ''):>18s}" for t in thread_counts)
        print(f"{preset}: {count_parameters(DeepIPCv2(config)):,} trainable parameters; inference batch 1, "
              f"ms (ratio to {BASELINE})")
        print(f"  {'':<22s}{head}")
        for name in names:
            cells = ""
            for t in thread_counts:
                s = results[t].get(name)
                cells += f" {1e3 * s:10.1f} ({s / results[t][BASELINE]:4.2f})" if s else f"{'-':>18s}"
            print(f"  {name:<22s}{cells}  {notes.get(name, '')}")
        skipped = [f"{k}: {v}" for k, v in notes.items() if v.startswith("skipped")]
        for line in skipped:
            print(f"  {line}")
        fastest = {t: min((s, n) for n, s in results[t].items()) for t in thread_counts}
        exact = {t: min((s, n) for n, s in results[t].items() if n != "bf16 autocast") for t in thread_counts}
        for t in thread_counts:
            base = results[t][BASELINE]
            print(f"  {t} thread(s): fastest {fastest[t][1]} {fastest[t][0] / base:.2f}x eager; "
                  f"fastest float32 {exact[t][1]} {exact[t][0] / base:.2f}x")


def train_step_s(config: DeepIPCv2Config, device: torch.device, repeats: int, batch: int,
                 channels_last: bool) -> float:
    """Median seconds of one training step (forward, losses, MGN backward, AdamW step)."""
    model = DeepIPCv2(config, seed=0, channels_last=channels_last).to(device).train()
    opt = torch.optim.AdamW(model.parameters(), lr=1e-4, weight_decay=1e-3)
    mgn = MGN()
    b = _batch(config, batch, device)

    def step() -> None:
        out = model(*_args(model, b))
        opt.zero_grad(set_to_none=True)
        mgn.backward(multitask_losses(out, b), model.shared_layer)
        opt.step()

    return _median_time(step, repeats, 1, device)


def training_table(device: torch.device, inputs: str, batch: int, repeats: int) -> None:
    steps = {}
    for preset in ("paper", "lite"):
        config = getattr(DeepIPCv2Config, preset)(inputs)
        n_train = repeats or (3 if preset == "paper" and device.type == "cpu" else 10)
        for channels_last in (True, False):
            s = train_step_s(config, device, n_train, batch, channels_last)
            steps[preset, channels_last] = s
            fmt = "channels-last" if channels_last else "NCHW"
            rate = batch / s
            print(f"  {preset} training batch {batch}, {fmt:<14s} {s:7.3f} s/step  {rate:7.1f} samples/s")
    for channels_last in (True, False):
        ratio = steps["paper", channels_last] / steps["lite", channels_last]
        fmt = "channels-last" if channels_last else "NCHW"
        print(f"  paper / lite training step ({fmt}): {ratio:.1f}x")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--device", default="all", help="cpu, cuda or all (cpu plus cuda if available)")
    parser.add_argument("--inputs", default="seg", choices=("seg", "dep", "segdep"))
    parser.add_argument("--batch", type=int, default=10, help="training batch size (paper: 10)")
    parser.add_argument("--repeats", type=int, default=0,
                        help="timed repeats (0 = 15 inference rounds, 3 paper training, 10 lite training)")
    parser.add_argument("--inference-threads", default="1,2", help="CPU thread counts of the inference table")
    parser.add_argument("--threads", type=int, default=0, help="torch CPU threads of training (0 = default)")
    parser.add_argument("--no-training", action="store_true", help="time inference only")
    args = parser.parse_args(argv)
    thread_counts = [int(t) for t in args.inference_threads.split(",")]
    default_threads = torch.get_num_threads()
    devices = [torch.device("cpu")] if args.device in ("all", "cpu") else [torch.device(args.device)]
    if args.device == "all" and torch.cuda.is_available():
        devices.append(torch.device("cuda"))
    logging.getLogger("torch._dynamo").setLevel(logging.ERROR)  # the forward's input checks break the graph
    warnings.filterwarnings("ignore", module="torch")
    print(f"torch {torch.__version__}, {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"inputs={args.inputs}")
    for device in devices:
        name = torch.cuda.get_device_name(device) if device.type == "cuda" else "CPU"
        print(f"\n== {device} ({name}); load average at start {os.getloadavg()[0]:.2f}")
        n_inf = args.repeats or (15 if device.type == "cpu" else 50)
        threads = thread_counts if device.type == "cpu" else [default_threads]
        inference_table(device, args.inputs, n_inf, threads)
        if not args.no_training:
            torch.set_num_threads(args.threads or default_threads)
            print(f"training, {torch.get_num_threads()} threads:")
            training_table(device, args.inputs, args.batch, args.repeats)
        print(f"load average at end {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
