"""Algorithm 1's blending of the network's MLP controls with the PIDs' (paper Algorithm 1, lower half;
[Conventions: control][conventions-control]).

[ControlPolicy][ipclab.deepipcv2.policy.ControlPolicy] runs both controllers every frame; this module decides
what is driven. The control weights

    beta_00 = a1 / (a1 + a0),  beta_10 = 1 - beta_00,  beta_01 = a2 / (a2 + a0),  beta_11 = 1 - beta_01

come from the MGN loss weights a0 (waypoints), a1 (steering) and a2 (throttle): the better the network's own
steering was trained relative to its waypoints, the more its steering counts.

Reading the algorithm's nesting. Inside "both throttles >= 0.1" the paper prints ``if ... if ... else``: two
separate ifs. Taken literally, the second if's else overwrites the first branch, so "only the MLP steers
(|MLP_ST| >= 0.1, |PID_ST| < 0.1)" would still end in the blend and the first branch would be dead code.
Its two conditions are mutually exclusive and mirror each other, and the outer chain is ``if / else if /
else if / else``; the intent is an ``else if``: use whichever steering is decisive when only one is, blend
when both or neither are. ipclab follows that intent (``literal=False``); ``literal=True`` reproduces the
printed nesting for comparison.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

THRESHOLD = 0.1  # Algorithm 1: a throttle or |steering| below this counts as "no action"
STEERING_LIMITS = (-1.0, 1.0)  # final steering range, positive = left
THROTTLE_LIMITS = (0.0, 1.0)  # final throttle range

# Which case of Algorithm 1 produced the final control (DriverOutput.branch, PolicyOutput.branch).
BRANCH_BLEND = "blend"  # both throttles and both (or neither) steerings active: beta-weighted
BRANCH_BLEND_MLP_STEER = "blend throttle, MLP steering"  # only the MLP's steering is decisive
BRANCH_BLEND_PID_STEER = "blend throttle, PID steering"  # only the PID's steering is decisive
BRANCH_MLP = "MLP"  # only the MLP throttle is active: the MLP drives
BRANCH_PID = "PID"  # only the PID throttle is active: the PID drives
BRANCH_STOP = "stop"  # neither wants to move
# Which controller drives (ControlPolicy.mode): Algorithm 1's blend, or one of its halves alone (ablations).
MODES = ("blend", "mlp", "pid")


class Betas(NamedTuple):
    """Algorithm 1's control weights beta (MLP weights first)."""

    beta_00: float  # MLP steering weight, a1 / (a1 + a0)
    beta_10: float  # PID steering weight, 1 - beta_00
    beta_01: float  # MLP throttle weight, a2 / (a2 + a0)
    beta_11: float  # PID throttle weight, 1 - beta_01


def blend_betas(loss_weights: Any) -> Betas:
    """Control weights beta from the MGN loss weights (Algorithm 1's notes).

    Parameters
    ----------
    loss_weights : array_like, shape (3,)
        a0 (waypoints), a1 (steering), a2 (throttle); finite, >= 0, with a0 + a1 > 0 and a0 + a2 > 0.

    Returns
    -------
    Betas
        (beta_00, beta_10, beta_01, beta_11). Equal weights (1, 1, 1) give (0.5, 0.5, 0.5, 0.5).
    """
    a = np.asarray(loss_weights, dtype=np.float64)
    if a.shape != (3,):
        raise ValueError(f"loss_weights must have shape (3,) [a0 waypoints, a1 steering, a2 throttle], "
                         f"got {a.shape}")
    if not np.all(np.isfinite(a)) or np.any(a < 0) or a[0] + a[1] <= 0 or a[0] + a[2] <= 0:
        raise ValueError(f"loss_weights must be finite and >= 0 with a0 + a1 > 0 and a0 + a2 > 0, "
                         f"got {a.tolist()}")
    b00 = float(a[1] / (a[1] + a[0]))
    b01 = float(a[2] / (a[2] + a[0]))
    return Betas(b00, 1.0 - b00, b01, 1.0 - b01)


class Blend(NamedTuple):
    """Result of Algorithm 1's blending: the control and the case that produced it (a BRANCH_* name)."""

    steering: float
    throttle: float
    branch: str


def blend(mlp_steering: float, mlp_throttle: float, pid_steering: float, pid_throttle: float,
          betas: Betas | tuple[float, float, float, float], threshold: float = THRESHOLD,
          literal: bool = False) -> Blend:
    """Algorithm 1's MLP/PID blending, with the case taken (see the module docstring on the nesting).

    Parameters
    ----------
    mlp_steering, mlp_throttle : float
        The command MLP's outputs.
    pid_steering, pid_throttle : float
        The PIDs' outputs.
    betas : Betas or 4 floats
        (beta_00, beta_10, beta_01, beta_11) from [blend_betas][ipclab.deepipcv2.blend.blend_betas].
    threshold : float
        0.1 in the paper, on throttle and on |steering|.
    literal : bool
        Reproduce the printed ``if ... if ... else`` nesting (first steering case overwritten) instead of
        the intended ``if ... else if ... else``.
    """
    values = (mlp_steering, mlp_throttle, pid_steering, pid_throttle)
    if len(betas) != 4 or not all(math.isfinite(float(v)) for v in (*values, *betas, threshold)):
        raise ValueError(f"controls, 4 betas and threshold must be finite numbers, got {values}, {betas}, "
                         f"{threshold}")
    mlp_st, mlp_th, pid_st, pid_th = (float(v) for v in values)
    b00, b10, b01, b11 = (float(b) for b in betas)
    mlp_moves, pid_moves = mlp_th >= threshold, pid_th >= threshold
    if mlp_moves and pid_moves:
        throttle = b01 * mlp_th + b11 * pid_th
        mlp_steers, pid_steers = abs(mlp_st) >= threshold, abs(pid_st) >= threshold
        if mlp_steers and not pid_steers and not literal:
            return Blend(mlp_st, throttle, BRANCH_BLEND_MLP_STEER)
        if pid_steers and not mlp_steers:
            return Blend(pid_st, throttle, BRANCH_BLEND_PID_STEER)
        return Blend(b00 * mlp_st + b10 * pid_st, throttle, BRANCH_BLEND)
    if mlp_moves:
        return Blend(mlp_st, mlp_th, BRANCH_MLP)
    if pid_moves:
        return Blend(pid_st, pid_th, BRANCH_PID)
    return Blend(0.0, 0.0, BRANCH_STOP)


def blend_controls(mlp_st: float, mlp_th: float, pid_st: float, pid_th: float,
                   betas: Betas | tuple[float, float, float, float], threshold: float = THRESHOLD,
                   literal: bool = False) -> tuple[float, float]:
    """Algorithm 1's final (steering, throttle); [blend][ipclab.deepipcv2.blend.blend] without the case
    name."""
    out = blend(mlp_st, mlp_th, pid_st, pid_th, betas, threshold, literal)
    return out.steering, out.throttle
