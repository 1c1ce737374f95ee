"""Tests of ipclab.control.tuning: Ziegler-Nichols against textbook values, reaction curve, loop reports."""

import math

import control as ct
import numpy as np
import pytest

from ipclab.control.pid import PIDGains, StandardPID, WindowPID
from ipclab.control.transfer import closed_loop_report, standard_pid_tf, window_pid_tf
from ipclab.control.tuning import reaction_curve, ultimate_gain, ziegler_nichols, ziegler_nichols_open_loop
from ipclab.control.vehicle import heading_plant, speed_plant

S = ct.tf("s")
TEXTBOOK = 1 / (S + 1) ** 3  # Ku = 8 at w = sqrt(3) (Ogata; Astrom & Hagglund)


def test_ultimate_gain_of_the_textbook_third_order_lag():
    ku, tu = ultimate_gain(TEXTBOOK)
    assert ku == pytest.approx(8.0, rel=1e-9)
    assert tu == pytest.approx(2 * math.pi / math.sqrt(3), rel=1e-9)  # 3.628 s
    assert ultimate_gain(TEXTBOOK).wu == pytest.approx(math.sqrt(3))


def test_closed_loop_at_ku_has_poles_on_the_imaginary_axis():
    ku, _ = ultimate_gain(TEXTBOOK)
    poles = np.sort_complex(ct.feedback(ku * TEXTBOOK, 1).poles())
    # (s + 1)^3 + 8 = 0  ->  s = -3, +-j sqrt(3)
    np.testing.assert_allclose(poles, [-3, -1j * math.sqrt(3), 1j * math.sqrt(3)], atol=1e-8)


@pytest.mark.parametrize("discrete", [False, True])
def test_whill_loops_at_ku_are_marginally_stable(discrete):
    for plant in (heading_plant(discrete=discrete), speed_plant(discrete=discrete)):
        ku, tu = ultimate_gain(plant)
        poles = ct.feedback(ku * plant, 1).poles()
        if discrete:
            edge = poles[np.argmax(np.abs(poles))]
            assert abs(edge) == pytest.approx(1.0, abs=1e-6)
            assert abs(np.angle(edge)) / 0.25 == pytest.approx(2 * math.pi / tu, rel=1e-6)
        else:
            edge = poles[np.argmax(poles.real)]
            assert edge.real == pytest.approx(0.0, abs=1e-6)
            assert abs(edge.imag) == pytest.approx(2 * math.pi / tu, rel=1e-6)


def test_classic_pid_rule_on_the_textbook_example():
    ku, tu = 8.0, 2 * math.pi / math.sqrt(3)
    g = ziegler_nichols(ku, tu, "classic_pid")
    assert (g.kp, g.ti, g.td) == pytest.approx((4.8, tu / 2, tu / 8))
    assert g.ki == pytest.approx(4.8 / 1.8138, rel=1e-4) and g.kd == pytest.approx(4.8 * 0.45345, rel=1e-4)
    expected = {  # Kp, Ti, Td from the published table (Ziegler & Nichols 1942; Pessen 1994)
        "p": (4.0, math.inf, 0.0), "pi": (3.6, tu / 1.2, 0.0), "pd": (6.4, math.inf, tu / 8),
        "pessen_integral": (5.6, 0.4 * tu, 0.15 * tu), "some_overshoot": (8 / 3, tu / 2, tu / 3),
        "no_overshoot": (1.6, tu / 2, tu / 3),
    }
    for rule, (kp, ti, td) in expected.items():
        g = ziegler_nichols(ku, tu, rule)
        assert (g.kp, g.ti, g.td) == pytest.approx((kp, ti, td)), rule
        assert g.ki == pytest.approx(0.0 if math.isinf(ti) else kp / ti)
    with pytest.raises(ValueError, match="unknown Ziegler-Nichols rule 'pidd'"):
        ziegler_nichols(ku, tu, "pidd")


