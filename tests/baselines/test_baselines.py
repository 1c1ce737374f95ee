"""Camera-LiDAR baselines (TransFuser, late fusion): parameter counts against the paper's Table 2 and
torchvision's ResNets, shapes, training, input errors, the camera normalisation, the PIDs and the authors'
LiDAR histogram grid."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import torch

from ipclab.baselines import (
    BaselineController,
    FusionGPT,
    LateFusion,
    LateFusionConfig,
    TransFuser,
    TransFuserConfig,
    normalize_image,
    resnet18,
    resnet34,
)
from ipclab.perception.projection import HistogramConfig, histogram_bev
from ipclab.runs import count_parameters

TRANSFUSER_PAPER = 66_233_922  # Table 2: 66.23M
LATEFUSION_PAPER = 32_644_482  # Table 2: 32.64M


def _inputs(batch: int = 2, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    image = torch.randint(0, 256, (batch, 3, 128, 256), generator=g).float()  # BGR 0-255
    lidar = (torch.randint(0, 6, (batch, 2, 128, 256), generator=g) / 5.0) * (
        torch.rand(batch, 2, 128, 256, generator=g) < 0.05)
    velocity = torch.rand(batch, 2, generator=g) * 5.0
    rp1 = torch.randn(batch, 2, generator=g) + torch.tensor([0.0, 4.0])
    rp2 = torch.randn(batch, 2, generator=g) + torch.tensor([0.0, 8.0])
    return image, lidar, velocity, rp1, rp2


@pytest.fixture(scope="module")
def paper_transfuser():
    return TransFuser(TransFuserConfig.paper(), seed=0).eval()


@pytest.fixture(scope="module")
def paper_latefusion():
    return LateFusion(LateFusionConfig.paper(), seed=0).eval()


# ------------------------------------------------------------------------------------------- ResNets
def test_resnet_counts_match_torchvision():
    # torchvision's published counts: resnet18 11,689,512, resnet34 21,797,672 (1000-class fc)
    assert count_parameters(resnet18()) == 11_689_512
    assert count_parameters(resnet34()) == 21_797_672
    fc = 512 * 1000 + 1000
    assert count_parameters(resnet34(num_classes=None)) == 21_797_672 - fc == 21_284_672
    # 2-channel stem: 64 x (3 - 2) x 7 x 7 = 3,136 fewer weights
    lidar_trunk = resnet18(num_classes=None, in_channels=2)
    assert count_parameters(lidar_trunk) == 11_689_512 - fc - 3_136 == 11_173_376


def test_resnet_names_and_shapes_are_torchvisions():
    state = resnet34().state_dict()
    expected = {
        "conv1.weight": (64, 3, 7, 7),
        "bn1.weight": (64,),
        "bn1.running_mean": (64,),
        "bn1.num_batches_tracked": (),
        "layer1.0.conv1.weight": (64, 64, 3, 3),
        "layer1.2.bn2.bias": (64,),
        "layer2.0.conv1.weight": (128, 64, 3, 3),
        "layer2.0.downsample.0.weight": (128, 64, 1, 1),
        "layer2.0.downsample.1.running_var": (128,),
        "layer3.5.conv2.weight": (256, 256, 3, 3),
        "layer4.0.downsample.0.weight": (512, 256, 1, 1),
        "layer4.2.bn2.weight": (512,),
        "fc.weight": (1000, 512),
        "fc.bias": (1000,),
    }
    for key, shape in expected.items():
        assert tuple(state[key].shape) == shape, key
    # 110 parameter tensors + 36 BatchNorms x 3 buffers (resnet34); 62 + 20 x 3 (resnet18)
    assert len(state) == 218 and len(resnet18().state_dict()) == 122
    assert "layer1.0.downsample.0.weight" not in state  # no shortcut conv where the shape stays


def test_imagenet_weights_load_into_the_image_encoder():
    # a stand-in for torchvision's resnet34 state_dict, fc dropped
    weights = {k: v for k, v in resnet34().state_dict().items() if not k.startswith("fc.")}
    model = LateFusion(LateFusionConfig.paper())
    model.image_encoder.load_state_dict(weights)  # strict: the trunk has exactly these keys
    assert torch.equal(model.image_encoder.layer4[2].conv2.weight, weights["layer4.2.conv2.weight"])


# ------------------------------------------------------------------------------------ parameter counts
def test_transfuser_paper_counts(paper_transfuser):
    m = paper_transfuser
    assert count_parameters(m) == TRANSFUSER_PAPER
    assert count_parameters(m.image_encoder) == 21_284_672
    assert count_parameters(m.lidar_encoder) == 11_173_376
    gpts = [count_parameters(t) for t in m.transformers]
    assert gpts == [96 * c * c + 173 * c for c in (64, 128, 256, 512)] == [404_288, 1_595_008, 6_335_744,
                                                                            25_254_400]
    assert count_parameters(m.join) == 512 * 256 + 256 + 256 * 128 + 128 + 128 * 64 + 64 == 172_480
    assert count_parameters(m.waypoints.decoder) == 3 * (6 * 64 + 64 * 64 + 2 * 64) == 13_824
    assert count_parameters(m.waypoints.output) == 130


def test_latefusion_paper_count(paper_latefusion):
    m = paper_latefusion
    assert count_parameters(m) == LATEFUSION_PAPER == 21_284_672 + 11_173_376 + 172_480 + 13_824 + 130
    assert count_parameters(LateFusion(LateFusionConfig.paper(), seed=0)) == count_parameters(
        LateFusion(LateFusionConfig(join_relu=True)))  # the original's ReLUs change nothing in the count


def test_lite_counts():
    assert count_parameters(TransFuser(TransFuserConfig.lite())) == 913_170
    assert count_parameters(LateFusion(LateFusionConfig.lite())) == 632_370


def test_fusion_gpt_init():
    gpt = FusionGPT(64, n_layer=2)
    assert count_parameters(gpt) == 2 * (12 * 64 * 64 + 13 * 64) + 64 * 64 + 3 * 64 + 2 * 64
    assert not gpt.pos_emb.any()  # positional embedding starts at zero
    linears = [m for m in gpt.modules() if isinstance(m, torch.nn.Linear)]
    weights = torch.cat([m.weight.detach().flatten() for m in linears])
    assert float(weights.std()) == pytest.approx(0.02, rel=0.02)
    assert not any(m.bias.any() for m in linears)


def test_fusion_tokens_are_image_first_row_major():
    gpt = FusionGPT(8, n_head=4, n_layer=1, dropout=0.0).eval()
    for block in gpt.blocks:  # zero the residual branches: the output is ln_f(tokens + pos + vel)
        torch.nn.init.zeros_(block.attn.proj.weight)
        torch.nn.init.zeros_(block.mlp[2].weight)
    image = torch.randn(1, 8, 4, 8)
    lidar = torch.randn(1, 8, 4, 8)
    out_image, out_lidar = gpt(image, lidar, torch.zeros(1, 2))
    ln = torch.nn.functional.layer_norm
    assert torch.allclose(out_image[0, :, 1, 3], ln(image[0, :, 1, 3], (8,)), atol=1e-5)
    assert torch.allclose(out_lidar[0, :, 3, 7], ln(lidar[0, :, 3, 7], (8,)), atol=1e-5)


# ---------------------------------------------------------------------------------------- forward
def test_paper_forward_shapes(paper_transfuser, paper_latefusion):
    x = _inputs(batch=1)
    with torch.no_grad():
        assert paper_transfuser(*x).shape == (1, 4, 2)
        assert paper_latefusion(*x).shape == (1, 4, 2)


def test_lite_forward_attention_and_round_trip():
    model = TransFuser(TransFuserConfig.lite(), seed=3).eval()
    x = _inputs(batch=2)
    model.keep_attention()
    with torch.no_grad():
        out = model(*x)
    assert out.shape == (2, 4, 2) and torch.isfinite(out).all()
    maps = model.attention_maps()
    assert len(maps) == 4 and maps[0][0].shape == (2, 4, 64, 64)
    assert torch.allclose(maps[3][0].sum(-1), torch.ones(2, 4, 64))  # softmax rows
    data = json.loads(json.dumps(model.to_dict()))
    assert data["model"] == "transfuser" and data["anchors"] == [4, 8]
    again = TransFuser.from_dict(data, model.state_dict()).eval()
    with torch.no_grad():
        assert torch.equal(again(*x), out)
    with pytest.raises(ValueError, match="'transfuser' config, expected 'latefusion'"):
        LateFusion.from_dict(data)
    assert torch.equal(TransFuser(TransFuserConfig.lite(), seed=3).join[0].weight, model.join[0].weight)


def test_latefusion_ignores_velocity_and_normalises_once():
    model = LateFusion(LateFusionConfig.lite(), seed=1).eval()
    image, lidar, velocity, rp1, rp2 = _inputs(batch=2)
    with torch.no_grad():
        a = model(image, lidar, velocity, rp1, rp2)
        b = model(image, lidar, None, rp1, rp2)
        fused = model.image_encoder(normalize_image(image)) + model.lidar_encoder(lidar)
        assert torch.allclose(model.features(image, lidar), fused)
    assert torch.equal(a, b)
    assert LateFusion.from_dict(model.to_dict()).config == model.config


@pytest.mark.parametrize("cls, config", [(TransFuser, TransFuserConfig.lite()),
                                         (LateFusion, LateFusionConfig.lite())])
def test_lite_trains(cls, config):
    torch.manual_seed(0)
    model = cls(config, seed=0).train()
    x = _inputs(batch=4, seed=1)
    target = torch.tensor([[0.0, 1.0], [0.0, 2.0], [0.2, 3.0], [0.4, 4.0]]).expand(4, 4, 2)
    optimizer = torch.optim.AdamW(model.parameters(), lr=1e-3, weight_decay=1e-3)
    losses = []
    for _ in range(5):
        loss = (model(*x) - target).abs().mean()  # the authors' L1 waypoint loss
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        losses.append(loss.item())
    assert losses[-1] < 0.8 * losses[0], losses


# ------------------------------------------------------------------------------------------ errors
@pytest.mark.parametrize("index, bad, message", [
    (0, torch.zeros(1, 3, 720, 1280), r"image must have shape \(1, 3, 128, 256\), got \(1, 3, 720, 1280\)"),
    (0, torch.zeros(3, 128, 256), r"shape \(B, 3, 128, 256\) \(BGR, 0-255\), got \(3, 128, 256\)"),
    (1, torch.zeros(1, 1, 128, 256), r"lidar must have shape \(1, 2, 128, 256\), got \(1, 1, 128, 256\)"),
    (2, torch.zeros(1, 1), r"velocity must have shape \(1, 2\) like the image's batch, got \(1, 1\)"),
    (3, torch.zeros(2, 2), r"rp1 must have shape \(1, 2\) like the image's batch, got \(2, 2\)"),
    (4, torch.full((1, 2), math.nan), "rp2 contains NaN"),
])
def test_bad_inputs(index, bad, message):
    model = TransFuser(TransFuserConfig.lite(), seed=0)
    x = list(_inputs(batch=1))
    x[index] = bad
    with pytest.raises(ValueError, match=message):
        model(*x)


def test_bad_configs():
    with pytest.raises(ValueError, match="normalize must be one of"):
        TransFuserConfig(normalize="rgb")
    with pytest.raises(ValueError, match="divisible by n_head"):
        TransFuserConfig(width=18)
    with pytest.raises(TypeError, match="TransFuserConfig"):
        TransFuser(LateFusionConfig.lite())


# ------------------------------------------------------------------------------------ normalisation
def test_normalisation_quirk_and_corrected_form():
    pixel = torch.tensor([255.0, 0.0, 128.0]).view(1, 3, 1, 1)  # B = 255, G = 0, R = 128 (BGR)
    authors = normalize_image(pixel, "authors").flatten().tolist()
    # channel c of the BGR 0-255 value with the RGB statistics of index c, no / 255
    assert authors == pytest.approx([(255 - 0.485) / 0.229, (0 - 0.456) / 0.224, (128 - 0.406) / 0.225])
    assert authors[0] == pytest.approx(1111.41, abs=0.01)
    imagenet = normalize_image(pixel, "imagenet").flatten().tolist()
    # RGB order, / 255, each colour with its own mean and std
    assert imagenet == pytest.approx([(128 / 255 - 0.485) / 0.229, (0 - 0.456) / 0.224, (1 - 0.406) / 0.225])
    assert imagenet == pytest.approx([0.07406, -2.03571, 2.64000], abs=1e-5)
    with pytest.raises(ValueError, match="normalize must be one of"):
        normalize_image(pixel, "none")


# --------------------------------------------------------------------------------------------- PIDs
def test_controller_hand_values():
    ctl = BaselineController()
    wp = np.array([[-0.1, 0.5], [-0.2, 1.0], [-0.3, 1.5], [-0.4, 2.0]])
    wheels = np.array([4.0, 4.0])  # 4 rad/s x 0.15 m = 0.6 m/s
    e = (math.degrees(math.atan2(0.75, -0.15)) - 90.0) * 0.075  # aim (-0.15, 0.75): 101.31 deg
    assert e == pytest.approx(0.848245, abs=1e-6)  # 11.30993 deg = atan(0.2) x 0.075
    v = 1.75 * math.hypot(0.1, 0.5) - 0.6  # desired 0.892328 m/s
    first = ctl.step(wp, wheels)
    # window of 15 starting at zeros: integral = e / 15, derivative = e - 0
    assert first.angle == pytest.approx(101.309932, abs=1e-6)
    assert first.steering == pytest.approx(0.5 * e + 0.25 * e / 15 + 0.15 * e)
    assert first.steering == pytest.approx(0.565497, abs=1e-6)
    assert first.throttle == pytest.approx(1.5 * v + 0.25 * v / 15 + 0.5 * v)
    assert first.throttle == pytest.approx(0.589529, abs=1e-6)
    second = ctl.step(wp, wheels)  # same error: integral 2e / 15, derivative 0
    assert second.steering == pytest.approx(0.5 * e + 0.25 * 2 * e / 15)
    assert second.throttle == pytest.approx(1.5 * v + 0.25 * 2 * v / 15)
    fast = ctl.step(wp, np.array([10.0, 10.0]))  # 1.5 m/s > desired: throttle clipped to 0 -> both 0
    assert fast.stopped and fast.steering == 0.0 and fast.throttle == 0.0
    ctl.reset()
    assert ctl.run(wp[None], wheels[None])[0] == pytest.approx([first.steering, first.throttle])


def test_controller_clips_and_saturates():
    ctl = BaselineController()
    far = ctl.step(np.array([[-3.0, -0.5], [-3.0, -1.5]]), np.zeros(2))  # aim behind and to the left
    assert far.angle == 0.0 and far.heading_error == -90.0  # the authors' clip: full right
    assert far.steering == -1.0 and far.throttle == 1.0  # 1.75 m/s desired: 1.5 x 1.75 + ... > 1
    wrapped = BaselineController(clip_angle=False).step(np.array([[-3.0, -0.5], [-3.0, -1.5]]), np.zeros(2))
    # aim (-3, -1): atan2 = -161.57 deg; -161.57 - 90 wraps to +108.43 = 90 + atan(1/3)
    assert wrapped.heading_error == pytest.approx(90.0 + math.degrees(math.atan2(1.0, 3.0)))
    assert wrapped.steering == 1.0  # turns left towards it
    weak = BaselineController().step(np.array([[0.0, 0.01], [0.0, 0.04]]), np.zeros(2))
    # desired 0.0525 m/s: throttle 0.0525 x (1.5 + 0.25 / 15 + 0.5) = 0.106 >= 0.1, so it drives
    assert weak.throttle == pytest.approx(0.0525 * (2.0 + 0.25 / 15)) and not weak.stopped
    with pytest.raises(ValueError, match=r"waypoints must have shape \(K, 2\) with K >= 2, got \(1, 2\)"):
        ctl.step(np.zeros((1, 2)), np.zeros(2))


# ------------------------------------------------------------------------------------ LiDAR histogram
def test_authors_histogram_grid():
    config = HistogramConfig.authors()
    assert config.shape == (128, 256) and config.split_z == 0.0
    points = np.array([
        [0.0, 5.0, -0.5],  # col floor(16 x 256/33) = floor(124.12) = 124; row 127 - floor(3.75 x 16) = 67
        [16.9, 9.2, 0.3],  # col floor(32.9 x 7.7576) = 255; row 127 - floor(7.95 x 16) = 0; above: channel 1
        [-15.95, 1.26, 0.0],  # col floor(0.388) = 0; row 127 - floor(0.16) = 127; z = 0 is "below"
        [1.0, 3.0, 0.1], [1.0, 3.0, 0.2],  # col floor(17 x 7.7576) = 131; row 127 - 28 = 99; two points
        *[[-1.0, 8.0, -1.0]] * 7,  # col floor(15 x 7.7576) = 116; row 127 - 108 = 19; 7 capped at 5
        [0.0, 1.2, 0.0], [0.0, 9.25, 0.0], [17.0, 5.0, 0.0], [-16.01, 5.0, 0.0],  # outside the grid
    ])
    hist = histogram_bev(points, config)
    assert hist.shape == (2, 128, 256)
    expected = np.zeros_like(hist)
    expected[0, 67, 124] = 0.2
    expected[1, 0, 255] = 0.2
    expected[0, 127, 0] = 0.2
    expected[1, 99, 131] = 0.4
    expected[0, 19, 116] = 1.0
    np.testing.assert_array_equal(hist, expected)
    assert HistogramConfig().shape == (256, 256) and HistogramConfig().x_left == -16.0  # default unchanged
