"""The online test: the safety driver's rule, the drivers, the campaign's bookkeeping, Table 5 arithmetic."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from ipclab._hash import import_closure
from ipclab.control.vehicle import DT, VehicleState
from ipclab.control.vehicle import step as vehicle_step
from ipclab.online.campaign import ONLINE_ROOTS, plan_drives, run_online
from ipclab.online.drive import DriveResult, drive_route
from ipclab.online.drivers import ExpertDriver, RouteFollower, ScriptedDriver
from ipclab.online.routes import drive_seed, online_routes
from ipclab.online.safety import SafetyRule
from ipclab.online.spec import DriverSpec, sensor_setup
from ipclab.online.tables import PAPER_ROUTE_KM, condition_table, table5_markdown
from ipclab.route.geodesy import wrap_angle
from ipclab.sim.env import EGO_CENTRE_FORWARD, EGO_LENGTH, EGO_WIDTH, SUBSTEPS, CampusEnv
from ipclab.sim.geometry import BOX, Primitives, rectangle_corners
from ipclab.sim.roads import Route
from ipclab.sim.world import World

WALL_FACE = 1.5  # [m] east of the lane centre: the wall's west face


def _straight_route(world: World, length: float = 50.0) -> Route:
    y = np.arange(0.0, length + 1e-9, 0.5)
    return Route("straight", np.column_stack([np.zeros_like(y), y]), (), (), world.origin)


def _wall_world(wall: bool) -> World:
    # a wall from y = -20 m to 70 m along the whole route, 0.2 m thick
    rows = [(BOX, WALL_FACE + 0.1, 25.0, 0.0, 45.0, 0.1, 0.0, 2.0, "concrete-wall", 1)] if wall else []
    return World.custom(Primitives.from_rows(rows), ground="asphalt")


def _grown_corners(x: float, y: float, heading: float, clearance: float) -> np.ndarray:
    """Corners of the footprint grown by ``clearance`` at the front and sides, by hand."""
    fx, fy = -math.sin(heading), math.cos(heading)
    c = EGO_CENTRE_FORWARD + 0.5 * clearance
    return rectangle_corners(x + c * fx, y + c * fy, heading, EGO_LENGTH + clearance,
                             EGO_WIDTH + 2 * clearance)


def test_swerve_into_a_wall_is_taken_over_on_the_right_frame_and_handed_back():
    rule = SafetyRule()
    free_world = _wall_world(False)
    free, free_log = drive_route(CampusEnv(free_world, scan=False), _straight_route(free_world),
                                 ScriptedDriver(range(8, 16)), seed=3, rule=SafetyRule(lane_half_width=10.0))
    # By hand: the first frame k whose command, held for the safety driver's 1 s foresight (the vehicle
    # model stepped from the logged state), brings the grown footprint to the wall's face x = WALL_FACE.
    def reaches(k: int) -> bool:
        state = VehicleState(*free_log.xy[k], free_log.heading[k], *free_log.wheels[k])
        for _ in range(round(rule.foresight / DT)):
            for _ in range(SUBSTEPS):
                state = vehicle_step(state, free_log.proposed_steering[k], free_log.proposed_throttle[k],
                                     DT / SUBSTEPS)
            if _grown_corners(state.x, state.y, state.heading, rule.clearance)[:, 0].max() >= WALL_FACE:
                return True
        return False

    expected_start = next(k for k in range(len(free_log.xy) - 1) if reaches(k))
    assert free.interventions == 0 and expected_start > 8

    world = _wall_world(True)
    result, log = drive_route(CampusEnv(world, scan=False), _straight_route(world),
                              ScriptedDriver(range(8, 16)), seed=3, rule=rule)
    assert result.interventions == 1 and result.collisions == 0 and result.completed
    event = result.events[0]
    assert (event["start"], event["reason"], event["cause"]) == (expected_start, "clearance", "static")
    np.testing.assert_array_equal(log.xy[: expected_start + 1], free_log.xy[: expected_start + 1])
    # handed back on the first frame after 2 s with |offset| <= 0.3 m and |heading error| <= 10 deg
    end = event["end"]
    ok = [(k - event["start"]) * DT >= 2.0 and abs(log.lateral[k]) <= 0.3
          and abs(wrap_angle(log.heading[k])) <= math.radians(10.0)
          for k in range(event["start"], len(log.xy))]
    assert end == event["start"] + int(np.argmax(ok))
    assert np.array_equal(np.flatnonzero(log.expert_drives), np.arange(event["start"], end))
    assert result.intervention_time == pytest.approx((end - event["start"]) * DT, abs=0)
    assert result.per_km == pytest.approx(1 / (result.distance / 1000.0), rel=1e-6)


def test_the_safety_driver_gives_up_a_drive_it_cannot_resolve():
    # a wall across the road 12 m ahead: the agent drives at it, the safety driver takes over and stops in
    # front of it, and after 15 s without progress ends the drive
    world = World.custom(Primitives.from_rows([(BOX, 0.0, 14.0, math.pi / 2, 4.0, 0.1, 0.0, 2.0,
                                                "concrete-wall", 1)]), ground="asphalt")
    rule = SafetyRule()
    result, log = drive_route(CampusEnv(world, scan=False), _straight_route(world), ScriptedDriver(), seed=0,
                              rule=rule)
    event = result.events[0]
    assert (event["reason"], event["cause"], event["end"]) == ("clearance", "static", None)
    assert result.gave_up and not result.completed and result.collisions == 0
    # ended on the frame after the first 15 s window of the safety driver's own driving without progress
    n, last = round(rule.give_up_time / DT), len(log.xy) - 1
    assert log.progress[last - 1] - log.progress[last - 1 - n] < rule.stall_distance
    assert log.progress[last - 2] - log.progress[last - 2 - n] >= rule.stall_distance


def test_a_driver_that_never_moves_is_taken_over_after_five_seconds():
    world = _wall_world(False)
    result, log = drive_route(CampusEnv(world, scan=False), _straight_route(world),
                              ScriptedDriver(throttle=0.0),
                              seed=0, max_frames=30)
    assert result.events[0]["start"] == round(5.0 / DT)  # 20 frames of no progress on a clear road
    assert result.events[0]["reason"] == "stall"
    assert not log.expert_drives[:20].any() and log.expert_drives[20]


def test_expert_needs_no_intervention_on_online_routes():
    env = CampusEnv(World.generate("test", 0), scan=False)
    for r in online_routes(0, count=2, length=70.0):
        for condition in ("noon", "night"):
            result, _ = drive_route(env, r.route, ExpertDriver(), f"{condition}0",
                                    drive_seed(0, r.index, condition, 0), r.situations)
            assert result.interventions == 0 and result.collisions == 0 and result.completed
            assert result.max_lateral < 0.3


def test_route_follower_is_blind_and_needs_the_safety_driver():
    env = CampusEnv(World.generate("test", 0), scan=False)
    r = online_routes(0, count=1)[0]
    result, _ = drive_route(env, r.route, RouteFollower(), "noon0", drive_seed(0, 0, "noon", 0), r.situations)
    assert result.interventions >= 1 and result.completed


def test_online_routes_are_deterministic_with_both_turns_and_situations():
    a, b = online_routes(0), online_routes(0)
    assert [r.describe() for r in a] == [r.describe() for r in b]
    turns = {k: sum(r.turns()[k] for r in a) for k in ("straight", "left", "right")}
    assert turns["left"] >= 3 and turns["right"] >= 3
    for r in a:  # and straight runs: at least 30 m between intersections somewhere on every route
        s = [0.0, *(t for t, _ in r.route.turns), r.route.length]
        assert max(np.diff(s)) >= 30.0
    assert all(len(r.situations) == 3 and abs(r.route.length - 162.5) < 0.5 for r in a)
    assert [r.describe() for r in online_routes(1)] != [r.describe() for r in a]


def test_table5_arithmetic_matches_the_papers_figures():
    # Runs with 5, 5 and 8 interventions over six routes: the paper's noon 1.000 +- 0.236 (population std);
    # 3, 4 and 5: its night 0.667 +- 0.136.
    def drives(condition, per_run):
        out = []
        for run, total in enumerate(per_run):
            counts = [total // 6 + (i < total % 6) for i in range(6)]
            out += [DriveResult(f"route{i:02d}", f"{condition}{run}", "x", True, False, 600, 160.0, 150.0,
                                1.0, n, 2.0 * n, n / 0.16, 0, {}, [], 0.1, 0.05)
                    for i, n in enumerate(counts)]
        return out

    table = condition_table(drives("noon", (5, 5, 8)) + drives("night", (3, 4, 5)))
    noon, night = table
    assert (round(noon["interventions_mean"], 3), round(noon["interventions_std"], 3)) == (1.0, 0.236)
    assert (round(night["interventions_mean"], 3), round(night["interventions_std"], 3)) == (0.667, 0.136)
    assert noon["time_mean"] == pytest.approx(2.0) and noon["per_km"] == pytest.approx(18 / 2.88)
    assert PAPER_ROUTE_KM == pytest.approx(29_123 / 54 * 0.25 * 1.25 / 1000)
    text = table5_markdown({"mine": table})
    assert "| noon | mine | 1.000 ± 0.236 |" in text and "paper: TransFuser | 1.889 ± 0.283" in text


def test_plan_drives_and_sensor_notes():
    assert len(plan_drives()) == 54 and len(plan_drives(quick=True)) == 3
    with pytest.raises(ValueError, match="conditions"):
        plan_drives(conditions=("dusk",))
    with pytest.raises(ValueError, match="routes"):
        plan_drives(routes=(6,))
    lidar, notes = sensor_setup({"source": "ipclab simulate", "azimuth_step_deg": 1.0}, None)
    assert lidar.azimuth_step_deg == 1.0 and "as in the checkpoint" in notes[0]
    lidar, notes = sensor_setup({"source": "ipclab simulate", "azimuth_step_deg": 1.0}, 0.4)
    assert lidar.azimuth_step_deg == 0.4 and "1 deg" in notes[0] and "0.4 deg" in notes[0]


def test_campaign_is_deterministic_resumable_and_refuses_other_settings(tmp_path):
    kw = dict(quick=True, route_length=40.0, progress=False, figures=False, animation=False)
    a = run_online(DriverSpec("expert"), tmp_path / "a", **kw)
    run_online(DriverSpec("expert"), tmp_path / "b", **kw)
    summary = (tmp_path / "a" / "summary.json").read_bytes()
    assert summary == (tmp_path / "b" / "summary.json").read_bytes()
    assert [r.interventions for r in a.results] == [0, 0, 0]
    (tmp_path / "a" / "drives" / "route01_evening0.json").unlink()  # as if killed before that drive ended
    again = run_online(DriverSpec("expert"), tmp_path / "a", **kw)
    assert (tmp_path / "a" / "summary.json").read_bytes() == summary and len(again.results) == 3
    with pytest.raises(FileExistsError, match="seed"):
        run_online(DriverSpec("expert"), tmp_path / "a", seed=1, **kw)
    manifest = tmp_path / "a" / "online.yml"  # as if written by an older ipclab: its drives are stale
    manifest.write_text(manifest.read_text().replace("code: ", "code: old"))
    with pytest.raises(FileExistsError, match="code"):
        run_online(DriverSpec("expert"), tmp_path / "a", **kw)
    data = json.loads(summary)
    assert data["settings"]["driver"]["kind"] == "expert" and len(data["drives"]) == 3


def test_checkpoint_driver_reports_a_sensor_mismatch(tmp_path):
    rep = run_online(DriverSpec("checkpoint", "checkpoints/seg_both/best.pt"), tmp_path / "ck", quick=True,
                     route_length=25.0, azimuth_step_deg=2.0, progress=False, figures=False, animation=False)
    assert any("1 deg" in n and "2 deg" in n for n in rep.notes)
    assert rep.settings["azimuth_step_deg"] == 2.0 and rep.settings["sensor"]["azimuth_step_deg"] == 1.0
    assert all(r.driver == "seg_both" and r.frames > 10 for r in rep.results)


def test_env_measures_the_offset_from_the_lane_centre():
    world = _wall_world(False)
    env = CampusEnv(world, scan=False)
    env.reset(_straight_route(world), "noon", 0)
    state = env.state
    from dataclasses import replace

    lateral, heading_error = env.route_offset(replace(state, x=-0.6, y=10.2, heading=0.1))
    assert lateral == pytest.approx(0.6) and heading_error == pytest.approx(0.1)  # west of a north road: left
    assert env.route_offset(replace(state, x=0.25, y=3.0))[0] == pytest.approx(-0.25)


def _one_line_error(capsys, argv) -> str:
    from ipclab.cli import main

    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own refusals (unknown choice) also exit with 2
        code = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err and "Traceback" not in "\n".join(err)
    return err[-1]


def test_cli_refuses_bad_input_in_one_line(tmp_path, capsys):
    import torch

    foreign = tmp_path / "foreign.pt"
    torch.save({"weights": torch.zeros(3)}, foreign)
    a_file = tmp_path / "taken"
    a_file.write_text("x")
    def error(*argv: str) -> str:
        return _one_line_error(capsys, list(argv))

    assert "checkpoint not found" in error("online", "--checkpoint", str(tmp_path / "no.pt"))
    assert "not an ipclab DeepIPCv2 checkpoint" in error("online", "--checkpoint", str(foreign))
    assert "unknown route 'route09'" in error("online", "--driver", "expert", "--routes", "route09")
    assert "invalid choice: 'dusk'" in error("online", "--driver", "expert", "--conditions", "dusk")
    assert "is a file" in error("online", "--driver", "expert", "--out", str(a_file))
    assert "exclude each other" in error("reproduce", "--online", "--online-quick")
    assert "--lateral-limit belongs to the first release's rule" in error(
        "online", "--driver", "expert", "--lateral-limit", "1.0")
    assert "invalid choice: 3" in error("online", "--driver", "expert", "--rule", "3")
    assert "invalid choice: 'val'" in error("online", "--driver", "expert", "--area", "val")
    assert not any(tmp_path.glob("*/online.yml"))  # nothing written by a refused command


@pytest.mark.parametrize("content, reason", [
    (b"seed: [0, 1\ndriver: expert\n", "not valid YAML (while parsing a flow sequence)"),
    (b"seed: 0\n\xff\xfe\x00", "not valid YAML (expected UTF-8 text (invalid start byte at byte 8))"),
])
def test_a_damaged_manifest_is_one_line_naming_it(tmp_path, capsys, content, reason):
    out = tmp_path / "expert"
    out.mkdir()
    (out / "online.yml").write_bytes(content)  # as if the disk filled while an older ipclab wrote it
    line = _one_line_error(capsys, ["online", "--driver", "expert", "--quick", "--out", str(out), "--quiet",
                                    "--no-figures"])
    assert line == (f"ipclab online: error: {out / 'online.yml'}: {reason}, so the online test in {out} "
                    "cannot be resumed; pass --overwrite to replace it or choose another --out")
    assert (out / "online.yml").read_bytes() == content  # left as it was
    assert not (out / "drives").exists()

def test_cli_online_quick_with_the_expert(tmp_path, capsys):
    from ipclab.cli import main

    out = tmp_path / "expert"
    assert main(["online", "--driver", "expert", "--quick", "--out", str(out), "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "| noon | expert | 0.000 ± 0.000 |" in printed and (out / "table5.csv").is_file()
    settings = json.loads((out / "summary.json").read_text())["settings"]
    assert settings["rule"]["version"] == 2 and settings["area"] == "test"
    # the first release's rule and the online-validation area, asked for by name
    val = tmp_path / "expert_val"
    assert main(["online", "--driver", "expert", "--no-figures", "--out", str(val), "--quiet", "--rule", "1",
                 "--lateral-limit", "2.5", "--area", "online_val", "--routes", "0", "--conditions", "noon",
                 "--runs", "1"]) == 0
    settings = json.loads((val / "summary.json").read_text())["settings"]
    assert settings["rule"]["version"] == 1 and settings["rule"]["lateral_limit"] == 2.5
    assert settings["area"] == "online_val" and settings["routes"][0]["route"] == "route00"


def test_online_study_puts_three_drivers_in_one_table(tmp_path):
    from ipclab.online.report import online_study

    study = online_study("checkpoints/seg_both/best.pt", "seg_both", tmp_path, quick=True, route_length=25.0,
                         progress=False)
    assert list(study.reports) == ["seg_both", "seg_both (mlp only)", "route-follower", "expert"]
    assert [r.settings["driver"]["mode"] for r in study.reports.values()][:2] == ["blend", "mlp"]
    text = study.markdown()
    for condition in ("noon", "evening", "night"):
        assert f"| {condition} | seg_both |" in text and f"| {condition} | paper: DeepIPCv2 |" in text
        assert f"| {condition} | seg_both (mlp only) |" in text
    with pytest.raises(ValueError, match="modes must be distinct names of"):
        online_study("checkpoints/seg_both/best.pt", "seg_both", tmp_path, modes=("mlp", "steer"))
    assert (tmp_path / "table5.md").read_text().count("| expert |") == 3


def test_every_module_a_drive_imports_keys_the_online_fingerprint():
    # a module the drive stack imports but the fingerprint omits would let a code change reuse stale drives
    code = ("import sys, ipclab.online.drive, ipclab.online.drivers, ipclab.online.routes, ipclab.sim.env, "
            "ipclab.deepipcv2.policy; print(' '.join(k for k in sys.modules if k.startswith('ipclab')))")
    loaded = set(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                check=True).stdout.split())
    online_code = set(import_closure(*ONLINE_ROOTS))  # what keys the drives: read from the imports
    assert loaded <= online_code, sorted(loaded - online_code)
