"""The safety driver's rule, branch by branch, on scripted drives whose verdict a hand computation gives.

Every drive here runs on a hand-built world (``World.custom``: a straight route north along x = 0, the lane
centre; Japan drives on the left, so the road's centreline lies 1.5 m to the right, at x = +1.5, and in the
road world below the kerb 1.5 m to the left, at x = -1.5). The expected frame of each takeover is worked out
from the logged states with the vehicle model alone, as a person with a stopwatch and the rule would.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from ipclab.control.vehicle import CRUISE_SPEED, DT, VehicleState
from ipclab.control.vehicle import step as vehicle_step
from ipclab.online.drive import drive_route
from ipclab.online.drivers import ScriptedDriver
from ipclab.online.safety import SafetyDriver, SafetyRule
from ipclab.sim.env import EGO_CENTRE_FORWARD, EGO_LENGTH, EGO_WIDTH, SUBSTEPS, CampusEnv
from ipclab.sim.geometry import MATERIAL_INDEX, rectangle_corners
from ipclab.sim.roads import LANE_OFFSET, Route
from ipclab.sim.world import World

LOOSE = SafetyRule(lane_half_width=50.0, clearance=0.0)  # a rule that never takes over on these worlds


def _route(world: World, length: float = 50.0) -> Route:
    y = np.arange(0.0, length + 1e-9, 0.5)
    return Route("straight", np.column_stack([np.zeros_like(y), y]), (), (), world.origin)


def _corners_x(x: float, y: float, heading: float) -> np.ndarray:
    """x of the footprint's corners, by hand (the footprint's centre is EGO_CENTRE_FORWARD ahead)."""
    cx, cy = x - EGO_CENTRE_FORWARD * math.sin(heading), y + EGO_CENTRE_FORWARD * math.cos(heading)
    return rectangle_corners(cx, cy, heading, EGO_LENGTH, EGO_WIDTH)[:, 0]


def _next(state: VehicleState, steering: float, throttle: float) -> VehicleState:
    for _ in range(SUBSTEPS):
        state = vehicle_step(state, steering, throttle, DT / SUBSTEPS)
    return state


def _first_frame(log, outside) -> int:
    """The first frame at which the current pose or the one a frame later under the proposed command has a
    footprint corner ``outside`` (a predicate on the corners' x)."""
    for k in range(len(log.xy) - 1):
        now = VehicleState(*log.xy[k], log.heading[k], *log.wheels[k])
        ahead = _next(now, log.proposed_steering[k], log.proposed_throttle[k])
        if any(outside(_corners_x(s.x, s.y, s.heading)) for s in (now, ahead)):
            return k
    raise AssertionError("never outside")


def test_crossing_the_centreline_into_the_oncoming_lane_is_taken_over_on_the_frame_it_would_happen():
    world = World.custom(ground="asphalt")
    route = _route(world)
    free, free_log = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(range(8, 20)), seed=3,
                                 rule=LOOSE)
    assert free.interventions == 0
    # the centreline is 1.5 m to the right of the lane centre: x = +1.5 on a route heading north
    expected = _first_frame(free_log, lambda xs: xs.max() > LANE_OFFSET)
    result, log = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(range(8, 20)), seed=3)
    assert result.interventions >= 1 and result.events[0]["reason"] == "centreline"
    assert result.events[0]["start"] == expected
    np.testing.assert_array_equal(log.xy[: expected + 1], free_log.xy[: expected + 1])
    assert free_log.xy[expected + 1:, 0].max() > 1.0  # left alone, it would have gone on into that lane
    # the first release's rule let the pose point reach 2 m, the footprint's edge 0.78 m into that lane
    old, _ = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(range(8, 20)), seed=3,
                         rule=SafetyRule.v1())
    assert old.events[0]["start"] > expected if old.events else True


def _road_world() -> World:
    """Grass, with a road from the kerb 1.5 m left of the lane centre (x = -1.5) to x = +4.5."""
    world = World.custom(ground="grass")
    g = world.ground
    x = g.x0 + (np.arange(g.shape[1]) + 0.5) * g.res
    g.codes[:, (x > -LANE_OFFSET) & (x < 3 * LANE_OFFSET)] = MATERIAL_INDEX["asphalt"]
    return world


