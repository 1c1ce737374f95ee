"""Algorithm 1's blend rules frame after frame: literal, hysteresis, smooth (ipclab.deepipcv2.blend)."""

from __future__ import annotations

import numpy as np
import pytest

from ipclab.deepipcv2.blend import (
    BRANCH_BLEND,
    BRANCH_BLEND_MLP_STEER,
    BRANCH_BLEND_PID_STEER,
    BRANCH_MLP,
    Blender,
    BlendRule,
    blend,
    smooth_decisiveness,
)
from ipclab.deepipcv2.policy import ControlPolicy

BETAS = (0.7, 0.3, 0.75, 0.25)
MLP_STEERING = 0.02  # the MLP hardly steers: on a straight, the PID's steering decides the case


def branches(rule: BlendRule, pid_steerings) -> list[str]:
    blender = Blender(BETAS, rule)
    return [blender(MLP_STEERING, 0.8, s, 0.9).branch for s in pid_steerings]


def test_literal_is_the_stateless_blend_of_algorithm_1():
    blender = Blender(BETAS, "literal")
    cases = ((0.5, 0.5, 0.05, 0.2), (0.05, 0.5, -0.4, 0.2), (0.3, 0.5, 0.3, 0.5), (0.1, 0.05, 0.2, 0.5))
    for controls in cases:
        assert blender(*controls) == blend(*controls, BETAS)


def test_hysteresis_switches_at_the_outer_thresholds_and_holds_between():
    # |PID steering| around 0.1 with a band of 0.05: decisive from 0.15, no longer below 0.05.
    pid = [0.08, 0.12, 0.16, 0.12, 0.07, 0.04, 0.09, 0.14, 0.155, -0.15, -0.06, -0.049]
    hyst, literal = BRANCH_BLEND_PID_STEER, BRANCH_BLEND
    assert branches(BlendRule("hysteresis"), pid) == [
        literal, literal, hyst, hyst, hyst, literal, literal, literal, hyst, hyst, hyst, literal]
    hard = branches(BlendRule("literal"), pid)
    assert hard == [literal, hyst, hyst, hyst, literal, literal, literal, hyst, hyst, hyst, literal, literal]


def test_a_steering_hovering_at_the_threshold_chatters_only_under_the_hard_rule():
    hover = [0.09, 0.11, 0.09, 0.11, 0.09, 0.11, 0.16, 0.09, 0.11, 0.09]
    changes = {kind: sum(a != b for a, b in zip(x, x[1:]))
               for kind, x in ((k, branches(BlendRule(k), hover)) for k in ("literal", "hysteresis"))}
    assert changes == {"literal": 8, "hysteresis": 1}


def test_hysteresis_state_resets():
    blender = Blender(BETAS, "hysteresis")
    assert blender(MLP_STEERING, 0.8, 0.2, 0.9).branch == BRANCH_BLEND_PID_STEER
    assert blender(MLP_STEERING, 0.8, 0.08, 0.9).branch == BRANCH_BLEND_PID_STEER  # held
    blender.reset()
    assert blender(MLP_STEERING, 0.8, 0.08, 0.9).branch == BRANCH_BLEND


def test_smooth_matches_the_literal_cases_outside_its_ramp_and_is_continuous_across():
    smooth = Blender(BETAS, "smooth")
    cases = ((0.5, 0.5, 0.01, 0.5), (0.01, 0.5, -0.4, 0.5), (0.3, 0.5, 0.3, 0.5), (0.02, 0.5, 0.03, 0.5))
    for controls in cases:
        assert smooth(*controls).steering == pytest.approx(blend(*controls, BETAS).steering)
    # across the ramp 0.05 .. 0.15 of the PID's steering the final steering moves without a jump
    values = [smooth(MLP_STEERING, 0.8, s, 0.9).steering for s in np.linspace(0.0, 0.3, 301)]
    assert np.max(np.abs(np.diff(values))) < 0.01
    hard = [Blender(BETAS, "literal")(MLP_STEERING, 0.8, s, 0.9).steering for s in np.linspace(0.0, 0.3, 301)]
    assert np.max(np.abs(np.diff(hard))) > 0.05  # at 0.1: from 0.7 * 0.02 + 0.3 * 0.1 to 0.1
    # by hand, PID steering 0.1: decisiveness 0.5, MLP's 0 -> MLP weight 0.5 * 0.7 + 0.5 * 0 = 0.35
    assert smooth_decisiveness(0.1) == pytest.approx(0.5)
    out = smooth(MLP_STEERING, 0.8, 0.1, 0.9)
    assert out.steering == pytest.approx(0.35 * MLP_STEERING + 0.65 * 0.1)


def test_the_throttle_cases_keep_the_hard_threshold_in_every_rule():
    for kind in ("hysteresis", "smooth"):
        out = Blender(BETAS, kind)(0.3, 0.5, 0.2, 0.05)
        assert out.branch == BRANCH_MLP and out.steering == 0.3 and out.throttle == 0.5


def test_blend_rules_refuse_nonsense():
    with pytest.raises(ValueError, match="blend kind"):
        BlendRule("fuzzy")
    with pytest.raises(ValueError, match="band"):
        BlendRule("smooth", band=0.2)
    with pytest.raises(ValueError, match="finite"):
        Blender(BETAS, "smooth")(float("nan"), 0.5, 0.0, 0.5)


def test_the_policy_takes_a_rule_and_resets_it():
    policy = ControlPolicy([0.45, 1.09, 1.46], blend="hysteresis")
    assert policy.blender.rule.kind == "hysteresis"
    policy.blender.decisive = (True, True)
    policy.reset()
    assert policy.blender.decisive == (False, False)
    assert BRANCH_BLEND_MLP_STEER  # the case names stay the literal rule's
