"""The bundled split against the full test split (ipclab.study.agreement) and the committed reference
numbers."""

from __future__ import annotations

import json
import os
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from ipclab._hash import sha256_file
from ipclab.deepipcv2.metrics import METRICS, EvaluationResult, Score
from ipclab.study import agreement

ROOT = Path(__file__).resolve().parents[2]
CHECKPOINTS = ROOT / "checkpoints"
FULL_DATA = Path(os.environ.get("IPCLAB_FULL_DATA", ROOT / "data" / "campus"))  # the campus preset, seed 0


def _result(run_tms: dict[str, float], frames: int = 10) -> EvaluationResult:
    """An EvaluationResult whose runs (``noon0``...) have the given TMs and whose frames all equal them."""
    zero = dict.fromkeys(METRICS, 0.0)
    runs = [Score(name, frames, 1, {**zero, "tm": tm}, zero) for name, tm in run_tms.items()]
    errors = np.zeros((frames * len(runs), 4))
    errors[:, 0] = np.repeat(list(run_tms.values()), frames)
    return EvaluationResult("fake", "seg", "both", [], runs, runs, errors, np.zeros(len(errors)),
                            np.zeros(len(errors)), np.zeros((len(errors), 3, 2)))


def _reference(tms: dict[str, float], frames: int = 1000) -> dict:
    return {"data": {"preset": "campus", "seed": 0, "split": "test_routes"},
            "variants": {n: {"sha256": f"hash-{n}", "tm": tm, "frames": frames} for n, tm in tms.items()}}


def test_split_tm_weighs_runs_equally():
    result = _result({"noon0": 0.1, "noon1": 0.3})
    result.runs[1] = Score("noon1", 90, 1, {**dict.fromkeys(METRICS, 0.0), "tm": 0.3}, {})
    assert agreement.split_tm(result) == pytest.approx(0.2)  # not (10 * 0.1 + 90 * 0.3) / 100


def test_compare_reports_tolerance_pairs_and_stale_checkpoints():
    reference = _reference({"a": 0.100, "b": 0.200, "c": 0.210})
    results = {"a": _result({"noon0": 0.114}), "b": _result({"noon0": 0.240}), "c": _result({"noon0": 0.230})}
    hashes = {"a": "hash-a", "b": "hash-b", "c": "hash-c"}
    found = agreement.compare(results, hashes, reference, {})
    assert [(v.name, v.within) for v in found.variants] == [("a", True), ("b", False), ("c", True)]
    assert found.variants[1].relative == pytest.approx(0.2)
    pairs = {(p.better, p.worse): p for p in found.pairs}
    assert set(pairs) == {("a", "b"), ("a", "c"), ("b", "c")}
    assert pairs[("b", "c")].gap == pytest.approx(0.01) and not pairs[("b", "c")].same_order
    assert all(p.spread is None and p.separated is None for p in found.pairs)
    assert "spread unknown" in found.markdown() and "1 of 3 variants" not in found.verdict()
    assert "TM within 15% of the full split's: 2 of 3 variants" in found.verdict()
    # with a measured spread of 0.05: only a-b and a-c are separated, and both keep their order
    spread = agreement.compare(results, hashes, reference, {"b": 0.05})
    assert [p.separated for p in spread.pairs] == [True, True, False]
    assert "2 of the 2 separated beyond the seed spread" in spread.verdict()
    stale = agreement.compare(results, {**hashes, "c": "retrained"}, reference, {})
    assert stale.stale == ["c"] and [v.name for v in stale.variants] == ["a", "b"] and not stale.ok


def test_a_pair_takes_the_larger_measured_spread_else_the_largest_known():
    assert agreement.pair_spread("a", "b", {}) is None
    assert agreement.pair_spread("a", "b", {"a": 0.01, "b": 0.03}) == 0.03
    assert agreement.pair_spread("c", "d", {"a": 0.01, "b": 0.03}) == 0.03


def test_read_spreads(tmp_path):
    path = tmp_path / agreement.SPREAD_FILE
    assert agreement.read_spreads(path) == {}
    path.write_text(json.dumps({"tm_spread": {"seg_both": None, "dep_both": 0.02},
                                "tm_by_seed": {"seg_both": {"0": 0.150, "1": 0.171, "2": 0.160}}}))
    assert agreement.read_spreads(path) == pytest.approx({"seg_both": 0.021, "dep_both": 0.02})
    path.write_text(json.dumps({"tm_spread": {"seg_both": -1}}))
    with pytest.raises(ValueError, match=">= 0"):
        agreement.read_spreads(path)


