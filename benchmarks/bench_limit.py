"""How far each DeepIPCv2 path runs from the hardware's limit: FLOPs counted, the core's peak, GFLOP/s.

Absolute milliseconds say little on their own (another CPU, another load); a rate beside the machine's own
limits says how much is left. This prints:

- the core: its vector ISA (from ``/proc/cpuinfo``), its clock measured by a dependent chain of integer
  additions (one a cycle; compiled with the system's C compiler when there is one, else the clock the kernel
  reports), and the theoretical float32 peak = FLOP a cycle x clock (two FMA units of the widest vector: 32
  FLOP a cycle with AVX2, 64 with AVX-512);
- a large float32 matmul's rate at the same thread count: what BLAS reaches on this core;
- FLOPs of the paper and lite presets, counted by ``torch.utils.flop_counter`` (direct convolution and
  matmul counts; pooling, BatchNorm and activations are not counted, which makes every rate below a slight
  under-estimate): a forward at batch 1 and a training step at batch 10 (forward + backward with the dense
  gradient; ipclab's sparse first-layer gradient does less work, so its training rate is given in these
  dense-equivalent FLOPs);
- each path's GFLOP/s: inference eager, fused (the deployment copy ``DeepIPCv2Driver`` runs),
  ``torch.compile`` of it, ONNX Runtime; training forward + backward + AdamW with and without the data
  pipeline (the bundled split's samples, ipclab's batch fetch);
- a per-layer table of the fused forward: where the time goes, each layer's FLOPs and rate.

    python benchmarks/bench_limit.py                  # about 3 minutes, one thread
    python benchmarks/bench_limit.py --threads 2 --no-compile

Run it on a quiet machine for figures to quote; the load average is printed at the start and the end.
"""

from __future__ import annotations

import argparse
import logging
import os
import platform
import shutil
import statistics
import subprocess
import tempfile
import time
import warnings
from collections.abc import Callable
from pathlib import Path

import torch
from torch.utils.flop_counter import FlopCounterMode

from ipclab.dataset.driving import DrivingDataset
from ipclab.deepipcv2.mgn import MGN, multitask_losses
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config, fuse_for_inference
from ipclab.deepipcv2.sparse import SparseInputConv2d

CLOCK_C = r"""
#include <stdio.h>
#include <time.h>
/* 8 dependent adds a loop turn: one a cycle, the loop's own counter and branch run beside them. The fastest
   of many short chunks is kept: a chunk the scheduler interrupted is slower, never faster. */
int main(void) {
    volatile long seed = 1; long a = seed; double best = 0;
    for (int chunk = 0; chunk < 40; chunk++) {
        struct timespec t0, t1; clock_gettime(CLOCK_MONOTONIC, &t0);
        for (long i = 0; i < 4000000L; i++) {
            __asm__ volatile("add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                             "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0" : "+r"(a));
        }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        double s = (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
        if (32000000.0 / s > best) best = 32000000.0 / s;
    }
    printf("%f %ld\n", best / 1e9, a);
    return 0;
}
"""


def cpu_flags() -> set[str]:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def measured_clock_ghz() -> tuple[float, str]:
    """The core's clock [GHz]: a chain of dependent adds (1 cycle each, the loop's own add and compare run
    beside it), or the kernel's reported MHz when no C compiler is at hand."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc and platform.machine() == "x86_64":
        with tempfile.TemporaryDirectory() as tmp:
            src, exe = Path(tmp) / "clock.c", Path(tmp) / "clock"
            src.write_text(CLOCK_C)
            if subprocess.run([cc, "-O1", str(src), "-o", str(exe)], capture_output=True).returncode == 0:
                out = subprocess.run([str(exe)], capture_output=True, text=True).stdout
                return float(out.split()[0]), "measured: dependent adds, fastest of 40 chunks"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("cpu MHz"):
            return float(line.split(":")[1]) / 1e3, "reported by the kernel"
    return float("nan"), "unknown"


def flop_per_cycle(flags: set[str]) -> tuple[int, str]:
    if "avx512f" in flags:
        return 64, "AVX-512: 2 FMA x 16 float32 x 2"
    if "avx2" in flags and "fma" in flags:
        return 32, "AVX2 + FMA: 2 FMA x 8 float32 x 2"
    return 16, "SSE/AVX: 2 x 4 float32 x 2"


def median_s(fn: Callable[[], object], repeats: int, warmup: int = 2) -> float:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def batch(config: DeepIPCv2Config, size: int, density: float = 0.12) -> dict[str, torch.Tensor]:
    """A synthetic batch with a LiDAR view's sparsity (one class per filled pixel)."""
    g = torch.Generator().manual_seed(0)
    out = {}
    for view, shape in (("front", config.front_size), ("bev", config.bev_size)):
        filled = torch.rand(size, 1, *shape, generator=g) < density
        cls = torch.randint(0, config.in_channels, (size, 1, *shape), generator=g)
        out[view] = (torch.zeros(size, config.in_channels, *shape).scatter_(1, cls, 1.0) * filled).contiguous(
            memory_format=torch.channels_last)
    out.update(rp1=torch.randn(size, 2, generator=g), rp2=torch.randn(size, 2, generator=g),
               wheels=torch.rand(size, 2, generator=g) * 8, command=torch.arange(size) % 3,
               waypoints=torch.randn(size, 3, 2, generator=g), steering=torch.rand(size, generator=g),
               throttle=torch.rand(size, generator=g))
    return out


