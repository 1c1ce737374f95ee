"""The ``ipclab`` console command.

Each subcommand lives in its own module under ``ipclab.commands`` and exposes
``register(subparsers)``, which adds its parser and sets ``func`` to a callable taking the parsed
arguments and returning an exit code. Errors a user can cause (bad files, bad options, bad values, a full
disk) become one line on stderr and exit code 2, never a traceback; warnings become one line too
(``ipclab <command>: warning: ...``, no source line). Every subcommand checks all its options before it
starts any work, with the same rules: [`check_seed`][ipclab.cli.check_seed] and
[`check_at_least`][ipclab.cli.check_at_least].
"""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from collections.abc import Sequence

import ipclab

# Order here is the order in ``ipclab --help``.
COMMANDS = ("project", "simulate", "check-dataset", "train", "evaluate", "export", "online", "reproduce",
            "train-segmenter", "segment")


SEED_LIMIT = 2**63  # seeds of every subcommand are integers 0 .. 2**63 - 1 (numpy and torch take them)


class UserError(Exception):
    """An error caused by the user's input that the CLI reports in one line (exit code 2)."""


def check_seed(value: int, option: str = "--seed") -> int:
    """``value`` if it is a seed every ipclab stage accepts (0 .. 2**63 - 1), else a UserError."""
    if not 0 <= value < SEED_LIMIT:
        raise UserError(f"{option} must be from 0 to 2**63 - 1, got {value}")
    return value


def check_at_least(value: int | None, low: int, option: str) -> int | None:
    """``value`` (None passes: the default applies) if it is at least ``low``, else a UserError."""
    if value is not None and value < low:
        raise UserError(f"{option} must be >= {low}, got {value}")
    return value


def check_gains(value: str, option: str = "--gains") -> str:
    """``value`` if it names PID gains the policy knows (a ``GAIN_PRESETS`` name or a Ziegler-Nichols rule
    of ``ipclab.tuning.ZN_RULES``), else a UserError."""
    from ipclab.pid import GAIN_PRESETS
    from ipclab.tuning import ZN_RULES

    if value not in GAIN_PRESETS and value not in ZN_RULES:
        raise UserError(f"{option} must be one of {', '.join([*GAIN_PRESETS, *ZN_RULES])}, got {value!r}")
    return value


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
    if hasattr(args, "quiet") and not sys.stderr.isatty():
        # A bar redraws its line with carriage returns: on a terminal that animates, in a captured log it
        # leaves hundreds of half lines. Off a terminal the commands print their plain summary lines only.
        args.quiet = True

    def one_line(message, category, filename, lineno, file=None, line=None) -> None:
        print(f"ipclab {args.command}: warning: {message}".splitlines()[0], file=sys.stderr)

    try:
        with warnings.catch_warnings():
            warnings.showwarning = one_line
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
