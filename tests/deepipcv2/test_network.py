"""DeepIPCv2 network (SPEC section 7): parameter counts against the paper, shapes, Eq. 7, command heads."""

from __future__ import annotations

import dataclasses
import json

import pytest
import torch
from torch import nn

from ipclab.deepipcv2.network import (
    DeepIPCv2,
    DeepIPCv2Config,
    DeepIPCv2Output,
    conv_taps,
    fold_batchnorm,
    fuse_for_inference,
    receptive_fields,
    shape_trace,
)
from ipclab.runs import count_parameters

PAPER_COUNTS = {"segdep": 5_960_168, "seg": 5_957_768, "dep": 5_912_168}  # SPEC 7; Table 2: 5.96/5.95/5.91M


def _inputs(config: DeepIPCv2Config, batch: int = 2, seed: int = 0, command=None):
    g = torch.Generator().manual_seed(seed)
    c = config.in_channels
    front = (torch.rand(batch, c, *config.front_size, generator=g) < 0.05).float()
    bev = (torch.rand(batch, c, *config.bev_size, generator=g) < 0.05).float()
    rp1, rp2, wheels = (torch.randn(batch, 2, generator=g) for _ in range(3))
    cmd = torch.arange(batch) % 3 if command is None else torch.as_tensor(command)
    return (front if "front" in config.view_names else None, bev if "bev" in config.view_names else None,
            rp1, rp2, wheels, cmd)


@pytest.fixture(scope="module")
def lite():
    return DeepIPCv2(DeepIPCv2Config.lite("segdep"), seed=0)


@pytest.mark.parametrize("inputs", sorted(PAPER_COUNTS))
def test_paper_parameter_counts_match_spec(inputs):
    assert count_parameters(DeepIPCv2(DeepIPCv2Config.paper(inputs))) == PAPER_COUNTS[inputs]


def test_paper_single_view_count_by_hand():
    # One seg encoder: sum over blocks of 2 convs (w + b) and 2 BN (2 C): 81,888 + 124,992 + 498,816 +
    # 1,992,960 = 2,698,656. Fusion conv 384 -> 384 (147,840), linear 384 -> 192 (73,920), GRUCell(8, 192)
    # 3*192*(8+192) + 6*192 = 116,352, waypoint head 18,722, three control heads 56,166.
    expected = 2_698_656 + 147_840 + 73_920 + 116_352 + 18_722 + 56_166
    for views in ("front", "bev"):
        assert count_parameters(DeepIPCv2(DeepIPCv2Config.paper("seg", views))) == expected == 3_111_656


def test_lite_parameter_counts_as_documented():
    assert count_parameters(DeepIPCv2(DeepIPCv2Config.lite("seg"))) == 184_632
    assert count_parameters(DeepIPCv2(DeepIPCv2Config.lite("dep"))) == 181_896
    assert count_parameters(DeepIPCv2(DeepIPCv2Config.lite("segdep"))) == 184_776
    assert count_parameters(DeepIPCv2(DeepIPCv2Config.lite("seg", "bev"))) == 105_824


def test_encoder_shapes_block_by_block():
    cfg = DeepIPCv2Config.paper("seg")
    model = DeepIPCv2(cfg)
    expected = {"bev": [(48, 62, 126), (96, 15, 31), (192, 7, 15), (384, 3, 7)],
                "front": [(48, 30, 127), (96, 15, 31), (192, 7, 15), (384, 3, 7)]}
    x = {"bev": torch.zeros(1, 20, 128, 256), "front": torch.zeros(1, 20, 64, 512)}
    with torch.no_grad():
        for view, encoder in (("bev", model.bev_encoder), ("front", model.front_encoder)):
            h = x[view]
            for block, shape in zip(encoder, expected[view]):
                h = block(h)
                assert tuple(h.shape[1:]) == shape
            assert cfg.encoder_output(view) == (384, 3, 7)
    assert tuple(model.shared_layer.shape) == (384, 768, 1, 1)
    assert model.shared_layer is model.fusion_conv.weight


