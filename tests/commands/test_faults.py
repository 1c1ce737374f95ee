"""Nothing lost at the edges: kills between the writes of an epoch, a full disk, same-size relabelled data,
and loose command-line input (issue 12).

The kill tests replace the network's training and validation by a fake epoch (every weight moves by
0.001 * epoch, the validation L_MTL follows :data:`VAL_TOTAL`), so that a run of five epochs costs only its
checkpoint writes; the commit protocol of ``Trainer.fit`` is what they test. Real training (and a resumed
run equal to an uninterrupted one) is tested in tests/deepipcv2/test_training.py.
"""

from __future__ import annotations

import contextlib
import csv
import errno
import io
import os
import resource
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from ipclab import _atomic, cli
from ipclab import runs as checkpoint_mod
from ipclab.dataset.driving import DrivingDataset
from ipclab.dataset.layout import Recording, list_recordings, write_route
from ipclab.deepipcv2 import evaluate as offline_test
from ipclab.deepipcv2.training import DEEPIPCV2_LOG_COLUMNS, TrainConfig, Trainer, load_checkpoint, train
from ipclab.runs import BEST, LAST, LOG
from ipclab.study import from_scratch, offline

# validation L_MTL per epoch: epochs 1, 2 and 4 improve, 3 and 5 do not; best.pt must end at epoch 4
VAL_TOTAL = {1: 3.0, 2: 2.0, 3: 2.5, 4: 1.5, 5: 1.8}
EPOCHS = len(VAL_TOTAL)
BEST_EPOCH = 4
IMPROVING = [e for e in VAL_TOTAL if VAL_TOTAL[e] < min([*(VAL_TOTAL[k] for k in range(1, e)), np.inf])]
WRITES = 2 * EPOCHS + len(IMPROVING)  # last.pt and log.csv every epoch, best.pt when it improved: 13
# the time of an epoch differs between runs
COMPARED = [c for c in DEEPIPCV2_LOG_COLUMNS if c != "epoch_time_s"]


class Killed(BaseException):
    """Stands in for kill -9: not an Exception, so nothing in ipclab catches it."""


