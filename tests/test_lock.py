"""One writer per output (``ipclab._lock``): the lock file beside the output, the busy error, the takeover
of a lock whose holder was killed (issue 29)."""

from __future__ import annotations

import os
import signal

import pytest

from ipclab._lock import OutputBusy, hold_output, lock_path


def test_the_lock_file_lies_beside_the_output_and_goes_on_release(tmp_path):
    out = tmp_path / "run"
    with hold_output(out) as lock:
        assert lock.path == tmp_path / ".run.ipclab-lock" and lock.stale_pid is None
        assert lock.path.read_text() == f"{os.getpid()}\n"
        assert not out.exists()  # the output itself is the command's to make
    assert not lock.path.exists()


def test_two_spellings_of_one_folder_share_one_lock(tmp_path):
    (tmp_path / "real").mkdir()
    (tmp_path / "alias").symlink_to(tmp_path / "real")
    assert lock_path(tmp_path / "alias") == lock_path(tmp_path / "x" / ".." / "real")
    with hold_output(tmp_path / "real"), pytest.raises(OutputBusy) as busy:
        with hold_output(tmp_path / "alias"):
            pass
    assert busy.value.pid == os.getpid()


def test_a_second_process_is_refused_with_the_holders_pid(tmp_path, start_holder):
    out = tmp_path / "out"
    holder = start_holder(out)
    try:
        with pytest.raises(OutputBusy) as busy:
            with hold_output(out):
                pass
    finally:
        holder.kill()
        holder.wait()
    assert busy.value.pid == holder.pid
    assert str(busy.value) == (f"{out} is being written by another ipclab process (pid {holder.pid}); wait "
                               "for it to end or choose another output")


def test_a_killed_holders_lock_is_taken_over(tmp_path, start_holder):
    out = tmp_path / "out"
    holder = start_holder(out)
    holder.send_signal(signal.SIGKILL)
    holder.wait()
    assert lock_path(out).read_text() == f"{holder.pid}\n"  # left behind: nobody released it
    with hold_output(out) as lock:  # the kernel released the flock with its holder
        assert lock.stale_pid == holder.pid and lock.path.read_text() == f"{os.getpid()}\n"
    assert not lock_path(out).exists()


def test_a_file_on_the_way_to_the_output_is_named(tmp_path):
    (tmp_path / "file").write_text("x")
    with pytest.raises(NotADirectoryError, match="file is a file, not a folder"):
        with hold_output(tmp_path / "file" / "deeper" / "out"):
            pass
