"""``ipclab reproduce`` end to end on the tiny synthetic data set, with five freshly trained lite variants.

The module fixture runs ``ipclab reproduce --from-scratch`` on ``synthetic_root`` (tests/conftest.py): the
data set is not an ipclab simulation, so it is used as it is; each variant trains for one epoch; then every
table and figure is written. The paper's numbers the report prints are checked against Tables 1, 3 and 4.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import os
import shutil
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from ipclab import cli
from ipclab.dataset.layout import list_recordings
from ipclab.deepipcv2.evaluate import evaluate_checkpoint, evaluate_driver, replay_driver
from ipclab.deepipcv2.metrics import METRICS, Score
from ipclab.runs import BEST, LAST, read_log
from ipclab.study import figures, tables
from ipclab.study.from_scratch import prepare_data, run_status
from ipclab.study.offline import reproduce
from ipclab.study.variants import VARIANTS, variant_spec


def _cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(list(argv))
    return rc, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def scratch(synthetic_root, tmp_path_factory):
    base = tmp_path_factory.mktemp("reproduce")
    ck, out = base / "checkpoints", base / "report"
    rc, stdout, stderr = _cli("reproduce", "--from-scratch", "--data", str(synthetic_root), "--checkpoints",
                              str(ck), "--out", str(out), "--epochs", "1", "--quiet")
    assert rc == 0, stderr
    return SimpleNamespace(data=synthetic_root, ck=ck, out=out, stdout=stdout, base=base)


def _copy_checkpoints(src: Path, dst: Path) -> Path:
    for name in VARIANTS:
        (dst / name).mkdir(parents=True)
        shutil.copy(src / name / BEST, dst / name / BEST)
    return dst


def test_from_scratch_writes_every_table_and_figure(scratch):
    names = ["table3.md", "table3.csv", "table4.md", "table4.csv", "table1_parameters.md",
             "table1_parameters.csv", "orderings.md", "versions.json", "README.md",
             *[f"figures/{kind}_{c}.png" for kind in ("metrics", "waypoints") for c in ("noon", "evening")],
             "figures/training.png", *[f"evaluations/{v}.csv" for v in VARIANTS]]
    for name in names:
        path = scratch.out / name
        assert path.is_file() and path.stat().st_size > 0, name
    assert not (scratch.out / "figures" / "metrics_night.png").exists()  # no night run in the data
    for name in VARIANTS:
        provenance = yaml.safe_load((scratch.ck / name / "command.txt").read_text())
        inputs, views = variant_spec(name)
        assert provenance["train"].startswith(f"ipclab train --data {scratch.data} --out {scratch.ck / name}")
        assert f"--inputs {inputs} --views {views} --preset lite --epochs 1 --seed 0" in provenance["train"]
        assert provenance["seed"] == 0 and provenance["data_preset"] is None  # not simulated here
        assert len(read_log(scratch.ck / name)["epoch"]) == 1
    # the paper's published values sit beside ours (Table 3 noon seg: TM 0.168 +- 0.005, MAE_WP 0.059)
    assert "| noon | seg_both | " in scratch.stdout and "| 0.168 ± 0.005 |" in scratch.stdout
    assert "| 0.258 ± 0.014 |" in scratch.stdout  # Table 4, evening, front only
    assert "5,957,768" in scratch.stdout and "5.95M + 14M PolarNet" in scratch.stdout
    assert scratch.stdout.count("The ranking") == 4  # 2 tables x 2 conditions, each with a verdict
    versions = yaml.safe_load((scratch.out / "versions.json").read_text())
    assert versions["libraries"]["torch"] and versions["data"]["recordings"] == 3
    assert versions["checkpoints"]["seg_bev"]["views"] == "bev"
    assert len(versions["checkpoints"]["dep_both"]["sha256"]) == 64


def test_report_numbers_equal_ipclab_evaluate(scratch):
    rc, _, err = _cli("evaluate", "--checkpoint", str(scratch.ck / "seg_front" / BEST), "--data",
                      str(scratch.data), "--quiet")
    assert rc == 0, err
    with open(scratch.ck / "seg_front" / "best_eval.csv") as f:
        theirs = {r["name"]: r for r in csv.DictReader(f) if r["level"] == "condition"}
    with open(scratch.out / "table4.csv") as f:
        ours = {r["condition"]: r for r in csv.DictReader(f)
                if r["variant"] == "seg_front" and r["source"] == "ipclab"}
    assert set(ours) == set(theirs) == {"noon", "evening"}
    for cond, row in ours.items():
        for key in (*METRICS, *(f"{m}_std" for m in METRICS), "frames", "runs"):
            assert row[key] == theirs[cond][key], (cond, key)
    # in memory, through the evaluation cache, exactly
    repro = reproduce(scratch.ck, scratch.data, scratch.out, progress=False)
    direct = evaluate_checkpoint(scratch.ck / "seg_both" / BEST, scratch.data, progress=False)
    cached = repro.results["seg_both"]
    np.testing.assert_array_equal(cached.errors, direct.errors)
    np.testing.assert_array_equal(cached.waypoints, direct.waypoints)
    assert [c.mean for c in cached.conditions] == [c.mean for c in direct.conditions]


def test_no_arguments_uses_the_bundled_folders(scratch, tmp_path, monkeypatch):
    (tmp_path / "data_samples").mkdir()
    os.symlink(scratch.data, tmp_path / "data_samples" / "campus_test")
    os.symlink(scratch.ck, tmp_path / "checkpoints")
    monkeypatch.chdir(tmp_path)
    rc, stdout, err = _cli("reproduce", "--quiet", "--frames", "1")
    assert rc == 0, err
    assert (tmp_path / "reports" / "reproduce" / "README.md").is_file()
    assert stdout.split("\nreport: ")[0] == scratch.stdout.split("\nreport: ")[0]


def test_rerun_skips_finished_stages_and_resumes_a_longer_cap(scratch):
    stamps = {n: (scratch.ck / n / LAST).stat().st_mtime_ns for n in VARIANTS}
    assert all(run_status(scratch.ck / n, 1) == "done" for n in VARIANTS)
    rc, _, err = _cli("reproduce", "--from-scratch", "--data", str(scratch.data), "--checkpoints",
                      str(scratch.ck), "--out", str(scratch.out), "--epochs", "1", "--quiet", "--frames", "0")
    assert rc == 0, err
    assert stamps == {n: (scratch.ck / n / LAST).stat().st_mtime_ns for n in VARIANTS}
    assert run_status(scratch.ck / "seg_bev", 2) == "resume"
    rc, _, err = _cli("reproduce", "--from-scratch", "--data", str(scratch.data), "--checkpoints",
                      str(scratch.ck), "--out", str(scratch.base / "longer"), "--epochs", "2", "--variants",
                      "seg_bev", "--quiet", "--frames", "0")
    assert rc == 0, err
    assert list(read_log(scratch.ck / "seg_bev")["epoch"]) == [1, 2]
    assert "--epochs 2" in (scratch.ck / "seg_bev" / "command.txt").read_text()


@pytest.mark.parametrize("damage", ["missing", "corrupt", "mislabelled", "no data"])
def test_bad_input_gives_one_line_and_exit_2(scratch, tmp_path, damage):
    ck = _copy_checkpoints(scratch.ck, tmp_path / "ck")
    data = scratch.data
    if damage == "missing":
        (ck / "seg_front" / BEST).unlink()
        expected = f"checkpoint not found: {ck / 'seg_front' / BEST} (variant seg_front"
    elif damage == "corrupt":
        (ck / "seg_bev" / BEST).write_bytes(b"PK\x03\x04 not really a zip")
        expected = f"{ck / 'seg_bev' / BEST}: not a readable ipclab checkpoint"
    elif damage == "mislabelled":
        shutil.copy(ck / "seg_both" / BEST, ck / "seg_front" / BEST)
        expected = "holds a seg/both network, but its folder names the seg/front variant seg_front"
    else:
        data = tmp_path / "nowhere"
        expected = f"data folder not found: {data}"
    rc, stdout, err = _cli("reproduce", "--checkpoints", str(ck), "--data", str(data), "--out",
                           str(tmp_path / "rep"), "--quiet")
    assert rc == 2
    assert err.count("\n") == 1 and err.startswith("ipclab reproduce: error: ") and expected in err, err
    assert stdout == ""


def test_the_agent_scores_as_the_offline_test(scratch):
    from ipclab.deepipcv2.policy import DeepIPCv2Driver
    from ipclab.study.variants import evaluation_dataset

    repro = reproduce(scratch.ck, scratch.data, scratch.out, variants=["seg_both"], frames=0, progress=False)
    result = repro.results["seg_both"]
    recording = list_recordings(scratch.data, ["test_routes"])[0]
    agent = DeepIPCv2Driver.from_checkpoint(scratch.ck / "seg_both" / BEST)
    replay = replay_driver(agent, recording)
    assert len(replay) == 20 and result.recordings[0].frames == 8  # the last 12 frames have no ground truth
    by_agent = evaluate_driver(agent, evaluation_dataset(repro.runs[0], scratch.data))
    # the agent folds BatchNorm into its convolutions: equal up to float rounding
    np.testing.assert_allclose(by_agent.waypoints, result.waypoints, atol=1e-4)
    np.testing.assert_allclose(by_agent.steering, result.steering, atol=1e-4)
    np.testing.assert_allclose(by_agent.throttle, result.throttle, atol=1e-4)
    np.testing.assert_allclose([o.steering for o in replay[:8]], result.steering[:8], atol=1e-4)
    assert [c.name for c in by_agent.conditions] == ["noon", "evening"]
    assert by_agent.conditions[0].mean["tm"] == pytest.approx(result.conditions[0].mean["tm"], abs=1e-4)


def test_explain_frame_states_the_errors(scratch):
    repro = reproduce(scratch.ck, scratch.data, scratch.out, variants=["seg_both"], frames=0, progress=False)
    from ipclab.study.variants import evaluation_dataset

    result, run = repro.results["seg_both"], repro.runs[0]
    dataset = evaluation_dataset(run, scratch.data)
    i = figures.worst_frames(result, 1)[0]
    facts = figures.explain_frame(result, dataset, i)
    assert facts["tm"] == pytest.approx(facts["mae_wp"] + facts["mae_st"] + facts["mae_th"])
    assert facts["tm"] == pytest.approx(result.errors.max())
    miss = np.hypot(*(result.waypoints[i, -1] - dataset.waypoints[i, -1]))
    assert f"3-s waypoint off by {miss:.2f} m" in facts["reasons"][-1]
    # synthetic frames 0..7 are all inside the PID's 15-frame warm-up window
    assert any("window is filling" in r for r in facts["reasons"])


def _fake(scores: dict[str, float], std: float = 0.0):
    runs = [SimpleNamespace(name=n, inputs=variant_spec(n)[0], views=variant_spec(n)[1]) for n in scores]
    results = {n: SimpleNamespace(conditions=[Score("noon", 10, 3, dict.fromkeys(METRICS, tm),
                                                    dict.fromkeys(METRICS, std))])
               for n, tm in scores.items()}
    return SimpleNamespace(runs=runs, results=results)


def _report_files(out: Path) -> dict[Path, bytes]:
    """Every file of a report folder and its bytes (the evaluation cache left out), hidden ones included."""
    return {p.relative_to(out): p.read_bytes() for p in sorted(out.rglob("*"))
            if p.is_file() and ".cache" not in p.relative_to(out).parts}


def test_the_report_is_renamed_into_place_readme_last(scratch, tmp_path, monkeypatch):
    out = tmp_path / "report"
    shutil.copytree(scratch.out, out)
    renamed, replace = [], os.replace
    monkeypatch.setattr(os, "replace", lambda src, dst: (renamed.append(Path(dst)), replace(src, dst))[1])
    repro = reproduce(scratch.ck, scratch.data, out, frames=0, progress=False)
    folders = (out, out / "figures", out / "evaluations")  # not the staging folder, not the evaluation cache
    into_place = [p.relative_to(out) for p in renamed if p.parent in folders]
    assert into_place[-1] == Path("README.md") and into_place.count(Path("README.md")) == 1
    names = {"table3.csv", "table4.md", "versions.json", "figures/training.png", "evaluations/seg_bev.csv"}
    assert names <= {str(p) for p in into_place}
    assert sorted(repro.files) == sorted(out / p for p in into_place)
    assert not [p for p in out.rglob(".*") if ".cache" not in p.parts]  # no staging folder, no temporary


@pytest.mark.parametrize("fault", ["a folder in the way", "disk full"])
def test_a_report_that_fails_part_way_leaves_the_old_report_intact(scratch, tmp_path, monkeypatch, fault):
    import tempfile

    from ipclab._atomic import WriteError

    out = tmp_path / "report"
    shutil.copytree(scratch.out, out)
    blocked = out / "figures" / "training.png"  # renamed after the tables and figures, before README.md
    if fault == "a folder in the way":
        blocked.unlink()
        blocked.mkdir()
    else:  # the disk fills while the temporary of figures/training.png is written beside it
        if not os.path.exists("/dev/full"):
            pytest.skip("needs /dev/full")
        mkstemp = tempfile.mkstemp

        def full(*args, **kw):
            if kw.get("dir") and Path(kw["dir"]) == blocked.parent and kw.get("prefix") == ".training.":
                return os.open("/dev/full", os.O_WRONLY), str(blocked.parent / ".training.full.tmp.png")
            return mkstemp(*args, **kw)

        monkeypatch.setattr(tempfile, "mkstemp", full)
    before = _report_files(out)
    assert len(before) > 20 and Path("README.md") in before
    with pytest.raises(WriteError) as caught:
        reproduce(scratch.ck, scratch.data, out, frames=0, progress=False)
    assert caught.value.filename == str(blocked)
    assert ("Is a directory" if fault == "a folder in the way" else "No space left") in str(caught.value)
    assert _report_files(out) == before  # each file as it was: no new table beside an old figure, no leftover


def test_orderings_against_the_papers_tables():
    # paper, noon: Table 3 seg 0.168 < segdep 0.196 < dep 0.276; Table 4 both 0.168 < bev 0.171 < front 0.258
    same = tables.orderings(_fake({"seg_both": 0.1, "segdep_both": 0.2, "dep_both": 0.3, "seg_front": 0.5,
                                   "seg_bev": 0.15}))
    assert [(o.table, o.agree) for o in same] == [("table3", True), ("table4", True)]
    assert [k for k, _ in same[0].paper] == ["seg", "segdep", "dep"]
    assert [tm for _, tm in same[1].paper] == [0.168, 0.171, 0.258]
    assert "The ranking agrees with the paper's." in same[0].sentence
    swapped = tables.orderings(_fake({"seg_both": 0.25, "segdep_both": 0.2, "dep_both": 0.3}, std=0.1))
    assert len(swapped) == 1 and not swapped[0].agree
    assert [n for n, _, _ in swapped[0].ours] == ["segdep_both", "seg_both", "dep_both"]
    assert "differs from the paper's" in swapped[0].sentence
    assert "Within one std over runs: segdep_both and seg_both; seg_both and dep_both." in swapped[0].sentence
    # two runs of the same paper row (lite and paper preset) can come in either order
    twins = tables.orderings(_fake({"seg_both": 0.2, "seg_both_paper": 0.1, "dep_both": 0.3}))
    assert twins[0].agree and [k for k, _ in twins[0].paper] == ["seg", "dep"]


def test_parameter_counts_against_table1():
    rows = {r["variant"]: r for r in tables.parameter_rows()}
    # SPEC 7's exact counts of the paper preset; the paper prints them truncated to 10k (Table 1)
    exact = {"seg_both": 5_957_768, "segdep_both": 5_960_168, "dep_both": 5_912_168}
    for name, count in exact.items():
        assert rows[name]["paper_preset"] == count
        assert math.floor(count / 1e4) / 100 == rows[name]["paper_table1_M"]
    assert rows["seg_both"]["segmenter_M"] == 14.0 and rows["dep_both"]["segmenter_M"] is None
    assert rows["seg_front"]["paper_table1_M"] is None and rows["seg_front"]["lite_preset"] == 105_824


def test_prepare_data_records_the_simulator_once(tmp_path, synthetic_root):
    root = tmp_path / "tiny"
    source, simulated = prepare_data(root, preset="tiny", seed=0, progress=False)
    assert simulated and source == f"ipclab simulate --preset tiny --seed 0 --out {root}"
    recordings = list_recordings(root)
    assert {r.split for r in recordings} == {"train_routes", "val_routes", "test_routes"}
    meta = recordings[0].meta_path(recordings[0].frames()[0])
    stamp = meta.stat().st_mtime_ns
    assert prepare_data(root, preset="tiny", seed=0, progress=False)[1]
    assert meta.stat().st_mtime_ns == stamp  # every recording was marked done: nothing recorded again
    source, simulated = prepare_data(synthetic_root, progress=False)  # not a simulation: used as it is
    assert not simulated and source.startswith("existing data set")
    partial = tmp_path / "partial"
    shutil.copytree(synthetic_root / "test_routes", partial / "test_routes")
    with pytest.raises(FileNotFoundError, match=r"holds no recordings in \['train_routes', 'val_routes'\]"):
        prepare_data(partial, progress=False)


def test_from_scratch_on_the_simulated_tiny_preset(tmp_path):
    """The whole pipeline as a user runs it: simulate, train the five variants, evaluate, report."""
    from ipclab.cli import main

    data, runs, out = tmp_path / "data", tmp_path / "runs", tmp_path / "report"
    code = main(["reproduce", "--from-scratch", "--preset", "tiny", "--epochs", "1", "--threads", "1",
                 "--data", str(data), "--checkpoints", str(runs), "--out", str(out), "--quiet"])
    assert code == 0
    for variant in ("seg_both", "segdep_both", "dep_both", "seg_front", "seg_bev"):
        assert (runs / variant / "best.pt").is_file()
        assert "ipclab train" in (runs / variant / "command.txt").read_text()
    assert any(out.glob("*.md")) and any(out.glob("*.csv")) and any(out.rglob("*.png"))