def _cli(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


def _no_temporary_files(folder: Path) -> bool:
    return not [p for p in folder.rglob("*") if ".tmp" in p.name]


# ------------------------------------------------------------------------------- kills at an epoch's end
@pytest.fixture
def fake_epochs(monkeypatch):
    """Epochs without the network's passes: every weight moves by 0.001 * epoch, the loss is scripted."""

    def train_epoch(self):
        with torch.no_grad():
            for p in self.model.parameters():
                p.add_(0.001 * self.epoch)
        return np.ones(3), 3.0

    def validate(self):
        return np.full(3, VAL_TOTAL[self.epoch] / 3)  # the MGN weights stay (1, 1, 1): val_total = VAL_TOTAL

    monkeypatch.setattr(Trainer, "train_epoch", train_epoch)
    monkeypatch.setattr(Trainer, "validate", validate)


@pytest.fixture
def reference(fake_epochs, synthetic_root, tmp_path) -> Path:
    out = tmp_path / "reference"
    result = train(synthetic_root, out, TrainConfig(max_epochs=EPOCHS), progress=False)
    assert (result.best_epoch, result.epochs, IMPROVING, WRITES) == (BEST_EPOCH, EPOCHS, [1, 2, 4], 13)
    return out


def _killed_run(monkeypatch, data: Path, run: Path, n: int, when: str, epochs: int = EPOCHS) -> None:
    """Train into ``run`` and die in the middle of the n-th atomic write of the run (all of them
    ipclab.runs's: the epoch's checkpoints and log, and the repairs), or just after it."""
    real, calls = _atomic.atomic_write, {"n": 0}

    @contextlib.contextmanager
    def dying(path, mode="wb"):
        calls["n"] += 1
        if calls["n"] == n and when == "during":
            with real(path, mode) as f:
                f.write(b"half a file" if "b" in mode else "half a file")
                raise Killed
        with real(path, mode) as f:
            yield f
        if calls["n"] == n and when == "after":
            raise Killed

    monkeypatch.setattr(checkpoint_mod, "atomic_write", dying)
    try:
        with pytest.raises(Killed):
            train(data, run, TrainConfig(max_epochs=epochs), progress=False)
    finally:
        monkeypatch.setattr(checkpoint_mod, "atomic_write", real)
    assert _no_temporary_files(run)  # an interrupted atomic write leaves nothing behind


def _rows(run: Path) -> list[dict]:
    with open(run / LOG, newline="") as f:
        return list(csv.DictReader(f))


def _assert_in_line(run: Path, reference: Path, epochs: int = EPOCHS) -> None:
    ours, theirs = load_checkpoint(run / BEST), load_checkpoint(reference / BEST)
    assert ours.epoch == theirs.epoch == BEST_EPOCH
    for (name, a), b in zip(ours.model.state_dict().items(), theirs.model.state_dict().values()):
        assert torch.equal(a, b), name  # the best epoch's weights, bit for bit
    np.testing.assert_array_equal(ours.loss_weights, theirs.loss_weights)
    rows = _rows(run)
    assert [int(r["epoch"]) for r in rows] == list(range(1, epochs + 1))  # one intact row per epoch
    for mine, ref in zip(rows, _rows(reference)):
        assert {c: mine[c] for c in COMPARED} == {c: ref[c] for c in COMPARED}
        assert float(mine["epoch_time_s"]) >= 0
    assert load_checkpoint(run / LAST).epoch == epochs
    assert _no_temporary_files(run)


@pytest.mark.parametrize("when", ["during", "after"])
@pytest.mark.parametrize("n", range(1, 14))
def test_a_kill_at_any_write_of_an_epoch_end_is_recovered_on_resume(
    reference, synthetic_root, tmp_path, monkeypatch, n, when
):
    if when == "after" and n == WRITES:
        pytest.skip("after its last write the run is complete")
    run = tmp_path / "killed"
    _killed_run(monkeypatch, synthetic_root, run, n, when)
    if (run / LAST).is_file():
        result = train(synthetic_root, run, resume=True, progress=False)
        assert result.best_epoch == BEST_EPOCH
    else:  # killed while writing the first last.pt: nothing was committed, and nothing is left
        assert not run.exists() or not list(run.iterdir())
        train(synthetic_root, run, TrainConfig(max_epochs=EPOCHS), progress=False)
    _assert_in_line(run, reference)


def test_best_weights_survive_a_kill_before_best_pt_when_no_later_epoch_improves(
    reference, synthetic_root, tmp_path, monkeypatch
):
    run = tmp_path / "killed"
    _killed_run(monkeypatch, synthetic_root, run, 10, "during")  # best.pt of epoch 4, the last improvement
    assert load_checkpoint(run / BEST).epoch == 2 and load_checkpoint(run / LAST).epoch == BEST_EPOCH
    rc, out, err = _cli("train", "--data", synthetic_root, "--out", run, "--resume", "--quiet")
    assert rc == 0, err
    assert f"note: {run / BEST}: restored epoch {BEST_EPOCH} (the best) from last.pt; it held epoch 2" in out
    assert f"note: {run / LOG}: rewritten from last.pt's history ({BEST_EPOCH} epochs)" in out
    _assert_in_line(run, reference)


def test_a_finished_run_killed_before_its_last_writes_is_brought_in_line_on_a_rerun(
    fake_epochs, synthetic_root, tmp_path, monkeypatch
):
    reference = tmp_path / "reference"
    train(synthetic_root, reference, TrainConfig(max_epochs=BEST_EPOCH), progress=False)
    run = tmp_path / "killed"
    _killed_run(monkeypatch, synthetic_root, run, 10, "during", epochs=BEST_EPOCH)  # the final best.pt
    assert _rows(run)[-1]["epoch"] == "3"
    assert from_scratch.run_status(run, BEST_EPOCH) == "done"  # reproduce --from-scratch's rerun: no training
    _assert_in_line(run, reference, epochs=BEST_EPOCH)
    assert checkpoint_mod.sync_run(run) == []  # in line now: nothing more to do


# ------------------------------------------------------------------------------------------ a full disk
def _fill_disk_under(monkeypatch, folder: Path) -> None:
    """Every atomic write of a file under ``folder`` fails as on a full disk (ENOSPC when flushed)."""
    real = os.fsync

    def fsync(fd: int) -> None:
        if os.readlink(f"/proc/self/fd/{fd}").startswith(str(folder.resolve())):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        real(fd)

    monkeypatch.setattr(os, "fsync", fsync)


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file()}


