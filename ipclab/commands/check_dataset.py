"""``ipclab check-dataset``: validate a data set in the published DeepIPCv2 layout, ours or the paper's.

```text
ipclab check-dataset data/campus
ipclab check-dataset /data/deepipcv2 --names-only     # skip reading the scans (fast)
```

Prints one line per problem (missing or extra frames, unreadable scans or labels, missing meta keys, lidseg
lengths that differ from their scans, missing route files; see [ipclab.dataset.check][]) and exits with code 2
when there is any; otherwise prints one summary line and exits with 0.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``check-dataset`` subcommand to the ``ipclab`` parser."""
    parser = subparsers.add_parser(
        "check-dataset",
        help="validate a data set in the published layout",
        description=__doc__.splitlines()[0].split(": ", 1)[1],
    )
    parser.add_argument("root", type=Path, metavar="DIR", help="data set root (holding *_routes/)")
    parser.add_argument("--names-only", action="store_true",
                        help="check names, meta files and route files, but do not read scans and labels")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Check the data set; returns 0 when clean, 2 when a problem was found."""
    from ipclab.dataset.check import check_dataset

    report = check_dataset(args.root, read_scans=not args.names_only, progress=not args.quiet)
    for line in report.problems:
        print(line)
    print(report.summary())
    return 0 if report.ok else 2
