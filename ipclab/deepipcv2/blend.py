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
when both or neither are. ipclab follows that intent; ``printed_nesting=True`` reproduces the printed
nesting for comparison.

How the cases are told apart ([BlendRule][ipclab.deepipcv2.blend.BlendRule], ``ipclab online --blend``):

- ``"literal"``: Algorithm 1 as the paper gives it, a hard 0.1 on |steering| (ipclab's reading of the
  nesting above). Near 0.1 the steering jumps between the MLP's, the PID's and their blend from one frame to
  the next: the switching of a hybrid system, with nothing to stop it chattering.
- ``"hysteresis"``: a steering becomes decisive above ``threshold + band`` and stops being so below
  ``threshold - band``; in between it keeps what it was the frame before (a Schmitt trigger), so a steering
  hovering at 0.1 no longer flips the case every frame. Stateful: [Blender][ipclab.deepipcv2.blend.Blender].
- ``"smooth"``: each steering's decisiveness ramps linearly from 0 at ``threshold - band`` to 1 at
  ``threshold + band``, and the MLP's steering weight is the cases' weights (1, 0, beta_00) averaged by
  those ramps: the same cases as ``"literal"`` away from the ramp, a continuous map across it.

The throttle cases (who moves at all) keep the hard 0.1 in every rule: a start or a stop is a decision.
ipclab's departures from the printed algorithm are documented where they are chosen (the README's online
test).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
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
# How Algorithm 1 tells its steering cases apart (BlendRule.kind; module docstring).
BLEND_KINDS = ("literal", "hysteresis", "smooth")
BAND = 0.05  # half-width of the hysteresis or of the smooth ramp around the 0.1 threshold [-]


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
          printed_nesting: bool = False) -> Blend:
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
    printed_nesting : bool
        Reproduce the printed ``if ... if ... else`` nesting (first steering case overwritten) instead of
        the intended ``if ... else if ... else``.
    """
    mlp_st, mlp_th, pid_st, pid_th, (b00, b10, b01, b11) = _checked(
        (mlp_steering, mlp_throttle, pid_steering, pid_throttle), betas, threshold)
    mlp_moves, pid_moves = mlp_th >= threshold, pid_th >= threshold
    if mlp_moves and pid_moves:
        throttle = b01 * mlp_th + b11 * pid_th
        mlp_steers, pid_steers = abs(mlp_st) >= threshold, abs(pid_st) >= threshold
        if mlp_steers and not pid_steers and not printed_nesting:
            return Blend(mlp_st, throttle, BRANCH_BLEND_MLP_STEER)
        if pid_steers and not mlp_steers:
            return Blend(pid_st, throttle, BRANCH_BLEND_PID_STEER)
        return Blend(b00 * mlp_st + b10 * pid_st, throttle, BRANCH_BLEND)
    return _one_or_none(mlp_st, mlp_th, pid_st, pid_th, mlp_moves, pid_moves)


def _checked(values: tuple, betas: Any, threshold: float) -> tuple:
    if len(betas) != 4 or not all(math.isfinite(float(v)) for v in (*values, *betas, threshold)):
        raise ValueError(f"controls, 4 betas and threshold must be finite numbers, got {values}, {betas}, "
                         f"{threshold}")
    return (*(float(v) for v in values), tuple(float(b) for b in betas))


def _one_or_none(mlp_st: float, mlp_th: float, pid_st: float, pid_th: float, mlp_moves: bool,
                 pid_moves: bool) -> Blend:
    """Algorithm 1's cases where at most one throttle is active."""
    if mlp_moves:
        return Blend(mlp_st, mlp_th, BRANCH_MLP)
    if pid_moves:
        return Blend(pid_st, pid_th, BRANCH_PID)
    return Blend(0.0, 0.0, BRANCH_STOP)


@dataclass(frozen=True)
class BlendRule:
    """How Algorithm 1 tells its steering cases apart (module docstring).

    Attributes
    ----------
    kind : str
        ``"literal"`` (the paper's hard threshold), ``"hysteresis"`` or ``"smooth"``.
    threshold : float
        Algorithm 1's 0.1, on throttle and on |steering|.
    band : float
        Half-width of the hysteresis, or of the smooth ramp, around ``threshold`` on |steering|; unused by
        ``"literal"``.
    """

    kind: str = "literal"
    threshold: float = THRESHOLD
    band: float = BAND

    def __post_init__(self) -> None:
        if self.kind not in BLEND_KINDS:
            raise ValueError(f"blend kind must be one of {BLEND_KINDS}, got {self.kind!r}")
        if not (math.isfinite(self.threshold) and self.threshold > 0):
            raise ValueError(f"threshold must be a finite number > 0, got {self.threshold!r}")
        if not (math.isfinite(self.band) and 0 <= self.band < self.threshold):
            raise ValueError(f"band must be finite, >= 0 and below the threshold {self.threshold}, got "
                             f"{self.band!r}")


