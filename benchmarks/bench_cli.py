"""How fast the ``ipclab`` command answers before any work: ``--help``, every command's ``--help`` and
argument errors, beside ``python -c pass`` and ``python -c "import torch"`` for reference.

Run from the repository root::

    python benchmarks/bench_cli.py [--repeats 5] [--root PATH]

``--root`` points the timed processes at another checkout of ipclab (``git worktree add /tmp/old HEAD~3``,
then ``--root /tmp/old``) to compare a change with what came before; the command names are read from the
checkout the benchmark runs from. Each call is a fresh ``python -m ipclab.cli ...`` process (what the console
script runs), started with ``PYTHONPATH=ROOT`` in ``ROOT``; its wall time covers the interpreter's start, the
imports and the answer. Every repeat runs every case once, in turn, so a load spike on this shared machine
hits all cases alike; the median and the smallest of the repeats are printed, with the load average before
and after. Target (issue 29): every ``--help`` and every argument error under 0.5 s on the 2-core machine.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TARGET = 0.5  # [s] the most a --help or an argument error may take (issue 29)

# Argument errors, one per kind: a bad choice and a missing option (argparse's), a value that run() refuses
# before any work (a negative seed), an option that does not apply to the chosen driver.
BAD_ARGUMENTS = (
    ("online", "--driver", "nonsense"),
    ("simulate", "--preset", "nonsense", "--out", "x"),
    ("train", "--data", "."),
    ("train", "--data", ".", "--out", "x", "--seed", "-1"),
    ("online", "--driver", "expert", "--mode", "mlp"),
)


def command_names() -> list[str]:
    """The subcommands, in the order of ``ipclab --help`` (read from this checkout's ``ipclab.cli``)."""
    sys.path.insert(0, str(REPO))
    from ipclab.cli import COMMANDS

    return [c.__name__.rsplit(".", 1)[1].replace("_", "-") for c in COMMANDS]


def wall_time(argv: list[str], root: Path) -> float:
    """Seconds from starting ``argv`` (in ``root``, ``PYTHONPATH=root``) to its exit."""
    env = dict(os.environ, PYTHONPATH=str(root))
    start = time.perf_counter()
    subprocess.run(argv, cwd=root, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="runs of every case (default 5)")
    parser.add_argument("--root", type=Path, default=REPO,
                        help="the ipclab checkout to time (default this one)")
    args = parser.parse_args()
    py = sys.executable
    cli = [py, "-m", "ipclab.cli"]
    cases: dict[str, list[str]] = {
        "python -c pass": [py, "-c", "pass"],
        'python -c "import torch"': [py, "-c", "import torch"],
        "ipclab --help": [*cli, "--help"],
    }
    for name in command_names():
        cases[f"ipclab {name} --help"] = [*cli, name, "--help"]
    for bad in BAD_ARGUMENTS:
        cases["ipclab " + " ".join(bad)] = [*cli, *bad]
    load_before = os.getloadavg()
    times: dict[str, list[float]] = {case: [] for case in cases}
    for _ in range(args.repeats):
        for case, argv in cases.items():
            times[case].append(wall_time(argv, args.root.resolve()))
    load_after = os.getloadavg()
    print(f"{args.root.resolve()}: {args.repeats} repeats, {os.cpu_count()} cores, load average "
          f"{load_before[0]:.2f} before, {load_after[0]:.2f} after")
    width = max(map(len, cases))
    print(f"{'case':<{width}}  median [s]  min [s]")
    for case, values in times.items():
        reference = case.startswith("python ")
        flag = "" if reference or statistics.median(values) < TARGET else f"  over {TARGET} s"
        print(f"{case:<{width}}  {statistics.median(values):10.3f}  {min(values):7.3f}{flag}")


if __name__ == "__main__":
    main()
