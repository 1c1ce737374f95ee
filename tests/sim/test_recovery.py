"""Recovery in the recorded data (ipclab.sim.recovery): labels are the expert's correction, bounds, seeds."""

from __future__ import annotations

import hashlib
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ipclab.control.whill import WHILL_C2
from ipclab.dataset.layout import META_KEYS, list_recordings, read_meta
from ipclab.route.geodesy import east_north_to_ego
from ipclab.sim import record, recording
from ipclab.sim.env import CampusEnv, expert_rollout
from ipclab.sim.expert import ExpertConfig
from ipclab.sim.presets import SIM_PRESETS, Preset
from ipclab.sim.recovery import (
    PERTURBATION_KINDS,
    Perturbation,
    RecoveryConfig,
    lateral_offset,
    perturbation_seed,
    recovery_rollout,
)
from ipclab.sim.roads import Route, offset_polyline
from ipclab.sim.world import World

# Often perturbed, so that 28 frames (7 s) of a 30 m route see several episodes.
BUSY = RecoveryConfig(drift_rate=0.5, lag_rate=0.3, kick_rate=0.3, gap=1.0)
REC = Preset("rec", "test", 1, 0, 1, route_length=30.0, test_route_length=30.0, test_repeats=1, max_frames=28,
             azimuth_step_deg=10.0, recovery=BUSY)


def _hashes(root: Path, part: str = "") -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted((root / part).rglob("*")) if p.is_file()}


def _offset_start(offset: float) -> tuple[World, Route, np.ndarray]:
    """A 40 m route along the longest straight lane of the train-val campus, shifted ``offset`` m left."""
    world = World.generate("train_val", 0)
    straight = [la for la in world.lanes if len(world.road_polylines[la.edge]) == 2]
    lane = max(straight, key=lambda la: la.length)
    assert lane.length > 50.0
    xy = offset_polyline(lane.xy[lane.s <= 40.0], offset)
    return world, Route("offset", xy, (), (lane.index,), world.origin), lane.xy


def test_labels_steer_back_to_the_lane_centre_as_pure_pursuit_says():
    world, route, lane = _offset_start(0.6)
    env = CampusEnv(world, scan=False)
    # A hand that pushes left all the time: the vehicle stays off centre, the labels keep correcting.
    push = RecoveryConfig(drift_rate=1e3, lag_rate=0.0, kick_rate=0.0, drift_amplitude=(0.3, 0.3),
                          drift_hold=(60.0, 60.0), gap=0.0, min_speed=0.0, max_offset=5.0)
    frames = list(recovery_rollout(env, route, "night", seed=0, perturbation=Perturbation(push),
                                   max_frames=24))
    clean = next(recovery_rollout(env, route, "night", seed=0))
    first = frames[0]
    assert first.lateral_offset == pytest.approx(0.6, abs=1e-6) and first.action.obstacle is None
    # Frame 0 by hand: L_d = max(2 m, 1.6 s x 1.25 m/s) = 2 m; aim (x, y) = (0.6, 2.0) m in the ego frame;
    # kappa = -2 x / (x^2 + y^2) = -1.2 / 4.36 = -0.2752 1/m (right); steering = v kappa / max_yaw_rate
    # = 1.25 x -0.2752 / 1.0 = -0.3440, through the hand's first lag step 1 - exp(-0.25 / 0.2) = 0.7135:
    c = ExpertConfig()
    lookahead = max(c.lookahead_min, c.lookahead_time * c.cruise_speed)
    raw = c.cruise_speed * (-2 * 0.6 / (0.6**2 + lookahead**2)) / WHILL_C2.max_yaw_rate
    assert raw == pytest.approx(-0.3440, abs=1e-4)
    assert first.action.steering == pytest.approx((1 - math.exp(-0.25 / c.smoothing)) * raw, abs=0.015)
    assert first.action.steering < 0 and first.executed[0] > first.action.steering  # executed: pushed left
    assert clean.action.steering == first.action.steering  # the perturbation does not change the expert
    # Later: pure pursuit from the pose reached (exact projection on the straight lane), against the labels.
    u = (lane[-1] - lane[0]) / np.linalg.norm(lane[-1] - lane[0])
    hand, labels = [], []
    for f in frames[8:]:
        p = np.array([f.obs.state.x, f.obs.state.y])
        aim = lane[0] + ((p - lane[0]) @ u + lookahead) * u - p
        ax, ay = east_north_to_ego(aim[0], aim[1], f.obs.state.heading)
        hand.append(f.action.target_speed * (-2 * ax / (ax**2 + ay**2)) / WHILL_C2.max_yaw_rate)
        labels.append(f.action.steering)
        assert f.lateral_offset > 0.3 and f.action.steering < 0  # right, back towards the centre
        assert f.executed[0] == pytest.approx(f.action.steering + 0.3, abs=1e-9)  # executed: the push on top
    assert labels == pytest.approx(hand, abs=0.07)  # the hand's lag, wander and 1/100 steps
    assert np.mean(labels) == pytest.approx(np.mean(hand), abs=0.02)