class Blender:
    """Algorithm 1's blending frame after frame under a [BlendRule][ipclab.deepipcv2.blend.BlendRule]
    (``"hysteresis"`` remembers which steerings were decisive).

    Parameters
    ----------
    betas : Betas or 4 floats
        From [blend_betas][ipclab.deepipcv2.blend.blend_betas].
    rule : BlendRule or str
        A rule, or a kind with the default threshold and band.
    """

    def __init__(self, betas: Betas | tuple[float, float, float, float],
                 rule: BlendRule | str = "literal") -> None:
        self.rule = BlendRule(rule) if isinstance(rule, str) else rule
        if not isinstance(self.rule, BlendRule):
            raise TypeError(f"rule must be a BlendRule or one of {BLEND_KINDS}, got {type(rule).__name__}")
        self.betas = Betas(*(float(b) for b in betas))
        self.reset()

    def reset(self) -> None:
        """Forget which steerings were decisive (start of a drive)."""
        self.decisive = (False, False)  # (MLP, PID), for "hysteresis"

    def __call__(self, mlp_steering: float, mlp_throttle: float, pid_steering: float,
                 pid_throttle: float) -> Blend:
        """One frame: the final (steering, throttle) and the case taken."""
        rule = self.rule
        if rule.kind == "literal":
            return blend(mlp_steering, mlp_throttle, pid_steering, pid_throttle, self.betas, rule.threshold)
        mlp_st, mlp_th, pid_st, pid_th, (b00, b10, b01, b11) = _checked(
            (mlp_steering, mlp_throttle, pid_steering, pid_throttle), self.betas, rule.threshold)
        low, high = rule.threshold - rule.band, rule.threshold + rule.band
        if rule.kind == "hysteresis":
            self.decisive = tuple(abs(x) >= high or (was and abs(x) >= low)
                                  for x, was in zip((mlp_st, pid_st), self.decisive))
        mlp_moves, pid_moves = mlp_th >= rule.threshold, pid_th >= rule.threshold
        if not (mlp_moves and pid_moves):
            return _one_or_none(mlp_st, mlp_th, pid_st, pid_th, mlp_moves, pid_moves)
        throttle = b01 * mlp_th + b11 * pid_th
        if rule.kind == "hysteresis":
            mlp_steers, pid_steers = self.decisive
            if mlp_steers and not pid_steers:
                return Blend(mlp_st, throttle, BRANCH_BLEND_MLP_STEER)
            if pid_steers and not mlp_steers:
                return Blend(pid_st, throttle, BRANCH_BLEND_PID_STEER)
            return Blend(b00 * mlp_st + b10 * pid_st, throttle, BRANCH_BLEND)
        d_mlp, d_pid = (smooth_decisiveness(x, rule.threshold, rule.band) for x in (mlp_st, pid_st))
        only_mlp, only_pid = d_mlp * (1.0 - d_pid), d_pid * (1.0 - d_mlp)
        weight = only_mlp + (1.0 - only_mlp - only_pid) * b00  # the MLP's steering weight
        branch = (BRANCH_BLEND_MLP_STEER if only_mlp >= 0.5 else BRANCH_BLEND_PID_STEER if only_pid >= 0.5
                  else BRANCH_BLEND)
        return Blend(weight * mlp_st + (1.0 - weight) * pid_st, throttle, branch)


def smooth_decisiveness(steering: float, threshold: float = THRESHOLD, band: float = BAND) -> float:
    """How decisive a steering is under the ``"smooth"`` rule: 0 below ``threshold - band``, 1 from
    ``threshold + band``, linear in |steering| between (a hard step at ``threshold`` for ``band`` 0)."""
    x = abs(float(steering))
    if band == 0:
        return float(x >= threshold)
    return min(max((x - threshold + band) / (2.0 * band), 0.0), 1.0)


def blend_controls(mlp_st: float, mlp_th: float, pid_st: float, pid_th: float,
                   betas: Betas | tuple[float, float, float, float], threshold: float = THRESHOLD,
                   printed_nesting: bool = False) -> tuple[float, float]:
    """Algorithm 1's final (steering, throttle); [blend][ipclab.deepipcv2.blend.blend] without the case
    name."""
    out = blend(mlp_st, mlp_th, pid_st, pid_th, betas, threshold, printed_nesting)
    return out.steering, out.throttle
