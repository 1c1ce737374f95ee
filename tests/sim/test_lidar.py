"""The HDL-32E model: geometry against hand computation, labels, noise statistics, determinism."""

from __future__ import annotations

import numpy as np
import pytest

from ipclab.perception.projection import HDL32E_ELEVATIONS_DEG
from ipclab.sim.geometry import BOX, CYLINDER, LABELS, Primitives
from ipclab.sim.lidar import Lidar, LidarConfig
from ipclab.sim.world import World

EXACT = LidarConfig(range_sigma=0.0, dropout_base=0.0, reference_reflectivity=1e-9, intensity_sigma=0.0)
H = EXACT.height


def _wall(y=10.0, half_length=20.0, top=5.0, material="concrete-wall"):
    """A 0.2 m thick wall across the north, its south face at y - 0.1."""
    return Primitives.from_rows([(BOX, 0.0, y, np.pi / 2, half_length, 0.1, 0.0, top, material, 0)])


def test_firing_order_table():
    e = HDL32E_ELEVATIONS_DEG
    assert e.shape == (32,)
    assert e[0] == -30.67 and e[-1] == 10.67 and e[15] == 0.0
    # the lasers interleave two fans 1.33 deg apart (SPEC 5)
    assert np.allclose(np.diff(np.sort(e)), 4.0 / 3.0, atol=0.011)


def test_ray_straight_at_wall_returns_distance_and_label():
    world = World.custom(_wall())
    scan = Lidar(EXACT).scan(world, (0.0, 0.0, 0.0), frame=0)
    fwd = scan.azimuth == 0  # azimuth 0 = straight ahead (ego +y)
    tan = np.tan(np.radians(HDL32E_ELEVATIONS_DEG))
    # beam e hits the face at y = 9.9 if 1.8 + 9.9 tan(e) lies in [0, 5], else the ground (9.55 m for -10.67)
    on_wall = (H + 9.9 * tan >= 0) & (H + 9.9 * tan <= 5.0)
    assert on_wall.sum() == 16  # -9.33 deg and up
    wall = fwd & on_wall[scan.ring]
    assert wall.sum() == 16
    assert np.allclose(scan.points[wall, 1], 9.9, atol=1e-5)
    assert np.allclose(scan.points[wall, 0], 0.0, atol=1e-5)
    assert np.all(scan.labels[wall] == LABELS["building"]) and np.all(scan.classes[wall] == 13)
    r3 = np.linalg.norm(scan.points[wall, :3], axis=1)
    assert np.allclose(r3, 9.9 / np.cos(np.radians(HDL32E_ELEVATIONS_DEG[scan.ring[wall]])), atol=1e-5)
    # the ring just below the wall's foot reaches the asphalt in front of it: 1.8 / tan(10.67 deg) = 9.5536 m
    low = fwd & (scan.ring == 30)
    assert np.isclose(scan.points[low, 1][0], 9.5536, atol=1e-3) and scan.labels[low][0] == LABELS["road"]


def test_heading_rotates_the_world_into_the_ego_frame():
    # a wall 10 m to the WEST, seen by a vehicle facing west (heading +90 deg, CCW from north): straight ahead
    wall = Primitives.from_rows([(BOX, -10.0, 0.0, 0.0, 20.0, 0.1, 0.0, 5.0, "brick-wall", 0)])
    scan = Lidar(EXACT).scan(World.custom(wall), (0.0, 0.0, np.pi / 2), frame=0)
    hit = (scan.azimuth == 0) & (scan.ring == 15)  # the 0.00 deg laser
    assert np.allclose(scan.points[hit, :3], [[0.0, 9.9, 0.0]], atol=1e-5)
    # and 90 deg clockwise (azimuth index 225 at 0.4 deg) is the ego's right = north: nothing there
    assert not np.any((scan.azimuth == 225) & (scan.ring == 15))


