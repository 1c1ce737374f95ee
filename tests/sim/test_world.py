"""The simulated campus: determinism, roads and routes, labels, traffic by condition."""

from __future__ import annotations

import numpy as np
import pytest

from ipclab.perception.classes import LEARNING_MAP
from ipclab.sim.actors import Actor
from ipclab.sim.density import DENSITY
from ipclab.sim.geometry import BOX, LABELS, MATERIALS, Primitives
from ipclab.sim.roads import LANE_OFFSET, ROAD_HALF_WIDTH
from ipclab.sim.traffic import Traffic, path_obstacle
from ipclab.sim.world import AREAS, World, WorldConfig, area_for_split


@pytest.fixture(scope="module")
def world() -> World:
    return World.generate("train_val", 0)


@pytest.fixture(scope="module")
def routes(world):
    return world.make_routes(4, 180.0, seed=2)


def test_generation_is_deterministic_by_seed(world):
    again = World(AREAS["train_val"], 0, WorldConfig())  # built afresh, not the cached object
    assert again is not world
    for name in ("cx", "cy", "hl", "z1", "label"):
        assert np.array_equal(getattr(again.static_primitives, name), getattr(world.static_primitives, name))
    assert np.array_equal(again.ground.codes, world.ground.codes)
    other = World.generate("train_val", 1)
    assert not np.array_equal(other.nodes, world.nodes)
    assert World.generate("train_val", 0) is world  # cached


def test_areas_are_separate_with_their_own_layout():
    from ipclab.route.geodesy import CAMPUS_ORIGIN, gnss_to_local

    assert AREAS["train_val"].origin == CAMPUS_ORIGIN
    test = World.generate("test", 0)
    east, north = gnss_to_local(*test.origin, *CAMPUS_ORIGIN, 0.0, method="wgs84")
    assert 1000.0 < np.hypot(east, north) < 2000.0  # 1.2 km south-east: the two areas never overlap
    assert test.nodes.shape != World.generate("train_val", 0).nodes.shape
    assert area_for_split("val_routes") == "train_val" and area_for_split("test") == "test"
    with pytest.raises(ValueError, match="split"):
        area_for_split("holdout")
    with pytest.raises(ValueError, match="area"):
        World.generate("moon")


def test_every_surface_has_a_semantickitti_label_and_material(world):
    labels = set(np.unique(world.static_primitives.label).tolist())
    ground = set(np.unique(world.ground_label(*np.meshgrid(np.linspace(-150, 150, 301),
                                                          np.linspace(-120, 120, 241)))).tolist())
    assert ground == {40, 44, 48, 72}  # road, parking, sidewalk, terrain
    assert {50, 51, 70, 71, 80, 81}.issubset(labels)  # building, fence, vegetation, trunk, pole, sign
    for lab in labels | ground | {LABELS[k] for k in LABELS if k != "unlabeled"}:
        assert lab in LEARNING_MAP and LEARNING_MAP[lab] != 0
    for m in MATERIALS.values():
        assert 0.0 <= m.reflectivity <= 1.0 and 0.0 <= m.porosity < 1.0 and len(m.color) == 3


def test_nothing_solid_stands_on_the_road(world):
    p = world.static_primitives
    low = p.z0 < 1.9
    assert not np.any(world.on_road(p.cx[low], p.cy[low]))
    # nor within 0.5 m of a lane centre (a lane runs 1.5 m left of the centreline, 1.5 m from the kerb)
    for lane in world.lanes[::3]:
        near = p.near(*lane.xy.mean(axis=0), 0.5 * lane.length + 5.0)
        near = near.select(near.z0 < 1.9)
        if len(near):
            assert near.distance_to(lane.xy[:, 0], lane.xy[:, 1]).min() > 0.5


def test_lanes_keep_left(world):
    lane = world.lanes[0]
    i, j = world.edges[lane.edge]
    a, b = world.nodes[i], world.nodes[j]
    d = (b - a) / np.hypot(*(b - a))
    left = np.array([-d[1], d[0]])
    if len(world.road_polylines[lane.edge]) == 2:  # straight road: exact offset
        assert np.allclose((lane.xy - a) @ left, LANE_OFFSET, atol=1e-9)
    assert np.all(world.on_road(lane.xy[:, 0], lane.xy[:, 1]))


