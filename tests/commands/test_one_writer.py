"""One writer per output folder, command by command (issue 29): while another process holds a folder's lock,
every command that would write it refuses in one line naming the folder and the holder's pid (exit code 2),
and writes nothing; a lock left by a killed run is taken over.

The holder is a small process that takes the same lock (as in ``tests/test_lock.py``); the second writer is
the real ``ipclab`` command in its own process. Each command's output is set up so that without the lock it
fails at once for another reason (a file where a folder goes, an empty data set, a checkpoint that is no
checkpoint), so a missing lock shows as a wrong message, not as a long run.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _setup(tmp: Path) -> dict[str, Path]:
    paths = {"data": tmp / "data", "checkpoints": tmp / "checkpoints", "file": tmp / "taken",
             "garbage": tmp / "run" / "best.pt"}
    paths["data"].mkdir()
    paths["checkpoints"].mkdir()
    paths["file"].write_text("a file where a folder goes")
    paths["garbage"].parent.mkdir()
    paths["garbage"].write_bytes(b"not a checkpoint")
    return paths


# command line, and the output whose lock the holder takes ({file} a file, {data} an empty folder, ...)
CASES = {
    "online": (["online", "--driver", "expert", "--quick", "--out", "{file}"], "{file}"),
    "simulate": (["simulate", "--preset", "tiny", "--out", "{file}"], "{file}"),
    "train": (["train", "--data", "{data}", "--out", "{tmp}/run_a"], "{tmp}/run_a"),
    "train --model transfuser": (["train", "--model", "transfuser", "--data", "{data}", "--out",
                                  "{tmp}/run_b"], "{tmp}/run_b"),
    "train-segmenter": (["train-segmenter", "--data", "{data}", "--out", "{tmp}/seg"], "{tmp}/seg"),
    "segment": (["segment", "{data}", "--checkpoint", "{garbage}"], "{data}"),
    "export": (["export", "--checkpoint", "{garbage}", "--onnx", "{tmp}/net.onnx"], "{tmp}/net.onnx"),
    "evaluate": (["evaluate", "--checkpoint", "{garbage}", "--data", "{data}"], "{tmp}/run/best_eval"),
    "reproduce": (["reproduce", "--checkpoints", "{checkpoints}", "--data", "{data}", "--out", "{tmp}/rep"],
                  "{tmp}/rep"),
    "reproduce --from-scratch": (["reproduce", "--from-scratch", "--data", "{file}", "--checkpoints",
                                  "{checkpoints}", "--out", "{tmp}/scratch"], "{file}"),
}


def ipclab(argv: list[str], timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "ipclab.cli", *argv], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout,
                          env=dict(os.environ, PYTHONPATH=str(ROOT), OMP_NUM_THREADS="1"))


@pytest.mark.parametrize("case", list(CASES))
def test_a_second_writer_is_refused_in_one_line_naming_the_holder(case, tmp_path, start_holder):
    paths = {name: str(path) for name, path in _setup(tmp_path).items()} | {"tmp": str(tmp_path)}
    argv, held = CASES[case]
    argv, held = [a.format(**paths) for a in argv], held.format(**paths)
    before = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))
    holder = start_holder(Path(held))
    try:
        done = ipclab(argv)
    finally:
        holder.kill()
        holder.wait()
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1, done.stderr[-2000:]
    assert lines[0] == (f"ipclab {argv[0]}: error: {held} is being written by another ipclab process (pid "
                        f"{holder.pid}); wait for it to end or choose another output")
    hidden_lock = Path(held).parent / f".{Path(held).name}.ipclab-lock"  # the holder's, left by its kill
    after = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p != hidden_lock)
    assert after == before  # nothing written


def test_a_killed_writers_lock_is_taken_over_and_the_rerun_finishes(tmp_path, start_holder):
    out = tmp_path / "tiny"
    holder = start_holder(out)  # as a killed ipclab simulate would leave it: a lock file with a dead pid
    holder.send_signal(signal.SIGKILL)
    holder.wait()
    assert (tmp_path / ".tiny.ipclab-lock").read_text() == f"{holder.pid}\n"
    done = ipclab(["simulate", "--preset", "tiny", "--out", str(out), "--quiet"])
    assert done.returncode == 0, done.stderr[-2000:]
    assert (out / "test_routes").is_dir() and not (tmp_path / ".tiny.ipclab-lock").exists()
