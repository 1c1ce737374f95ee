"""Multi-task loss (Eq. 8) and MGN (SPEC section 8): steps by hand, a lagging task, the reference defect."""

from __future__ import annotations

import pytest
import torch

from ipclab.deepipcv2.mgn import MGN, multitask_loss, multitask_losses
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config, DeepIPCv2Output


def _linear_losses(w: torch.Tensor, scales=(1.0, 2.0, 4.0)):
    """L_i = c_i sum(w): dL_i/dw = c_i (1, ..., 1), so ||dL_i/dw|| = c_i sqrt(n) exactly."""
    return [c * w.sum() for c in scales]


def _lagging_problem(unweighted: bool, steps: int = 150):
    """Three regression heads on one shared layer; task 2 (a noisy nonlinear target) cannot keep up."""
    g = torch.Generator().manual_seed(0)
    x = torch.randn(256, 8, generator=g)
    targets = (x @ torch.randn(8, 1, generator=g), x @ torch.randn(8, 1, generator=g),
               torch.sin(3 * x[:, :1] * x[:, 1:2]) + 0.5 * torch.randn(256, 1, generator=g))
    torch.manual_seed(0)
    shared = torch.nn.Linear(8, 16)
    heads = torch.nn.ModuleList(torch.nn.Linear(16, 1) for _ in range(3))
    opt = torch.optim.Adam([*shared.parameters(), *heads.parameters()], lr=1e-2)
    mgn = MGN(lr=1e-2, unweighted=unweighted)
    history = []
    for _ in range(steps):
        z = torch.relu(shared(x))
        losses = [(h(z) - y).abs().mean() for h, y in zip(heads, targets)]
        opt.zero_grad()
        mgn.backward(losses, shared.weight)
        opt.step()
        history.append(mgn.weights)
    return mgn, torch.stack(history), [loss.item() for loss in losses]


def test_multitask_losses_by_hand():
    out = DeepIPCv2Output(torch.zeros(2, 3, 2), torch.tensor([0.5, -0.5]), torch.tensor([0.2, 0.4]))
    target = {"waypoints": torch.ones(2, 3, 2) * torch.tensor([1.0, 3.0]),
              "steering": torch.tensor([0.0, 0.5]), "throttle": torch.tensor([0.3, 0.4])}
    l_wp, l_st, l_th = multitask_losses(out, target)
    assert l_wp.item() == pytest.approx(2.0)  # mean of |1| and |3| over 6 coordinates x 2 samples
    assert l_st.item() == pytest.approx(0.75)  # (0.5 + 1.0) / 2
    assert l_th.item() == pytest.approx(0.05)  # (0.1 + 0.0) / 2
    total = multitask_loss((l_wp, l_st, l_th), torch.tensor([1.0, 0.5, 2.0]))
    assert total.item() == pytest.approx(2.0 + 0.375 + 0.1)  # Eq. 8


def test_multitask_losses_bad_shapes():
    out = DeepIPCv2Output(torch.zeros(2, 3, 2), torch.zeros(2), torch.zeros(2))
    bad = {"waypoints": torch.zeros(2, 2), "steering": torch.zeros(2), "throttle": torch.zeros(2)}
    with pytest.raises(ValueError, match=r"waypoints: .* must both have shape \(B, 3, 2\)"):
        multitask_losses(out, bad)
    with pytest.raises(KeyError, match="throttle"):
        multitask_losses(out, {"waypoints": torch.zeros(2, 3, 2), "steering": torch.zeros(2)})


def test_first_step_by_hand():
    # n = 4, c = (1, 2, 4): ||dL_i/dw|| = (2, 4, 8), a = 1 so G = (2, 4, 8), G_avg = 14/3; at the first
    # step L = L(0) so r = 1 and C_i = 14/3. dL_grad/da_i = sign(G_i - C_i) ||dL_i/dw|| = (-2, -4, +8);
    # Adam's first step moves each a_i by lr against the sign: a = (1.01, 1.01, 0.99), then rescaled to sum 3.
    w = torch.nn.Parameter(torch.ones(4))
    mgn = MGN(lr=0.01)
    total = mgn.backward(_linear_losses(w), w)
    assert total == pytest.approx(4.0 * (1 + 2 + 4))  # the weighted loss with a = 1
    torch.testing.assert_close(w.grad, torch.full((4,), 7.0))  # d(sum a_i c_i sum w)/dw = sum c_i
    torch.testing.assert_close(mgn.last_grad_norms, torch.tensor([2.0, 4.0, 8.0]))
    torch.testing.assert_close(mgn.last_targets, torch.full((3,), 14 / 3))
    expected = torch.tensor([1.01, 1.01, 0.99]) * 3 / 3.01
    torch.testing.assert_close(mgn.weights, expected, atol=1e-6, rtol=0)
    assert mgn.weights.sum().item() == pytest.approx(3.0)