needs_proc = pytest.mark.skipif(not Path("/proc/self/fd").is_dir(), reason="needs Linux /proc")


def test_train_on_a_full_disk_gives_one_line_and_keeps_the_run(trained_run, synthetic_root, tmp_path):
    run = tmp_path / "run"
    shutil.copytree(trained_run, run)
    before = _snapshot(run)
    limit = (run / LAST).stat().st_size // 2  # bytes: no checkpoint fits, as on a disk about to fill up

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    code = "import sys; from ipclab.cli import main; sys.exit(main())"
    argv = ["train", "--data", str(synthetic_root), "--out", str(run), "--resume", "--epochs", "3", "--quiet"]
    done = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True,
                          preexec_fn=small_files, timeout=600)
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1, done.stderr
    assert done.stderr.startswith(f"ipclab train: error: cannot write {run / LAST}: "), done.stderr
    assert ".tmp" not in done.stderr
    assert _snapshot(run) == before and _no_temporary_files(run)


def test_torch_save_runtime_error_becomes_a_write_error(tmp_path, monkeypatch):
    path = tmp_path / "last.pt"
    path.write_bytes(b"old")

    def short_write(obj, f):
        f.write(b"PK partial")
        raise RuntimeError("[enforce fail at inline_container.cc:672] . unexpected pos 960448 vs 960340")

    monkeypatch.setattr(torch, "save", short_write)
    with pytest.raises(OSError) as exc:
        checkpoint_mod.save_checkpoint(path, {})
    assert str(exc.value) == (f"cannot write {path}: the write stopped short, is the disk full? (unexpected "
                              "pos 960448 vs 960340) (the earlier version, if any, is kept)")
    assert path.read_bytes() == b"old" and [p.name for p in tmp_path.iterdir()] == ["last.pt"]


@needs_proc
def test_evaluate_on_a_full_disk_gives_one_line_and_keeps_the_old_table(trained_run, synthetic_root, tmp_path,
                                                                        monkeypatch):
    folder = tmp_path / "ck"
    folder.mkdir()
    shutil.copy(trained_run / BEST, folder / BEST)
    (folder / "best_eval.csv").write_text("old table\n")
    before = _snapshot(folder)
    _fill_disk_under(monkeypatch, folder)
    rc, out, err = _cli("evaluate", "--checkpoint", folder / BEST, "--data", synthetic_root, "--quiet")
    assert rc == 2
    # the markdown and the CSV are one commit (EvaluationResult.save), the markdown written first
    assert err == (f"ipclab evaluate: error: cannot write {folder / 'best_eval.md'}: No space left on "
                   "device (the earlier version, if any, is kept)\n")
    assert _snapshot(folder) == before and _no_temporary_files(folder)


@needs_proc
def test_reproduce_on_a_full_disk_gives_one_line_and_keeps_the_old_report(trained_run, synthetic_root,
                                                                          tmp_path, monkeypatch):
    ck, report = tmp_path / "ck", tmp_path / "report"
    (ck / "seg_both").mkdir(parents=True)
    shutil.copy(trained_run / BEST, ck / "seg_both" / BEST)
    report.mkdir()
    (report / "README.md").write_text("the old report\n")
    before = _snapshot(report)
    _fill_disk_under(monkeypatch, report)
    rc, out, err = _cli("reproduce", "--checkpoints", ck, "--data", synthetic_root, "--out", report,
                        "--variants", "seg_both", "--frames", "0", "--quiet")
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith(f"ipclab reproduce: error: cannot write {report}/"), err
    assert "No space left on device" in err and ".tmp" not in err
    assert _snapshot(report) == before and _no_temporary_files(report)


