"""The first layer's sparse weight gradient and the packed view cache: the same numbers as the dense path."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from ipclab.dataset.driving import DrivingDataset
from ipclab.deepipcv2.sparse import SparseInputConv2d, filled_pixels, sparse_weight_grad
from ipclab.deepipcv2.training import TrainConfig, train


def _sparse_batch(shape, density, seed, signed=False):
    g = torch.Generator().manual_seed(seed)
    x = torch.rand(shape, generator=g)
    if signed:
        x = x * 2 - 1
    x = x * (torch.rand(shape[0], 1, *shape[2:], generator=g) < density)  # whole pixels empty or filled
    return x.contiguous(memory_format=torch.channels_last)


def _dense_grad(x, g, kernel, padding, dilation):
    w = torch.zeros(g.shape[1], x.shape[1], *kernel, requires_grad=True)
    (grad,) = torch.autograd.grad(F.conv2d(x, w, None, 1, padding, dilation), w, g)
    return grad


def test_weight_grad_of_one_point_by_hand():
    # one filled pixel, value 2 in channel 1 at (y, x) = (3, 4); 3x3 kernel, padding 1, dilation 2:
    # tap (ky, kx) sends it to output (3 + 1 - 2 ky, 4 + 1 - 2 kx), so dL/dW[o, 1, ky, kx] = 2 g[o, that]
    x = torch.zeros(1, 2, 6, 7)
    x[0, 1, 3, 4] = 2.0
    out_h, out_w = 6 + 2 - 4, 7 + 2 - 4  # 4 x 5
    g = torch.arange(3 * out_h * out_w, dtype=torch.float32).reshape(1, 3, out_h, out_w) + 1
    grad = sparse_weight_grad(x, g, (3, 3), (1, 1), (2, 2))
    expected = torch.zeros(3, 2, 3, 3)
    for ky in range(3):
        for kx in range(3):
            yo, xo = 3 + 1 - 2 * ky, 4 + 1 - 2 * kx
            if 0 <= yo < out_h and 0 <= xo < out_w:
                expected[:, 1, ky, kx] = 2 * g[0, :, yo, xo]
    assert torch.equal(grad, expected)
    assert expected[0, 1, 1, 1] == 2 * g[0, 0, 2, 3]  # (3 + 1 - 2, 4 + 1 - 2)
    assert int(filled_pixels(x)) == 3 * 7 + 4


@pytest.mark.parametrize("kernel,padding,dilation,signed", [
    ((3, 3), (0, 0), (2, 2), False),  # the lite preset's first layer
    ((5, 5), (3, 3), (2, 2), False),  # the paper preset's
    ((3, 5), (1, 2), (1, 2), True),  # a log-depth-like signed input, unequal sides
])
def test_sparse_grad_equals_the_dense_one(kernel, padding, dilation, signed):
    x = _sparse_batch((3, 5, 20, 40), 0.12, seed=1, signed=signed)
    oh = 20 + 2 * padding[0] - dilation[0] * (kernel[0] - 1)
    ow = 40 + 2 * padding[1] - dilation[1] * (kernel[1] - 1)
    g = torch.randn(3, 4, oh, ow, generator=torch.Generator().manual_seed(2))
    dense = _dense_grad(x, g, kernel, padding, dilation)
    sparse = sparse_weight_grad(x, g, kernel, padding, dilation)
    # the same sum in another order: float32 rounding, about 1e-7 of the largest entry
    assert (sparse - dense).abs().max() <= 1e-5 * dense.abs().max()


def test_layer_is_conv2d_forward_bit_for_bit_and_falls_back_where_it_must():
    torch.manual_seed(0)
    layer = SparseInputConv2d(5, 4, 3, padding=0, dilation=2)
    plain = torch.nn.Conv2d(5, 4, 3, padding=0, dilation=2)
    plain.load_state_dict(layer.state_dict())
    x = _sparse_batch((2, 5, 16, 24), 0.1, seed=3)
    assert torch.equal(layer(x), plain(x))
    layer(x).square().sum().backward()
    plain(x).square().sum().backward()
    assert (layer.weight.grad - plain.weight.grad).abs().max() <= 1e-5 * plain.weight.grad.abs().max()
    assert torch.allclose(layer.bias.grad, plain.bias.grad, rtol=1e-5, atol=0)
    xg = x.clone().requires_grad_(True)  # a gradient for the input: the dense path gives it
    layer(xg).sum().backward()
    assert xg.grad is not None and xg.grad.abs().sum() > 0
    with pytest.raises(ValueError, match="stride 1"):
        SparseInputConv2d(5, 4, 3, stride=2)


def _one_epoch(root, out, monkeypatch, sparse):
    monkeypatch.setattr(SparseInputConv2d, "sparse_grad", sparse)
    config = TrainConfig(preset="lite", max_epochs=1, seed=0)
    return train(root, out, config, progress=False).history[0]


def test_epoch_one_losses_are_the_dense_paths_to_float_tolerance(synthetic_root, tmp_path, monkeypatch):
    dense = _one_epoch(synthetic_root, tmp_path / "dense", monkeypatch, False)
    sparse = _one_epoch(synthetic_root, tmp_path / "sparse", monkeypatch, True)
    keys = [k for k in dense if k.startswith(("train_", "val_", "a_"))]
    for k in keys:
        # the first layer's gradient differs by float32 rounding (1e-7 relative) each step; AdamW divides by
        # the root of the squared gradient and so carries relative differences through, and over an epoch of
        # steps they stay far below 1e-4 of each loss
        assert sparse[k] == pytest.approx(dense[k], rel=1e-4), k


@pytest.mark.parametrize("inputs", ["seg", "dep", "segdep"])
def test_a_batch_is_the_stacked_items_bit_for_bit(synthetic_root, tmp_path, inputs):
    data = DrivingDataset(synthetic_root, "val", inputs=inputs, cache_dir=tmp_path, progress=False)
    indices = [3, 0, len(data) - 1, 3]
    batch = data.batch(indices)
    items = [data[i] for i in indices]
    for key in batch:
        stacked = torch.stack([item[key] for item in items])
        assert torch.equal(batch[key], stacked), key
    assert batch["front"].is_contiguous(memory_format=torch.channels_last)
    # and the cached values are the projection's
    fresh = data.project(data.samples[indices[0]])
    np.testing.assert_array_equal(items[0]["bev"].numpy(), fresh["bev"])
    uncached = DrivingDataset(synthetic_root, "val", inputs=inputs, cache=False, progress=False)
    assert torch.equal(uncached.batch(indices)["front"], batch["front"])
    with pytest.raises(ValueError, match="at least one index"):
        data.batch([])
    with pytest.raises(IndexError, match="out of range"):
        data.batch([len(data)])


def test_packed_cache_is_smaller(synthetic_root, tmp_path):
    data = DrivingDataset(synthetic_root, "val", inputs="segdep", views="front", cache_dir=tmp_path,
                          progress=False)
    files = sorted(tmp_path.glob("proj-*/front/**/*.npz"))
    h, w = 64, 512
    # 20 class bits and a depth-mask bit a pixel, and a float32 a filled pixel, against 21 float32s a pixel
    filled = max(int((data[i]["front"][-1] != 0).sum()) for i in range(len(data)))
    largest = max(f.stat().st_size for f in files)
    assert largest < h * w * 21 / 8 + 4 * filled + 2048 < h * w * 21 * 4 / 10