def test_each_beam_hits_flat_ground_where_geometry_says():
    scan = Lidar(EXACT).scan(World.custom(ground="asphalt"), (3.0, -2.0, 0.7), frame=0)
    n_az = EXACT.n_azimuth
    for b, e in enumerate(HDL32E_ELEVATIONS_DEG):
        ring = scan.points[scan.ring == b]
        if e >= 0:
            assert len(ring) == 0  # level and upward beams see only sky
            continue
        d = H / np.tan(np.radians(-e))
        assert len(ring) == n_az  # the whole ring, 360 deg
        assert np.allclose(np.hypot(ring[:, 0], ring[:, 1]), d, rtol=1e-5)
        assert np.allclose(ring[:, 2], -H, atol=1e-5)
    # hand values: the lowest laser at 1.8 / tan(30.67 deg) = 3.0352 m, the -1.33 deg one at 77.53 m
    lowest = scan.points[scan.ring == 0]
    assert np.isclose(np.hypot(*lowest[0, :2]), 3.0352, atol=1e-3)
    assert np.isclose(np.hypot(*scan.points[scan.ring == 13][0, :2]), 77.529, atol=1e-2)
    assert np.all(scan.labels == LABELS["road"]) and np.all(scan.classes == 9)


def test_beams_over_a_low_box_hit_its_roof():
    car = Primitives.from_rows([(BOX, 0.0, 8.0, 0.0, 2.0, 0.9, 0.0, 1.5, "car-white", 7, LABELS["car"])])
    scan = Lidar(EXACT).scan(World.custom(car), (0.0, 0.0, 0.0), frame=0)
    fwd = (scan.azimuth == 0) & (scan.labels == LABELS["car"])
    z = scan.points[fwd, 2]
    y = scan.points[fwd, 1]
    side = np.isclose(y, 6.0, atol=1e-5)  # rear face of the car at y = 8 - 2
    roof = np.isclose(z, 1.5 - H, atol=1e-5) & ~side
    assert side.any() and roof.any() and np.all(side | roof)
    # a beam reaches the roof at d = (H - 1.5) / tan(-e), inside [6, 10]
    e = np.radians(HDL32E_ELEVATIONS_DEG[scan.ring[fwd][roof]])
    assert np.allclose(y[roof], (H - 1.5) / np.tan(-e), atol=1e-4)
    assert np.all((y[roof] >= 6.0) & (y[roof] <= 10.0))
    assert np.all(scan.instances[fwd] == 7)


def test_pole_cylinder_distance():
    pole = Primitives.from_rows([(CYLINDER, 0.0, 5.0, 0.0, 0.1, 0.1, 0.0, 6.0, "metal-pole", 0)])
    scan = Lidar(EXACT).scan(World.custom(pole), (0.0, 0.0, 0.0), frame=0)
    hit = (scan.azimuth == 0) & (scan.ring == 15)
    assert np.allclose(scan.points[hit, 1], 4.9, atol=1e-5) and scan.labels[hit][0] == LABELS["pole"]
    # the pole subtends 2 asin(0.1 / 5) = 2.29 deg: azimuths within +-1.15 deg see it, 0.4 deg apart
    level = (scan.ring == 15) & (scan.labels == LABELS["pole"])
    assert level.sum() == 5


def test_range_noise_sigma_and_sunlight():
    cfg = LidarConfig(dropout_base=0.0, reference_reflectivity=1e-9)
    world = World.custom(ground="grass")
    for condition, factor in (("night", 1.0), ("noon1", 1.5)):
        scan = Lidar(cfg, seed=3).scan(world, (0.0, 0.0, 0.0), frame=0, condition=condition)
        e = np.radians(HDL32E_ELEVATIONS_DEG[scan.ring])
        true = H / np.sin(-e)
        err = np.linalg.norm(scan.points[:, :3], axis=1) - true
        assert abs(err.mean()) < 1e-3
        assert np.isclose(err.std(), 0.02 * factor, rtol=0.05)


def test_dropouts_grow_with_range_and_fall_with_reflectivity():
    cfg = LidarConfig()
    lidar = Lidar(cfg, seed=1)
    n_az = cfg.n_azimuth
    rings = {}
    for ground in ("asphalt", "grass"):
        world = World.custom(ground=ground, extent=150.0)
        scan = lidar.scan(world, (0.0, 0.0, 0.0), frame=0, condition="night")
        rings[ground] = np.bincount(scan.ring, minlength=32) / n_az
    # lowest laser (3 m) vs the -1.33 deg laser (77.5 m): the far ring keeps fewer returns; asphalt is lost
    # beyond 100 sqrt(0.1 / 0.2) = 70.7 m
    for kept in rings.values():
        assert kept[0] > 0.95 and kept[13] < kept[0] - 0.2
    assert rings["asphalt"][13] == 0.0
    # model value on asphalt (rho 0.1) at 38.6 m: lost range 100 sqrt(0.1 / 0.2) = 70.7 m,
    # p = 0.02 + 0.98 (38.64 / 70.71)^2 = 0.313; grass (rho 0.38) keeps more
    r = H / np.sin(np.radians(2.67))
    expected = 1 - (0.02 + 0.98 * (r / (100 * np.sqrt(0.5))) ** 2)
    assert abs(rings["asphalt"][11] - expected) < 0.05
    assert rings["grass"][11] > rings["asphalt"][11]