@needs_proc
def test_a_report_that_cannot_be_finished_leaves_the_earlier_one_whole(trained_run, synthetic_root, tmp_path,
                                                                       monkeypatch):
    ck, report = tmp_path / "ck", tmp_path / "report"
    (ck / "seg_both").mkdir(parents=True)
    shutil.copy(trained_run / BEST, ck / "seg_both" / BEST)
    argv = ("reproduce", "--checkpoints", ck, "--data", synthetic_root, "--out", report, "--variants",
            "seg_both", "--frames", "0", "--quiet")
    assert _cli(*argv)[0] == 0
    (report / "table3.md").write_text("the earlier table\n")  # so that the new report differs from it
    before = _snapshot(report)
    real = os.fsync

    def full_at_the_readme(fd: int) -> None:  # every table and figure is written, then the disk is full
        name = os.readlink(f"/proc/self/fd/{fd}")
        if "/.writing-" in name and Path(name).name.startswith(".README."):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        real(fd)

    monkeypatch.setattr(os, "fsync", full_at_the_readme)
    rc, out, err = _cli(*argv)
    assert rc == 2
    assert err == (f"ipclab reproduce: error: cannot write {report / 'README.md'}: No space left on device "
                   "(the earlier version, if any, is kept)\n")
    assert _snapshot(report) == before  # not one table of the new report replaced the earlier one
    assert not list(report.glob(".writing-*")) and _no_temporary_files(report)


def test_a_folder_in_the_way_is_named_not_the_temporary_file(tmp_path):
    scan = tmp_path / "scan.pcd"
    _write_scan(scan, nan=False)
    out = tmp_path / "views.png"
    out.mkdir()
    rc, _, err = _cli("project", scan, "--no-labels", "--out", out)
    assert rc == 2
    assert err.startswith(f"ipclab project: error: cannot write {out}: Is a directory"), err
    assert ".tmp" not in err and _no_temporary_files(tmp_path)


# --------------------------------------------------------------------------------- stale cached scores
def test_same_size_relabelled_data_is_scored_again(trained_run, synthetic_copy, tmp_path, monkeypatch):
    ck = tmp_path / "ck"
    (ck / "seg_both").mkdir(parents=True)
    shutil.copy(trained_run / BEST, ck / "seg_both" / BEST)
    calls = {"n": 0}
    real = offline_test.evaluate_checkpoint

    def counting(*args, **kwargs):
        calls["n"] += 1
        return real(*args, **kwargs)

    monkeypatch.setattr(offline, "evaluate_checkpoint", counting)
    kw = dict(variants=["seg_both"], frames=0, progress=False)
    first = offline.reproduce(ck, synthetic_copy, tmp_path / "report", **kw).results["seg_both"]
    again = offline.reproduce(ck, synthetic_copy, tmp_path / "report", **kw).results["seg_both"]
    assert calls["n"] == 1  # unchanged data: scored from the cache
    np.testing.assert_array_equal(again.errors, first.errors)
    for rec in list_recordings(synthetic_copy, ["test_routes"]):  # relabel every scan, same size and time
        for frame in rec.frames():
            seg = rec.lidseg_path(frame)
            st = seg.stat()
            np.save(seg, (np.load(seg) + 7) % 20)
            os.utime(seg, ns=(st.st_atime_ns, st.st_mtime_ns))
            assert seg.stat().st_size == st.st_size
    relabelled = offline.reproduce(ck, synthetic_copy, tmp_path / "report", **kw).results["seg_both"]
    assert calls["n"] == 2  # scored again, without --recompute
    assert not np.array_equal(relabelled.errors, first.errors)
    assert DrivingDataset(synthetic_copy, "test", progress=False).built == 0  # projected once, relabelled


def test_hashing_the_bundled_split_is_cheap():
    import time

    bundled = Path(__file__).resolve().parents[2] / "data_samples" / "campus_test"
    if not bundled.is_dir():
        pytest.skip("no bundled data_samples/campus_test")
    start = time.perf_counter()
    fingerprint = offline.data_fingerprint(bundled, "test")
    seconds = time.perf_counter() - start
    assert fingerprint["frames"] == sum(len(r.frames()) for r in list_recordings(bundled)) > 0
    assert fingerprint["files"] > fingerprint["frames"]  # meta of every frame, scan and lidseg of most
    assert seconds < 10, f"hashing {fingerprint['files']} files took {seconds:.1f} s"


# ------------------------------------------------------------------------------------------ loose input
def _write_scan(path: Path, nan: bool) -> None:
    from ipclab.perception.scans import write_pcd

    points = np.random.default_rng(0).normal(scale=5.0, size=(100, 4)).astype(np.float32)
    if nan:
        points[3, 0] = np.nan
    write_pcd(path, points)