def test_leaving_the_road_on_the_left_is_taken_over_before_the_kerb():
    world = _road_world()
    route = _route(world)
    agent = lambda: ScriptedDriver(range(6, 18), swerve_steering=0.4)  # noqa: E731  (a swerve to the left, to the kerb)
    free, free_log = drive_route(CampusEnv(world, scan=False), route, agent(), seed=1, rule=LOOSE)
    kerb = -LANE_OFFSET
    expected = _first_frame(free_log, lambda xs: xs.min() < kerb)
    result, _ = drive_route(CampusEnv(world, scan=False), route, agent(), seed=1)
    assert result.events[0]["reason"] == "off-road" and result.events[0]["start"] == expected
    assert result.collisions == 0 and result.completed


def test_a_collision_on_the_arrival_frame_is_an_intervention():
    obs = SimpleNamespace(frame=57, collision=True)
    driver = SafetyDriver(SafetyRule())
    driver.finish(obs, completed=True)
    assert [(e.start, e.reason, e.end) for e in driver.interventions] == [(57, "collision", 58)]
    old = SafetyDriver(SafetyRule.v1())
    old.finish(obs, completed=True)
    assert old.interventions == []  # the first release's loop ended before looking
    clean = SafetyDriver(SafetyRule())
    clean.finish(SimpleNamespace(frame=57, collision=False), completed=True)
    assert clean.interventions == []


def test_a_crawling_driver_is_taken_over_once_every_stall_period():
    world = World.custom(ground="asphalt")
    route = _route(world, 30.0)
    rule = SafetyRule()
    crawl = ScriptedDriver(throttle=0.15)  # about 0.19 m/s: more than 0.1 m in 5 s, far less than the expert
    result, log = drive_route(CampusEnv(world, scan=False), route, crawl, seed=0, max_frames=80, rule=rule)
    # By hand: on a clear straight the expert aims at the cruise speed, so its pace over a 5 s window is
    # 20 frames x 0.25 s x 1.25 m/s = 6.25 m; half of it is 3.125 m. The window first fills at frame 20.
    window = round(rule.stall_time / DT)
    assert log.progress[window] - log.progress[0] < rule.crawl_fraction * window * DT * CRUISE_SPEED
    assert log.progress[window] - log.progress[0] > rule.stall_distance  # not a stand-still
    starts = [e["start"] for e in result.events if e["reason"] == "stall"]
    assert starts[0] == window
    # handed back after 2 s, the next window fills 20 frames later: one takeover per stall period
    assert all(b - a == window + round(rule.handback_time / DT) for a, b in zip(starts, starts[1:]))
    assert len(starts) >= 3
    old, _ = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(throttle=0.15), seed=0,
                         max_frames=80,
                         rule=SafetyRule.v1())
    assert old.interventions == 0  # the first release's rule let it crawl
    keeper, _ = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(), seed=0, rule=rule)
    assert keeper.interventions == 0 and keeper.completed
    assert result.per_km > keeper.per_km and result.interventions > keeper.interventions


def test_a_drive_reaching_the_time_limit_is_finished_by_the_safety_driver():
    world = World.custom(ground="asphalt")
    route = _route(world, 40.0)
    result, log = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(throttle=1.0), seed=0,
                              max_frames=12)
    assert not result.completed and not result.gave_up
    assert [(e["reason"], e["start"]) for e in result.events] == [("unfinished", 12)]
    remaining = route.length - log.progress[-1]
    assert result.credited_distance == pytest.approx(remaining, abs=1e-6)
    assert result.credited_time == pytest.approx(remaining / CRUISE_SPEED, abs=1e-6)
    assert result.intervention_time == pytest.approx(remaining / CRUISE_SPEED, abs=1e-6)
    covered_km = (result.distance + result.credited_distance) / 1000.0
    assert result.per_km == pytest.approx(1 / covered_km, rel=1e-6)
    assert result.total_time == pytest.approx(12 * DT + remaining / CRUISE_SPEED, abs=1e-6)


def test_a_deadlock_given_up_credits_the_rest_of_the_route_to_the_safety_driver():
    from ipclab.sim.geometry import BOX, Primitives

    # a wall across the road 14 m ahead: the safety driver stops before it and after 15 s gives up
    world = World.custom(Primitives.from_rows([(BOX, 0.0, 14.0, math.pi / 2, 4.0, 0.1, 0.0, 2.0,
                                                "concrete-wall", 1)]), ground="asphalt")
    route = _route(world)
    result, log = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(), seed=0)
    assert result.gave_up and not result.completed
    assert [e["reason"] for e in result.events] == ["clearance"]  # driving already: no second takeover
    remaining = route.length - log.progress[-1]
    assert remaining > 30.0
    driven = np.count_nonzero(log.expert_drives) * DT
    assert result.credited_distance == pytest.approx(remaining, abs=1e-6)
    assert result.intervention_time == pytest.approx(driven + remaining / CRUISE_SPEED, abs=1e-6)