def test_without_a_perturbation_the_drive_is_drive_expert_and_labels_are_executed():
    world = World.generate("train_val", 0)
    route = world.make_routes(1, 30.0, seed=1)[0]
    env = CampusEnv(world, scan=False)
    ours = [(f.obs.state, f.action.steering, f.action.throttle, f.executed, f.perturbation)
            for f in recovery_rollout(env, route, "noon", seed=np.random.SeedSequence(3), max_frames=30)]
    theirs = [(o.state, a.steering, a.throttle)
              for o, a in expert_rollout(env, route, "noon", seed=3, max_frames=30)]
    assert len(ours) == len(theirs) == 30
    for (state, st, th, executed, kind), (state2, st2, th2) in zip(ours, theirs):
        assert (state.x, state.y, state.heading, st, th) == (state2.x, state2.y, state2.heading, st2, th2)
        assert executed == (st, th) and kind == ""


@pytest.fixture(scope="module")
def rec_root(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("rec") / "rec"
    assert record.simulate(REC, root, seed=0, progress=False).problems == []
    return root


def test_recovery_recordings_are_reproducible_and_the_test_split_is_clean(rec_root, tmp_path):
    before = _hashes(rec_root)
    rec = next(r for r in list_recordings(rec_root) if r.split == "train_routes")
    done = rec_root / recording.STATE_DIR / recording.DONE_DIR / rec.split / rec.condition
    (done / f"{rec.route}.yml").unlink()
    assert record.simulate(REC, rec_root, seed=0, progress=False).skipped == 5  # records that one again
    assert _hashes(rec_root) == before  # same seed and preset: the same bytes
    # The same preset without recovery drives the test routes exactly as the recovery preset does.
    clean = tmp_path / "clean"
    record.simulate(replace(REC, train_routes=0, recovery=None), clean, seed=0, progress=False)
    ours, theirs = _hashes(rec_root, "test_routes"), _hashes(clean, "test_routes")
    assert ours.keys() == theirs.keys()
    assert {k: v for k, v in ours.items() if "/meta/" not in k} == {
        k: v for k, v in theirs.items() if "/meta/" not in k}
    for test in (r for r in list_recordings(rec_root) if r.split == "test_routes"):
        for frame in test.frames():
            meta = read_meta(test.meta_path(frame))
            assert meta["sim_executed_steering_throttle"] == [meta["whill_steering"], meta["whill_throttle"]]
            assert meta["sim_perturbation"] == ""
            other = read_meta(clean / Path(test.path).relative_to(rec_root) / "meta" / f"{frame}.yml")
            assert {k: v for k, v in meta.items() if k not in recording.RECOVERY_META_KEYS} == other
    plans = record.plan_recordings(SIM_PRESETS["campus"])
    assert all(p.recovery is None for p in plans if p.split == "test_routes")
    assert SIM_PRESETS["campus"].recovery is not None
    assert all(p.recovery == SIM_PRESETS["campus"].recovery for p in plans if p.split != "test_routes")


def test_train_labels_are_the_experts_and_the_executed_command_is_recorded(rec_root):
    perturbed = 0
    for rec in (r for r in list_recordings(rec_root) if r.split == "train_routes"):
        metas = [read_meta(rec.meta_path(f)) for f in rec.frames()]
        assert list(metas[0]) == [*META_KEYS, *recording.EXTRA_META_KEYS]  # the recovery keys at the end
        for m in metas:
            label = [m["whill_steering"], m["whill_throttle"]]
            assert m["sim_perturbation"] in ("", *PERTURBATION_KINDS)
            if m["sim_perturbation"] == "":
                assert m["sim_executed_steering_throttle"] == label
            perturbed += m["sim_executed_steering_throttle"] != label
    assert perturbed >= 10  # of 84 frames, with BUSY's rates
    counts = record.command_distribution(rec_root)
    assert sum(counts["train_routes"].values()) == sum(counts["test_routes"].values()) == 3 * (28 - 12)
    assert counts["val_routes"] == {"straight": 0, "left": 0, "right": 0}


def test_perturbation_statistics_follow_the_config():
    c = RecoveryConfig()
    # Duty cycle by hand: p = 1 - exp(-0.11 x 0.25) = 0.02713 a frame, (1 - p) / p = 35.86 frames of wait
    # after a 12-frame gap; episodes of 4 + 8 (drift), 8 (lag), 2 (kick) frames weighted 6 : 3 : 2 -> 9.09;
    # 9.09 / (12 + 35.86 + 9.09) = 0.1596.
    assert c.duty_cycle() == pytest.approx(0.1596, abs=5e-4)
    hand = Perturbation(c, seed=perturbation_seed(np.random.SeedSequence(0, spawn_key=(0, 1, 2))))
    rng = np.random.default_rng(1)
    kinds, pushes = [], []
    for _ in range(40_000):
        st, th = float(rng.uniform(-0.3, 0.3)), float(rng.uniform(0.5, 1.0))
        executed = hand.apply(st, th)
        kinds.append(hand.kind)
        if hand.kind in ("drift", "kick"):
            pushes.append((hand.kind, executed[0] - st))
            assert executed[1] == th
        elif hand.kind == "":
            assert executed == (st, th)
    kinds = np.array(kinds)
    assert np.mean(kinds != "") == pytest.approx(c.duty_cycle(), rel=0.08)
    share = {k: np.mean(kinds == k) for k in PERTURBATION_KINDS}
    weights = c.rates * c.mean_frames() / (c.rates @ c.mean_frames())
    assert [share[k] / np.mean(kinds != "") for k in PERTURBATION_KINDS] == pytest.approx(weights, abs=0.03)
    drift = np.abs([d for k, d in pushes if k == "drift"])
    kick = np.abs([d for k, d in pushes if k == "kick"])
    assert drift.max() <= c.drift_amplitude[1] + 1e-6 and kick.min() >= c.kick_amplitude[0] - 1e-6
    assert kick.max() <= c.kick_amplitude[1] + 1e-6
    # Episodes are at least `gap` apart.
    starts = np.flatnonzero((kinds[1:] != "") & (kinds[:-1] == "")) + 1
    ends = np.flatnonzero((kinds[:-1] != "") & (kinds[1:] == "")) + 1
    assert np.min(starts[1:] - ends[: len(starts) - 1]) >= round(c.gap / 0.25)
    # Suppressed: the expert's command, and an active episode ends.
    assert hand.apply(0.1, 0.6, obstacle=True) == (0.1, 0.6) and hand.kind == ""
    assert hand.apply(0.1, 0.6, offset=0.85) == (0.1, 0.6)
    assert hand.apply(0.1, 0.6, speed=0.3) == (0.1, 0.6)
    assert hand.apply(0.1, 0.6, remaining=5.0) == (0.1, 0.6)


def test_a_seeded_drive_with_recovery_stays_within_its_bounds():
    world = World.generate("train_val", 0)
    route = world.make_balanced_routes(1, 100.0, seed=0)[0]
    env = CampusEnv(world, scan=False)
    c = RecoveryConfig()
    frames = list(recovery_rollout(env, route, "night", seed=5, perturbation=Perturbation(c, seed=5)))
    offsets = np.array([f.lateral_offset for f in frames])
    kinds = np.array([f.perturbation for f in frames])
    assert frames[-1].obs.done
    assert not any(f.obs.collision or f.obs.off_road for f in frames)
    assert 0.3 < np.abs(offsets).max() < c.max_offset + 0.15  # excursions, bounded (overshoot included)
    assert 0.05 < np.mean(kinds != "") < 1.3 * c.duty_cycle()  # suppression only removes episodes
    assert all(f.perturbation == "" for f in frames if f.action.obstacle is not None)
    clean = np.array([f.lateral_offset for f in recovery_rollout(env, route, "night", seed=5)])
    assert np.abs(clean).max() < 0.2 and np.sqrt(np.mean(offsets**2)) > 3 * np.sqrt(np.mean(clean**2))


def test_lateral_offset_by_hand_and_config_errors():
    path = np.array([[0.0, 0.0], [0.0, 10.0], [10.0, 10.0]])  # north, then east
    assert lateral_offset(path, -0.6, 5.0) == pytest.approx(0.6)  # west of a northward path: left
    assert lateral_offset(path, 1.0, 5.0) == pytest.approx(-1.0)
    assert lateral_offset(path, 5.0, 11.0) == pytest.approx(1.0)  # north of an eastward path: left
    with pytest.raises(ValueError, match="drift_hold must be a range"):
        RecoveryConfig(drift_hold=(3.0, 1.0))
    with pytest.raises(ValueError, match="max_offset must be a finite number > 0"):
        RecoveryConfig(max_offset=0.0)
    with pytest.raises(ValueError, match="recovery must be a RecoveryConfig"):
        replace(REC, recovery={"drift_rate": 1.0})


def test_balanced_routes_have_as_many_left_as_right_turns():
    world = World.generate("train_val", 0)
    routes = world.make_balanced_routes(8, 249.8, seed=0)
    again = world.make_balanced_routes(8, 249.8, seed=0)
    assert all(np.array_equal(a.xy, b.xy) and a.turns == b.turns for a, b in zip(routes, again))
    left = sum(t == "left" for r in routes for _, t in r.turns)
    right = sum(t == "right" for r in routes for _, t in r.turns)
    assert abs(left - right) <= 1 and left + right >= 8
    assert [r.name for r in routes] == [f"route{i:02d}" for i in range(8)]
    assert all(r.length == pytest.approx(249.8, abs=0.5) for r in routes)
