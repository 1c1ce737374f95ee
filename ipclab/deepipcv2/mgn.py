"""Multi-task loss (paper Eq. 8) and Modified Gradient Normalization, MGN (paper Sec. III-C).

DeepIPCv2 learns three tasks at once, waypoints (WP), steering (ST) and throttle (TH), with

    L = a0 L_WP + a1 L_ST + a2 L_TH                                             (Eq. 8)

where every L_i is an L1 loss (L_WP averages the 6 waypoint coordinates) and the loss weights a_i are learnt
by MGN, a GradNorm-like rule (Chen et al. 2018; Natan and Miura's compact-perception work). At one shared
layer W (the fusion 1x1 conv of [ipclab.deepipcv2.network.DeepIPCv2][]):

    G_i   = || d(a_i L_i) / dW ||_2               gradient norm of the *weighted* task loss
    G_avg = mean_i G_i
    r_i   = (L_i / L_i(0)) / mean_j (L_j / L_j(0))   relative inverse training rate, L_i(0) at epoch start
    C_i   = G_avg r_i^alpha                         target, held constant (no gradient)
    L_grad = sum_i |G_i - C_i|                      minimised over the a_i only

after which the a_i are rescaled to sum to the number of tasks. A task whose loss falls more slowly than the
others (r_i > 1) is given a larger target gradient, so its weight rises.

The DeepIPCv2 reference script takes G_i on the *unweighted* losses; then G_i does not depend on a_i, L_grad
has no gradient with respect to the weights, and they stay at 1.0. ``MGN(unweighted=True)`` reproduces that
defect for teaching and for the test that guards against it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import torch
import torch.distributed as dist

TASKS = ("waypoints", "steering", "throttle")  # order of the losses and of the weights a0, a1, a2
WEIGHT_FLOOR = 1e-3  # smallest loss weight kept before renormalising; keeps every task in the loss


def multitask_losses(output: Any, target: Any) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The three L1 losses of Eq. 8 (paper Eq. 13-14), averaged over the batch.

    Parameters
    ----------
    output : DeepIPCv2Output or mapping
        ``waypoints`` (B, 3, 2) [m], ``steering`` (B,), ``throttle`` (B,).
    target : mapping or object with the same three fields
        Ground truth of the same shapes (a collated [ipclab.dataset.driving.DrivingDataset][] batch works).

    Returns
    -------
    (L_WP, L_ST, L_TH) : three scalar tensors
        L_WP = mean |wp - wp_gt| over the batch and the 6 coordinates; L_ST, L_TH = mean |. - gt|.
    """
    losses = []
    for name, tail in (("waypoints", (3, 2)), ("steering", ()), ("throttle", ())):
        pred, true = _field(output, name, "output"), _field(target, name, "target")
        true = torch.as_tensor(true, dtype=pred.dtype, device=pred.device)
        if pred.ndim != 1 + len(tail) or tuple(pred.shape[1:]) != tail or true.shape != pred.shape:
            expected = "(B, 3, 2)" if tail else "(B,)"
            raise ValueError(f"{name}: prediction and target must both have shape {expected}, "
                             f"got {tuple(pred.shape)} and {tuple(true.shape)}")
        losses.append((pred - true).abs().mean())
    return losses[0], losses[1], losses[2]


def multitask_loss(losses: Sequence[torch.Tensor], weights: torch.Tensor | Sequence[float]) -> torch.Tensor:
    """Eq. 8: L = sum_i a_i L_i, with ``weights`` a (detached or constant) vector of shape (num_tasks,)."""
    w = torch.as_tensor(weights, dtype=losses[0].dtype, device=losses[0].device).detach()
    if w.shape != (len(losses),):
        raise ValueError(f"weights must have shape ({len(losses)},), got {tuple(w.shape)}")
    return sum(wi * li for wi, li in zip(w, losses))


def _field(obj: Any, name: str, what: str) -> torch.Tensor:
    value = obj[name] if isinstance(obj, Mapping) else getattr(obj, name, None)
    if value is None:
        raise KeyError(f"{what} has no {name!r}")
    return value