def test_deterministic_by_seed_and_frame():
    world = World.generate("train_val", 0)
    pose = (*world.lanes[0].xy[3], 0.2)
    a = Lidar(seed=5).scan(world, pose, frame=4, condition="noon")
    b = Lidar(seed=5).scan(world, pose, frame=4, condition="noon")
    c = Lidar(seed=5).scan(world, pose, frame=5, condition="noon")
    assert np.array_equal(a.points, b.points) and np.array_equal(a.labels, b.labels)
    assert not np.array_equal(a.points[:100], c.points[:100])
    # the internal stream is deterministic too
    s1, s2 = Lidar(seed=2), Lidar(seed=2)
    for _ in range(2):
        assert np.array_equal(s1.scan(world, pose).points, s2.scan(world, pose).points)
    # a campus scan sees a realistic mix of classes
    assert {40, 48, 72}.issubset(set(np.unique(a.labels).tolist()))
    assert 15_000 < len(a) < 28_800


def test_porous_foliage_lets_some_beams_through():
    crown = Primitives.from_rows([(CYLINDER, 0.0, 6.0, 0.0, 2.0, 2.0, 0.0, 8.0, "foliage", 0)])
    scan = Lidar(EXACT, seed=0).scan(World.custom(crown), (0.0, 0.0, 0.0), frame=0)
    up = scan.ring == 31  # +10.67 deg: behind the crown is open sky
    leaf = np.abs(scan.points[:, 0]) < 1.0
    frac = np.sum(up & leaf) / max(np.sum((scan.azimuth < 10) | (scan.azimuth > 890)), 1)
    assert 0.0 < frac < 1.0
    n_leaf = np.sum((scan.labels == LABELS["vegetation"]) & (scan.ring == 31))
    n_rays = 2 * int(np.degrees(np.arcsin(2.0 / 6.0)) / 0.4) + 1
    assert 0.55 < n_leaf / n_rays < 0.85  # porosity 0.3


def test_bad_input():
    world = World.custom()
    with pytest.raises(ValueError, match="pose"):
        Lidar().scan(world, (0.0, np.nan, 0.0))
    with pytest.raises(ValueError, match="pose"):
        Lidar().scan(world, (0.0, 1.0))
    with pytest.raises(ValueError, match="condition"):
        Lidar().scan(world, (0.0, 0.0, 0.0), condition="dawn")
    with pytest.raises(ValueError, match="azimuth_step_deg"):
        LidarConfig(azimuth_step_deg=20.0)
    assert LidarConfig(azimuth_step_deg=0.166).n_azimuth == 2169  # the real sensor: 69,408 rays
    with pytest.raises(ValueError, match="ground"):
        World.custom(ground="lava")


def test_ray_directions_match_points():
    d = Lidar(EXACT).ray_directions()
    assert d.shape == (900 * 32, 3)
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0)
    assert np.allclose(d[0], [0.0, np.cos(np.radians(30.67)), -np.sin(np.radians(30.67))])


