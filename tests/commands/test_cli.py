"""The console command: version, help, one-line errors."""

import subprocess
import sys

import pytest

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


# --------------------------------------------------------------------- one-line argument errors (issue 29)
def _refusal(capsys, argv: list[str]) -> str:
    """The one stderr line with which ``ipclab argv`` is refused (exit code 2)."""
    try:
        code = cli.main(argv)
    except SystemExit as exc:
        code = exc.code
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1, lines
    return lines[0]


@pytest.mark.parametrize("command", [c.__name__.rsplit(".", 1)[1].replace("_", "-") for c in cli.COMMANDS])
def test_every_commands_argparse_errors_are_one_line(capsys, command):
    line = _refusal(capsys, [command, "--no-such-option"])
    assert line.startswith(f"ipclab {command}: error: ") and "usage:" not in line


@pytest.mark.parametrize("argv, expected", [
    (["nonsense"], "ipclab: error: argument COMMAND: invalid choice: 'nonsense'"),
    (["online", "--driver", "nonsense"],
     "ipclab online: error: argument --driver: invalid choice: 'nonsense'"),
    (["online", "--driver", "expert", "--mode", "fast"], "ipclab online: error: argument --mode: invalid "
     "choice: 'fast'"),
    (["online", "--driver", "expert", "--blend", "soft"], "argument --blend: invalid choice: 'soft'"),
    (["online", "--driver", "expert", "--conditions", "dusk"],
     "argument --conditions: invalid choice: 'dusk'"),
    (["online", "--driver", "expert", "--area", "val"], "argument --area: invalid choice: 'val'"),
    (["online", "--driver", "expert", "--rule", "3"], "argument --rule: invalid choice: 3"),
    (["online", "--driver", "expert", "--runs", "many"], "argument --runs: invalid int value: 'many'"),
    (["online"], "ipclab online: error: one of the arguments --checkpoint --driver is required"),
    (["simulate", "--preset", "huge", "--out", "x"], "ipclab simulate: error: argument --preset: invalid "
     "choice: 'huge'"),
    (["simulate", "--preset", "tiny"], "ipclab simulate: error: the following arguments are required: --out"),
    (["simulate", "--out", "x", "--workers", "two"], "argument --workers: invalid int value: 'two'"),
    (["train", "--data", "d", "--out", "o", "--inputs", "rgb"], "argument --inputs: invalid choice: 'rgb'"),
    (["reproduce", "--online-modes", "fast"], "argument --online-modes: invalid choice: 'fast'"),
])
def test_bad_choices_and_missing_options_are_one_line(capsys, argv, expected):
    assert expected in _refusal(capsys, argv)


@pytest.mark.parametrize("driver", ["expert", "route-follower"])
@pytest.mark.parametrize("option", [["--mode", "mlp"], ["--mode", "blend"], ["--blend", "smooth"],
                                    ["--device", "cuda"], ["--device", "cpu"], ["--threads", "2"],
                                    ["--speed-input", "1.0"], ["--segmenter", "oracle"],
                                    ["--azimuth-step", "0.2"]])
def test_options_a_driver_without_a_network_has_no_use_for_are_refused(capsys, tmp_path, driver, option):
    out = tmp_path / "never"
    line = _refusal(capsys, ["online", "--driver", driver, *option, "--out", str(out)])
    assert line.startswith(f"ipclab online: error: {option[0]} applies to a --checkpoint driver, not to "
                           f"--driver {driver}: it ") and not out.exists()


def test_the_expert_takes_no_gains_but_the_route_follower_does(capsys, tmp_path):
    out = str(tmp_path / "x")
    line = _refusal(capsys, ["online", "--driver", "expert", "--gains", "paper", "--out", out])
    assert ("--gains applies to a --checkpoint driver, not to --driver expert: it follows the simulator's "
            "path without PIDs") in line
    line = _refusal(capsys, ["online", "--driver", "route-follower", "--gains", "nonsense"])
    assert "--gains" in line and "applies to a --checkpoint driver" not in line  # a bad name, not an option