def test_first_order_lag_has_no_ultimate_gain():
    with pytest.raises(ValueError, match="never reaches -180 deg"):
        ultimate_gain(1 / (S + 1))
    with pytest.raises(ValueError, match="SISO"):
        ultimate_gain("plant")


def test_reaction_curve_recovers_fopdt():
    k, l, t_const = 3.0, 2.0, 5.0
    t = np.linspace(0.0, 60.0, 6001)
    lag = ct.step_response(k / (t_const * S + 1), T=t)
    delayed = np.interp(t - l, t, np.squeeze(lag.outputs), left=0.0)  # exact dead time of 2 s
    curve = reaction_curve(ct.TimeResponseData(t, delayed, None, issiso=True))
    assert curve.gain == pytest.approx(k, rel=0.05)
    assert curve.dead_time == pytest.approx(l, rel=0.05)
    assert curve.time_constant == pytest.approx(t_const, rel=0.05)
    tuned = ziegler_nichols_open_loop(curve, "pid")
    assert tuned.kp == pytest.approx(1.2 * t_const / (k * l), rel=0.05)
    assert (tuned.ti, tuned.td) == pytest.approx((2 * l, 0.5 * l), rel=0.05)
    pi = ziegler_nichols_open_loop(curve, "pi")
    assert pi.kp == pytest.approx(0.9 * t_const / (k * l), rel=0.05)
    assert pi.ti == pytest.approx(l / 0.3, rel=0.05)


def test_reaction_curve_tangent_of_third_order_lag_by_hand():
    curve = reaction_curve(TEXTBOOK, final_time=20.0)
    # inflection of 1 - e^-t (1 + t + t^2/2) at t = 2: y = 1 - 5 e^-2, slope = 2 e^-2
    slope = 2 * math.exp(-2)
    assert curve.t_inflection == pytest.approx(2.0, abs=2e-3)
    assert curve.dead_time == pytest.approx(2 - (1 - 5 * math.exp(-2)) / slope, rel=1e-3)  # 0.8055 s
    assert curve.time_constant == pytest.approx(1 / slope, rel=1e-3)  # 3.6945 s
    with pytest.raises(ValueError, match="stable"):
        reaction_curve(1 / S)


def test_discrete_transfer_functions_match_the_controllers():
    errors = np.random.default_rng(3).normal(size=60)
    t = np.arange(60) * 0.25
    gains = PIDGains(0.7, 0.4, 0.2)
    window = WindowPID(gains, 7, error_scale=2.0)
    expected = [window.step(e) for e in errors]
    resp = ct.forced_response(window_pid_tf(gains, 7, 0.25, 2.0), T=t, U=errors)
    np.testing.assert_allclose(np.squeeze(resp.outputs), expected, atol=1e-12)
    standard = StandardPID(PIDGains(1.2, 0.8, 0.3), 0.25, anti_windup="none", derivative_time_constant=0.1)
    expected = [standard.step(e) for e in errors]
    resp = ct.forced_response(standard_pid_tf(PIDGains(1.2, 0.8, 0.3), 0.25, 0.1), T=t, U=errors)
    np.testing.assert_allclose(np.squeeze(resp.outputs), expected, atol=1e-12)


def test_closed_loop_report_by_hand():
    report = closed_loop_report(TEXTBOOK, PIDGains(4.0))
    assert report.stable and report.gain_margin == pytest.approx(2.0, rel=1e-6)  # Ku / Kp = 8 / 4
    # first-order loop: 1 / (s + 2), rise ln 9 / 2, 2% settling ln 50 / 2, no overshoot, no phase crossover
    first = closed_loop_report(1 / (S + 1), PIDGains(1.0))
    assert first.overshoot == pytest.approx(0.0, abs=1e-6)
    assert first.rise_time == pytest.approx(math.log(9) / 2, rel=0.03)
    assert first.settling_time == pytest.approx(math.log(50) / 2, rel=0.03)
    assert math.isinf(first.gain_margin)
    unstable = closed_loop_report(TEXTBOOK, PIDGains(9.0))
    assert not unstable.stable and math.isnan(unstable.overshoot)
