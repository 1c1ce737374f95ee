"""Atomic writes never leave a half-written file behind."""

import pytest

from ipclab._atomic import WriteError, atomic_path, atomic_write, atomic_write_files


def test_failed_write_keeps_the_old_file(tmp_path):
    path = tmp_path / "out.txt"
    path.write_text("old")
    with pytest.raises(RuntimeError), atomic_write(path, "w") as f:
        f.write("new but broken")
        raise RuntimeError("interrupted")
    assert path.read_text() == "old"
    assert list(tmp_path.iterdir()) == [path]


def test_atomic_path_keeps_suffix_and_replaces(tmp_path):
    path = tmp_path / "sub" / "x.npy"
    with atomic_path(path) as tmp:
        assert tmp.suffix == ".npy" and tmp.parent == path.parent
        tmp.write_bytes(b"abc")
    assert path.read_bytes() == b"abc"
    assert [p.name for p in path.parent.iterdir()] == ["x.npy"]


def test_bad_mode():
    with pytest.raises(ValueError, match="mode must be"), atomic_write("x", "a"):
        pass


def test_finished_files_get_normal_permissions(tmp_path):
    import os

    path = tmp_path / "perm.txt"
    with atomic_write(path, "w") as f:
        f.write("x")
    mask = os.umask(0)
    os.umask(mask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask


def test_files_that_belong_together_are_written_as_one_commit(tmp_path):
    a, b = tmp_path / "t.md", tmp_path / "sub" / "t.csv"
    atomic_write_files({a: "# new\n", b: b"x,y\n1,2\n"})
    assert a.read_text() == "# new\n" and b.read_bytes() == b"x,y\n1,2\n"
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["sub", "t.csv", "t.md"]


@pytest.mark.parametrize("failure", ["disk full on the second", "a folder in the way of the second"])
def test_a_failed_commit_leaves_every_file_as_it_was(tmp_path, monkeypatch, failure):
    import errno
    import os

    from ipclab import _atomic

    a, b = tmp_path / "t.md", tmp_path / "t.csv"
    a.write_text("old md")
    if failure.startswith("disk full"):
        b.write_text("old csv")
        real, calls = os.fsync, []

        def full(fd):
            calls.append(fd)
            if len(calls) == 2:
                raise OSError(errno.ENOSPC, "No space left on device")
            return real(fd)

        monkeypatch.setattr(_atomic.os, "fsync", full)
        match = f"cannot write {b}: No space left on device"
    else:
        b.mkdir()
        match = f"cannot write {b}: Is a directory"
    with pytest.raises(WriteError, match=match):
        atomic_write_files({a: "new md", b: "new csv"})
    assert a.read_text() == "old md"
    assert b.is_dir() or b.read_text() == "old csv"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv", "t.md"]  # no temporary left