def test_relative_rate_uses_epoch_start_losses():
    # Second step: losses (4, 8, 16) x s with s = sum(w); the first step's sum was 4. If only task 0 halves,
    # r = (0.5, 1, 1) / mean = (0.6, 1.2, 1.2), so task 0 gets the smallest target.
    w = torch.nn.Parameter(torch.ones(4))
    mgn = MGN(lr=0.01, alpha=1.5)
    mgn.backward(_linear_losses(w), w)
    a = mgn.weights
    mgn.backward([0.5 * (1.0 * w.sum()), 2.0 * w.sum(), 4.0 * w.sum()], w)
    G = a * torch.tensor([1.0, 4.0, 8.0])  # norms: 0.5 * 2, 4, 8
    r = torch.tensor([0.6, 1.2, 1.2])
    torch.testing.assert_close(mgn.last_grad_norms, G)
    torch.testing.assert_close(mgn.last_targets, G.mean() * r**1.5)
    mgn.start_epoch()
    assert mgn.initial_losses is None


def test_lagging_task_weight_rises_and_sum_is_kept():
    mgn, history, final = _lagging_problem(unweighted=False)
    torch.testing.assert_close(history.sum(dim=1), torch.full((len(history),), 3.0))
    assert final[2] > final[0] and final[2] > final[1]  # task 2 lags
    assert mgn.weights[2] > 2.0  # ... so its weight rose from 1
    assert mgn.weights[0] < 0.5 and mgn.weights[1] < 0.5
    assert history[10, 2] < history[-1, 2]  # and kept rising


def test_unweighted_reference_defect_freezes_the_weights():
    # SPEC 8: with G_i on the unweighted losses, L_grad has no gradient in a, and the weights stay at 1.
    # The lagging-task test above would fail under this defect.
    mgn, history, _ = _lagging_problem(unweighted=True, steps=30)
    assert torch.equal(mgn.weights, torch.ones(3))
    assert torch.equal(history, torch.ones(30, 3))


def test_update_every():
    w = torch.nn.Parameter(torch.ones(4))
    mgn = MGN(lr=0.01, update_every=3)
    seen = []
    for _ in range(4):
        mgn.backward(_linear_losses(w), w)
        seen.append(mgn.weights)
    assert not torch.equal(seen[0], torch.ones(3))  # step 0 updates
    assert torch.equal(seen[1], seen[0]) and torch.equal(seen[2], seen[0])  # steps 1, 2 do not
    assert not torch.equal(seen[3], seen[2])  # step 3 does


def test_state_dict_resumes_exactly(tmp_path):
    def run(mgn, w, n):
        for k in range(n):
            mgn.backward(_linear_losses(w, (1.0, 2.0 + 0.1 * k, 4.0 - 0.2 * k)), w)

    w = torch.nn.Parameter(torch.ones(4))
    straight = MGN(lr=0.05)
    run(straight, w, 6)
    first = MGN(lr=0.05)
    run(first, w, 3)
    torch.save(first.state_dict(), tmp_path / "mgn.pt")
    resumed = MGN()
    resumed.load_state_dict(torch.load(tmp_path / "mgn.pt", weights_only=True))
    assert resumed.lr == 0.05 and resumed.steps == 3
    for k in range(3, 6):
        resumed.backward(_linear_losses(w, (1.0, 2.0 + 0.1 * k, 4.0 - 0.2 * k)), w)
    torch.testing.assert_close(resumed.weights, straight.weights)


def test_on_the_real_network():
    model = DeepIPCv2(DeepIPCv2Config.lite("seg", "bev"), seed=0)
    g = torch.Generator().manual_seed(0)
    bev = (torch.rand(2, 20, 128, 256, generator=g) < 0.05).float()
    rp = torch.randn(2, 2, generator=g)
    out = model(None, bev, rp, rp, rp, torch.tensor([0, 2]))
    target = {"waypoints": torch.ones(2, 3, 2), "steering": torch.zeros(2), "throttle": torch.full((2,), 0.5)}
    mgn = MGN(lr=0.01)
    mgn.backward(multitask_losses(out, target), model.shared_layer)
    assert model.shared_layer.grad is not None and model.bev_encoder[0][0].weight.grad is not None
    assert not torch.equal(mgn.weights, torch.ones(3))
    assert mgn.weights.sum().item() == pytest.approx(3.0)


def test_errors():
    w = torch.nn.Parameter(torch.ones(4))
    with pytest.raises(ValueError, match="expected 3 losses, got 2"):
        MGN().backward(_linear_losses(w)[:2], w)
    with pytest.raises(ValueError, match=r"loss 1 \(steering\) is nan"):
        MGN().backward([w.sum(), w.sum() * float("nan"), w.sum()], w)
    with pytest.raises(ValueError, match="scalar"):
        MGN().backward([w, w.sum(), w.sum()], w)
    other = torch.nn.Parameter(torch.ones(1))
    with pytest.raises(ValueError, match="depend on the shared layer"):
        MGN().backward([w.sum(), w.sum(), other.sum()], w)
    with pytest.raises(ValueError, match="update_every"):
        MGN(update_every=0)
    with pytest.raises(ValueError, match="lr must be"):
        MGN(lr=float("nan"))
