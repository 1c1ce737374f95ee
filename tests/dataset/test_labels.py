"""The ``segmenter`` option: oracle views unchanged, PolarNet views equal a hand projection of its labels,
caches keyed by the checkpoint's bytes, the agent relabels in closed loop, reports say which labels."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import subprocess
import sys

import numpy as np
import pytest
import torch
import yaml

import ipclab
from ipclab.dataset.driving import CACHE_VERSION, DrivingDataset
from ipclab.dataset.labels import ORACLE, Labels, resolve_labels
from ipclab.dataset.layout import sensor_settings
from ipclab.perception.projection import ProjectionConfig, project_bev, project_views
from ipclab.perception.scans import ego_to_kitti, kitti_to_ego, load_scan, read_pcd
from ipclab.polarnet.checkpoint import POLARNET_FORMAT, POLARNET_FORMAT_VERSION
from ipclab.polarnet.network import PolarNet
from ipclab.polarnet.presets import PolarNetConfig
from ipclab.polarnet.segment import Segmenter, segment_dataset
from ipclab.polarnet.voxel import PolarGrid
from ipclab.runs import save_checkpoint

SEG_BOTH = "checkpoints/seg_both/best.pt"  # bundled lite DeepIPCv2 (segmentation, both views)


def tiny_polarnet(seed: int) -> PolarNet:
    """A randomly initialised PolarNet small enough to label a scan in milliseconds."""
    torch.manual_seed(seed)
    config = PolarNetConfig(grid=PolarGrid(size=(16, 16, 4)), point_channels=(8,), point_features=8,
                            compressed=4, unet_channels=(4, 4, 4, 4, 4), dropblock_prob=0.0)
    return PolarNet(config).eval()


def write_polarnet(path, seed: int):
    model = tiny_polarnet(seed)
    save_checkpoint(path, {"format": POLARNET_FORMAT, "version": POLARNET_FORMAT_VERSION, "kind": "weights",
                           "model_config": model.config.to_dict(), "model_state": model.state_dict(),
                           "epoch": 0, "history": []})
    return path


@pytest.fixture(scope="module")
def tiny_ckpts(tmp_path_factory):
    folder = tmp_path_factory.mktemp("polarnet")
    return write_polarnet(folder / "a.pt", 1), write_polarnet(folder / "b.pt", 2)


# ------------------------------------------------------------------------------------------ resolution
def test_resolve_labels_reads_every_form_of_the_option(tiny_ckpts):
    assert resolve_labels(None).oracle and resolve_labels("oracle").key == ORACLE
    assert resolve_labels().to_dict() == {"labels": "oracle"}
    labels = resolve_labels(tiny_ckpts[0])
    digest = hashlib.sha256(tiny_ckpts[0].read_bytes()).hexdigest()  # the file's bytes, by hashlib
    assert labels.to_dict() == {"labels": "polarnet", "checkpoint": str(tiny_ckpts[0]), "sha256": digest}
    assert labels.key == f"polarnet-{digest}" and resolve_labels(labels) is labels
    in_memory = resolve_labels(Segmenter(tiny_polarnet(1)))
    other = resolve_labels(Segmenter(tiny_polarnet(2)))
    assert in_memory.checkpoint is None and in_memory.sha256 != other.sha256
    assert labels.classify(np.zeros((0, 4), np.float32)).shape == (0,)  # a scan that hit nothing
    with pytest.raises(RuntimeError, match="no segmenter"):
        Labels().classify(np.ones((3, 4)))


def test_bad_segmenters_are_one_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="segmenter checkpoint not found: .*nope.pt"):
        resolve_labels(tmp_path / "nope.pt")
    with pytest.raises(ValueError, match="must be 'oracle' or a PolarNet checkpoint: .*not a PolarNet"):
        resolve_labels(SEG_BOTH)  # a DeepIPCv2 checkpoint
    with pytest.raises(ValueError, match="got int"):
        resolve_labels(3)


# --------------------------------------------------------------------------------------------- dataset
def test_oracle_views_are_todays(synthetic_root, tmp_path):
    default = DrivingDataset(synthetic_root, "test", cache_dir=tmp_path, progress=False)
    oracle = DrivingDataset(synthetic_root, "test", cache_dir=tmp_path, progress=False, segmenter="oracle")
    assert oracle.built == 0 and oracle.cache_key == default.cache_key
    # the cache key as it was computed before the option existed (no labels in the payload)
    payload = {"projection": dataclasses.asdict(ProjectionConfig()), "inputs": "seg",
               "version": CACHE_VERSION, "ipclab": ipclab.__version__}
    assert default.cache_key == hashlib.sha1(json.dumps(payload, sort_keys=True, default=repr).encode()
                                             ).hexdigest()[:16]
    sample = oracle.samples[3]
    rec = sample.recording
    scan = load_scan(rec.pcd_path(sample.frame), rec.lidseg_path(sample.frame))
    views = project_views(scan.points, scan.classes, "seg", ProjectionConfig())
    np.testing.assert_array_equal(oracle[3]["bev"].numpy(), views.bev)
    np.testing.assert_array_equal(oracle[3]["front"].numpy(), views.front)


def test_polarnet_views_equal_a_projection_of_its_labels(synthetic_root, tiny_ckpts, tmp_path):
    data = DrivingDataset(synthetic_root, "test", cache_dir=tmp_path, progress=False, segmenter=tiny_ckpts[0])
    sample = data.samples[5]
    rec = sample.recording
    sensor = read_pcd(rec.pcd_path(sample.frame))  # by hand: the network on the PCD, then Eq. 1-6
    with torch.no_grad():
        classes = Segmenter(tiny_polarnet(1))(sensor)
    views = project_views(kitti_to_ego(sensor), classes, "seg", ProjectionConfig())
    np.testing.assert_array_equal(data[5]["bev"].numpy(), views.bev)
    np.testing.assert_array_equal(data[5]["front"].numpy(), views.front)
    oracle = load_scan(rec.pcd_path(sample.frame), rec.lidseg_path(sample.frame)).classes
    assert (classes != oracle).any()  # a random network: the two label sets differ, so the test bites
    assert not np.array_equal(data[5]["bev"].numpy(),
                              project_bev(kitti_to_ego(sensor), oracle, "seg", ProjectionConfig()))


def test_cache_is_keyed_by_the_checkpoint_bytes(synthetic_copy, tiny_ckpts, tmp_path):
    cache = tmp_path / "cache"
    a = DrivingDataset(synthetic_copy, "test", cache_dir=cache, progress=False, segmenter=tiny_ckpts[0])
    b = DrivingDataset(synthetic_copy, "test", cache_dir=cache, progress=False, segmenter=tiny_ckpts[1])
    oracle = DrivingDataset(synthetic_copy, "test", cache_dir=cache, progress=False)
    assert len({a.cache_key, b.cache_key, oracle.cache_key}) == 3
    assert a.built == b.built == oracle.built == 2 * len(a) > 0  # two views per frame, each set its own
    folders = sorted(p.name for p in cache.glob("proj-*"))
    assert folders == sorted(f"proj-{d.cache_key}" for d in (a, b, oracle))
    assert DrivingDataset(synthetic_copy, "test", cache_dir=cache, progress=False,
                          segmenter=tiny_ckpts[0]).built == 0  # same file: reused
    moved = write_polarnet(tmp_path / "a.pt", 3)  # a changed checkpoint under a path already used
    first = DrivingDataset(synthetic_copy, "test", cache_dir=cache, progress=False, segmenter=moved)
    write_polarnet(moved, 4)
    again = DrivingDataset(synthetic_copy, "test", cache_dir=cache, progress=False, segmenter=moved)
    assert first.built == again.built == 2 * len(a) and first.cache_key != again.cache_key
    assert not np.array_equal(first[0]["bev"].numpy(), again[0]["bev"].numpy())
    # PolarNet needs no lidseg file: a data set without labels still gives views
    for f in synthetic_copy.glob("test_routes/*/*/velodyne/lidseg/*.npy"):
        f.unlink()
    bare = DrivingDataset(synthetic_copy, "test", cache=False, progress=False, segmenter=tiny_ckpts[0])
    np.testing.assert_array_equal(bare[0]["bev"].numpy(), a[0]["bev"].numpy())
    with pytest.raises(FileNotFoundError, match="lidseg"):
        DrivingDataset(synthetic_copy, "test", cache_dir=tmp_path / "c2", progress=False)


def test_replay_with_a_segmenter_needs_no_lidseg(synthetic_copy, tiny_ckpts):
    from ipclab.dataset.layout import list_recordings
    from ipclab.deepipcv2.evaluate import replay_driver, scanned_frames
    from ipclab.deepipcv2.policy import DeepIPCv2Driver

    rec = list_recordings(synthetic_copy, ["test_routes"])[0]
    labelled = replay_driver(DeepIPCv2Driver.from_checkpoint(SEG_BOTH, segmenter=tiny_ckpts[0]), rec)
    for f in rec.path.glob("velodyne/lidseg/*.npy"):
        f.unlink()
    assert scanned_frames(rec, labels=False) == rec.frames()[: len(labelled)]
    assert scanned_frames(rec) == []  # no frame has its classes
    bare = replay_driver(DeepIPCv2Driver.from_checkpoint(SEG_BOTH, segmenter=tiny_ckpts[0]), rec)
    assert [o.steering for o in bare] == [o.steering for o in labelled]  # PolarNet never read them
    with pytest.raises(ValueError, match="no frames with a scan and its lidseg"):
        replay_driver(DeepIPCv2Driver.from_checkpoint(SEG_BOTH), rec)  # the oracle needs its labels


# ------------------------------------------------------------------------------------------- the agent
def test_agent_in_closed_loop_projects_predicted_labels(tiny_ckpts):
    from ipclab.deepipcv2.policy import DeepIPCv2Driver
    from ipclab.online.routes import online_routes
    from ipclab.online.spec import DriverSpec, load_driver
    from ipclab.sim.env import CampusEnv
    from ipclab.sim.world import World

    driver, _ = load_driver(DriverSpec("checkpoint", SEG_BOTH, segmenter=str(tiny_ckpts[0])), keep_bev=True)
    assert isinstance(driver, DeepIPCv2Driver) and driver.labels.key == resolve_labels(tiny_ckpts[0]).key
    env = CampusEnv(World.generate("test", 0))
    route = online_routes(0, length=25.0)[0].route
    obs = env.reset(route, "noon", 0)
    driver.start_route(*route.gnss(), env)
    for _ in range(3):
        action = driver.act(obs)
        with torch.no_grad():
            # the sensor frame in the scan's own float32: PolarNet bins in the scan's dtype (polarnet.voxel)
            predicted = Segmenter(tiny_polarnet(1))(ego_to_kitti(np.asarray(obs.points)))
        expected = project_bev(obs.points, predicted, "seg", driver.projection)
        np.testing.assert_array_equal(action.bev, expected)
        assert not np.array_equal(action.bev, project_bev(obs.points, obs.classes, "seg",
                                                          driver.projection))
        obs = env.step(action.steering, action.throttle)
    oracle, _ = load_driver(DriverSpec("checkpoint", SEG_BOTH), keep_bev=True)
    assert oracle.labels.oracle
    assert DriverSpec("checkpoint", SEG_BOTH, mode="mlp", segmenter="x.pt").label == \
        "seg_both (mlp only, PolarNet labels)"
    with pytest.raises(ValueError, match="segmenter applies to a checkpoint"):
        DriverSpec("expert", segmenter="x.pt")


def test_online_test_records_and_keys_the_labels(tiny_ckpts, tmp_path):
    from ipclab._hash import import_closure
    from ipclab.online.campaign import ONLINE_ROOTS, run_online
    from ipclab.online.spec import DriverSpec

    kw = dict(routes=(0,), conditions=("noon",), runs=1, route_length=20.0, progress=False, figures=False,
              animation=False)
    rep = run_online(DriverSpec("checkpoint", SEG_BOTH, segmenter=str(tiny_ckpts[0])), tmp_path / "a", **kw)
    manifest = yaml.safe_load((tmp_path / "a" / "online.yml").read_text())
    assert manifest["labels"] == resolve_labels(tiny_ckpts[0]).to_dict()
    assert json.loads((tmp_path / "a" / "summary.json").read_text())["settings"]["labels"]["sha256"] == \
        resolve_labels(tiny_ckpts[0]).sha256
    assert any("PolarNet" in n for n in rep.notes)
    with pytest.raises(FileExistsError, match="driver, labels"):  # other labels: these drives are not reused
        run_online(DriverSpec("checkpoint", SEG_BOTH, segmenter=str(tiny_ckpts[1])), tmp_path / "a", **kw)
    # every module a drive with a segmenter imports keys the fingerprint
    code = ("import sys, ipclab.online.drive, ipclab.online.drivers, ipclab.online.spec, ipclab.sim.env; "
            f"from ipclab.dataset.labels import resolve_labels; resolve_labels({str(tiny_ckpts[0])!r}); "
            "print(' '.join(k for k in sys.modules if k.startswith('ipclab')))")
    loaded = set(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                check=True).stdout.split())
    online_code = set(import_closure(*ONLINE_ROOTS))  # what keys the drives: read from the imports
    assert loaded <= online_code, sorted(loaded - online_code)


# ------------------------------------------------------------------------------------ reports and CLI
def test_evaluation_records_the_labels_and_its_cache_keeps_them(trained_run, synthetic_root, tiny_ckpts,
                                                                 tmp_path):
    from ipclab._hash import import_closure
    from ipclab.deepipcv2.evaluate import evaluate_checkpoint
    from ipclab.deepipcv2.metrics import EvaluationResult
    from ipclab.study.offline import EVAL_ROOTS

    assert {f"ipclab.{m}" for m in ("dataset.labels", "polarnet.segment", "polarnet.network",
                                    "polarnet.voxel")} <= set(import_closure(*EVAL_ROOTS))
    kw = dict(cache_dir=tmp_path / "cache", progress=False)
    oracle = evaluate_checkpoint(trained_run / "best.pt", synthetic_root, **kw)
    polar = evaluate_checkpoint(trained_run / "best.pt", synthetic_root, segmenter=tiny_ckpts[0], **kw)
    assert oracle.labels == {"labels": "oracle"} and "Per-point classes: oracle" in oracle.to_markdown()
    assert polar.labels["sha256"] == resolve_labels(tiny_ckpts[0]).sha256
    assert polar.labels["sha256"] in polar.to_markdown()
    assert not np.array_equal(oracle.waypoints, polar.waypoints)
    polar.dump(tmp_path / "entry")
    back = EvaluationResult.load(tmp_path / "entry")
    assert back.labels == polar.labels and np.array_equal(back.errors, polar.errors)


def test_reproduce_keys_its_cache_and_records_the_labels(trained_run, synthetic_root, tiny_ckpts, tmp_path):
    import shutil

    from ipclab.study.offline import reproduce

    folder = tmp_path / "checkpoints" / "seg_both"  # the lite run trained seg inputs on both views
    shutil.copytree(trained_run, folder)
    kw = dict(variants=["seg_both"], frames=0, progress=False, cache_dir=tmp_path / "proj")
    out = tmp_path / "report"
    polar = reproduce(folder.parent, synthetic_root, out, segmenter=tiny_ckpts[0], **kw)
    oracle = reproduce(folder.parent, synthetic_root, out, **kw)
    assert len(list((out / ".cache").glob("seg_both-*.json"))) == 2  # one cache entry per labels
    assert polar.settings["labels"] == resolve_labels(tiny_ckpts[0]).to_dict()
    assert oracle.settings["labels"] == {"labels": "oracle"}
    assert polar.results["seg_both"].labels["sha256"] == resolve_labels(tiny_ckpts[0]).sha256
    again = reproduce(folder.parent, synthetic_root, out, segmenter=tiny_ckpts[0], **kw)  # from the cache
    np.testing.assert_array_equal(again.results["seg_both"].errors, polar.results["seg_both"].errors)
    assert json.loads((out / "versions.json").read_text())["evaluation"]["labels"]["labels"] == "polarnet"
    assert "per-point classes: PolarNet" in (out / "README.md").read_text()
    with pytest.raises(ValueError, match="oracle labels"):
        reproduce(folder.parent, synthetic_root, out, segmenter=tiny_ckpts[0], write_reference=True, **kw)
    from ipclab.study.variants import evaluation_dataset, load_variant

    run = load_variant(folder.parent, "seg_both")  # the report's figures draw the views that were scored
    drawn = evaluation_dataset(run, synthetic_root, cache_dir=tmp_path / "proj", segmenter=tiny_ckpts[0])
    assert drawn.labels.key == resolve_labels(tiny_ckpts[0]).key
    assert evaluation_dataset(run, synthetic_root, cache_dir=tmp_path / "proj").labels.oracle


def _one_line_error(capsys, argv) -> str:
    from ipclab.cli import main

    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    return err


@pytest.mark.parametrize("command", [
    ["evaluate", "--checkpoint", SEG_BOTH, "--data", "data_samples/campus_test"],
    ["online", "--checkpoint", SEG_BOTH, "--quick"],
    ["reproduce"],
])
def test_cli_refuses_a_bad_segmenter_in_one_line(capsys, tmp_path, command):
    err = _one_line_error(capsys, [*command, "--segmenter", str(tmp_path / "missing.pt"),
                                   *(["--out", str(tmp_path / "o")] if command[0] != "evaluate" else [])])
    assert "segmenter checkpoint not found" in err and not (tmp_path / "o").exists()
    err = _one_line_error(capsys, [*command, "--segmenter", SEG_BOTH,
                                   *(["--out", str(tmp_path / "o")] if command[0] != "evaluate" else [])])
    assert "not a PolarNet checkpoint" in err and not (tmp_path / "o").exists()


def test_cli_refuses_a_segmenter_for_a_driver_without_scans(capsys, tiny_ckpts, tmp_path):
    err = _one_line_error(capsys, ["online", "--driver", "expert", "--segmenter", str(tiny_ckpts[0]),
                                   "--out", str(tmp_path / "o")])
    assert "--segmenter applies to a --checkpoint driver" in err


# ------------------------------------------------------------------------------------------- layout
def test_sensor_settings_report_the_labels_ipclab_segment_wrote(synthetic_copy, tiny_ckpts):
    before = sensor_settings(synthetic_copy)
    segment_dataset(synthetic_copy, Segmenter.from_checkpoint(tiny_ckpts[0]), overwrite=True, progress=False)
    after = sensor_settings(synthetic_copy)
    digest = hashlib.sha256(tiny_ckpts[0].read_bytes()).hexdigest()
    assert after["labels"] == "polarnet" and before.get("labels") in (None, "oracle")
    assert after["segmenter"] == {"checkpoint": str(tiny_ckpts[0]), "sha256": digest}
    assert {k: v for k, v in after.items() if k not in ("labels", "segmenter")} == \
        {k: v for k, v in before.items() if k != "labels"}
    (synthetic_copy / ".ipclab" / "segmenter.yml").write_text("- not a mapping\n")
    with pytest.raises(ValueError, match="segmenter manifest"):
        sensor_settings(synthetic_copy)