def _pedestrian_at(world: World, route: Route, situations, rule: SafetyRule, frames: int):
    """Drive the lane-keeper ``frames`` frames; the environment then holds that frame's traffic."""
    env = CampusEnv(world, scan=False)
    drive_route(env, route, ScriptedDriver(), seed=0, situations=situations, rule=rule, max_frames=frames)
    (person,) = [a for a in env.traffic.actors if a.kind == "person"]
    return env, (person.x, person.y)


def test_clearance_sees_a_pedestrian_where_it_will_be_not_where_it_is():
    from ipclab.sim.situations import CROSS_SPEED, Situation

    # a lane-keeper that never brakes, and a pedestrian who steps out from the far sidewalk at s = 30 m
    world = World.custom(ground="asphalt")
    route = _route(world, 60.0)
    crossing = (Situation("crossing", 30.0),)
    rule = SafetyRule()
    result, log = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(), seed=0,
                              situations=crossing, rule=rule)
    first = result.events[0]
    assert (first["reason"], first["cause"]) == ("clearance", "person")
    assert result.collisions == 0 and result.completed and result.interventions == 1
    k = first["start"]
    env, now = _pedestrian_at(world, route, crossing, rule, k)
    assert env.obstacle_within(rule.clearance) is None  # at the takeover nobody is within 0.5 m yet ...
    assert env.obstacle_within(2.0) is not None  # ... but the pedestrian is close, and walking
    _, later = _pedestrian_at(world, route, crossing, rule, k + 1)
    assert math.hypot(later[0] - now[0], later[1] - now[1]) == pytest.approx(CROSS_SPEED * DT, rel=0.05)
    # without the second of foresight the same pedestrian is seen later
    blind, _ = drive_route(CampusEnv(world, scan=False), route, ScriptedDriver(), seed=0, situations=crossing,
                           rule=SafetyRule(foresight=0.0))
    assert blind.events[0]["start"] > k


def test_the_handback_waits_until_nothing_is_about_to_be_reached():
    # handback_time 0, so only the state decides: on the lane, aligned, nothing within the clearance, and
    # the expert's next obstacle further than handback_gap (5 m) ahead
    driver = SafetyDriver(SafetyRule(handback_time=0.0))
    env = SimpleNamespace(obstacle_within=lambda clearance, *pose: None)
    on_lane = SimpleNamespace(lateral_offset=0.0, heading_error=0.0)
    ahead = lambda d: SimpleNamespace(obstacle=None if d is None else SimpleNamespace(distance=d))  # noqa: E731
    assert [driver.may_hand_back(env, on_lane, ahead(d)) for d in (None, 5.1, 5.0, 4.9, 0.5)] == [
        True, True, False, False, False]
    off = SimpleNamespace(lateral_offset=0.31, heading_error=0.0)  # handback_lateral 0.3 m
    askew = SimpleNamespace(lateral_offset=0.0, heading_error=math.radians(11))  # handback_heading 10 deg
    assert not driver.may_hand_back(env, off, ahead(None))
    assert not driver.may_hand_back(env, askew, ahead(None))
    crowded = SimpleNamespace(obstacle_within=lambda clearance, *pose: "person")
    assert not driver.may_hand_back(crowded, on_lane, ahead(None))
    no_gap = SafetyDriver(SafetyRule(handback_time=0.0, handback_gap=0.0))
    assert no_gap.may_hand_back(env, on_lane, ahead(0.5))


def test_the_rule_is_checked_on_construction():
    with pytest.raises(ValueError, match="version must be one of"):
        SafetyRule(version=3)
    with pytest.raises(ValueError, match="lane_half_width .* must exceed handback_lateral"):
        SafetyRule(lane_half_width=0.2)
    with pytest.raises(ValueError, match="crawl_fraction must be < 1"):
        SafetyRule(crawl_fraction=1.0)
    assert SafetyRule.v1().to_dict()["version"] == 1 and SafetyRule().lane_half_width == LANE_OFFSET
