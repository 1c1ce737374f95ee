"""Algorithm 1's steering loop measured on drive logs (ipclab.online.steering) and the selection's rules
(ipclab.study.steering), on logs whose answers a hand computation gives."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ipclab.control.steering_loop import DesignChoice
from ipclab.deepipcv2.blend import BRANCH_BLEND, BRANCH_BLEND_PID_STEER
from ipclab.online.drive import DriveLog
from ipclab.online.steering import aim_angles, branch_statistics, waypoint_response
from ipclab.study.steering import MARGIN_LADDER, CandidateScore, achievable_design, best

ROUTE = np.stack([np.zeros(401), np.arange(401) * 0.5], axis=1)  # 200 m north


def straight_log(frames: int, lateral: np.ndarray, waypoints: np.ndarray, branch=None, command=None,
                 expert=None) -> DriveLog:
    """A drive north along x = 0 at 1.25 m/s, ``lateral`` m left of it (x = -lateral), heading north."""
    w = 1.25 / 0.15
    y = 10.0 + np.arange(frames) * 1.25 * 0.25
    xy = np.stack([-lateral, y], axis=1)
    return DriveLog(xy=xy, heading=np.zeros(frames), speed=np.full(frames, 1.25), lateral=lateral,
                    progress=y, steering=np.zeros(frames), throttle=np.ones(frames),
                    proposed_steering=np.zeros(frames), proposed_throttle=np.ones(frames),
                    expert_drives=np.zeros(frames, bool) if expert is None else expert,
                    collision=np.zeros(frames, bool), waypoints=waypoints,
                    command=np.zeros(frames, np.int64) if command is None else command,
                    wheels=np.full((frames, 2), w), branch=branch)


def test_aim_angles_by_hand():
    # 0.5 m left of the lane centre, heading along it: perfect waypoints 1.25 and 2.5 m ahead lie 0.5 m to the
    # right, so the aim point (0.5, 1.875) in the ego frame (x right) is atan2(1.875, 0.5) - 90 deg away
    frames = 20
    lateral = np.full(frames, 0.5)
    predicted = np.tile(np.array([[0.25, 1.25], [0.25, 2.5], [0.25, 3.75]]), (frames, 1, 1))
    p, q, usable = aim_angles(straight_log(frames, lateral, predicted), ROUTE)
    assert q[0] == pytest.approx(math.atan2(1.875, 0.5) - math.pi / 2)  # -0.2606 rad: steer right
    assert p[0] == pytest.approx(math.atan2(1.875, 0.25) - math.pi / 2)  # half the offset, half the angle
    assert usable.all()


def test_waypoint_response_over_drives_sees_half_a_deviation_a_frame_late():
    frames = 120
    rng = np.random.default_rng(3)
    lateral = np.convolve(rng.normal(0, 0.4, frames), np.ones(6) / 6, mode="same")
    shown = np.concatenate([[0.0], lateral[:-1]]) * 0.5  # the previous frame's offset, halved
    waypoints = np.stack([np.stack([shown, np.full(frames, d)], axis=1) for d in (1.25, 2.5, 3.75)], axis=1)
    log = straight_log(frames, lateral, waypoints)
    fit = waypoint_response([(log, ROUTE), (log, ROUTE)])
    assert fit.lag == 1 and fit.gain == pytest.approx(0.5, abs=0.03)
    assert fit.samples == 2 * (frames - 1)  # no pair spans the two drives


def test_branch_statistics_count_switches_on_straights_only():
    frames = 9
    nan = np.full((frames, 3, 2), np.nan)
    blend, pid = BRANCH_BLEND, BRANCH_BLEND_PID_STEER
    branch = np.array([blend, pid, blend, blend, pid, pid, blend, blend, ""])
    command = np.array([0, 0, 0, 0, 1, 1, 0, 0, -1])  # frames 4 and 5 turn left
    stats = branch_statistics([straight_log(frames, np.zeros(frames), nan, branch, command)])
    # straights: frames 0-3 and 6-7 (the turn breaks the sequence): changes 0->1, 1->2 and none in 6-7
    assert stats.frames == 8 and stats.switches_per_minute == pytest.approx(2 / (6 * 0.25 / 60))
    assert stats.share == {BRANCH_BLEND: 5 / 8, BRANCH_BLEND_PID_STEER: 3 / 8}
    assert stats.straight_share == {BRANCH_BLEND: 5 / 6, BRANCH_BLEND_PID_STEER: 1 / 6}
    with pytest.raises(ValueError, match="reports Algorithm 1's case"):
        branch_statistics([straight_log(frames, np.zeros(frames), nan)])


def test_the_ladder_takes_the_strictest_margins_a_plant_allows():
    assert achievable_design(0, 1.0, 3.0) == DesignChoice(0, 1.0, *MARGIN_LADDER[0], 3.0)
    two_frames = achievable_design(2, 0.5, 5.0)
    assert (two_frames.phase_margin, two_frames.gain_margin) == (40.0, 2.0)  # 50 and 45 deg are out of reach


def test_the_selection_rule_is_per_km_then_offset():
    def s(name, per_km, rms):
        return CandidateScore(name, "pid", "paper", "literal", 18, 18, 0, 0, 0.0, per_km, rms, 0.0, math.nan)

    assert best([s("a", 3.0, 0.1), s("b", 2.0, 0.3), s("c", 2.0, 0.2)]).name == "c"


def test_a_drive_logs_both_steerings_of_whatever_has_them():
    from dataclasses import dataclass

    from ipclab.online.drive import drive_route
    from ipclab.online.drivers import ScriptedDriver
    from ipclab.sim.env import CampusEnv
    from ipclab.sim.roads import Route
    from ipclab.sim.world import World

    @dataclass
    class Output:  # a camera-LiDAR baseline's: no MLP, its PIDs' steering
        steering: float
        throttle: float
        waypoints: None = None
        command: int = -1
        branch: str = "PID"
        bev: None = None
        mlp_steering: None = None
        pid_steering: float = 0.0

    class Baseline(ScriptedDriver):
        def act(self, obs):
            a = super().act(obs)
            return Output(a.steering, a.throttle, pid_steering=a.steering)

    road = World.custom(ground="asphalt")
    y = np.arange(0.0, 20.5, 0.5)
    route = Route("straight", np.column_stack([np.zeros_like(y), y]), (), (), road.origin)
    _, log = drive_route(CampusEnv(road, scan=False), route, Baseline(), seed=0, max_frames=12)
    assert np.isnan(log.mlp_steering).all() and log.branch[0] == "PID" and log.branch[-1] == ""
    np.testing.assert_array_equal(log.pid_steering[:-1], log.proposed_steering[:-1])
    _, plain = drive_route(CampusEnv(road, scan=False), route, ScriptedDriver(), seed=0, max_frames=12)
    assert np.isnan(plain.pid_steering).all() and plain.branch[0] == "lane"


def test_a_folder_s_score_by_hand(tmp_path):
    import json

    import yaml

    from ipclab.study.steering import score_folder

    # 40 frames north at 1.25 m/s weaving with heading 0.1 sin(2 pi 0.25 t): the yaw rate and the lateral
    # acceleration v * yaw rate are known, so is their change per second
    frames, dt = 40, 0.25
    t = np.arange(frames) * dt
    log = straight_log(frames, 0.2 * np.sin(2 * np.pi * 0.25 * t), np.zeros((frames, 3, 2)))
    log.heading[:] = 0.1 * np.sin(2 * np.pi * 0.25 * t)
    log.steering[:] = 0.05 * t  # a ramp: the steering rate is 0.05 per second
    folder = tmp_path / "seg_both-pid-tuned"
    (folder / "drives").mkdir(parents=True)
    log.save(folder / "drives" / "route00_noon0.npz")
    result = {"distance": 150.0, "credited_distance": 50.0, "interventions": 3, "completed": True,
              "collisions": 0}
    (folder / "drives" / "route00_noon0.json").write_text(json.dumps(result))
    (folder / "online.yml").write_text(yaml.safe_dump({"driver": {"kind": "checkpoint", "mode": "pid",
                                                                  "gains": "tuned"}}))
    s = score_folder(folder)
    assert (s.name, s.mode, s.gains, s.blend) == ("seg_both-pid-tuned", "pid", "tuned", "literal")
    assert s.per_route == 3 and s.per_km == pytest.approx(3 / 0.2)  # 200 m driven and credited
    assert s.rms_lateral == pytest.approx(np.sqrt(np.mean(log.lateral**2)))
    assert s.steering_rate == pytest.approx(0.05)
    accel = 1.25 * np.diff(log.heading) / dt
    jerk = np.diff(accel)[: frames - 2] / dt
    assert s.jerk == pytest.approx(np.sqrt(np.mean(jerk**2)))
    assert math.isnan(s.switches_per_minute)
    (folder / "online.yml").write_text(yaml.safe_dump({"driver": {"kind": "expert"}}))
    with pytest.raises(ValueError, match="DeepIPCv2 checkpoints"):
        score_folder(folder)


def test_waypoint_noise_integrates_to_the_variance_and_finds_a_fast_wobble():
    from ipclab.control.steering_loop import WaypointResponse
    from ipclab.online.steering import waypoint_noise

    rng = np.random.default_rng(0)
    t = np.arange(4096) * 0.25
    ideal = 0.1 * np.sin(2 * np.pi * 0.05 * t)
    wobble = 0.02 * np.sin(2 * np.pi * 1.5 * t)  # 1.5 Hz: six frames per period
    predicted = np.empty_like(ideal)
    predicted[1:] = 0.5 * ideal[:-1] + 0.01 + wobble[1:]
    predicted[0] = 0.0
    fit = WaypointResponse(0.5, 1, 0.01, 0.0, 1.0, len(t))
    noise = waypoint_noise(predicted, ideal, fit, segment=32)
    df = noise.frequency[1] - noise.frequency[0]
    assert noise.frequency[-1] == pytest.approx(2.0) and df == pytest.approx(0.125)
    # the residual is the wobble alone: a sinusoid of amplitude a has variance a^2 / 2, all at 1.5 Hz
    assert noise.rms == pytest.approx(0.02 / math.sqrt(2), rel=0.02)
    assert noise.psd.sum() * df == pytest.approx(0.02**2 / 2, rel=0.05)
    assert noise.high_share > 0.99 and noise.frequency[np.argmax(noise.psd)] == pytest.approx(1.5)
    white = waypoint_noise(rng.normal(0, 0.01, 8192), np.zeros(8192), WaypointResponse(0, 0, 0, 0, 0, 8192))
    assert white.psd.sum() * (white.frequency[1] - white.frequency[0]) == pytest.approx(1e-4, rel=0.05)
    # flat: bins 0.5 .. 1.875 Hz count twice, 0 and 2 Hz once, of 1 + 2 x 15 + 1
    assert white.high_share == pytest.approx(25 / 32, abs=0.02)
    with pytest.raises(ValueError, match="no stretch"):
        waypoint_noise(predicted, ideal, fit, mask=np.arange(len(t)) % 10 != 0)


def test_score_refuses_a_folder_that_is_not_an_online_test_in_one_line(tmp_path, capsys):
    from ipclab.study.steering import main

    assert main(["--score", str(tmp_path / "nothing"), "--out", str(tmp_path / "scores.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is not an online-test folder" in err[0]
    assert not (tmp_path / "scores.json").exists()