def test_traffic_actors_carry_moving_labels_and_instances():
    from ipclab.sim.actors import Actor
    from ipclab.sim.traffic import Traffic

    traffic = Traffic.__new__(Traffic)
    traffic.condition = "evening1"
    car = Actor("car", 0.0, 10.0, 0.0, 5.0, 4.3, 1.75, 1.5, "car-silver", 3, "lane")
    person = Actor("person", -4.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.7, "clothing-light", 4, "crossing")
    traffic.actors = [car, person]
    scan = Lidar(EXACT).scan(World.custom(), (0.0, 0.0, 0.0), traffic, frame=0)
    on_car = scan.instances == 3
    assert np.all(scan.labels[on_car] == LABELS["moving-car"]) and np.all(scan.classes[on_car] == 1)
    # the rear bumper at y = 10 - 2.15 faces the sensor
    level = on_car & (scan.ring == 15) & (scan.azimuth == 0)
    assert np.allclose(scan.points[level, 1], 7.85, atol=1e-5)
    on_person = scan.instances == 4
    assert on_person.any() and np.all(scan.labels[on_person] == LABELS["person"])  # standing: static label
    assert np.all(scan.classes[on_person] == 6)
    # the person (radius 0.25 at 4 m to the left, azimuth 270 deg) is met at 3.75 m
    side = on_person & (scan.ring == 15) & (scan.azimuth == 675)
    assert np.allclose(scan.points[side, :2], [[-3.75, 0.0]], atol=1e-4)


def test_the_one_shape_footprint_paths_give_the_mixed_paths_bits():
    from ipclab.sim.lidar import ray_footprint

    rng = np.random.default_rng(7)
    n = 2_000
    psi = rng.uniform(-np.pi, np.pi, n)
    sa, ca = np.sin(psi), np.cos(psi)
    cx, cy = rng.uniform(-20, 20, n), rng.uniform(-20, 20, n)
    h = rng.uniform(-np.pi, np.pi, n)
    ux, uy, hl, hw = -np.sin(h), np.cos(h), rng.uniform(0.1, 5, n), rng.uniform(0.0, 3, n)
    cyl = rng.random(n) < 0.5
    mixed = ray_footprint(sa, ca, cx, cy, ux, uy, hl, hw, cyl)
    assert np.isfinite(mixed[0]).sum() > 100  # some rays meet their footprint
    for shape in (True, False):
        k = cyl == shape
        one = ray_footprint(sa[k], ca[k], cx[k], cy[k], ux[k], uy[k], hl[k], hw[k], shape)
        for a, b in zip(one, mixed):
            assert np.array_equal(a, b[k])
        d_in, d_out, cos = ray_footprint(sa[k], ca[k], cx[k], cy[k], ux[k], uy[k], hl[k], hw[k], shape,
                                          cos=False)
        assert cos is None and np.array_equal(d_in, mixed[0][k]) and np.array_equal(d_out, mixed[1][k])
    # by hand: a ray north meets a unit circle at (0, 5) from 4 m to 6 m, a 2 x 1 m box there from 4.5 m
    assert [float(v) for v in ray_footprint(0.0, 1.0, 0.0, 5.0, 0.0, 1.0, 1.0, 0.5, True)[:2]] == [4.0, 6.0]
    assert [float(v) for v in ray_footprint(0.0, 1.0, 0.0, 5.0, 1.0, 0.0, 1.0, 0.5, False)[:2]] == [4.5, 5.5]


def test_traffic_shapes_are_shared_until_an_actor_moves():
    from ipclab.sim.actors import shapes
    from ipclab.sim.traffic import Traffic

    world = World.generate("train_val", 0)
    route = world.make_routes(1, 60.0, seed=0)[0]
    ego = (*route.xy[0], route.headings[0])
    traffic = Traffic(world, "noon", 0, ego=ego)
    first = traffic.primitives()
    assert traffic.primitives() is first  # the camera's call after the LiDAR's costs nothing
    assert not first.cx.flags.writeable
    fresh = shapes(traffic.actors)
    assert all(np.array_equal(getattr(first, f), getattr(fresh, f)) for f in ("cx", "cy", "hl", "z1"))
    traffic.step(0.25, ego)
    moved = traffic.primitives()
    assert moved is not first and np.array_equal(moved.cx, shapes(traffic.actors).cx)
    traffic.actors[0].x += 1.0  # a change made from outside counts too
    assert np.array_equal(traffic.primitives().cx, shapes(traffic.actors).cx)
    assert not np.array_equal(traffic.primitives().cx, moved.cx)


def test_expand_runs_by_hand():
    from ipclab.sim.geometry import expand_runs

    owner, place = expand_runs(np.array([2, 0, 3, 1]))
    assert owner.tolist() == [0, 0, 2, 2, 2, 3] and place.tolist() == [0, 1, 0, 1, 2, 0]
    owner, place = expand_runs(np.zeros(3, np.int64))
    assert owner.size == 0 and place.size == 0
