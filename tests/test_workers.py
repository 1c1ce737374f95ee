"""Worker processes die with their parent (issue 29): a parent killed by SIGKILL leaves no worker behind.

Each test starts a real parent process with two pool workers busy in a 60-s sleep, kills the parent with
SIGKILL (which no Python code can catch or clean up after), and then watches every process the parent had
started (the workers and multiprocessing's resource tracker) through /proc: all must be gone within a few
seconds. Before ``ipclab._workers``, all of them were still alive a minute later.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GONE_WITHIN = 5.0  # [s] for every worker to end once its parent is killed (the watchdog polls every 0.5 s)
START_WITHIN = 60.0  # [s] for the parent to start its two workers on a busy 2-core machine

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc (Linux)")

# the parent: two jobs that sleep 60 s in two workers, through each of ipclab's pools
PARENTS = {
    "worker_pool": "import time; from ipclab._workers import worker_pool\n"
                   "with worker_pool(2) as pool:\n"
                   "    futures = [pool.submit(time.sleep, 60) for _ in range(2)]\n"
                   "    [f.result() for f in futures]\n",
    "simulate --workers (map_unordered)": "import time; from ipclab.sim.parallel import map_unordered\n"
                                          "list(map_unordered(time.sleep, [(60,), (60,)], 2))\n",
}


def _stat(pid: int) -> tuple[str, int] | None:
    """(state, parent pid) of a live process from /proc, None when it is gone (a zombie counts as gone)."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return None
    state, ppid = text.rsplit(")", 1)[1].split()[:2]
    return None if state in ("Z", "X") else (state, int(ppid))


def _children(pid: int) -> set[int]:
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and (stat := _stat(int(entry.name))) and stat[1] == pid:
            found.add(int(entry.name))
    return found


def _spawned_workers(pids: set[int]) -> set[int]:
    def cmdline(pid: int) -> str:
        try:
            return Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
        except OSError:
            return ""

    return {p for p in pids if "spawn_main" in cmdline(p)}


@pytest.mark.parametrize("pool", list(PARENTS))
def test_workers_end_when_the_parent_is_killed(pool):
    parent = subprocess.Popen([sys.executable, "-c", PARENTS[pool]], cwd=ROOT,
                              env=dict(os.environ, PYTHONPATH=str(ROOT)))
    try:
        deadline = time.monotonic() + START_WITHIN
        while len(_spawned_workers(_children(parent.pid))) < 2:
            assert parent.poll() is None, f"the parent ended on its own with code {parent.returncode}"
            assert time.monotonic() < deadline, "the parent did not start two workers"
            time.sleep(0.1)
        time.sleep(1.0)  # the workers run their initializer and start sleeping
        started = _children(parent.pid)
    finally:
        parent.send_signal(signal.SIGKILL)
        parent.wait()
    deadline = time.monotonic() + GONE_WITHIN
    while (alive := {p for p in started if _stat(p) is not None}) and time.monotonic() < deadline:
        time.sleep(0.1)
    for pid in alive:  # do not leave them to the next test
        os.kill(pid, signal.SIGKILL)
    assert not alive, f"{len(alive)} of the {len(started)} processes the killed parent started are alive"


def test_a_worker_whose_parent_is_already_gone_ends_at_once():
    # die_with_parent told a pid that is not its parent's: the parent "died" before the signal was armed
    code = ("import os; from ipclab._workers import die_with_parent; die_with_parent(os.getppid() + 1); "
            "print('still here')")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert done.returncode == -signal.SIGKILL and "still here" not in done.stdout


def test_the_death_signal_is_armed_on_linux():
    code = "import os; from ipclab._workers import die_with_parent; print(die_with_parent(os.getppid()))"
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, PYTHONPATH=str(ROOT)), check=True)
    assert done.stdout.strip() == str(sys.platform.startswith("linux"))