def test_paper_forward_shapes():
    cfg = DeepIPCv2Config.paper("seg")
    with torch.no_grad():
        out = DeepIPCv2(cfg, seed=0).eval()(*_inputs(cfg, batch=2))
    assert isinstance(out, DeepIPCv2Output)
    assert out.waypoints.shape == (2, 3, 2) and out.steering.shape == (2,) and out.throttle.shape == (2,)
    assert torch.all(out.steering >= -1) and torch.all(out.throttle >= 0)  # ReLU heads: o >= 0


@pytest.mark.parametrize("views", ["front", "bev", "both"])
def test_every_view_variant_runs(views):
    cfg = DeepIPCv2Config.lite("seg", views)
    out = DeepIPCv2(cfg, seed=0)(*_inputs(cfg, batch=3))
    assert out.waypoints.shape == (3, 3, 2)


def test_waypoints_accumulate_eq7(lite):
    # Waypoint head's last weights 0, bias (dx, dy) = (0.5, 1.0): Eq. 7 gives (0.5, 1), (1, 2), (1.5, 3).
    model = DeepIPCv2(lite.config, seed=0)
    with torch.no_grad():
        model.waypoint_head[-1].weight.zero_()
        model.waypoint_head[-1].bias.copy_(torch.tensor([0.5, 1.0]))
        out = model.eval()(*_inputs(model.config, batch=2))
    expected = torch.tensor([[0.5, 1.0], [1.0, 2.0], [1.5, 3.0]]).expand(2, 3, 2)
    torch.testing.assert_close(out.waypoints, expected)


def test_command_selects_its_head(lite):
    # With zero last weights head k outputs relu(bias) = (o0, o1) = (0.1 (k + 1), 0.2 (k + 1)).
    model = DeepIPCv2(lite.config, seed=0).eval()
    with torch.no_grad():
        for k, head in enumerate(model.control_heads):
            head[1].weight.zero_()
            head[1].bias.copy_(torch.tensor([0.1, 0.2]) * (k + 1))
        out = model(*_inputs(model.config, batch=5, command=[2, 0, 1, 1, 2]))
    o0 = torch.tensor([0.3, 0.1, 0.2, 0.2, 0.3])
    torch.testing.assert_close(out.steering, 2 * o0 - 1)  # steering = 2 o0 - 1
    torch.testing.assert_close(out.throttle, 2 * o0)


def test_batched_equals_one_sample_at_a_time(lite):
    model = lite.eval()
    args = _inputs(model.config, batch=4, command=[0, 1, 2, 1])
    with torch.no_grad():
        batched = model(*args)
        for i in range(4):
            single = model(*(a[i:i + 1] for a in args))
            torch.testing.assert_close(single.waypoints[0], batched.waypoints[i], atol=1e-5, rtol=1e-5)
            torch.testing.assert_close(single.steering[0], batched.steering[i], atol=1e-5, rtol=1e-5)


def test_only_the_chosen_head_gets_gradient():
    cfg = dataclasses.replace(DeepIPCv2Config.lite("seg"), control_activation="sigmoid")
    model = DeepIPCv2(cfg, seed=0)  # sigmoid: no dead ReLU can hide the chosen head's gradient
    out = model(*_inputs(model.config, batch=2, command=[1, 1]))
    (out.steering.sum() + out.throttle.sum()).backward()
    grads = [h[0].weight.grad.abs().sum().item() for h in model.control_heads]
    assert grads[0] == 0.0 and grads[2] == 0.0 and grads[1] > 0


def test_fused_inference_matches_eval_mode():
    model = DeepIPCv2(DeepIPCv2Config.lite("segdep"), seed=1)
    args = _inputs(model.config, batch=3)
    with torch.no_grad():  # give BatchNorm non-trivial running statistics
        for seed in range(3):
            model.train()(*_inputs(model.config, batch=3, seed=seed + 10))
    model.eval()
    with torch.no_grad():
        ref = model(*args)
    fused = fuse_for_inference(model)
    assert not any(isinstance(m, nn.BatchNorm2d) for m in fused.modules())
    assert any(isinstance(m, nn.BatchNorm2d) for m in model.modules())  # the original is untouched
    with torch.inference_mode():
        out = fused(*args)
    for a, b in zip(out, ref):
        torch.testing.assert_close(a, b, atol=1e-5, rtol=1e-4)
    with pytest.raises(RuntimeError, match="fused for inference"):
        fused.train()


