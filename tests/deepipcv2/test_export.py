"""ONNX export of the deployment network: ONNX Runtime against PyTorch on bundled frames, the dynamic batch
axis, the metadata, ``ipclab export``'s errors and the driving agent's ONNX backend."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
import torch

from ipclab import cli
from ipclab.dataset.driving import DrivingDataset
from ipclab.deepipcv2.export import (
    FORMAT,
    OPSET,
    OUTPUT_NAMES,
    TOLERANCE,
    OnnxRunner,
    export_checkpoint,
    export_onnx,
    max_deviation,
    read_metadata,
)
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config, fuse_for_inference
from ipclab.deepipcv2.policy import DeepIPCv2Driver
from ipclab.deepipcv2.training import load_checkpoint
from ipclab.perception.scans import load_scan
from ipclab.route.geodesy import local_to_gnss

onnx = pytest.importorskip("onnx")
pytest.importorskip("onnxruntime")

ROOT = Path(__file__).resolve().parents[2]
CHECKPOINT = ROOT / "checkpoints" / "seg_both" / "best.pt"
BUNDLE = ROOT / "data_samples" / "campus_test"
SCANS = ROOT / "data_samples" / "scans"
ORIGIN = (34.7009, 137.4087)
needs_bundle = pytest.mark.skipif(not CHECKPOINT.is_file() or not BUNDLE.is_dir(), reason="no bundle")


@pytest.fixture(scope="module")
def exported(tmp_path_factory) -> Path:
    return export_checkpoint(CHECKPOINT, tmp_path_factory.mktemp("onnx") / "seg_both.onnx")


def _frames(indices: list[int]) -> tuple[torch.Tensor, ...]:
    """Forward arguments for bundled test frames (recorded lidseg views, route points, wheels, command)."""
    ds = DrivingDataset(BUNDLE, "test", inputs="seg", views="both", cache=False,
                        conditions=("noon0", "night0"), progress=False)
    items = [ds[i] for i in indices]
    keys = ("front", "bev", "rp1", "rp2", "wheels", "command")
    return tuple(torch.stack([it[k] for it in items]) for k in keys)


@needs_bundle
def test_onnx_runtime_equals_pytorch_on_bundled_frames(exported):
    model = fuse_for_inference(load_checkpoint(CHECKPOINT).model)
    runner = OnnxRunner(exported)
    # batch 1 and batch 3 through one file (the batch axis is dynamic); the frames' commands are 0, 1, 0,
    # then every frame under a right turn's MLP (the bundle's noon0 and night0 have no right turns)
    for indices, command in (([0], None), ([5, 15, 40], None), ([5, 15, 40], [2, 2, 2])):
        args = _frames(indices)
        if command is not None:
            args = (*args[:5], torch.tensor(command))
        with torch.inference_mode():
            ref = model(*args)
        out = runner(*args)
        for name, r, o in zip(OUTPUT_NAMES, ref, out):
            assert o.shape == r.shape and o.dtype == torch.float32, name
            assert float((o - r).abs().max()) <= TOLERANCE, name
        assert float(ref.waypoints[..., 1].abs().max()) > 0.5  # real predictions, not zeros


@needs_bundle
def test_graph_declares_opset_names_and_a_dynamic_batch(exported):
    graph = onnx.load(str(exported))
    onnx.checker.check_model(graph)
    assert {o.domain: o.version for o in graph.opset_import}[""] == OPSET
    inputs = {i.name: i.type.tensor_type for i in graph.graph.input}
    assert list(inputs) == ["front", "bev", "rp1", "rp2", "wheels", "command"]
    assert [o.name for o in graph.graph.output] == list(OUTPUT_NAMES)
    dims = [[d.dim_param or d.dim_value for d in t.shape.dim] for t in inputs.values()]
    assert dims == [["batch", 20, 64, 512], ["batch", 20, 128, 256], ["batch", 2], ["batch", 2], ["batch", 2],
                    ["batch"]]
    assert inputs["command"].elem_type == onnx.TensorProto.INT64
    assert inputs["front"].elem_type == onnx.TensorProto.FLOAT


@needs_bundle
def test_metadata_names_the_checkpoint(exported):
    meta = read_metadata(exported)
    ckpt = load_checkpoint(CHECKPOINT)
    assert meta["ipclab.format"] == FORMAT and meta["ipclab.opset"] == OPSET
    assert meta["ipclab.checkpoint_sha256"] == hashlib.sha256(CHECKPOINT.read_bytes()).hexdigest()
    assert meta["ipclab.runs"] == "best.pt" and meta["ipclab.epoch"] == ckpt.epoch
    assert DeepIPCv2Config.from_dict(meta["ipclab.deepipcv2.network"]) == ckpt.config
    np.testing.assert_array_equal(meta["ipclab.loss_weights"], ckpt.loss_weights)
    assert meta["ipclab.projection_config"]["bev_rows"] == 128
    assert [i["name"] for i in meta["ipclab.inputs"]][-1] == "command"
    assert OnnxRunner(exported).config == ckpt.config


@pytest.mark.parametrize("inputs, views", [("dep", "bev"), ("segdep", "front")])
def test_single_view_models_export_only_their_view(inputs, views):
    model = DeepIPCv2(DeepIPCv2Config.lite(inputs, views), seed=3).eval()
    runner = OnnxRunner(export_onnx(model))
    assert runner.input_names == (views, "rp1", "rp2", "wheels", "command")
    assert max_deviation(fuse_for_inference(model), runner) <= TOLERANCE
    assert model.training is False and not model.inference_only  # the model itself is left as it was


def test_runner_rejects_bad_inputs_and_foreign_files(tmp_path):
    model = DeepIPCv2(DeepIPCv2Config.lite("dep", "bev"), seed=0).eval()
    runner = OnnxRunner(export_onnx(model, check=False))
    bev, route = torch.zeros(1, 1, 128, 256), torch.zeros(1, 2)
    with pytest.raises(ValueError, match=r"bev must have shape \(1, 1, 128, 256\)"):
        runner(None, torch.zeros(1, 1, 64, 256), route, route, route, torch.tensor([0]))
    with pytest.raises(ValueError, match=r"command values must be in 0..2"):
        runner(None, bev, route, route, route, torch.tensor([3]))
    with pytest.raises(ValueError, match="wheels contains NaN"):
        runner(None, bev, route, route, torch.tensor([[0.0, float("nan")]]), torch.tensor([0]))
    with pytest.raises(ValueError, match=r"rp2 must have shape \(B, 2\)"):
        runner(None, bev, route, torch.zeros(2, 2), route, torch.tensor([0]))
    identity = onnx.helper.make_model(onnx.helper.make_graph(
        [onnx.helper.make_node("Identity", ["x"], ["y"])], "g",
        [onnx.helper.make_tensor_value_info("x", onnx.TensorProto.FLOAT, [1])],
        [onnx.helper.make_tensor_value_info("y", onnx.TensorProto.FLOAT, [1])]),
        opset_imports=[onnx.helper.make_opsetid("", 17)], ir_version=8)  # one any onnxruntime loads
    with pytest.raises(ValueError, match="not an ipclab DeepIPCv2 export"):
        OnnxRunner(identity.SerializeToString())
    (tmp_path / "junk.onnx").write_bytes(b"not a model")
    with pytest.raises(ValueError, match="not a readable ONNX model"):
        OnnxRunner(tmp_path / "junk.onnx")


def _one_error(capsys, argv: list[str]) -> str:
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("ipclab export: error: "), err
    return err


@needs_bundle
def test_cli_writes_and_refuses_to_overwrite(tmp_path, capsys):
    out = tmp_path / "deploy" / "seg_both.onnx"
    assert cli.main(["export", "--checkpoint", str(CHECKPOINT), "--onnx", str(out)]) == 0
    assert "opset 18" in capsys.readouterr().out and out.is_file()
    before = out.read_bytes()
    assert "exists; pass --force" in _one_error(capsys, ["export", "--checkpoint", str(CHECKPOINT),
                                                         "--onnx", str(out)])
    assert out.read_bytes() == before
    assert cli.main(["export", "--checkpoint", str(CHECKPOINT), "--onnx", str(out), "--force"]) == 0
    assert read_metadata(out)["ipclab.checkpoint_sha256"] == read_metadata(before)["ipclab.checkpoint_sha256"]
    assert sorted(p.name for p in out.parent.iterdir()) == ["seg_both.onnx"]  # no temporary file left


def test_cli_errors_are_one_line(tmp_path, capsys):
    ckpt = str(CHECKPOINT)
    assert "checkpoint not found" in _one_error(capsys, ["export", "--checkpoint", str(tmp_path / "no.pt"),
                                                         "--onnx", str(tmp_path / "a.onnx")])
    (tmp_path / "file").write_text("x")
    assert "is a file, not a folder" in _one_error(capsys, ["export", "--checkpoint", ckpt,
                                                            "--onnx", str(tmp_path / "file" / "a.onnx")])
    assert "must be a .onnx file" in _one_error(capsys, ["export", "--checkpoint", ckpt,
                                                         "--onnx", str(tmp_path / "a.pt")])
    (tmp_path / "bad.pt").write_bytes(b"junk")
    assert "not a readable ipclab checkpoint" in _one_error(
        capsys, ["export", "--checkpoint", str(tmp_path / "bad.pt"), "--onnx", str(tmp_path / "b.onnx")])
    assert not list(tmp_path.glob("*.onnx"))


@needs_bundle
def test_agent_onnx_backend_drives_like_torch():
    lat, lon = local_to_gnss(np.array([0.0, 2.0, 6.0, 12.0]), np.array([8.0, 16.0, 24.0, 30.0]), *ORIGIN, 0.0)
    agents = [DeepIPCv2Driver.from_checkpoint(CHECKPOINT, backend=b) for b in ("torch", "onnx")]
    for agent in agents:
        agent.set_route(lat, lon)
    for k, wheels in enumerate(([0.0, 0.0], [4.0, 4.2], [6.0, 5.5])):
        scan = load_scan(SCANS / f"scan_{k:03d}.pcd", SCANS / f"scan_{k:03d}.npy")
        ref, out = (a.step(scan.points, scan.classes, *ORIGIN, 0.1 * k, wheels) for a in agents)
        np.testing.assert_allclose(out.waypoints, ref.waypoints, atol=TOLERANCE, rtol=0)
        for name in ("steering", "throttle", "mlp_steering", "mlp_throttle", "pid_steering", "pid_throttle"):
            assert getattr(out, name) == pytest.approx(getattr(ref, name), abs=TOLERANCE), name
        assert out.branch == ref.branch and out.command == ref.command
    with pytest.raises(ValueError, match="backend must be one of"):
        DeepIPCv2Driver(agents[0].model, [1.0, 1.0, 1.0], backend="tensorrt")


@needs_bundle
def test_agent_bf16_precision_stays_close_to_float32():
    lat, lon = local_to_gnss(np.array([0.0, 2.0, 6.0, 12.0]), np.array([8.0, 16.0, 24.0, 30.0]), *ORIGIN, 0.0)
    agents = [DeepIPCv2Driver.from_checkpoint(CHECKPOINT, mode="mlp", precision=p) for p in ("fp32", "bf16")]
    for agent in agents:
        agent.set_route(lat, lon)
    moved = 0.0
    for k, wheels in enumerate(([0.0, 0.0], [4.0, 4.2], [6.0, 5.5])):
        scan = load_scan(SCANS / f"scan_{k:03d}.pcd", SCANS / f"scan_{k:03d}.npy")
        ref, out = (a.step(scan.points, scan.classes, *ORIGIN, 0.1 * k, wheels) for a in agents)
        # bfloat16 keeps 8 significant bits: a few centimetres on waypoints metres away, ~1e-2 on controls
        np.testing.assert_allclose(out.waypoints, ref.waypoints, atol=0.05, rtol=0)
        assert out.mlp_steering == pytest.approx(ref.mlp_steering, abs=0.02)
        assert out.mlp_throttle == pytest.approx(ref.mlp_throttle, abs=0.02)
        moved = max(moved, float(np.abs(out.waypoints - ref.waypoints).max()))
    assert moved > 0  # it did run in bfloat16
    with pytest.raises(ValueError, match="'bf16' with backend 'torch'"):
        DeepIPCv2Driver(agents[0].model, [1.0, 1.0, 1.0], backend="onnx", precision="bf16")
    with pytest.raises(ValueError, match="precision must be one of"):
        DeepIPCv2Driver(agents[0].model, [1.0, 1.0, 1.0], precision="fp16")
