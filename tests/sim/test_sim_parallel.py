"""``ipclab simulate --workers``: several processes write the bytes one does (ipclab.sim.parallel)."""

from __future__ import annotations

import hashlib

import pytest

from ipclab import cli
from ipclab.sim import record
from ipclab.sim.parallel import check_workers, map_unordered


def _files(root):
    """Relative path -> SHA-256 of every file under ``root``."""
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


def test_two_workers_write_the_bytes_one_writes(tmp_path):
    serial = record.simulate("tiny", tmp_path / "one", seed=2, progress=False)
    parallel = record.simulate("tiny", tmp_path / "two", seed=2, progress=False, workers=2)
    one, two = _files(tmp_path / "one"), _files(tmp_path / "two")
    assert one == two
    assert sum(p.endswith(".pcd") for p in one) == 9 * 16  # tiny: 9 recordings of 16 frames
    assert [r.to_dict() for r in parallel.results] == [r.to_dict() for r in serial.results]
    again = record.simulate("tiny", tmp_path / "two", seed=2, progress=False, workers=2)  # all done: skipped
    assert again.skipped == len(serial.results) and _files(tmp_path / "two") == two


def _square_or_fail(x: int) -> int:
    if x == 3:
        raise RuntimeError("job 3 failed")
    return x * x


def test_map_unordered_gives_every_result_once_and_raises_a_job_s_error():
    got = dict(map_unordered(_square_or_fail, [(0,), (1,), (2,)], workers=2))
    assert got == {0: 0, 1: 1, 2: 4}
    assert dict(map_unordered(_square_or_fail, [(5,), (4,)], workers=1)) == {0: 25, 1: 16}
    with pytest.raises(RuntimeError, match="job 3 failed"):
        list(map_unordered(_square_or_fail, [(1,), (3,), (2,)], workers=2))


@pytest.mark.parametrize("bad", [0, -1, 1.5, True, "2"])
def test_bad_worker_counts_are_refused(bad, tmp_path, capsys):
    with pytest.raises(ValueError, match="workers must be an integer >= 1"):
        check_workers(bad)
    if isinstance(bad, int) and not isinstance(bad, bool):
        out = tmp_path / "never"
        assert cli.main(["simulate", "--preset", "tiny", "--out", str(out), "--workers", str(bad)]) == 2
        assert "workers must be an integer >= 1" in capsys.readouterr().err
        assert not out.exists()  # refused before any work
