"""Atomic writes never leave a half-written file behind."""

import pytest

from ipclab._atomic import atomic_path, atomic_write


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