def test_routes_are_continuous_on_the_road_and_turn(world, routes):
    for r in routes:
        step = np.hypot(*np.diff(r.xy, axis=0).T)
        assert step.max() < 0.5 + 1e-6 and abs(r.length - 180.0) < 0.6
        assert any(t != "straight" for _, t in r.turns)
        # the lane centre and a WHILL-wide band around it stay on asphalt
        h = r.headings
        for off in (-0.4, 0.0, 0.4):
            x = r.xy[:, 0] + off * np.cos(h)
            y = r.xy[:, 1] + off * np.sin(h)
            assert np.all(world.on_road(x, y))
        x, y, h0 = r.start_pose
        assert not world.collides(x, y, h0, 1.0, 0.6)
    assert len({r.start_lane for r in routes}) == len(routes)
    again = World.generate("train_val", 0).make_routes(4, 180.0, seed=2)
    assert all(np.array_equal(a.xy, b.xy) for a, b in zip(routes, again))


def test_route_gnss_points_are_12_m_apart(world, routes):
    from ipclab.route.geodesy import gnss_to_local

    r = routes[0]
    lat, lon = r.gnss()
    x, y = gnss_to_local(lat, lon, *world.origin, 0.0, method="wgs84")
    pts = np.stack([x, y], axis=1)
    assert np.allclose(pts, r.route_points(), atol=1e-6)  # round trip through the geodesic
    assert np.allclose(pts[0], r.xy[0], atol=1e-6) and np.allclose(pts[-1], r.xy[-1], atol=1e-6)
    chord = np.hypot(*np.diff(pts, axis=0).T)
    assert len(pts) == 16  # 180 m: points at 0, 12, ..., 180
    assert np.all(chord <= 12.0 + 1e-6) and np.median(chord) > 11.99  # shorter only across a turn
    assert 34.69 < lat.min() and lat.max() < 34.71