def test_write_and_read_a_reference(tmp_path):
    (tmp_path / "seg_both").mkdir()
    result = _result({"noon0": 0.2, "noon1": 0.4})
    run = SimpleNamespace(name="seg_both", sha256="abc", path=tmp_path / "seg_both" / "best.pt")
    data = {"root": "/data/campus", "split": "test_routes", "recordings": 2, "frames": 20, "sha256": "f00",
            "simulation": {"seed": 0, "preset": {"name": "campus"}}}
    repro = SimpleNamespace(runs=[run], results={"seg_both": result}, settings={
        "data": data, "command": "ipclab reproduce --data data/campus --write-reference", "batch_size": 1,
        "gains": "paper"})
    path = agreement.write_reference(repro)
    assert path == tmp_path / agreement.REFERENCE_FILE
    ref = agreement.read_reference(path)
    assert ref["variants"]["seg_both"]["tm"] == pytest.approx(0.3)
    assert ref["variants"]["seg_both"]["runs"]["noon1"]["tm"] == pytest.approx(0.4)
    assert ref["data"] == {"preset": "campus", "seed": 0, "split": "test_routes", "recordings": 2,
                           "frames": 20, "sha256": "f00"}
    cut = {"name": "samples", "windows": {"source": "campus"}}
    windowed = {**data, "simulation": {"seed": 0, "preset": cut}}
    assert agreement.applies(ref, windowed) and not agreement.applies(ref, data)
    assert not agreement.applies(ref, {**windowed, "simulation": {**windowed["simulation"], "seed": 1}})
    repro.settings["data"] = windowed
    with pytest.raises(ValueError, match="wants a full test split"):
        agreement.write_reference(repro)
    path.write_text("{}")
    with pytest.raises(ValueError, match="not an ipclab reference"):
        agreement.read_reference(path)


def test_a_reference_written_again_keeps_the_variants_it_did_not_score(tmp_path):
    (tmp_path / "seg_both").mkdir()
    data = {"root": "/data/campus", "split": "test_routes", "recordings": 2, "frames": 20, "sha256": "f00",
            "simulation": {"seed": 0, "preset": {"name": "campus"}}}

    def repro(name, tms, command, sha="f00"):
        run = SimpleNamespace(name=name, sha256=f"sha-{name}", path=tmp_path / name / "best.pt")
        return SimpleNamespace(runs=[run], results={name: _result(tms)}, settings={
            "data": {**data, "sha256": sha}, "command": command, "batch_size": 1, "gains": "paper"})

    path = agreement.write_reference(repro("seg_both", {"noon0": 0.2, "noon1": 0.4}, "first"))
    agreement.write_reference(repro("dep_both", {"noon0": 0.1, "noon1": 0.3}, "second"))
    ref = agreement.read_reference(path)
    assert sorted(ref["variants"]) == ["dep_both", "seg_both"]
    assert ref["variants"]["seg_both"]["tm"] == pytest.approx(0.3)  # (0.2 + 0.4) / 2, kept
    assert ref["variants"]["seg_both"]["command"] == "first"
    assert ref["variants"]["dep_both"]["command"] == ref["command"] == "second"
    agreement.write_reference(repro("seg_both", {"noon0": 0.1, "noon1": 0.1}, "third"))  # rescored
    ref = agreement.read_reference(path)
    assert ref["variants"]["seg_both"]["tm"] == pytest.approx(0.1) and "dep_both" in ref["variants"]
    agreement.write_reference(repro("seg_both", {"noon0": 0.2, "noon1": 0.2}, "other data", sha="bad"))
    ref = agreement.read_reference(path)  # other data: the old entries describe something else
    assert sorted(ref["variants"]) == ["seg_both"] and ref["data"]["sha256"] == "bad"


# ------------------------------------------------------------------------------ the committed reference
needs_reference = pytest.mark.skipif(not (CHECKPOINTS / agreement.REFERENCE_FILE).is_file(),
                                     reason="no committed reference")


@needs_reference
def test_the_committed_reference_is_for_the_bundled_checkpoints():
    ref = agreement.read_reference(CHECKPOINTS / agreement.REFERENCE_FILE)
    assert ref["data"]["preset"] == "campus" and ref["data"]["seed"] == 0
    for name, entry in ref["variants"].items():
        assert entry["sha256"] == sha256_file(CHECKPOINTS / name / "best.pt"), (
            f"{name}: the reference is for another checkpoint; write it again: {agreement.WRITE_COMMAND}")
        runs = [r["tm"] for r in entry["runs"].values()]
        assert entry["tm"] == pytest.approx(np.mean(runs), abs=1e-12)
        assert sum(r["frames"] for r in entry["runs"].values()) == entry["frames"]
    agreement.read_spreads(CHECKPOINTS / agreement.SPREAD_FILE)  # readable


@needs_reference
@pytest.mark.skipif(not (FULL_DATA / "test_routes").is_dir(), reason="no full campus test split here")
def test_the_committed_reference_numbers_come_from_this_code():
    """Evaluate one run (noon0) of the full split again with one variant: the reference's numbers."""
    from ipclab.dataset.driving import DrivingDataset
    from ipclab.deepipcv2.evaluate import evaluate_model
    from ipclab.deepipcv2.training import load_checkpoint

    ref = agreement.read_reference(CHECKPOINTS / agreement.REFERENCE_FILE)
    name = "seg_bev" if "seg_bev" in ref["variants"] else next(iter(ref["variants"]))
    ck = load_checkpoint(CHECKPOINTS / name / "best.pt")
    dataset = DrivingDataset(FULL_DATA, "test", inputs=ck.config.inputs, views=ck.config.views,
                             projection=ck.projection, conditions=["noon0"], progress=False)
    result = evaluate_model(ck.model, ck.loss_weights, dataset, batch_size=ref["evaluation"]["batch_size"],
                            gains=ref["evaluation"]["gains"], progress=False)
    expected = ref["variants"][name]["runs"]["noon0"]
    for m in METRICS:
        assert result.runs[0].mean[m] == pytest.approx(expected[m], abs=1e-9), m