def args_of(b: dict) -> tuple:
    return b.get("front"), b.get("bev"), b["rp1"], b["rp2"], b["wheels"], b["command"]


def count_flops(fn: Callable[[], object]) -> int:
    with FlopCounterMode(display=False) as counter:
        fn()
    return counter.get_total_flops()


def training_step(model: DeepIPCv2, opt: torch.optim.Optimizer, mgn: MGN, b: dict) -> None:
    out = model(*args_of(b))
    opt.zero_grad(set_to_none=True)
    mgn.backward(multitask_losses(out, b), model.shared_layer)
    opt.step()


def per_layer(fused: DeepIPCv2, b: dict, repeats: int) -> list[tuple[str, float, int]]:
    """(layer, median ms, FLOPs) of each leaf module of the fused forward, in call order."""
    times: dict[str, list[float]] = {}
    starts: dict[str, float] = {}
    hooks = []
    leaves = [(n, m) for n, m in fused.named_modules() if not list(m.children()) and n
              and not isinstance(m, torch.nn.Identity)]
    for name, module in leaves:
        hooks.append(module.register_forward_pre_hook(
            lambda _m, _a, name=name: starts.__setitem__(name, time.perf_counter())))
        hooks.append(module.register_forward_hook(lambda _m, _a, _o, name=name: times.setdefault(
            name, []).append(time.perf_counter() - starts[name])))
    with torch.inference_mode():
        for _ in range(repeats + 2):
            fused(*args_of(b))
    for h in hooks:
        h.remove()
    with torch.inference_mode(), FlopCounterMode(display=False) as counter:
        fused(*args_of(b))
    flops = counter.get_flop_counts()
    out = []
    for name, _ in leaves:
        if name in times:
            t = statistics.median(times[name][2:])
            out.append((name, t * 1e3 * (len(times[name]) // (repeats + 2)),
                        int(sum(flops.get(f"DeepIPCv2.{name}", {}).values()))))
    return out


def measure_preset(preset: str, args: argparse.Namespace, peak: float, mm_rate: float) -> None:
    """Print one preset's FLOPs, each path's time and rate, and (paper) the per-layer table."""
    rows: list[tuple[str, str, float, float]] = []
    config = getattr(DeepIPCv2Config, preset)(args.inputs)
    b1 = batch(config, 1)
    eager = DeepIPCv2(config, seed=0, channels_last=False).eval()
    fused = fuse_for_inference(DeepIPCv2(config, seed=0).eval())
    with torch.no_grad():
        f_fwd = count_flops(lambda: eager(*args_of(b1)))
    paths: dict[str, Callable[[], object]] = {}
    paths["eager (NCHW)"] = lambda: eager(*args_of(b1))
    paths["fused (deployment)"] = lambda: fused(*args_of(b1))
    if not args.no_compile:
        try:
            compiled = torch.compile(fused)
            with torch.inference_mode():
                compiled(*args_of(b1))
            paths["torch.compile"] = lambda: compiled(*args_of(b1))
        except Exception as exc:  # no C++ compiler, an inductor bug
            print(f"  torch.compile skipped: {str(exc).splitlines()[0][:80]}")
    try:
        from ipclab.deepipcv2.export import OnnxRunner

        runner = OnnxRunner.from_model(fused, threads=args.threads)
        paths["ONNX Runtime"] = lambda: runner(*args_of(b1))
    except ModuleNotFoundError as exc:
        print(f"  ONNX Runtime skipped: {exc}")
    for name, fn in paths.items():
        with torch.inference_mode():
            s = median_s(fn, args.repeats)
        rows.append((preset, f"inference {name}, batch 1", s, f_fwd / s / 1e9))
    # training: dense-equivalent FLOPs of a step at batch 10
    b10 = batch(config, 10)
    model = DeepIPCv2(config, seed=0).train()
    opt, mgn = torch.optim.AdamW(model.parameters(), lr=1e-4), MGN()
    SparseInputConv2d.sparse_grad = False
    f_step = count_flops(lambda: training_step(model, opt, mgn, b10))
    n = 2 if preset == "paper" else args.repeats
    for sparse in (False, True):
        SparseInputConv2d.sparse_grad = sparse
        s = median_s(lambda: training_step(model, opt, mgn, b10), n, warmup=1)
        label = "ipclab (sparse first-layer gradient)" if sparse else "dense gradient"
        rows.append((preset, f"training step, batch 10, {label}", s, f_step / s / 1e9))
    if preset == "lite" and Path(args.data).is_dir():
        with tempfile.TemporaryDirectory() as tmp:
            data = DrivingDataset(args.data, "test", inputs=args.inputs, cache_dir=tmp, progress=False)
            order = list(range(len(data)))
            k = iter(range(10**9))

            def with_data() -> None:
                i = next(k) * 10 % (len(order) - 10)
                training_step(model, opt, mgn, data.batch(order[i:i + 10]))

            s = median_s(with_data, args.repeats, warmup=1)
            rows.append((preset, "training step, batch 10, ipclab, with the data pipeline", s,
                         f_step / s / 1e9))
    print(f"\n{preset}: forward {f_fwd / 1e9:.2f} GFLOP at batch 1; training step {f_step / 1e9:.2f} GFLOP "
          f"at batch 10 (dense count)")
    for p, name, s, rate in rows:
        if p == preset:
            print(f"  {name:<62s} {s * 1e3:9.1f} ms {rate:7.1f} GFLOP/s  {rate / peak:5.0%} of peak "
                  f"{rate / mm_rate:5.0%} of matmul")
    if preset == "paper":
        print("  per layer of the fused forward (batch 1):")
        layers = per_layer(fused, b1, args.repeats)
        total = sum(t for _, t, _ in layers)
        for name, t, fl in sorted(layers, key=lambda r: -r[1])[:12]:
            rate = f"{fl / (t / 1e3) / 1e9:7.1f} GFLOP/s" if fl else ""
            print(f"    {name:<34s} {t:7.2f} ms {t / total:5.1%}  {fl / 1e6:8.1f} MFLOP {rate}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--inputs", default="seg", choices=("seg", "dep", "segdep"))
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--no-compile", action="store_true", help="skip torch.compile (minutes to build)")
    parser.add_argument("--data", default="data_samples/campus_test", help="samples of the data pipeline row")
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    logging.getLogger("torch._dynamo").setLevel(logging.ERROR)
    warnings.filterwarnings("ignore")
    flags = cpu_flags()
    per_cycle, isa = flop_per_cycle(flags)
    clock, how = measured_clock_ghz()
    peak = per_cycle * clock * args.threads  # every thread on a core of its own
    print(f"torch {torch.__version__}, {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"{args.threads} thread(s); load average {os.getloadavg()[0]:.2f}")
    amx = "amx_tile" in flags
    print(f"core: {isa}; clock {clock:.2f} GHz ({how}); AMX {'yes' if amx else 'no'}, "
          f"avx512_bf16 {'yes' if 'avx512_bf16' in flags else 'no'}")
    a, b2 = torch.randn(2048, 2048), torch.randn(2048, 2048)
    mm_rate = 2 * 2048**3 / median_s(lambda: a @ b2, args.repeats) / 1e9
    print(f"theoretical float32 peak {peak:.1f} GFLOP/s ({args.threads} thread(s)); 2048^3 matmul "
          f"{mm_rate:.1f} GFLOP/s ({mm_rate / peak:.0%} of peak)")
    for preset in ("paper", "lite"):
        measure_preset(preset, args, peak, mm_rate)
    print(f"\nload average at end {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
