"""Staged situations on the train and val recordings (``Preset.situations``): where they go, what changes."""

from __future__ import annotations

import hashlib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from ipclab.sim import record, recording
from ipclab.sim.env import CampusEnv
from ipclab.sim.lidar import LidarConfig
from ipclab.sim.presets import SIM_PRESETS, TRAIN_SITUATIONS
from ipclab.sim.recovery import recovery_rollout
from ipclab.sim.situations import END_MARGIN, SPACING, START_MARGIN, TURN_MARGIN, Situation
from ipclab.sim.world import World

TINY = SIM_PRESETS["tiny"]


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


def test_campus_stages_the_online_tests_kinds_on_train_and_val_only():
    campus = SIM_PRESETS["campus"]
    assert campus.situations == TRAIN_SITUATIONS == ("crossing", "crossing", "stopped-truck", "parked-car")
    assert SIM_PRESETS["samples"].situations == () and TINY.situations == ()
    plans = record.plan_recordings(campus, seed=0)
    plain = record.plan_recordings(replace(campus, situations=()), seed=0)
    placed = {}
    for p, q in zip(plans, plain):
        # the same recordings with the same random streams: only the staged encounters differ
        assert (p.split, p.condition, p.route.name, p.seed.spawn_key) == (q.split, q.condition, q.route.name,
                                                                            q.seed.spawn_key)
        if p.split == "test_routes":
            assert p.situations == ()
            continue
        s = np.array([x.s for x in p.situations])
        assert sorted(x.kind for x in p.situations) == sorted(TRAIN_SITUATIONS)  # 250 m has room for all four
        assert np.all(np.diff(s) >= SPACING) and s[0] >= START_MARGIN and s[-1] <= p.route.length - END_MARGIN
        for s_turn, _ in p.route.turns:
            assert np.all(np.abs(s - s_turn) >= TURN_MARGIN)
        placed[(p.route.name, p.condition)] = tuple(s)
    # drawn from each recording's own seed: a route meets them at other places under each condition
    assert len(set(placed.values())) == len(placed)
    assert record.plan_recordings(campus, seed=0)[0].situations == plans[0].situations  # deterministic


def test_staging_leaves_the_test_split_byte_identical_and_is_written_down(tmp_path):
    staged = replace(TINY, name="tiny-staged", route_length=120.0, situations=("crossing", "parked-car"))
    plain = replace(staged, situations=())
    a = record.simulate(staged, tmp_path / "staged", seed=0, progress=False)
    b = record.simulate(plain, tmp_path / "plain", seed=0, progress=False)
    assert a.problems == [] and b.problems == []
    ha, hb = _hashes(tmp_path / "staged"), _hashes(tmp_path / "plain")
    test_files = [k for k in hb if k.startswith("test_routes/")]
    assert test_files and all(ha[k] == hb[k] for k in test_files)
    # the parked car at s >= 18 m is within the LiDAR's reach from the start: the train scans see it
    assert any(ha[k] != hb[k] for k in hb if k.startswith("train_routes/") and k.endswith(".pcd"))
    done = tmp_path / "staged" / recording.STATE_DIR / recording.DONE_DIR
    marker = yaml.safe_load((done / "train_routes" / "noon" / "route00.yml").read_text())
    assert sorted(d["kind"] for d in marker["situations"]) == ["crossing", "parked-car"]
    assert "situations" not in yaml.safe_load((done / "test_routes" / "noon0" / "route00.yml").read_text())
    manifest = yaml.safe_load((tmp_path / "staged" / recording.STATE_DIR / record.SIM_MANIFEST).read_text())
    assert manifest["preset"]["situations"] == ["crossing", "parked-car"]
    assert "situations" not in yaml.safe_load(
        (tmp_path / "plain" / recording.STATE_DIR / record.SIM_MANIFEST).read_text())["preset"]


def test_the_expert_stops_for_a_staged_crossing_and_the_labels_say_so():
    world = World.generate("train_val", 0)
    route = world.select_routes(1, 60.0, 0)[0]
    env = CampusEnv(world, lidar_config=LidarConfig(azimuth_step_deg=4.0))
    frames = list(recovery_rollout(env, route, "noon", seed=3, max_frames=120,
                                   situations=(Situation("crossing", 25.0),)))
    speeds = np.array([f.obs.state.v for f in frames])
    person = [i for i, f in enumerate(frames) if f.action.obstacle is not None
              and f.action.obstacle.kind == "person"]
    assert person, "the expert never saw the staged pedestrian"
    assert speeds[person[0]] > 1.2 and speeds[person].min() < 0.1  # from cruise (1.25 m/s) to a near stop
    assert min(f.action.throttle for f in frames[person[0]:person[-1] + 1]) < 0.05  # the label brakes
    assert not any(f.obs.collision for f in frames)
    assert speeds[-1] > 1.0  # and drives on once the pedestrian has crossed


def test_preset_situations_are_checked():
    with pytest.raises(ValueError, match="Preset.situations must be a tuple of"):
        replace(TINY, situations=("crossing", "bicycle"))
    with pytest.raises(ValueError, match="Preset.situations must be a tuple of"):
        replace(TINY, situations=["crossing"])


def test_campus_v2_is_campus_before_staging():
    v2, campus = SIM_PRESETS["campus-v2"], SIM_PRESETS["campus"]
    assert v2.situations == ()
    assert replace(v2, name="campus", description=campus.description, situations=TRAIN_SITUATIONS) == campus
    assert all(p.situations == () for p in record.plan_recordings(v2, seed=0))
