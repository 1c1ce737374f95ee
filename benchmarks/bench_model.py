"""DeepIPCv2 speed: inference milliseconds at batch 1 and training samples per second at batch 10.

Both presets (``paper`` = SPEC section 7, ``lite``), on the CPU and on CUDA when available. Inference is timed
three ways: plain eager eval mode (NCHW, ``torch.no_grad``), the same with channels-last memory, and the
deployment path (:func:`ipclab.model.fuse_for_inference`: BatchNorm folded, channels-last, under
``torch.inference_mode``). A training step is what ``ipclab train`` does: forward, the three L1 losses,
MGN's backward (:class:`ipclab.mgn.MGN`) and an AdamW step.

    python benchmarks/bench_model.py                  # about 1-2 minutes on a 2-core CPU
    python benchmarks/bench_model.py --device cuda

Timings are medians over repeats after warm-up; the load average is printed because other processes on a
shared machine slow everything down.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from collections.abc import Callable

import torch

from ipclab.mgn import MGN, multitask_losses
from ipclab.model import DeepIPCv2, DeepIPCv2Config, count_parameters, fuse_for_inference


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
    def sync() -> None:
        if device.type == "cuda":
            torch.cuda.synchronize(device)

    for _ in range(warmup):
        fn()
    sync()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        sync()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def inference_ms(config: DeepIPCv2Config, device: torch.device, repeats: int) -> dict[str, float]:
    """Median ms per batch-1 forward: eager NCHW, eager channels-last, fused deployment path."""
    b = _batch(config, 1, device)
    results = {}
    for name, channels_last in (("eager", False), ("eager channels-last", True)):
        model = DeepIPCv2(config, seed=0, channels_last=channels_last).to(device).eval()
        with torch.no_grad():
            results[name] = 1e3 * _median_time(lambda m=model: m(*_args(m, b)), repeats, 3, device)
    fused = fuse_for_inference(DeepIPCv2(config, seed=0).eval()).to(device)
    with torch.inference_mode():
        seconds = _median_time(lambda: fused(*_args(fused, b)), repeats, 3, device)
    results["fused + inference_mode"] = 1e3 * seconds
    return results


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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--device", default="all", help="cpu, cuda or all (cpu plus cuda if available)")
    parser.add_argument("--inputs", default="seg", choices=("seg", "dep", "segdep"))
    parser.add_argument("--batch", type=int, default=10, help="training batch size (paper: 10)")
    parser.add_argument("--repeats", type=int, default=0,
                        help="timed repeats (0 = 15 inference, 3 paper training, 10 lite training)")
    parser.add_argument("--threads", type=int, default=0, help="torch CPU threads (0 = torch's default)")
    args = parser.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    devices = [torch.device("cpu")] if args.device in ("all", "cpu") else [torch.device(args.device)]
    if args.device == "all" and torch.cuda.is_available():
        devices.append(torch.device("cuda"))
    print(f"torch {torch.__version__}, {platform.processor() or platform.machine()}, "
          f"{torch.get_num_threads()} threads, {os.cpu_count()} CPUs, inputs={args.inputs}")
    for device in devices:
        name = torch.cuda.get_device_name(device) if device.type == "cuda" else "CPU"
        print(f"\n== {device} ({name}); load average at start {os.getloadavg()[0]:.2f}")
        steps = {}
        for preset in ("paper", "lite"):
            config = getattr(DeepIPCv2Config, preset)(args.inputs)
            n_inf = args.repeats or (15 if device.type == "cpu" else 50)
            n_train = args.repeats or (3 if preset == "paper" and device.type == "cpu" else 10)
            print(f"{preset}: {count_parameters(DeepIPCv2(config)):,} trainable parameters")
            for label, ms in inference_ms(config, device, n_inf).items():
                print(f"  inference batch 1, {label:<24s} {ms:8.1f} ms")
            for channels_last in (True, False):
                s = train_step_s(config, device, n_train, args.batch, channels_last)
                steps[preset, channels_last] = s
                fmt = "channels-last" if channels_last else "NCHW"
                rate = args.batch / s
                print(f"  training batch {args.batch}, {fmt:<14s} {s:7.3f} s/step  {rate:7.1f} samples/s")
        for channels_last in (True, False):
            ratio = steps["paper", channels_last] / steps["lite", channels_last]
            fmt = "channels-last" if channels_last else "NCHW"
            print(f"  paper / lite training step ({fmt}): {ratio:.1f}x")
        print(f"load average at end {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
