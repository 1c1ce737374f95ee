"""Sensors, expert and stepping interface of the simulated campus (ipclab.sim.sensors, .expert, .env)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ipclab.route import geodesy
from ipclab.route.geodesy import wrap_angle
from ipclab.route.gnss import CEP_TO_SIGMA, GNSS_MODES, GnssReceiver
from ipclab.sim.actors import Actor
from ipclab.sim.env import EGO_LENGTH, CampusEnv
from ipclab.sim.expert import EGO_FRONT, Expert, ExpertConfig, plan_path
from ipclab.sim.presets import SIM_PRESETS
from ipclab.sim.record import plan_recordings
from ipclab.sim.sensors import EncoderConfig, WheelEncoders, WheelImuOdometry, steel_field
from ipclab.sim.traffic import PathObstacle
from ipclab.sim.world import World


def _to_gnss(x, y):
    return geodesy.local_to_gnss(x, y, *geodesy.CAMPUS_ORIGIN, 0.0, method="wgs84")


@pytest.fixture(scope="module")
def world():
    return World.generate("train_val", 0)


# -- sensors ---------------------------------------------------------------------------------------
def test_cep_to_sigma_is_the_rayleigh_median():
    # A circular Gaussian's radial error is Rayleigh(sigma); its median is sigma sqrt(2 ln 2) = 1.1774 sigma.
    assert 1.0 / CEP_TO_SIGMA == pytest.approx(1.17741, abs=1e-5)


def test_gnss_error_has_the_datasheet_cep_and_gauss_markov_correlation():
    mode = GNSS_MODES["sbas"]
    metres = lambda x, y: (x, y)  # noqa: E731 (identity "GNSS": the error statistics do not need geodesy)
    # Fixes far apart in time are independent: their median radial error is the CEP (1.0 m for SBAS).
    rx = GnssReceiver(metres, np.random.default_rng(0), "sbas")
    far = np.array([rx.read(0.0, 0.0, 50 * mode.tau).error for _ in range(4000)])
    assert np.median(np.hypot(*far.T)) == pytest.approx(1.0, rel=0.05)
    assert far.std(axis=0) == pytest.approx([mode.sigma] * 2, rel=0.06)
    # At 4 Hz successive errors differ by the white part and a little wander:
    # var(e[k+1] - e[k]) = 2 sigma^2 (w + (1 - w)(1 - exp(-dt / tau))), w the white share.
    rx = GnssReceiver(metres, np.random.default_rng(1), "sbas")
    e = np.array([rx.read(0.0, 0.0, 0.25).error for _ in range(20000)])
    w = mode.white_fraction
    expected = 2 * mode.sigma**2 * (w + (1 - w) * (1 - math.exp(-0.25 / mode.tau)))
    assert np.var(np.diff(e, axis=0), axis=0) == pytest.approx([expected] * 2, rel=0.05)


def test_gnss_fix_is_the_true_position_plus_its_error():
    rx = GnssReceiver(_to_gnss, np.random.default_rng(2), "rtk")
    fix = rx.read(30.0, -40.0, 0.25)
    east, north = geodesy.gnss_to_local(fix.latitude, fix.longitude, *geodesy.CAMPUS_ORIGIN, 0.0,
                                        method="wgs84")
    assert east == pytest.approx(30.0 + fix.error[0], abs=0.012)  # 1e-7 deg rounding: <= 0.55 cm per axis
    assert north == pytest.approx(-40.0 + fix.error[1], abs=0.012)
    assert fix.fix_type == "rtk_fixed" and abs(fix.error).max() < 0.1
    with pytest.raises(ValueError, match="GNSS mode"):
        GnssReceiver(_to_gnss, np.random.default_rng(0), "dgps")


def test_encoders_are_quantised_and_scaled():
    enc = WheelEncoders(np.random.default_rng(3), EncoderConfig(noise_std=0.0))
    w = enc.read(8.0, 9.0)
    q = EncoderConfig().resolution
    assert q == pytest.approx(0.004 / 3.6 / 0.15)
    assert np.allclose(w / q, np.round(w / q))
    assert w == pytest.approx(np.array([8.0, 9.0]) * enc.scale, abs=q / 2)


def test_odometry_frame_is_forward_left_from_the_start():
    # A hand-worked drive: 10 m straight, then a quarter circle of radius 5 m to the left, at 1 m/s.
    odo = WheelImuOdometry(wheel_radius=0.15)
    dt, v = 0.01, 1.0
    for _ in range(1000):
        odo.update(np.array([v / 0.15, v / 0.15]), 0.0, dt)
    assert odo.position[:2] == pytest.approx([10.0, 0.0], abs=1e-9)
    dt = 0.5 * math.pi * 5.0 / v / 1000
    for _ in range(1000):
        odo.update(np.array([v / 0.15, v / 0.15]), v / 5.0, dt)
    assert odo.position[:2] == pytest.approx([15.0, 5.0], abs=1e-5)  # midpoint rule: O(dt^2)
    assert odo.yaw == pytest.approx(math.pi / 2, abs=1e-12)


def test_steel_dipole_on_its_axis():
    # On the axis of a dipole m at distance r the field is mu0/(4 pi) 2 m / r^3: 400 A m^2 at 2 m -> 10 uT.
    from ipclab.heading.field import earth_field_enu

    b = earth_field_enu()
    u = b / np.linalg.norm(b)
    centre = np.array([0.0, 0.0, 0.5])
    field = steel_field(centre + 2.0 * u, np.zeros((1, 2)))
    assert field == pytest.approx(10.0 * u, abs=1e-9)
    assert np.all(steel_field(np.array([50.0, 0.0, 0.8]), np.zeros((1, 2))) == 0.0)


# -- expert ----------------------------------------------------------------------------------------
def test_plan_path_recovers_the_lanes_from_gnss_points(world):
    for route in world.make_routes(4, 120.0, seed=5):
        path = plan_path(world, *route.gnss())
        d = np.hypot(route.xy[:, None, 0] - path[None, :, 0], route.xy[:, None, 1] - path[None, :, 1])
        assert d.min(axis=1).max() < 0.26 and d.min(axis=0).max() < 0.26  # half the 0.5 m vertex spacing
    with pytest.raises(ValueError, match="do not run along any lane"):
        plan_path(world, np.array([34.0, 34.0001]), np.array([137.0, 137.0]))


def test_target_speed_stops_short_of_an_obstacle():
    cfg = ExpertConfig()
    straight = np.column_stack([np.zeros(101), np.arange(101.0)])
    ex = Expert(straight, config=cfg)
    assert ex.target_speed(0.0, None) == cfg.cruise_speed
    ahead = PathObstacle(4.0, "person", 30, 0.0, -1)
    free = 4.0 - EGO_FRONT - cfg.stop_gap  # v = sqrt(2 a d_free) = 1.118 m/s
    assert ex.target_speed(0.0, ahead) == pytest.approx(math.sqrt(2 * cfg.decel * free))
    assert ex.target_speed(0.0, PathObstacle(2.5, "person", 30, 0.0, -1)) == 0.0
    assert ex.target_speed(99.5, None) == pytest.approx(math.sqrt(2 * cfg.decel * 0.3))


def test_expert_completes_the_tiny_routes_without_collision_or_leaving_the_road():
    plans = [p for p in plan_recordings(SIM_PRESETS["tiny"], 0) if p.condition in ("noon", "noon0")]
    assert len(plans) == 3
    for plan in plans:
        env = CampusEnv(World.generate(plan.area, plan.world_seed), scan=False)
        obs = env.reset(plan.route, plan.condition, seed=plan.seed)
        expert = Expert.from_gnss(env.world, *plan.route.gnss(), seed=1)
        steer, rates = [], []
        for _ in range(400):
            action = expert.act(obs.state, env.world, env.traffic)
            steer.append(action.steering)
            obs = env.step(action.steering, action.throttle)
            assert not obs.collision and not obs.off_road, (plan.route.name, obs.frame)
            if obs.done:
                break
        assert obs.done, f"{plan.route.name} not finished after {obs.frame} frames"
        assert obs.progress == pytest.approx(plan.route.length, abs=1.0)
        rates = np.abs(np.diff(steer))
        assert rates.max() <= ExpertConfig().steer_rate * 0.25 + 1e-9  # rate-limited joystick
        assert np.allclose(np.array(steer) * 100, np.round(np.array(steer) * 100))  # 1/100 steps


def test_expert_waits_for_a_pedestrian_in_its_lane(world):
    route = world.make_routes(1, 60.0, seed=11)[0]
    env = CampusEnv(world, scan=False)
    obs = env.reset(route, "night", seed=4)
    env.traffic.actors = [a for a in env.traffic.actors if a.parked]  # only the test's pedestrian moves in
    k = int(np.searchsorted(route.s, 12.0))
    person = Actor("person", *route.xy[k], 0.0, 0.0, 0.5, 0.5, 1.7, "clothing-dark", 9999)
    env.traffic.actors.append(person)
    expert = Expert(route.xy, seed=0)
    for _ in range(80):  # 20 s
        obs = env.step(*_act(expert, obs, env))
        assert not obs.collision
    front = obs.state.position + EGO_FRONT * obs.state.forward
    gap = np.hypot(*(front - route.xy[k])) - 0.25  # the person is a 0.25 m cylinder
    assert obs.state.v < 0.02 and 1.0 < gap < ExpertConfig().stop_gap + 0.5
    env.traffic.actors.remove(person)
    for _ in range(20):
        obs = env.step(*_act(expert, obs, env))
    assert obs.state.v > 1.0  # drives on once the way is clear


def _act(expert, obs, env):
    a = expert.act(obs.state, env.world, env.traffic)
    return a.steering, a.throttle


# -- environment -----------------------------------------------------------------------------------
def test_env_observation_and_determinism(world):
    route = world.make_routes(1, 40.0, seed=2)[0]
    from ipclab.sim.lidar import LidarConfig

    env = CampusEnv(world, lidar_config=LidarConfig(azimuth_step_deg=4.0))
    runs = []
    for _ in range(2):
        obs = [env.reset(route, "evening", seed=7)]
        for _ in range(3):
            obs.append(env.step(0.1, 1.0))
        runs.append(obs)
    a, b = runs
    for oa, ob in zip(a, b):
        assert np.array_equal(oa.points, ob.points) and np.array_equal(oa.classes, ob.classes)
        assert oa.latitude == ob.latitude and oa.heading == ob.heading
        assert np.array_equal(oa.wheel_speeds, ob.wheel_speeds)
    last = a[-1]
    assert last.frame == 3 and last.time == pytest.approx(0.75)
    assert len(last.points) == len(last.classes) == len(last.labels) > 1000
    ground = last.classes == 9  # road under the LiDAR mast: z = -1.80 m in the ego frame
    assert np.median(last.points[ground, 2]) == pytest.approx(-1.80, abs=0.03)
    # EKF heading within a few degrees of the truth, GNSS within a few metres, 3 x 0.25 s of driving.
    assert abs(math.degrees(wrap_angle(last.heading - last.state.heading))) < 4.0  # ~1 deg RMS
    east, north = world.from_gnss(last.latitude, last.longitude)
    assert math.hypot(east - last.state.x, north - last.state.y) < 4.0
    assert last.state.v > 0.5 and last.sensors.odom_position[0] > 0.3
    assert len(last.sensors.imu) == 5 and len(a[0].sensors.imu) == 1  # 20 Hz IMU, 4 Hz frames


def test_env_rejects_bad_calls(world):
    env = CampusEnv(world, scan=False)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0.0, 0.0)
    route = world.make_routes(1, 30.0, seed=3)[0]
    with pytest.raises(ValueError, match="condition"):
        env.reset(route, "dawn")
    with pytest.raises(ValueError, match="Route"):
        env.reset("route00")
    env.reset(route, "night2", seed=0)
    with pytest.raises(ValueError, match="steering must be finite"):
        env.step(float("nan"), 0.5)
    assert EGO_LENGTH == pytest.approx(0.985)