def test_fold_batchnorm_by_hand():
    conv = nn.Conv2d(1, 1, 1)
    bn = nn.BatchNorm2d(1).eval()
    with torch.no_grad():
        conv.weight.fill_(2.0)
        conv.bias.fill_(1.0)
        bn.running_mean.fill_(3.0)
        bn.running_var.fill_(4.0 - bn.eps)  # sqrt(var + eps) = 2
        bn.weight.fill_(0.5)
        bn.bias.fill_(0.25)
    fused = fold_batchnorm(conv, bn)
    # s = 0.5 / 2 = 0.25: w' = 2 * 0.25 = 0.5, b' = (1 - 3) * 0.25 + 0.25 = -0.25
    assert fused.weight.item() == pytest.approx(0.5)
    assert fused.bias.item() == pytest.approx(-0.25)
    x = torch.randn(1, 1, 4, 4)
    torch.testing.assert_close(fused(x), bn(conv(x)))


def test_channels_last_does_not_change_numbers():
    cfg = DeepIPCv2Config.lite("seg")
    a, b = DeepIPCv2(cfg, seed=2).eval(), DeepIPCv2(cfg, seed=2, channels_last=False).eval()
    args = _inputs(cfg, batch=2)
    with torch.no_grad():
        for x, y in zip(a(*args), b(*args)):
            torch.testing.assert_close(x, y, atol=1e-5, rtol=1e-4)


def test_seed_is_deterministic_and_leaves_global_rng_alone():
    cfg = DeepIPCv2Config.lite("seg")
    torch.manual_seed(123)
    before = torch.rand(1)
    torch.manual_seed(123)
    a, b = DeepIPCv2(cfg, seed=7), DeepIPCv2(cfg, seed=7)
    assert torch.rand(1) == before
    for (ka, va), (kb, vb) in zip(a.state_dict().items(), b.state_dict().items()):
        assert ka == kb and torch.equal(va, vb)
    assert not torch.equal(DeepIPCv2(cfg, seed=8).shared_layer, a.shared_layer)


def test_dict_round_trip_rebuilds_the_model(tmp_path):
    model = DeepIPCv2(DeepIPCv2Config.lite("dep", "front"), seed=3).eval()
    data = json.loads(json.dumps(model.to_dict()))  # plain JSON types only
    path = tmp_path / "m.pt"
    torch.save({"config": model.to_dict(), "state": model.state_dict()}, path)
    saved = torch.load(path, weights_only=True)
    rebuilt = DeepIPCv2.from_dict(saved["config"], saved["state"]).eval()
    assert DeepIPCv2Config.from_dict(data) == model.config
    args = _inputs(model.config, batch=2)
    with torch.no_grad():
        torch.testing.assert_close(rebuilt(*args).waypoints, model(*args).waypoints)


def test_config_errors():
    with pytest.raises(ValueError, match="inputs must be one of"):
        DeepIPCv2Config(inputs="rgb")
    with pytest.raises(ValueError, match="views must be one of"):
        DeepIPCv2Config(views="side")
    with pytest.raises(ValueError, match="same grid"):
        DeepIPCv2Config(front_pools=((2, 2), (2, 4), (2, 2), (2, 2)))
    with pytest.raises(ValueError, match="one entry per block"):
        DeepIPCv2Config(channels=(8, 16, 32))
    with pytest.raises(ValueError, match="unknown DeepIPCv2Config keys"):
        DeepIPCv2Config.from_dict({"inputs": "seg", "colour": 3})
    with pytest.raises(ValueError, match="newer"):
        DeepIPCv2Config.from_dict({"version": 99})


