"""The console command: version, help, one-line errors."""

import subprocess
import sys

import ipclab
from ipclab import cli


def test_version(capsys):
    try:
        cli.main(["--version"])
    except SystemExit as exc:
        assert exc.code == 0
    assert ipclab.__version__ in capsys.readouterr().out


def test_no_command_prints_help(capsys):
    assert cli.main([]) == 0
    assert "usage: ipclab" in capsys.readouterr().out


def test_console_entry_point_runs():
    out = subprocess.run([sys.executable, "-m", "ipclab.cli", "--help"], capture_output=True, text=True)
    assert out.returncode == 0 and "project" in out.stdout