class MGN:
    """Learnt loss weights a_i by Modified Gradient Normalization
    ([Conventions: training][conventions-training]).

    Parameters
    ----------
    num_tasks : int
        Number of losses (3 for DeepIPCv2: waypoints, steering, throttle).
    alpha : float
        Restoring-force strength of GradNorm; 1.5 as in the MGN and GradNorm papers.
    lr : float
        Learning rate of the weights' own Adam optimiser. 1e-4, the network's rate (paper Sec. III-C): with
        ~2,000 steps an epoch the weights can move by up to ~0.2 an epoch.
    update_every : int
        Update the weights every this many [backward][ipclab.deepipcv2.mgn.MGN.backward] calls (1 = every
        step). The model is back-propagated on every call.
    unweighted : bool
        Debug flag reproducing the reference defect: G_i on the unweighted L_i, so the weights never move.
    """

    def __init__(self, num_tasks: int = 3, alpha: float = 1.5, lr: float = 1e-4, update_every: int = 1,
                 unweighted: bool = False) -> None:
        if not isinstance(num_tasks, int) or num_tasks < 2:
            raise ValueError(f"num_tasks must be an integer >= 2, got {num_tasks!r}")
        if not (math.isfinite(alpha) and alpha >= 0):
            raise ValueError(f"alpha must be a finite number >= 0, got {alpha!r}")
        if not (math.isfinite(lr) and lr > 0):
            raise ValueError(f"lr must be a finite number > 0, got {lr!r}")
        if not isinstance(update_every, int) or update_every < 1:
            raise ValueError(f"update_every must be an integer >= 1, got {update_every!r}")
        self.num_tasks, self.alpha, self.lr = num_tasks, float(alpha), float(lr)
        self.update_every, self.unweighted = update_every, unweighted
        self._a = torch.ones(num_tasks, requires_grad=True)
        self._optimizer = torch.optim.Adam([self._a], lr=self.lr)
        self.initial_losses: torch.Tensor | None = None  # L_i(0), taken at the first backward of an epoch
        self.steps = 0  # backward calls so far
        self.last_grad_norms: torch.Tensor | None = None  # G_i of the last weight update, (num_tasks,)
        self.last_targets: torch.Tensor | None = None  # C_i of the last weight update, (num_tasks,)
        # Set by the trainer in a multi-process run (ipclab.deepipcv2.distributed): losses and the per-task
        # gradients
        # at W are averaged over the processes, rank 0 updates the a_i and broadcasts them.
        self.distributed = False

    @property
    def weights(self) -> torch.Tensor:
        """The current loss weights a_i, shape (num_tasks,), summing to num_tasks (a copy, no gradient)."""
        return self._a.detach().clone()

    def start_epoch(self) -> None:
        """Forget L_i(0); the next [backward][ipclab.deepipcv2.mgn.MGN.backward] takes its losses as the
        epoch's initial losses."""
        self.initial_losses = None

    def backward(self, losses: Sequence[torch.Tensor], shared: torch.nn.Parameter) -> float:
        """Back-propagate sum_i a_i L_i into the model, then update the a_i by MGN.

        Parameters
        ----------
        losses : sequence of num_tasks scalar tensors
            The task losses L_i of this batch, still attached to the model's graph.
        shared : Parameter
            The shared layer W (``model.shared_layer``), reached by every loss.

        Returns
        -------
        float
            The weighted total sum_i a_i L_i with the weights used for this step (before their update).

        The caller then steps its own optimiser; the weights' optimiser is internal. Gradients already in
        the model's ``.grad`` are accumulated into, as with ``loss.backward()``.
        """
        if len(losses) != self.num_tasks:
            raise ValueError(f"expected {self.num_tasks} losses, got {len(losses)}")
        for i, loss in enumerate(losses):
            if not isinstance(loss, torch.Tensor) or loss.ndim != 0:
                got = tuple(loss.shape) if isinstance(loss, torch.Tensor) else type(loss).__name__
                raise ValueError(f"loss {i} must be a scalar tensor, got {got}")
            if not bool(torch.isfinite(loss)):
                raise ValueError(f"loss {i} ({TASKS[i] if self.num_tasks == 3 else i}) is {loss.item()}")
        detached = torch.stack([loss.detach().float() for loss in losses])
        if self.distributed:  # the whole batch's L_i, the mean of the processes' shares
            dist.all_reduce(detached, op=dist.ReduceOp.SUM)
            detached = detached / dist.get_world_size()
        detached = detached.cpu()
        if self.initial_losses is None:
            self.initial_losses = detached.clamp_min(1e-12)
        update = self.steps % self.update_every == 0
        self.steps += 1
        grads = None
        if update:  # per-task gradients at the shared layer, before the graph is freed
            grads = [torch.autograd.grad(loss, shared, retain_graph=True, allow_unused=True)[0]
                     for loss in losses]
            if any(g is None for g in grads):
                raise ValueError("every loss must depend on the shared layer; one does not")
        a = self._a.detach()
        total = sum(a[i].to(loss.device, loss.dtype) * loss for i, loss in enumerate(losses))
        total.backward()
        if update:
            norms = self._grad_norms(grads)
            if not self.distributed or dist.get_rank() == 0:
                self._update_weights(detached, norms)
            if self.distributed:  # every process takes rank 0's weights
                weights = self._a.detach().to(grads[0].device)
                dist.broadcast(weights, src=0)
                with torch.no_grad():
                    self._a.copy_(weights.cpu())
        return float(total.detach())

    def _grad_norms(self, grads: Sequence[torch.Tensor]) -> torch.Tensor:
        """||dL_i/dW|| per task, (num_tasks,); in a multi-process run of the gradient averaged over them."""
        if not self.distributed:
            return torch.stack([g.detach().float().norm() for g in grads]).cpu()
        flat = torch.stack([g.detach().float().reshape(-1) for g in grads])
        dist.all_reduce(flat, op=dist.ReduceOp.SUM)
        return (flat / dist.get_world_size()).norm(dim=1).cpu()

    def _update_weights(self, losses: torch.Tensor, norms: torch.Tensor) -> None:
        """One MGN step on the a_i. ``losses`` are the L_i, ``norms`` the ||dL_i/dW||, both (num_tasks,)."""
        if self.unweighted:  # the reference defect: G_i = ||dL_i/dW||, no dependence on a_i
            G = norms
        else:  # G_i = ||d(a_i L_i)/dW|| = a_i ||dL_i/dW|| (a_i > 0), differentiable in a_i
            G = self._a * norms
        ratio = losses / self.initial_losses
        r = ratio / ratio.mean()
        target = (G.mean() * r**self.alpha).detach()
        l_grad = (G - target).abs().sum()
        self._optimizer.zero_grad(set_to_none=True)
        if l_grad.requires_grad:
            l_grad.backward()
            self._optimizer.step()
        self.last_grad_norms, self.last_targets = G.detach(), target
        with torch.no_grad():
            self._a.clamp_(min=WEIGHT_FLOOR)
            self._a.mul_(self.num_tasks / self._a.sum())

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to resume: weights, optimiser state, L_i(0), step count and settings."""
        return {
            "weights": self.weights, "optimizer": self._optimizer.state_dict(), "steps": self.steps,
            "initial_losses": None if self.initial_losses is None else self.initial_losses.clone(),
            "num_tasks": self.num_tasks, "alpha": self.alpha, "lr": self.lr,
            "update_every": self.update_every, "unweighted": self.unweighted,
        }

    def load_state_dict(self, state: Mapping[str, Any]) -> None:
        """Restore from [state_dict][ipclab.deepipcv2.mgn.MGN.state_dict]; the settings stored there replace
        this instance's."""
        missing = {"weights", "optimizer", "steps"} - set(state)
        if missing:
            raise KeyError(f"MGN state is missing {sorted(missing)}")
        weights = torch.as_tensor(state["weights"], dtype=torch.float32)
        if weights.ndim != 1 or weights.numel() < 2 or not bool(torch.isfinite(weights).all()):
            raise ValueError(f"MGN weights must be a finite vector of >= 2 tasks, got {weights.tolist()}")
        distributed = self.distributed  # how this run is launched, not part of the state
        self.__init__(weights.numel(), state.get("alpha", self.alpha), state.get("lr", self.lr),
                      state.get("update_every", self.update_every), state.get("unweighted", self.unweighted))
        self.distributed = distributed
        with torch.no_grad():
            self._a.copy_(weights)
        self._optimizer.load_state_dict(state["optimizer"])
        self.steps = int(state["steps"])
        init = state.get("initial_losses")
        self.initial_losses = None if init is None else torch.as_tensor(init, dtype=torch.float32)