def test_forward_input_errors(lite):
    cfg = lite.config
    front, bev, rp1, rp2, wheels, cmd = _inputs(cfg, batch=2)
    with pytest.raises(ValueError, match=r"bev must have shape \(2, 21, 128, 256\).*got \(2, 21, 64, 512\)"):
        lite(front, front, rp1, rp2, wheels, cmd)
    with pytest.raises(ValueError, match="front must have shape .* got None"):
        lite(None, bev, rp1, rp2, wheels, cmd)
    with pytest.raises(ValueError, match=r"rp2 must have shape \(2, 2\)"):
        lite(front, bev, rp1, rp2[:1], wheels, cmd)
    with pytest.raises(ValueError, match="wheels contains NaN"):
        lite(front, bev, rp1, rp2, torch.full((2, 2), float("nan")), cmd)
    with pytest.raises(ValueError, match="command values must be in 0..2"):
        lite(front, bev, rp1, rp2, wheels, torch.tensor([0, 3]))
    with pytest.raises(ValueError, match="command must be an int64"):
        lite(front, bev, rp1, rp2, wheels, torch.tensor([0.0, 1.0]))
    bad = bev.clone()
    bad[0, 0, 0, 0] = float("inf")
    with pytest.raises(ValueError, match="bev contains NaN or inf"):
        lite(front, bad, rp1, rp2, wheels, cmd)


def test_receptive_fields_by_hand():
    # Front rows: block 1 convs add 8 + 8 to 1 (17), avg 2 adds 1 (18, stride 2); block 2 adds 4*2 twice
    # (34), pool 2 adds 2 (36, stride 4); block 3 adds 2*4 twice (52) and 4 (56, stride 8); block 4: 88 + 8.
    assert receptive_fields(DeepIPCv2Config.paper(), "front") == [(18, 20), (36, 64), (56, 144), (96, 304)]
    assert receptive_fields(DeepIPCv2Config.paper(), "bev")[-1] == (160, 160)
    assert conv_taps(5, 2).tolist() == [-4, -2, 0, 2, 4]
    assert conv_taps(3, 1).tolist() == [-1, 0, 1]


def test_shape_trace_lists_every_stage(lite):
    trace = dict(shape_trace(lite, *_inputs(lite.config, batch=1)))
    assert trace["front block 1"] == (1, 8, 30, 127) and trace["bev block 1"] == (1, 8, 62, 126)
    assert trace["concat"] == (1, 128, 3, 7) and trace["global avg pool + linear = h0"] == (1, 64)
    names = [name for name, _ in shape_trace(lite, *_inputs(lite.config, batch=1))]
    assert names.count("GRU step") == 3 and names.count("waypoint head (dx, dy)") == 3


def test_control_bias_starts_the_heads_alive_and_changes_nothing_else():
    plain = DeepIPCv2(DeepIPCv2Config.lite("segdep"), seed=0)
    biased = DeepIPCv2(DeepIPCv2Config.lite("segdep", control_bias=0.5), seed=0)
    a, b = plain.state_dict(), biased.state_dict()
    assert [k for k in a if not torch.equal(a[k], b[k])] == [f"control_heads.{i}.1.bias" for i in range(3)]
    assert all(torch.equal(head[1].bias, torch.full((2,), 0.5)) for head in biased.control_heads)
    assert "control_bias" not in DeepIPCv2Config.lite().to_dict()  # configs without it read as before
    assert DeepIPCv2Config.from_dict(biased.config.to_dict()).control_bias == 0.5
    # every sample of a batch starts inside the ReLU's live side: steering strictly between -1 and 1
    g = torch.Generator().manual_seed(4)
    x = ((torch.rand(6, 21, 64, 512, generator=g) < 0.01).float(),
         (torch.rand(6, 21, 128, 256, generator=g) < 0.01).float())
    with torch.no_grad():
        route = torch.randn(6, 2), torch.randn(6, 2), torch.rand(6, 2) * 8, torch.arange(6) % 3
        out = biased.eval()(*x, *route)
    assert bool(((out.steering > -1) & (out.steering < 1)).all()) and bool((out.throttle > 0).all())
    with pytest.raises(ValueError, match="control_bias must be a finite number"):
        DeepIPCv2Config.lite(control_bias=float("nan"))
