"""The light study: same poses, only the light changes (ipclab.study.light)."""

from __future__ import annotations

import numpy as np
import pytest

from ipclab.baselines import TransFuser, TransFuserConfig
from ipclab.baselines.driver import BaselineDriver
from ipclab.sim.env import CampusEnv
from ipclab.study.light import light_shift


@pytest.fixture(scope="module")
def scene():
    env = CampusEnv("train_val", world_seed=0)
    return env, env.world.make_routes(1, 60.0, seed=3)[0]


def test_shift_is_the_mean_waypoint_distance_from_noon(scene):
    env, route = scene
    agent = BaselineDriver(TransFuser(TransFuserConfig.lite(), seed=0))
    study = light_shift({"tf": agent}, route, "train_val", frames=8, every=4, env=env)
    assert study.frames == 2  # frames 4 and 8
    wp = study.waypoints["tf"]
    assert wp["noon"].shape == (2, 4, 2) and study.shift["tf"]["noon"] == 0.0
    for c in ("evening", "night"):  # hand form: mean over moments and waypoints of the Euclidean distance
        d = np.sqrt(((wp[c] - wp["noon"]) ** 2).sum(-1)).mean()
        assert study.shift["tf"][c] == pytest.approx(d, rel=1e-12) and d > 0
    # untrained attention is close to uniform over 64 tokens: 32 of them LiDAR, a share of 32/64
    assert all(abs(s - 0.5) < 0.05 for shares in study.attention.values() for s in shares)
    assert len(study.attention["night"]) == 4  # one share per fusion stage
    assert study.luminance["night"] < 0.5 * study.luminance["noon"]
    again = light_shift({"tf": agent}, route, "train_val", frames=8, every=4, env=env)
    assert again.shift == study.shift  # deterministic
    reach = np.sqrt((wp["noon"] ** 2).sum(-1)).mean()  # mean distance of noon's waypoints
    assert study.relative["tf"]["night"] == pytest.approx(study.shift["tf"]["night"] / reach, rel=1e-12)
    assert "| tf | 0.0 (0.0%) |" in study.markdown() and set(study.blind) == {"tf"}
    assert study.blind["tf"] > 0  # a black frame moves an untrained network's waypoints too


def test_bad_drivers(scene):
    env, route = scene
    with pytest.raises(ValueError, match="at least one"):
        light_shift({}, route, "train_val", env=env)
    with pytest.raises(TypeError, match="BaselineDriver or DeepIPCv2Driver"):
        light_shift({"x": object()}, route, "train_val", frames=4, every=4, env=env)
    with pytest.raises(ValueError, match=">= 1"):
        light_shift({"x": object()}, route, "train_val", frames=0, env=env)
