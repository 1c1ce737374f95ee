"""The command line answers at once (issue 29): ``ipclab --help``, every ``ipclab <command> --help`` and an
argument error load neither torch nor the simulator (nor numpy or matplotlib), so they take the interpreter's
start and little more, where they took 4-7 s of imports on the 2-core machine. Measured by
``benchmarks/bench_cli.py``; tested here by what the process imported, not by a clock.

The parsers show values whose homes are heavy to import (choices, defaults) from the copies in
``ipclab.commands.options.HOME_VALUES``; the last test checks every copy against its home.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from importlib import import_module
from pathlib import Path

import pytest

from ipclab.cli import COMMANDS
from ipclab.commands.options import HOME_VALUES

ROOT = Path(__file__).resolve().parents[2]
HEAVY = ("torch", "ipclab.sim", "numpy", "matplotlib")  # what a parser must not load
NAMES = [c.__name__.rsplit(".", 1)[1].replace("_", "-") for c in COMMANDS]
# run the command line in a fresh interpreter and report which of HEAVY it imported
PROBE = ("import json, sys\nfrom ipclab.cli import main\ntry:\n    main(sys.argv[1:])\nexcept SystemExit:\n"
         f"    pass\nprint(json.dumps([m for m in {HEAVY!r} if m in sys.modules]), file=sys.__stderr__)\n")


def loaded(*argv: str) -> list[str]:
    done = subprocess.run([sys.executable, "-c", PROBE, *argv], cwd=ROOT, capture_output=True, text=True,
                          timeout=120, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    return json.loads(done.stderr.strip().splitlines()[-1])


def test_ipclab_help_loads_nothing_heavy():
    assert loaded("--help") == []


@pytest.mark.parametrize("command", NAMES)
def test_command_help_loads_neither_torch_nor_the_simulator(command):
    assert loaded(command, "--help") == []


@pytest.mark.parametrize("argv", [
    ("online", "--driver", "nonsense"),  # argparse's: a bad choice
    ("train", "--data", "."),  # argparse's: a missing option
    ("online", "--driver", "expert", "--device", "cuda"),  # run's: an option that does not apply
    ("reproduce", "--online", "--online-quick"),  # run's: options that exclude each other
    ("train", "--data", ".", "--out", "never", "--batch-size", "0"),  # run's: a number TrainConfig refuses
    ("train-segmenter", "--data", ".", "--out", "never", "--every", "0"),
    ("simulate", "--out", "never", "--seed", "-1"),
])
def test_argument_errors_load_neither_torch_nor_the_simulator(argv):
    assert loaded(*argv) == []


@pytest.mark.parametrize("key", list(HOME_VALUES))
def test_every_copied_value_equals_its_home(key):
    module, expression = key.split(":", 1)
    assert eval(expression, vars(import_module(module))) == HOME_VALUES[key], key  # noqa: S307
