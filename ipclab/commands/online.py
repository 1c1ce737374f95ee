"""``ipclab online``: the paper's online test (Table 5): a driver in closed loop on the simulated campus.

```text
ipclab online --checkpoint checkpoints/seg_both/best.pt          # 6 routes x 3 conditions x 3 runs
ipclab online --checkpoint checkpoints/seg_both/best.pt --quick  # one drive per condition
ipclab online --checkpoint checkpoints/seg_both/best.pt --segmenter checkpoints/polarnet_lite.pt
ipclab online --checkpoint runs/transfuser/best.pt --quick       # a camera-LiDAR baseline (the camera on)
ipclab online --driver expert --out reports/online/expert        # the sanity check
ipclab online --driver route-follower                            # GNSS route points only, no LiDAR
```
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from ipclab._lock import hold_output
from ipclab.commands.options import HOME_VALUES, UserError, check_at_least, check_gains_option, check_seed

ONLINE_OUT = Path("reports") / "online"
DEFAULT_DEVICE = "cpu"  # the torch device of a checkpoint driver without --device

# the parser's values, copied from their homes (ipclab.commands.options.HOME_VALUES: no numpy, torch or
# simulator loads before the options are checked)
_ROUTES = HOME_VALUES["ipclab.online.routes:ROUTES"]
_RUNS = HOME_VALUES["ipclab.online.routes:RUNS"]
_RULE = {"version": HOME_VALUES["ipclab.online.safety:SafetyRule().version"],
         "clearance": HOME_VALUES["ipclab.online.safety:SafetyRule().clearance"],
         "first lateral_limit": HOME_VALUES["ipclab.online.safety:SafetyRule.v1().lateral_limit"]}


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``online`` subcommand to the ``ipclab`` parser."""
    gain_names = HOME_VALUES["ipclab.control.gains:gain_names()"]
    driver_kinds = HOME_VALUES["ipclab.online.spec:DRIVER_KINDS"]
    p = subparsers.add_parser(
        "online",
        help="online test (paper Table 5): drive the simulated campus in closed loop, count interventions",
        description="Drive the test routes of the simulated campus with a DeepIPCv2 checkpoint (or the "
        "expert, or a GNSS-only route follower) while a safety driver takes over when needed; count "
        "interventions and their time per route, per condition, beside the paper's Table 5. Resumes an "
        "interrupted run.",
    )
    who = p.add_mutually_exclusive_group(required=True)
    who.add_argument("--checkpoint", type=Path, help="a best.pt from ipclab train (DeepIPCv2, or a "
                     "TransFuser / late-fusion baseline trained with --model)")
    who.add_argument("--driver", choices=[k for k in driver_kinds if k != "checkpoint"],
                     help="a driver without a checkpoint: the expert, or the GNSS route follower")
    p.add_argument("--mode", choices=HOME_VALUES["ipclab.deepipcv2.blend:MODES"],
                   help="a DeepIPCv2 checkpoint's controller: Algorithm 1's blend (default), or the MLP or "
                   "the PIDs alone")
    p.add_argument("--gains", metavar="GAINS",
                   help=f"PID gains: {', '.join(gain_names)} (a preset, a Ziegler-Nichols rule tuned on "
                   "the WHILL, or tuned: ipclab's steering PD designed for its margins) or a steering design "
                   "design:delay=D,gain=G,pm=P,gm=M,noise=N (default paper; reference, its authors', for a "
                   "baseline checkpoint)")
    p.add_argument("--blend", choices=HOME_VALUES["ipclab.deepipcv2.blend:BLEND_KINDS"],
                   help="how Algorithm 1 tells its steering cases apart: literal (the paper's hard 0.1, "
                   "default), hysteresis or smooth; a DeepIPCv2 checkpoint in blend mode only")
    p.add_argument("--routes", nargs="+", metavar="ROUTE",
                   help=f"route indices 0..{_ROUTES - 1} or names route00.. (default all {_ROUTES})")
    p.add_argument("--conditions", nargs="+", choices=HOME_VALUES["ipclab.online.routes:ONLINE_CONDITIONS"],
                   help="default noon evening night")
    p.add_argument("--runs", type=int, default=_RUNS,
                   help=f"runs per route and condition, 1..{_RUNS} (default {_RUNS})")
    p.add_argument("--seed", type=int, default=0, help="draws routes, situations and traffic (default 0)")
    p.add_argument("--area", choices=HOME_VALUES["ipclab.online.routes:tuple(ONLINE_AREAS)"], default="test",
                   help="test: the final figures (default); online_val: the validation drives that every "
                   "selection (an epoch, a gain set) uses, on other streets than the test's")
    p.add_argument("--rule", type=int, choices=HOME_VALUES["ipclab.online.safety:RULE_VERSIONS"],
                   default=_RULE["version"],
                   help=f"the safety driver's rule: {_RULE['version']} (ipclab 0.2's, default) or 1 (the "
                   "first release's, for comparison with figures measured with it)")
    p.add_argument("--quick", action="store_true",
                   help="one drive per condition (routes 0, 1, 2), no figures: about a minute")
    p.add_argument("--out", type=Path, help=f"output folder (default {ONLINE_OUT}/<driver>)")
    p.add_argument("--azimuth-step", type=float, metavar="DEG",
                   help="LiDAR azimuth step [deg] (default: the checkpoint's training data's)")
    p.add_argument("--clearance", type=float, default=_RULE["clearance"],
                   help=f"safety driver's clearance [m] (default {_RULE['clearance']})")
    p.add_argument("--lateral-limit", type=float,
                   help=f"--rule 1 only: the pose point's largest offset from the lane centre [m] "
                   f"(default {_RULE['first lateral_limit']})")
    p.add_argument("--segmenter", metavar="CKPT",
                   help="a DeepIPCv2 checkpoint's per-point classes: oracle (the simulator's exact ones, "
                   "default) or a PolarNet checkpoint that labels every scan in closed loop, as in the paper")
    p.add_argument("--speed-input", type=float, metavar="RAD_S",
                   help="a camera-LiDAR baseline's network reads this wheel speed instead of the measured "
                        "one (its PIDs still read the measured one)")
    p.add_argument("--no-figures", action="store_true", help="no route figures and no animation")
    p.add_argument("--overwrite", action="store_true", help="replace an online test with other settings")
    p.add_argument("--device", help=f"a checkpoint driver's torch device: cpu, cuda, cuda:N or mps (default "
                   f"{DEFAULT_DEVICE})")
    p.add_argument("--threads", type=int, metavar="N",
                   help="a checkpoint driver's torch CPU threads (default 1: one core)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=run)


def parse_routes(values: list[str] | None) -> tuple[int, ...]:
    """Route indices from ``0``, ``5`` or ``route03`` style names."""
    if not values:
        return tuple(range(_ROUTES))
    out = []
    for v in values:
        text = v[5:] if v.startswith("route") else v
        if not text.isdigit() or not 0 <= int(text) < _ROUTES:
            raise UserError(f"unknown route {v!r}; expected 0..{_ROUTES - 1} or "
                            f"route00..route{_ROUTES - 1:02d}")
        out.append(int(text))
    return tuple(dict.fromkeys(out))


def refuse_inapplicable(args: argparse.Namespace) -> None:
    """A UserError naming the first option given that a driver without a checkpoint (the expert, the route
    follower) has no use for: they run no network and read no LiDAR scan (the simulator casts none for them,
    [ipclab.online.campaign][]), and the expert follows the simulator's path without PIDs."""
    network = "runs no network"
    unused = {
        "--mode": (args.mode, f"{network} to choose a controller of"),
        "--blend": (args.blend, f"{network}, so no Algorithm 1 blend"),
        "--segmenter": (args.segmenter, "sees no scan, so no per-point classes"),
        "--speed-input": (args.speed_input, f"{network} to feed a wheel speed to"),
        "--device": (args.device, f"{network} to place on a device"),
        "--threads": (args.threads, f"{network} to give torch threads"),
        "--azimuth-step": (args.azimuth_step, "reads no LiDAR scan"),
    }
    if args.driver == "expert":
        unused["--gains"] = (args.gains, "follows the simulator's path without PIDs")
    for option, (value, why) in unused.items():
        if value is not None:
            raise UserError(f"{option} applies to a --checkpoint driver, not to --driver {args.driver}: it "
                            f"{why}")


def run(args: argparse.Namespace) -> int:
    """Validate every argument, then run (or resume) the online test and print its Table 5 analogue.

    The options that need no file are checked first, before numpy, torch or the simulator load; then the
    checkpoint and the segmenter are read; then the output folder is locked (one writer) and looked at.
    """
    if args.checkpoint is None:
        refuse_inapplicable(args)
    if args.quick and (args.routes or args.conditions or args.runs != _RUNS):
        raise UserError("--quick drives its own three drives; leave out --routes, --conditions and --runs")
    routes = parse_routes(args.routes)
    if not 1 <= args.runs <= _RUNS:
        raise UserError(f"--runs must be from 1 to {_RUNS}, got {args.runs}")
    check_seed(args.seed)
    check_at_least(args.threads, 1, "--threads")
    if args.azimuth_step is not None and not 0 < args.azimuth_step <= 10:
        raise UserError(f"--azimuth-step must be in (0, 10] deg, got {args.azimuth_step}")
    if args.lateral_limit is not None and args.rule != 1:
        raise UserError(f"--lateral-limit belongs to the first release's rule (--rule 1); rule {args.rule} "
                        "keeps the footprint within its lane instead")
    if args.speed_input is not None and not (math.isfinite(args.speed_input) and args.speed_input >= 0):
        raise UserError(f"--speed-input must be a finite wheel speed >= 0 rad/s, got {args.speed_input}")
    if args.blend not in (None, "literal") and args.mode not in (None, "blend"):
        raise UserError(f"--blend {args.blend}: a rule of Algorithm 1's blend; --mode {args.mode} drives "
                        "one half alone")
    if args.gains is not None:
        check_gains_option(args.gains)

    from ipclab.online.campaign import plan_drives
    from ipclab.online.routes import ONLINE_CONDITIONS
    from ipclab.online.safety import SafetyRule
    from ipclab.online.spec import DriverSpec

    conditions = tuple(args.conditions or ONLINE_CONDITIONS)
    plan_drives(routes, conditions, args.runs)  # raises on a bad combination before any work
    limit = {} if args.lateral_limit is None else {"lateral_limit": args.lateral_limit}
    rule = SafetyRule(version=args.rule, clearance=args.clearance, **limit)
    if args.checkpoint is not None:
        spec = _checkpoint_driver(args)
    else:
        spec = DriverSpec(args.driver, gains=args.gains or "paper")
    out = args.out or ONLINE_OUT / spec.label.replace(" ", "_").replace("(", "").replace(")", "")
    with hold_output(out):  # one writer per folder: taken before the folder is looked at
        if out.exists() and not out.is_dir():
            raise UserError(f"--out {out} is a file, expected a folder")
        return _drive(args, spec, out, routes, conditions, rule)


def _checkpoint_driver(args: argparse.Namespace):
    """The DriverSpec of ``--checkpoint``, once its file, its kind and its segmenter fit the options."""
    from ipclab.baselines.controller import AUTHORS_GAINS
    from ipclab.baselines.train import is_baseline_checkpoint
    from ipclab.dataset.labels import ORACLE, resolve_labels
    from ipclab.online.spec import DriverSpec, load_driver
    from ipclab.runs import peek_checkpoint, resolve_device

    device = args.device or DEFAULT_DEVICE
    resolve_device(device)
    if not args.checkpoint.is_file():
        raise UserError(f"checkpoint not found: {args.checkpoint}")
    # the network a baseline checkpoint holds, read memory-mapped (None for a DeepIPCv2 checkpoint)
    baseline = peek_checkpoint(args.checkpoint).model if is_baseline_checkpoint(args.checkpoint) else None
    if baseline is not None and (args.mode is not None or args.segmenter is not None
                                 or args.blend is not None):
        given = " and ".join(o for o, v in (("--mode", args.mode), ("--segmenter", args.segmenter),
                                            ("--blend", args.blend)) if v)
        raise UserError(f"{given}: for a DeepIPCv2 checkpoint only; {args.checkpoint} is a {baseline} "
                        "baseline, driven by its authors' PIDs alone and reading no per-point classes")
    if args.speed_input is not None and baseline is None:
        raise UserError(f"--speed-input: for a camera-LiDAR baseline checkpoint; {args.checkpoint} is a "
                        "DeepIPCv2 one")
    segmenter = args.segmenter or ORACLE
    resolve_labels(segmenter)  # a missing or foreign segmenter: one line, before the network loads
    gains = args.gains or (AUTHORS_GAINS if baseline else "paper")
    spec = DriverSpec("checkpoint", str(args.checkpoint), mode=args.mode or "blend", gains=gains,
                      segmenter=segmenter, speed_input=args.speed_input, blend=args.blend or "literal")
    load_driver(spec, device)  # a foreign or broken file fails here, before anything is written
    return spec


def _drive(args: argparse.Namespace, spec, out: Path, routes: tuple[int, ...], conditions: tuple[str, ...],
           rule) -> int:
    """Run (or resume) the online test into ``out`` and print its Table 5 analogue; returns 0."""
    import torch

    from ipclab.online.campaign import run_online

    torch.set_num_threads(args.threads or 1)
    report = run_online(spec, out, seed=args.seed, routes=routes, conditions=conditions, runs=args.runs,
                        quick=args.quick, rule=rule, azimuth_step_deg=args.azimuth_step,
                        device=args.device or DEFAULT_DEVICE, overwrite=args.overwrite,
                        figures=not (args.no_figures or args.quick),
                        animation=not (args.no_figures or args.quick), progress=not args.quiet,
                        area=args.area)
    for note in report.notes:
        print(f"note: {note}")
    print((out / "table5.md").read_text(), end="")
    if report.frames_per_second == report.frames_per_second:  # not NaN: something was driven now
        print(f"drove at {report.frames_per_second:.1f} closed-loop frames per second")
    print(f"wrote {out} ({len(report.results)} drives)")
    return 0
