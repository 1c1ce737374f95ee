"""The steering loop of Algorithm 1's PID branch: identification, margins, weave, design
(ipclab.control.steering_loop), checked against closed forms and closed-loop drives of the WHILL model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ipclab.control.gains import controllers, designed_steering, tuned_steering
from ipclab.control.pid import GAIN_PRESETS, make_controllers
from ipclab.control.steering_loop import (
    TUNED_DESIGN,
    DesignChoice,
    SteeringPlant,
    design_steering_pd,
    identify_steering_plant,
    identify_waypoint_response,
    measure_weave,
    predict_limit_cycle,
    saturation_gain,
    steering_report,
    yaw_rates,
)
from ipclab.control.tracking import track_route
from ipclab.control.transfer import standard_pid_tf, window_pid_tf
from ipclab.control.vehicle import CRUISE_SPEED, DT, VehicleState, step
from ipclab.control.whill import WHILL_C2

STRAIGHT = np.stack([np.zeros(4001), np.arange(4001) * 0.05], axis=1)  # 200 m north
PAPER = GAIN_PRESETS["paper"]


def paper_controller():
    return window_pid_tf(PAPER.steer, PAPER.steer_window, DT, PAPER.steer_error_scale)


def simulated_drive(frames: int = 400, delay: int = 0, seed: int = 0):
    """Steering held per frame (a random staircase), throttle 1: applied steering and yaw rates."""
    rng = np.random.default_rng(seed)
    commands = np.repeat(rng.uniform(-0.6, 0.6, frames // 4 + 1), 4)[:frames]
    w = CRUISE_SPEED / WHILL_C2.wheel_radius
    state, wheels, applied = VehicleState(0.0, 0.0, 0.0, w, w), [], []
    for k in range(frames):
        acting = commands[k - delay] if k >= delay else 0.0
        wheels.append((state.w_l, state.w_r))
        applied.append(commands[k])  # what the log says was asked for; it acts ``delay`` frames later
        state = step(state, acting, 1.0, DT)
    return np.array(applied), yaw_rates(np.array(wheels))


def test_identification_recovers_the_whill_s_yaw_gain_lag_and_delay():
    steering, yaw = simulated_drive()
    found = identify_steering_plant(steering, yaw)
    assert found.plant.delay_frames == 0
    assert found.plant.yaw_gain == pytest.approx(WHILL_C2.max_yaw_rate, rel=1e-6)
    assert found.plant.time_constant == pytest.approx(WHILL_C2.motor_time_constant, rel=1e-6)
    assert found.pole == pytest.approx(math.exp(-DT / 0.6), rel=1e-9)  # a = exp(-dt / tau) = 0.6592
    delayed = identify_steering_plant(*simulated_drive(delay=1))
    assert delayed.plant.delay_frames == 1 and delayed.rms_residual[1] < 1e-9 < delayed.rms_residual[0]
    with pytest.raises(ValueError, match="excite"):
        identify_steering_plant(np.zeros(50), np.zeros(50))


def test_the_sampled_aim_plant_matches_the_closed_form_of_one_held_period():
    import control as ct

    plant = SteeringPlant().aim_tf()
    response = ct.step_response(plant, T=np.arange(0, 3) * DT).outputs.ravel()
    tau, k, v, lookahead = 0.6, 1.0, CRUISE_SPEED, 1.5 * CRUISE_SPEED
    decay = 1 - math.exp(-DT / tau)
    heading = k * (DT - tau * decay)  # int_0^dt K (1 - exp(-t / tau)) dt
    offset = v * k * (DT**2 / 2 - tau * DT + tau**2 * decay)  # int_0^dt v psi(t) dt
    assert response[0] == pytest.approx(0.0, abs=1e-12)
    assert response[1] == pytest.approx(heading + offset / lookahead, rel=1e-9)  # 0.0481 rad
    assert response[1] == pytest.approx(0.04813, abs=5e-5)
    delayed = ct.step_response(SteeringPlant(delay_frames=1, waypoint_gain=0.5).aim_tf(),
                               T=np.arange(0, 3) * DT).outputs.ravel()
    assert delayed[1] == pytest.approx(0.0, abs=1e-12) and delayed[2] == pytest.approx(0.5 * response[1])


def test_the_paper_s_gains_leave_the_loop_a_weave_that_a_drive_shows_at_the_predicted_frequency():
    report = steering_report(paper_controller(), SteeringPlant().aim_tf())
    assert report.report.stable
    assert report.report.phase_margin == pytest.approx(2.67, abs=0.05)  # deg: almost none
    assert report.report.gain_margin == pytest.approx(1.30, abs=0.01)
    assert report.mode.frequency == pytest.approx(0.403, abs=0.002) and report.mode.damping < 0.03
    drive = track_route(*controllers("paper"), route=STRAIGHT, lateral_offset=0.5)
    measured = measure_weave(drive.steering[40:])
    bin_width = 1.0 / (len(drive.steering[40:]) * DT)
    assert abs(measured.frequency - report.mode.frequency) <= bin_width  # 0.401 Hz measured
    assert measured.amplitude > 0.02  # still ringing after 10 s on a straight line, perfect waypoints


def test_the_tuned_pid_follows_perfect_waypoints_without_a_weave_where_the_paper_s_weaves():
    for delay, paper_bound in ((0, 0.02), (1, 0.5)):
        paper = track_route(*controllers("paper"), route=STRAIGHT, lateral_offset=0.5, delay_frames=delay)
        tuned = track_route(*controllers("tuned"), route=STRAIGHT, lateral_offset=0.5, delay_frames=delay)
        settled = slice(80, None)  # after 20 s
        assert measure_weave(tuned.steering[settled]).amplitude < 1e-3
        assert np.max(np.abs(tuned.cross_track[settled])) < 0.01
        assert measure_weave(paper.steering[settled]).amplitude > paper_bound
    # with one frame of delay the paper's loop is unstable in the small: a limit cycle held by the steering
    # limit, about 1 m either side of the lane centre
    paper = track_route(*controllers("paper"), route=STRAIGHT, lateral_offset=0.5, delay_frames=1)
    assert measure_weave(paper.cross_track[80:]).amplitude > 0.5


def test_saturation_describing_function_by_hand():
    assert saturation_gain(0.5) == 1.0
    assert saturation_gain(2.0) == pytest.approx(2 / math.pi * (math.asin(0.5) + 0.5 * math.sqrt(0.75)))
    assert saturation_gain(2.0) == pytest.approx(0.6090, abs=1e-4)
    assert saturation_gain(1e4) == pytest.approx(4 / math.pi * 1e-4, rel=1e-3)  # a relay's 4 / (pi A)


def test_limit_cycle_prediction_satisfies_the_harmonic_balance():
    import control as ct

    plant = SteeringPlant(delay_frames=1, waypoint_gain=0.5).aim_tf()
    controller = paper_controller()
    cycle = predict_limit_cycle(controller, plant)
    assert cycle is not None and cycle.loop_gain > 1
    z = np.exp(1j * 2 * math.pi * cycle.frequency * DT)
    loop = complex(controller(z) * plant(z))
    assert abs(math.degrees(np.angle(loop))) == pytest.approx(180.0, abs=0.1)
    assert saturation_gain(cycle.amplitude) * abs(loop) == pytest.approx(1.0, rel=1e-6)
    assert predict_limit_cycle(controller, SteeringPlant().aim_tf()) is None  # stable in the small
    assert not ct.isctime(plant)


def test_measure_weave_of_a_sinusoid_on_a_trend():
    t = np.arange(400) * DT
    signal = 0.2 * np.sin(2 * math.pi * 0.3 * t) + 0.01 * t + 1.0
    weave = measure_weave(signal)
    assert weave.frequency == pytest.approx(0.3, abs=0.01)
    assert weave.amplitude == pytest.approx(0.2, rel=0.05)
    with pytest.raises(ValueError, match="16 samples"):
        measure_weave(np.zeros(5))


def test_the_design_keeps_its_margins_and_noise_gain():
    plant = SteeringPlant(delay_frames=1, waypoint_gain=0.5).aim_tf()
    design = design_steering_pd(plant, 50.0, 2.5, noise_gain=5.0)
    report = design.report.report
    assert report.stable and report.phase_margin >= 50.0 - 0.5 and report.gain_margin >= 2.5
    g, tf_ = design.gains, design.derivative_time_constant
    noise = abs(complex(standard_pid_tf(g, DT, tf_)(-1.0)))
    assert noise == pytest.approx(g.kp + 2 * g.kd / (2 * tf_ + DT)) and noise <= 5.0 + 1e-9
    with pytest.raises(ValueError, match="no PD"):
        design_steering_pd(plant, 80.0, 10.0, noise_gain=1.0)


def test_design_names_round_trip_and_tuned_is_its_design():
    choice = DesignChoice(1, 0.5, 50.0, 2.5, 5.0)
    assert choice.name == "design:delay=1,gain=0.5,pm=50,gm=2.5,noise=5"
    assert DesignChoice.parse(choice.name) == choice
    assert controllers(choice.name)[0].gains == designed_steering(choice).gains
    assert controllers("tuned")[0].gains == tuned_steering().gains == designed_steering(TUNED_DESIGN).gains
    steer, throttle = controllers("tuned")
    assert steer.derivative_time_constant == DT and throttle.gains == make_controllers("paper")[1].gains
    with pytest.raises(ValueError, match="a design is named"):
        controllers("design:delay=one")


def test_waypoint_response_recovers_a_gain_a_lag_and_a_bias():
    rng = np.random.default_rng(1)
    ideal = np.convolve(rng.normal(0, 0.1, 600), np.ones(8) / 8, mode="same")
    predicted = np.full_like(ideal, np.nan)
    predicted[1:] = 0.45 * ideal[:-1] - 0.01 + rng.normal(0, 0.002, 599)
    fit = identify_waypoint_response(predicted, ideal)
    assert fit.lag == 1 and fit.samples == 598  # frames 2 .. 599: both ends of each pair known
    assert fit.gain == pytest.approx(0.45, abs=0.01) and fit.bias == pytest.approx(-0.01, abs=1e-3)
    assert fit.residual == pytest.approx(0.002, rel=0.1)
