"""The ``ipclab`` console command.

Each subcommand lives in its own module under :mod:`ipclab.commands` and exposes
``register(subparsers)``, which adds its parser and sets ``func`` to a callable taking the parsed
arguments and returning an exit code. Errors a user can cause (bad files, bad options, bad values)
become one line on stderr and exit code 2, never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

import ipclab

# Order here is the order in ``ipclab --help``.
COMMANDS = ("project", "simulate", "check-dataset", "train", "evaluate", "online", "reproduce")


class UserError(Exception):
    """An error caused by the user's input that the CLI reports in one line (exit code 2)."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="ipclab",
        description="Learn and reproduce DeepIPCv2 (Natan and Miura, IEEE Access 2025) stage by stage.",
    )
    parser.add_argument("--version", action="version", version=f"ipclab {ipclab.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        module = f"ipclab.commands.{name.replace('-', '_')}"
        try:
            importlib.import_module(module).register(sub)
        except ModuleNotFoundError as exc:  # a stage not built yet
            if exc.name != module:
                raise
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code (0 success, 2 bad input)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("ipclab: interrupted; finished files are kept, rerun to resume", file=sys.stderr)
        return 130
    except (UserError, ValueError, KeyError, OSError, EOFError) as exc:
        message = str(exc) if not isinstance(exc, KeyError) else f"missing key {exc}"
        print(f"ipclab {args.command}: error: {message}".splitlines()[0], file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
