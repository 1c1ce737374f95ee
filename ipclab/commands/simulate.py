"""``ipclab simulate``: record a driving data set on the simulated campus in the published layout.

```text
ipclab simulate --out data/campus                      # the default `campus` preset, seed 0
ipclab simulate --preset tiny --out /tmp/tiny --seed 3
ipclab simulate --preset paper --out data/paper --labels --azimuth-step 0.166
ipclab simulate --out data/campus --workers 2           # two processes, the same bytes
ipclab simulate --out data/campus_rgb --camera          # also the front camera's stereolabs/rgb/*.png
```

Drives the presets' routes with the expert ([ipclab.sim.record][]), writes the published layout's folders
([Conventions: layout][conventions-layout]), and resumes an interrupted run when started again with the same
options. An output made with other options is only replaced with ``--overwrite``. Ends with the share of
straight / left / right commands in each split (`ipclab.sim.record.command_distribution`).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ipclab.commands.options import HOME_VALUES

# the presets' names and descriptions, and the default, copied from ipclab.sim.presets
# (ipclab.commands.options.HOME_VALUES: the parser is built without loading the simulator)
_PRESET_DESCRIPTIONS = HOME_VALUES["ipclab.sim.presets:{name: preset.description for name, preset in "
                                  "SIM_PRESETS.items()}"]
_DEFAULT_PRESET = HOME_VALUES["ipclab.sim.presets:DEFAULT_PRESET"]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``simulate`` subcommand to the ``ipclab`` parser."""
    parser = subparsers.add_parser(
        "simulate",
        help="record a driving data set on the simulated campus",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
        epilog="presets: " + "; ".join(f"{name}: {text}" for name, text in _PRESET_DESCRIPTIONS.items()),
    )
    parser.add_argument("--preset", choices=tuple(_PRESET_DESCRIPTIONS), default=_DEFAULT_PRESET,
                        help=f"what to record (default {_DEFAULT_PRESET})")
    parser.add_argument("--out", type=Path, required=True, help="output folder (the data set root)")
    parser.add_argument("--seed", type=int, default=0, help="seed of worlds, routes and noise (default 0)")
    parser.add_argument("--overwrite", action="store_true",
                        help="replace an existing output (its train/val/test_routes folders)")
    parser.add_argument("--labels", action="store_true", help="also write SemanticKITTI .label files")
    parser.add_argument("--azimuth-step", type=float, metavar="DEG",
                        help="LiDAR azimuth step in degrees instead of the preset's (real HDL-32E: 0.166)")
    parser.add_argument("--camera", action="store_true",
                        help="also record the front camera as stereolabs/rgb/<frame>.png (camera baselines)")
    parser.add_argument("--workers", type=int, default=1, metavar="N",
                        help="record in N processes side by side (default 1; the output is the same bytes)")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Record the data set; returns 0, or 1 if the expert collided or left the road somewhere."""
    from ipclab._lock import hold_output
    from ipclab.commands.options import check_seed

    check_seed(args.seed)
    from ipclab.sim.parallel import check_workers  # light: no simulator behind it

    check_workers(args.workers)
    from ipclab.sim.record import command_distribution, command_summary, simulate

    with hold_output(args.out):  # one writer per data set: before the folder is looked at
        report = simulate(args.preset, args.out, seed=args.seed, overwrite=args.overwrite,
                          labels=True if args.labels else None, azimuth_step_deg=args.azimuth_step,
                          progress=not args.quiet, workers=args.workers, camera=True if args.camera else None)
    for line in report.problems:
        print(f"ipclab simulate: warning: {line}", file=sys.stderr)
    print(report.summary())
    print("commands (samples with waypoint ground truth):")
    print("\n".join("  " + line for line in command_summary(command_distribution(report.root)).splitlines()))
    return 1 if report.problems else 0
