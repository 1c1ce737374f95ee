"""What every ``ipclab`` subcommand's options share: errors a user caused, reported in one line, and the
checks every subcommand applies with the same rules before any work starts.

[`check_seed`][ipclab.commands.options.check_seed], [`check_at_least`][ipclab.commands.options.check_at_least]
and [`check_gains_option`][ipclab.commands.options.check_gains_option] raise a
[`UserError`][ipclab.commands.options.UserError], which [ipclab.cli.main][] prints as one line with exit
code 2.
"""

from __future__ import annotations

from ipclab._config import is_seed


class UserError(Exception):
    """An error caused by the user's input that the CLI reports in one line (exit code 2)."""


def check_seed(value: int, option: str = "--seed") -> int:
    """``value`` if it is a seed every ipclab stage accepts (0 .. 2**63 - 1), else a UserError."""
    if not is_seed(value):
        raise UserError(f"{option} must be from 0 to 2**63 - 1, got {value}")
    return value


def check_at_least(value: int | None, low: int, option: str) -> int | None:
    """``value`` (None passes: the default applies) if it is at least ``low``, else a UserError."""
    if value is not None and value < low:
        raise UserError(f"{option} must be >= {low}, got {value}")
    return value


def check_gains_option(value: str, option: str = "--gains") -> str:
    """``value`` if it names PID gains ([ipclab.control.gains.check_gains][]), else a UserError naming
    ``option``."""
    from ipclab.control.gains import check_gains as check

    try:
        return check(value, name=option)
    except ValueError as exc:
        raise UserError(str(exc)) from None
