"""``EvaluationResult.save`` writes its CSV and markdown as one commit: a failure leaves both old files."""

from __future__ import annotations

import errno

import numpy as np
import pytest

from ipclab import _atomic
from ipclab._atomic import WriteError
from ipclab.deepipcv2.metrics import EvaluationResult, summarize


def _result(tm: float) -> EvaluationResult:
    errors = np.array([[tm, 0.1, 0.1, 0.1], [tm, 0.2, 0.1, 0.0]])
    runs, conditions = summarize(errors, ["noon0", "noon1"])
    n = len(errors)
    return EvaluationResult("DeepIPCv2", "seg", "both", conditions, runs, runs, errors, np.zeros(n),
                            np.zeros(n), np.zeros((n, 3, 2)))


def test_save_writes_both_files(tmp_path):
    result = _result(0.3)
    csv_path, md_path = result.save(tmp_path, "x_eval")
    assert (csv_path.name, md_path.name) == ("x_eval.csv", "x_eval.md")
    assert csv_path.read_text() == result.to_csv() and md_path.read_text() == result.to_markdown()
    assert "| Noon | DeepIPCv2 | Segmentation | 0.300 ± 0.000 |" in md_path.read_text()


@pytest.mark.parametrize("fails", ["csv", "md"])
def test_a_save_that_fails_half_way_keeps_both_earlier_files(tmp_path, monkeypatch, fails):
    old = _result(0.3)
    csv_path, md_path = old.save(tmp_path, "x_eval")
    new = _result(0.5)
    # the markdown is written first, the CSV second: let the disk fill up on one of them
    real, calls = _atomic.os.fsync, []

    def full(fd):
        calls.append(fd)
        if len(calls) == (1 if fails == "md" else 2):
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(fd)

    monkeypatch.setattr(_atomic.os, "fsync", full)
    with pytest.raises(WriteError, match="No space left on device"):
        new.save(tmp_path, "x_eval")
    assert csv_path.read_text() == old.to_csv() and md_path.read_text() == old.to_markdown()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x_eval.csv", "x_eval.md"]