def test_ground_labels_and_on_road(world):
    lane = world.lanes[4]
    x, y = lane.xy[len(lane.xy) // 2]
    assert world.ground_label(x, y) == LABELS["road"] and world.on_road(x, y)
    h = lane.s[1] - lane.s[0]
    assert h > 0
    # sidewalk beyond the kerb: centreline + 4 m on either side of a straight road
    k = next(i for i, p in enumerate(world.road_polylines) if len(p) == 2)
    a, b = world.road_polylines[k]
    mid, d = (a + b) / 2, (b - a) / np.hypot(*(b - a))
    left = np.array([-d[1], d[0]])
    assert world.ground_label(*(mid + (ROAD_HALF_WIDTH + 1.0) * left)) == LABELS["sidewalk"]
    assert world.ground_label(*(mid - (ROAD_HALF_WIDTH + 1.0) * left)) == LABELS["sidewalk"]
    assert world.ground_label(1e4, 1e4) == LABELS["terrain"]
    with pytest.raises(ValueError, match="finite"):
        world.on_road(np.array([0.0, np.nan]), 0.0)


def test_static_collision_query():
    wall = Primitives.from_rows([(BOX, 0.0, 5.0, np.pi / 2, 3.0, 0.1, 0.0, 2.0, "block-fence", 0)])
    crown = Primitives.from_rows([(BOX, 0.0, -5.0, 0.0, 3.0, 3.0, 2.5, 6.0, "foliage", 0)])
    w = World.custom(Primitives.concat(wall, crown))
    assert w.collides(0.0, 4.5, 0.0, 1.0, 0.6)  # front edge at 5.0 > wall face at 4.9
    assert not w.collides(0.0, 4.3, 0.0, 1.0, 0.6)  # front edge at 4.8: 0.1 m short
    assert not w.collides(0.0, -5.0, 0.0, 1.0, 0.6)  # under a crown that starts at 2.5 m
    assert w.collides(3.3, 4.9, np.pi / 4, 1.0, 0.6)  # a corner touching the wall's end


def _moving(t: Traffic) -> int:
    return sum(1 for a in t.actors if a.role != "parked")


def test_traffic_density_noon_evening_night(world):
    d = [DENSITY[c] for c in ("noon", "evening", "night")]
    for field in ("cars_per_km", "pedestrians_per_km", "bicyclists_per_km", "parking_occupancy"):
        assert getattr(d[0], field) > getattr(d[1], field) > getattr(d[2], field)
    for seed in range(3):
        n = [_moving(Traffic(world, c, seed=seed)) for c in ("noon", "evening", "night")]
        conditions = ("noon", "evening", "night")
        parked = [len(Traffic(world, c, seed=seed).actors) - m for c, m in zip(conditions, n)]
        assert n[0] > n[1] > n[2] > 0 and parked[0] > parked[1] > parked[2]
    assert Traffic(world, "noon2", seed=0).condition == "noon2"
    with pytest.raises(ValueError, match="condition"):
        Traffic(world, "dusk")


def test_traffic_moves_on_its_ground_and_is_deterministic(world, routes):
    ego = routes[0].start_pose
    a, b = Traffic(world, "noon", seed=4, ego=ego), Traffic(world, "noon", seed=4, ego=ego)
    for _ in range(24):  # 6 s
        a.step(0.25, ego)
        b.step(0.25, ego)
    assert [(p.x, p.y) for p in a.actors] == [(p.x, p.y) for p in b.actors]
    for p in a.actors:
        label = int(world.ground_label(p.x, p.y))
        if p.role == "lane":
            assert label == LABELS["road"]
            assert p.moving == (p.label in (LABELS["moving-car"], LABELS["moving-truck"]))
        elif p.role == "sidewalk":
            assert label == LABELS["sidewalk"]
            assert p.label in (LABELS["moving-person"], LABELS["moving-bicyclist"])
        assert np.hypot(p.x - ego[0], p.y - ego[1]) > 0.75 or p.role == "parked"
    # cars covered 6 s at up to 7 m/s
    moved = [p for p in a.actors if p.role == "lane"]
    assert moved and max(p.speed for p in moved) <= 7.0 + 1e-9


def test_cars_never_drive_into_a_standing_ego(world):
    lane = world.lanes[2]
    x, y = lane.xy[len(lane.xy) // 2]
    d = lane.xy[len(lane.xy) // 2 + 1] - lane.xy[len(lane.xy) // 2]
    ego = (float(x), float(y), float(np.arctan2(-d[0], d[1])))
    t = Traffic(world, "noon", seed=0, ego=ego)
    # a car right behind the ego in its lane, driving at it
    k = len(lane.xy) // 2 - 24  # 12 m back
    t.actors.append(Actor("car", *lane.xy[k], ego[2], 5.0, 4.3, 1.75, 1.5, "car-red", 999, "lane",
                          lane.xy.copy(), s=float(lane.s[k]), v_des=5.0, lane=lane.index))
    for _ in range(160):  # 40 s
        t.step(0.25, ego)
        centre = (ego[0] - 0.25 * np.sin(ego[2]), ego[1] + 0.25 * np.cos(ego[2]))
        assert not t.collides(*centre, ego[2], 1.0, 0.56)
    follower = t.actors[-1]
    gap = np.hypot(follower.x - x, follower.y - y)
    assert follower.speed == 0.0 and 2.0 < gap < 12.0


def test_path_obstacle_distance():
    w = World.custom()
    path = np.stack([np.zeros(41), np.linspace(0.0, 20.0, 41)], axis=1)  # north along x = 0
    t = Traffic.__new__(Traffic)
    t.actors = [Actor("person", 0.3, 8.0, 0.0, 0.0, 0.5, 0.5, 1.7, "clothing-dark", 1, "sidewalk")]
    ob = path_obstacle(w, t, path, half_width=0.6)
    # the person's circle (r 0.25) at 0.3 m from the path: inside the 0.6 m corridor from y = 8 - sqrt(...)
    expect = 8.0 - np.sqrt((0.6 + 0.25) ** 2 - 0.3**2)
    assert ob is not None and ob.kind == "person" and abs(ob.distance - expect) < 0.13
    t.actors[0].x = 1.2  # 0.95 m clear of the path: no obstacle
    assert path_obstacle(w, t, path, half_width=0.6) is None
    # a pedestrian walking west towards the path from 3 m to the right at 1.5 m/s arrives within 3 s
    walker = Actor("person", 3.0, 10.0, np.pi / 2, 1.5, 0.5, 0.5, 1.7, "clothing-red", 1, "crossing",
                   np.array([[3.0, 10.0], [-3.0, 10.0]]))
    t.actors = [walker]
    ob = path_obstacle(w, t, path, half_width=0.6, horizon=3.0)
    assert ob is not None and ob.speed == 1.5 and 9.0 < ob.distance < 10.0
    assert path_obstacle(w, t, path, half_width=0.6, horizon=1.0) is None
    with pytest.raises(ValueError, match="path"):
        path_obstacle(w, t, np.zeros((1, 2)), 0.6)
