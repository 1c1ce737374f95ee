"""The first convolution of each encoder, with a weight gradient that reads only the filled pixels of a LiDAR
view (a training-speed device; the network it computes is the paper's, Sec. III-A).

A LiDAR projection is mostly empty: on the simulated campus about 14% of the front view's pixels and 8.5% of
the BEV's hold a point (notebook 06 shows why: every other row of the front view is a vacant beam row, and the
BEV thins out with range). In an empty pixel every input channel is 0, so it adds nothing to the gradient of
the first layer's weights,

    dL/dW[o, c, ky, kx] = sum over b, y, x of  g[b, o, y, x] * X[b, c, y - p + ky d, x - p + kx d],

where ``g`` is the gradient at the layer's output, ``p`` its padding and ``d`` its dilation. A dense
convolution's backward pass still visits every pixel of every channel, and on a CPU it is the slowest
operation of a training step (about 40% of the lite network's step, measured by
``benchmarks/bench_training.py``). [SparseInputConv2d][ipclab.deepipcv2.sparse.SparseInputConv2d] sums over
the filled pixels only: it lists them once, gathers the output gradient at each of the kernel's k x k taps
(rows of a zero-padded copy of ``g``, so that taps falling outside the output add exactly 0) and takes one
small matrix product per tap. The forward pass is the dense convolution itself, bit for bit; the gradient
is the same sum taken in another order, so it agrees with the dense one to float32 rounding (a relative
difference of about 1e-6, ``tests/deepipcv2/test_sparse.py``), as two BLAS libraries would.

The layer has no gradient with respect to its input (nothing before the first layer learns), so it takes
this path only when its input needs none, on the CPU, in float32 (not under autocast) and with gradients
enabled; otherwise it is ``nn.Conv2d`` (cuDNN's backward pass is fast enough on a GPU). Its parameters,
``state_dict`` keys and outputs are ``nn.Conv2d``'s, so checkpoints written before it existed load unchanged.
"""

from __future__ import annotations

from typing import Any

import torch
import torch.nn.functional as F
from torch import nn


def filled_pixels(x: torch.Tensor) -> torch.Tensor:
    """Flat indices (into B x H x W, row-major) of the pixels where any channel of ``x`` is non-zero.

    Parameters
    ----------
    x : Tensor, shape (B, C, H, W)
        A batch of views, any memory format.

    Returns
    -------
    Tensor, shape (n,), int64
        Increasing indices b H W + y W + x.
    """
    nhwc = x.permute(0, 2, 3, 1)
    # the sum of |x| over the channels, as one matrix-vector product (a reduction over the short last axis of
    # channels-last memory is several times slower as .any()): > 0 exactly where a channel is non-zero. A
    # view with no negative value (class channels, and log depths beyond 1 m) needs no |.|, which would write
    # a copy of the whole batch
    if bool(x.amin() < 0):
        nhwc = nhwc.abs()
    magnitude = nhwc.reshape(-1, x.shape[1]) @ x.new_ones(x.shape[1])
    return magnitude.nonzero().squeeze(1)


def sparse_weight_grad(x: torch.Tensor, grad_out: torch.Tensor, kernel_size: tuple[int, int],
                       padding: tuple[int, int], dilation: tuple[int, int]) -> torch.Tensor:
    """dL/dW of a stride-1 convolution, summed over the filled pixels of its input only.

    Parameters
    ----------
    x : Tensor, shape (B, C, H, W)
        The convolution's input.
    grad_out : Tensor, shape (B, O, H', W')
        dL/d(output).
    kernel_size, padding, dilation : (int, int)
        The convolution's, (rows, cols); stride 1, one group.

    Returns
    -------
    Tensor, shape (O, C, kh, kw)
        Equal to the dense weight gradient up to float rounding.
    """
    b_, c_, h_, w_ = x.shape
    o_ = grad_out.shape[1]
    (kh, kw), (ph, pw), (dh, dw) = kernel_size, padding, dilation
    filled = filled_pixels(x)
    values = x.permute(0, 2, 3, 1).reshape(-1, c_).index_select(0, filled)  # (n, C)
    # g with a margin of the kernel's reach on every side, so every tap of every input pixel lands on a row
    mh, mw = (kh - 1) * dh, (kw - 1) * dw
    padded = F.pad(grad_out, (mw, mw, mh, mh)).permute(0, 2, 3, 1).contiguous()  # (B, H'+2mh, W'+2mw, O)
    hp, wp = padded.shape[1], padded.shape[2]
    rows = padded.view(-1, o_)
    b, rest = filled // (h_ * w_), filled % (h_ * w_)
    y, xx = rest // w_, rest % w_
    # input pixel (y, x) reaches output (y + p - ky d, x + p - kx d) through tap (ky, kx)
    base = (b * hp + y + ph + mh) * wp + xx + pw + mw
    grad = grad_out.new_empty(kh, kw, o_, c_)
    for ky in range(kh):
        for kx in range(kw):
            taps = rows.index_select(0, base - (ky * dh * wp + kx * dw))  # (n, O)
            torch.mm(taps.t(), values, out=grad[ky, kx])
    return grad.permute(2, 3, 0, 1)


class _SparseWeightGrad(torch.autograd.Function):
    """conv2d forward; backward: the weight gradient over filled pixels, the bias gradient, no input
    gradient."""

    @staticmethod
    def forward(ctx: Any, x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None,
                padding: tuple[int, int], dilation: tuple[int, int]) -> torch.Tensor:
        ctx.save_for_backward(x)
        ctx.conv = (tuple(weight.shape[2:]), padding, dilation, bias is not None)
        return F.conv2d(x, weight, bias, 1, padding, dilation)

    @staticmethod
    def backward(ctx: Any, grad_out: torch.Tensor) -> tuple:
        (x,) = ctx.saved_tensors
        kernel, padding, dilation, has_bias = ctx.conv
        grad_w = None
        if ctx.needs_input_grad[1]:
            grad_w = sparse_weight_grad(x, grad_out, kernel, padding, dilation)
        grad_b = grad_out.sum(dim=(0, 2, 3)) if has_bias and ctx.needs_input_grad[2] else None
        return None, grad_w, grad_b, None, None


class SparseInputConv2d(nn.Conv2d):
    """``nn.Conv2d`` (stride 1, one group, zero padding) whose weight gradient skips the input's empty pixels.

    Used as the first layer of each DeepIPCv2 encoder ([ipclab.deepipcv2.network.Encoder][]); see the module
    docstring. ``sparse_grad = False`` (on the class or an instance) takes the dense gradient everywhere, for
    comparisons.
    """

    sparse_grad = True

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        if self.stride != (1, 1) or self.groups != 1 or self.padding_mode != "zeros" or isinstance(
                self.padding, str):
            raise ValueError("SparseInputConv2d needs stride 1, one group and numeric zero padding, got "
                             f"stride {self.stride}, groups {self.groups}, padding {self.padding!r} "
                             f"({self.padding_mode})")

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if (self.sparse_grad and torch.is_grad_enabled() and self.weight.requires_grad and not x.requires_grad
                and x.device.type == "cpu" and x.dtype == self.weight.dtype == torch.float32
                and not torch.is_autocast_enabled("cpu")):
            return _SparseWeightGrad.apply(x, self.weight, self.bias, self.padding, self.dilation)
        return super().forward(x)
