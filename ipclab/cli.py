"""The ``ipclab`` console command.

Each subcommand lives in its own module under ``ipclab.commands`` and exposes
``register(subparsers)``, which adds its parser and sets ``func`` to a callable taking the parsed
arguments and returning an exit code. Errors a user can cause (bad files, bad options, bad values, a full
disk) become one line on stderr and exit code 2, never a traceback; argparse's own refusals (a bad choice,
a missing option) too, as ``ipclab <command>: error: ...`` without the usage block; warnings become one line
too (``ipclab <command>: warning: ...``, no source line). Every subcommand checks all its options before it
starts any work, with the same rules ([ipclab.commands.options][]). Building the parser loads no numpy,
torch or simulator (``ipclab --help`` answers at once); each command imports what it needs when it runs.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Sequence
from typing import NoReturn

import ipclab
from ipclab.commands import (
    check_dataset,
    evaluate,
    export,
    online,
    project,
    reproduce,
    segment,
    simulate,
    train,
    train_segmenter,
)
from ipclab.commands.options import UserError

# The subcommands, in the order of ``ipclab --help``: each module's ``register`` adds its parser.
COMMANDS = (project, simulate, check_dataset, train, evaluate, export, online, reproduce, train_segmenter,
            segment)


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose refusals are one line, ``ipclab <command>: error: <what>`` (exit code 2),
    like every other error of the command line; ``--help`` still shows the usage."""

    def error(self, message: str) -> NoReturn:
        """Print ``message``'s first line after the command's name and exit with code 2."""
        self.exit(2, f"{self.prog}: error: {message.splitlines()[0] if message else 'bad arguments'}\n")


def build_parser() -> argparse.ArgumentParser:
    """The ``ipclab`` parser with every subcommand's (each a [OneLineParser][ipclab.cli.OneLineParser])."""
    parser = OneLineParser(
        prog="ipclab",
        description="Learn and reproduce DeepIPCv2 (Natan and Miura, IEEE Access 2025) stage by stage.",
    )
    parser.add_argument("--version", action="version", version=f"ipclab {ipclab.__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for command in COMMANDS:
        command.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code (0 success, 2 bad input)."""
    parser = build_parser()
    args, unknown = parser.parse_known_args(argv)
    if unknown:  # as parse_args would refuse them, but naming the command they were given to
        prog = f"ipclab {args.command}" if args.command else "ipclab"
        parser.exit(2, f"{prog}: error: unrecognized arguments: {' '.join(unknown)}\n")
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