@pytest.mark.parametrize("argv, expected", [
    (["train", "--data", "{data}", "--out", "{tmp}/run", "--seed", "-1"],
     "ipclab train: error: --seed must be from 0 to 2**63 - 1, got -1"),
    (["train", "--data", "{data}", "--out", "{tmp}/run", "--seed", str(2**70)],
     f"ipclab train: error: --seed must be from 0 to 2**63 - 1, got {2**70}"),
    (["simulate", "--out", "{tmp}/sim", "--seed", str(2**63)],
     f"ipclab simulate: error: --seed must be from 0 to 2**63 - 1, got {2**63}"),
    (["reproduce", "--threads", "0", "--data", "{data}", "--out", "{tmp}/rep"],
     "ipclab reproduce: error: --threads must be >= 1, got 0"),
    (["reproduce", "--from-scratch", "--epochs", "0", "--data", "{tmp}/sim", "--checkpoints", "{tmp}/ck",
      "--out", "{tmp}/rep"], "ipclab reproduce: error: --epochs must be >= 1, got 0"),
    (["reproduce", "--from-scratch", "--seed", str(2**64), "--data", "{tmp}/sim", "--checkpoints", "{tmp}/ck",
      "--out", "{tmp}/rep"], f"ipclab reproduce: error: --seed must be from 0 to 2**63 - 1, got {2**64}"),
    (["reproduce", "--from-scratch", "--variants", "seg_sideways", "--data", "{tmp}/sim", "--checkpoints",
      "{tmp}/ck", "--out", "{tmp}/rep"], "ipclab reproduce: error: unknown variant 'seg_sideways'"),
    (["evaluate", "--checkpoint", "{run}/best.pt", "--data", "{data}", "--batch-size", "0"],
     "ipclab evaluate: error: --batch-size must be >= 1, got 0"),
    (["evaluate", "--checkpoint", "{run}/best.pt", "--data", "{data}", "--gains", "strong"],
     "ipclab evaluate: error: --gains must be one of paper, "),
])
def test_loose_options_give_one_line_and_exit_2_before_any_work(argv, expected, synthetic_root, trained_run,
                                                                tmp_path):
    fill = {"data": synthetic_root, "tmp": tmp_path, "run": trained_run}
    rc, out, err = _cli(*[a.format(**fill) for a in argv])
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith(expected), err
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # nothing simulated, trained or written


def test_train_config_refuses_seeds_outside_the_range():
    with pytest.raises(ValueError, match=r"seed must be an integer from 0 to 2\*\*63 - 1, got -1"):
        TrainConfig(seed=-1)
    with pytest.raises(ValueError, match="seed must be an integer"):
        TrainConfig(seed=2**63)
    assert TrainConfig(seed=2**63 - 1).seed == 2**63 - 1


@pytest.mark.parametrize("damage", ["one route point", "empty condition", "cycle in a split",
                                    "cycle in a recording"])
def test_check_dataset_names_each_damage_in_one_line(synthetic_copy, damage):
    rec = Recording(synthetic_copy, "test_routes", "noon1", "route_04")
    if damage == "one route point":
        write_route(rec.route_file, np.array([34.7]), np.array([137.4]))
        expected = ("test_routes/noon1/route_04: route file route_04_routepoint_list.yml has 1 point(s), "
                    "expected at least 2")
    elif damage == "empty condition":
        (synthetic_copy / "test_routes" / "night2").mkdir()
        expected = "test_routes/night2: empty condition folder"
    elif damage == "cycle in a split":
        os.symlink(".", synthetic_copy / "test_routes" / "night0")
        expected = "test_routes/night0: symbolic link cycle (-> ., back to a folder that holds it)"
    else:
        os.symlink("../..", rec.path / "velodyne" / "again")
        expected = "test_routes/noon1/route_04/velodyne/again: symbolic link cycle (-> ../.., back to"
    rc, out, err = _cli("check-dataset", synthetic_copy, "--quiet", "--names-only")
    lines = out.splitlines()
    assert rc == 2 and len(lines) == 2, out  # the problem and the summary
    assert lines[0].startswith(expected), lines[0]
    assert "1 problem(s)" in lines[1]


def test_a_nan_point_cloud_warns_in_one_line(tmp_path):
    scan = tmp_path / "nan.pcd"
    _write_scan(scan, nan=True)
    rc, out, err = _cli("project", scan, "--no-labels", "--out", tmp_path / "views.png")
    assert rc == 0
    assert err == "ipclab project: warning: dropped 1 of 100 points with NaN or infinite coordinates\n"
