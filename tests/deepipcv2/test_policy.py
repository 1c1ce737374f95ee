"""Algorithm 1's MLP/PID blending (SPEC section 6), the control policy and the driving agent."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch

from ipclab.control.pid import REFERENCE_STEER_SCALE
from ipclab.deepipcv2.blend import (
    BRANCH_BLEND,
    BRANCH_BLEND_MLP_STEER,
    BRANCH_BLEND_PID_STEER,
    BRANCH_MLP,
    BRANCH_PID,
    BRANCH_STOP,
    blend,
    blend_betas,
    blend_controls,
)
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config
from ipclab.deepipcv2.policy import ControlPolicy, DeepIPCv2Driver
from ipclab.perception.projection import ProjectionConfig, project_views
from ipclab.perception.scans import load_scan
from ipclab.route.geodesy import local_to_gnss

SCANS = Path(__file__).resolve().parents[2] / "data_samples" / "scans"
BETAS = (0.8, 0.2, 0.6, 0.4)
ORIGIN = (34.7009, 137.4087)


def test_betas_by_hand():
    assert blend_betas([1.0, 1.0, 1.0]) == (0.5, 0.5, 0.5, 0.5)
    b = blend_betas([0.5, 2.0, 0.5])  # beta_00 = 2 / 2.5, beta_01 = 0.5 / 1.0
    assert b.beta_00 == pytest.approx(0.8) and b.beta_10 == pytest.approx(0.2)
    assert b.beta_01 == pytest.approx(0.5) and b.beta_11 == pytest.approx(0.5)
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        blend_betas([1.0, 1.0])
    with pytest.raises(ValueError, match=">= 0"):
        blend_betas([1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match="finite"):
        blend_betas([1.0, float("nan"), 1.0])


# (mlp_st, mlp_th, pid_st, pid_th) -> (steering, throttle, branch), betas (0.8, 0.2, 0.6, 0.4), threshold 0.1
CASES = [
    ((0.5, 0.5, 0.3, 0.2), (0.8 * 0.5 + 0.2 * 0.3, 0.6 * 0.5 + 0.4 * 0.2, BRANCH_BLEND)),
    ((0.5, 0.5, 0.05, 0.2), (0.5, 0.38, BRANCH_BLEND_MLP_STEER)),
    ((0.05, 0.5, -0.4, 0.2), (-0.4, 0.38, BRANCH_BLEND_PID_STEER)),
    ((0.05, 0.5, -0.05, 0.2), (0.8 * 0.05 - 0.2 * 0.05, 0.38, BRANCH_BLEND)),  # neither steers: blend
    ((-0.1, 0.1, 0.0, 0.1), (-0.1, 0.1, BRANCH_BLEND_MLP_STEER)),  # 0.1 counts (>=), |steering|
    ((0.3, 0.5, 0.9, 0.05), (0.3, 0.5, BRANCH_MLP)),
    ((0.3, 0.05, 0.9, 0.5), (0.9, 0.5, BRANCH_PID)),
    ((0.3, 0.05, 0.9, 0.0999), (0.0, 0.0, BRANCH_STOP)),
]


@pytest.mark.parametrize(("controls", "expected"), CASES)
def test_algorithm1_cases(controls, expected):
    out = blend(*controls, BETAS)
    assert out.steering == pytest.approx(expected[0])
    assert out.throttle == pytest.approx(expected[1])
    assert out.branch == expected[2]
    assert blend_controls(*controls, BETAS) == (out.steering, out.throttle)


def test_printed_nesting_overwrites_the_mlp_steering_case():
    # As printed, the second "if ... else" runs after the first "if", so the MLP-only case ends in the blend.
    out = blend(0.5, 0.5, 0.05, 0.2, BETAS, printed_nesting=True)
    assert out.steering == pytest.approx(0.8 * 0.5 + 0.2 * 0.05) and out.branch == BRANCH_BLEND
    assert blend(0.05, 0.5, -0.4, 0.2, BETAS, printed_nesting=True).steering == -0.4  # PID case unaffected


def test_blend_rejects_nan():
    with pytest.raises(ValueError, match="finite"):
        blend(float("nan"), 0.5, 0.0, 0.5, BETAS)


def test_policy_straight_by_hand():
    # wp 0.4 m apart straight ahead: heading error 0 -> PID steering 0; gamma = 1.75 * 0.4 = 0.7 m/s,
    # nu = 4 rad/s * 0.15 m = 0.6 m/s, e = 0.1; window PID (2.5, 0.25, 0.5), n = 15, first step:
    # u = 2.5 e + 0.25 e / 15 + 0.5 (e - 0) = 0.301667. MLP (0, 0.5): both throttles act, neither steers.
    policy = ControlPolicy([1.0, 1.0, 1.0], gains="paper")
    wps = np.array([[0.0, 0.4], [0.0, 0.8], [0.0, 1.2]])
    out = policy.act(wps, 0.0, 0.5, np.array([4.0, 4.0]))
    u = 2.5 * 0.1 + 0.25 * 0.1 / 15 + 0.5 * 0.1
    assert out.pid_steering == 0.0 and out.pid_throttle == pytest.approx(u)
    assert out.pid.desired_speed == pytest.approx(0.7) and out.pid.speed == pytest.approx(0.6)
    assert out.steering == 0.0 and out.throttle == pytest.approx(0.5 * 0.5 + 0.5 * u)
    assert out.branch == BRANCH_BLEND
    second = policy.act(wps, 0.0, 0.5, np.array([4.0, 4.0]))  # window mean 0.2/15, derivative 0
    assert second.pid_throttle == pytest.approx(2.5 * 0.1 + 0.25 * 0.2 / 15)
    policy.reset()
    assert policy.act(wps, 0.0, 0.5, np.array([4.0, 4.0])).pid_throttle == pytest.approx(u)


def test_policy_modes_drive_with_one_controller_alone():
    # the same frame as above: the MLP alone gives (0, 0.5), the PIDs alone (0, u); the blend mixes them
    wps, wheels = np.array([[0.0, 0.4], [0.0, 0.8], [0.0, 1.2]]), np.array([4.0, 4.0])
    u = 2.5 * 0.1 + 0.25 * 0.1 / 15 + 0.5 * 0.1
    mlp = ControlPolicy([1.0, 1.0, 1.0], mode="mlp").act(wps, 0.3, 0.5, wheels)
    pid = ControlPolicy([1.0, 1.0, 1.0], mode="pid").act(wps, 0.3, 0.5, wheels)
    assert (mlp.steering, mlp.throttle, mlp.branch) == (0.3, 0.5, BRANCH_MLP)
    assert (pid.steering, pid.branch) == (0.0, BRANCH_PID) and pid.throttle == pytest.approx(u)
    assert mlp.pid_throttle == pytest.approx(u)  # the PIDs step in every mode
    with pytest.raises(ValueError, match="mode"):
        ControlPolicy([1.0, 1.0, 1.0], mode="both")
    zn = ControlPolicy([1.0, 1.0, 1.0], gains="no_overshoot", mode="pid")
    assert type(zn.steer_pid).__name__ == "StandardPID"


def test_policy_steers_left_towards_a_left_aim_point_and_clips():
    policy = ControlPolicy([1.0, 1.0, 1.0])
    wps = np.array([[-0.2, 0.4], [-0.4, 0.8], [-0.6, 1.2]])  # aim (-0.3, 0.6): 26.57 deg to the left
    out = policy.act(wps, 1.8, 0.5, np.array([0.0, 0.0]))  # MLP steering above 1 (ReLU head)
    assert out.pid.heading_error == pytest.approx(math.atan2(0.3, 0.6))
    e = out.pid.heading_error * REFERENCE_STEER_SCALE
    assert out.pid_steering == pytest.approx(min(1.0, e * (1.0 + 0.25 / 15 + 0.15)))  # clipped at 1
    assert out.steering == 1.0  # 0.5 * 1.8 + 0.5 * 1.0 = 1.4, clipped to the actuator range


def _scan(k: int = 0):
    scan = load_scan(SCANS / f"scan_{k:03d}.pcd", SCANS / f"scan_{k:03d}.npy")
    return scan.points, scan.classes


def _route(east: list[float], north: list[float]):
    return local_to_gnss(np.array(east), np.array(north), *ORIGIN, 0.0)


@pytest.fixture(scope="module")
def lite_model():
    return DeepIPCv2(DeepIPCv2Config.lite("seg"), seed=0).eval()


@pytest.mark.parametrize(("east", "command"),
                         [([0.0, 0.0, 0.0], 0), ([6.0, 12.0, 18.0], 2), ([-6.0, -12.0, -18.0], 1)])
def test_agent_step_matches_the_pipeline_by_hand(lite_model, east, command):
    points, classes = _scan(0)
    agent = DeepIPCv2Driver(lite_model, [0.8, 1.4, 0.8])
    agent.set_route(*_route(east, [12.0, 24.0, 36.0]))
    out = agent.step(points, classes, *ORIGIN, 0.0, [5.0, 5.0])  # at the origin, facing north
    assert out.command == command
    np.testing.assert_allclose(out.rp1, [east[0], 12.0], atol=1e-6)
    np.testing.assert_allclose(out.rp2, [east[1], 24.0], atol=1e-6)
    # the same frame by hand: projection, the unfused network in eval mode, a fresh policy
    views = project_views(points, classes, "seg", ProjectionConfig())
    f, b = (torch.from_numpy(v)[None] for v in views)
    with torch.no_grad():
        rp1, rp2 = (torch.tensor(np.array([rp]), dtype=torch.float32) for rp in (out.rp1, out.rp2))
        ref = lite_model(f, b, rp1, rp2, torch.tensor([[5.0, 5.0]]), torch.tensor([command]))
    np.testing.assert_allclose(out.waypoints, ref.waypoints[0].numpy(), atol=1e-5)
    assert out.mlp_steering == pytest.approx(ref.steering.item(), abs=1e-5)
    act = ControlPolicy([0.8, 1.4, 0.8]).act(ref.waypoints[0].double().numpy(), ref.steering.item(),
                                             ref.throttle.item(), np.array([5.0, 5.0]))
    assert out.steering == pytest.approx(act.steering, abs=1e-5)
    assert out.throttle == pytest.approx(act.throttle, abs=1e-5)
    assert out.front.shape == (20, 64, 512) and out.bev.shape == (20, 128, 256)
    assert -1.0 <= out.steering <= 1.0 and 0.0 <= out.throttle <= 1.0
    # predict: the same network call from the route points alone, no tracker or controller
    np.testing.assert_array_equal(agent.predict(points, classes, out.rp1, out.rp2, [5.0, 5.0]), out.waypoints)
    with pytest.raises(ValueError, match="wheel_speeds must be 2 finite numbers"):
        agent.predict(points, classes, out.rp1, out.rp2, [5.0])


def test_agent_single_view_and_depth_only():
    model = DeepIPCv2(DeepIPCv2Config.lite("dep", "bev"), seed=0)
    agent = DeepIPCv2Driver(model, [1.0, 1.0, 1.0])
    agent.set_route(*_route([0.0, 0.0], [12.0, 24.0]))
    points, _ = _scan(1)
    out = agent.step(points, None, *ORIGIN, 0.0, [0.0, 0.0])  # dep needs no labels
    assert out.front is None and out.bev.shape == (1, 128, 256)


def test_agent_errors(lite_model):
    agent = DeepIPCv2Driver(lite_model, [1.0, 1.0, 1.0])
    points, classes = _scan(0)
    with pytest.raises(RuntimeError, match="set_route"):
        agent.step(points, classes, *ORIGIN, 0.0, [0.0, 0.0])
    agent.set_route(*_route([0.0, 0.0], [12.0, 24.0]))
    with pytest.raises(ValueError, match="classes"):
        agent.step(points, None, *ORIGIN, 0.0, [0.0, 0.0])
    with pytest.raises(ValueError, match="wheel_speeds must be 2 finite numbers"):
        agent.step(points, classes, *ORIGIN, 0.0, [0.0, float("nan")])
    with pytest.raises(ValueError, match="projection grids"):
        DeepIPCv2Driver(lite_model, [1.0, 1.0, 1.0], projection=ProjectionConfig(bev_rows=64))


def test_agent_from_checkpoint(trained_run):
    from ipclab.deepipcv2.training import load_checkpoint

    agent = DeepIPCv2Driver.from_checkpoint(trained_run / "best.pt")
    ckpt = load_checkpoint(trained_run / "best.pt")
    assert agent.policy.betas == blend_betas(ckpt.loss_weights)  # the checkpoint's MGN weights set beta
    assert agent.config == ckpt.config and agent.projection == ckpt.projection
    agent.set_route(*_route([0.0, 0.0], [12.0, 24.0]))
    points, classes = _scan(2)
    out = agent.step(points, classes, *ORIGIN, 0.0, [4.0, 4.0])
    assert out.waypoints.shape == (3, 2) and np.all(np.isfinite(out.waypoints))
