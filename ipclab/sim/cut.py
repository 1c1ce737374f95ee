"""Record a windowed preset: drive the test recordings, keep the windows ([ipclab.sim.windows][]).

[record_condition][ipclab.sim.cut.record_condition] handles one condition (noon, evening or night) at a
time, the unit the windows are chosen over, in two passes over its recordings (``noon0..2`` x routes):

1. each recording is driven to its end and only its meta mappings are kept
   ([frame_facts][ipclab.sim.windows.frame_facts]); [choose_windows][ipclab.sim.windows.choose_windows]
   then picks the condition's windows, and the choice is written to
   ``<out>/.ipclab/windows/<condition>.yml`` (so that a resumed run skips this pass);
2. each recording is driven again, as far as its last window reaches, and the frames inside its windows
   are written, each window into its own recording folder ``<condition><k>/<route>_<first frame>_<kind>/``
   with frames renumbered from ``00000``; then the recording's done marker, which lists its windows.

Driving a plan twice gives the same frames (every stream is spawned from the plan's seed), so the written
files are byte for byte those of the full recording (``ipclab simulate`` of the source preset), renamed;
the windows' route files start at the route point the full recording's tracker steers towards at the
window's first frame (``FrameFacts.route_index``), so rp1 and rp2 are the full recording's too. A rerun
records again, from scratch, every recording without a done marker that still matches its windows' files
([trusted_done][ipclab.sim.recording.trusted_done]).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml
from tqdm.auto import tqdm

from ipclab._atomic import atomic_write
from ipclab.dataset.layout import Recording, condition_group, frame_name, write_meta, write_route
from ipclab.sim.lidar import LidarConfig
from ipclab.sim.presets import Preset
from ipclab.sim.recording import (
    STATE_DIR,
    RecordingPlan,
    RecordingResult,
    record_frames,
    trusted_done,
    write_done,
    write_frame,
)
from ipclab.sim.windows import STOP_SPEED, Window, choose_windows, frame_facts

WINDOWS_DIR = "windows"  # in STATE_DIR: the windows chosen for each condition


def _key(plan: RecordingPlan) -> tuple[int, int]:
    """(repeat, route index) of a test plan: ``noon2``'s route 1 -> (2, 1)."""
    return int(plan.condition[-1]), plan.route_index


def choose(plans: list[RecordingPlan], preset: Preset, lidar_config: LidarConfig,
           progress: bool = False) -> dict[tuple[int, int], list[Window]]:
    """Pass 1: drive every recording of one condition and choose its windows (see the module docstring)."""
    facts = {}
    for plan in tqdm(plans, desc=f"choosing windows ({condition_group(plans[0].condition)})", unit="rec",
                     leave=False, disable=not progress):
        metas = [meta for _, _, _, meta in record_frames(plan, lidar_config, preset.recovery is not None)]
        facts[_key(plan)] = frame_facts(*plan.route.gnss(), metas)
    chosen = choose_windows(facts, preset.windows)
    for key, windows in chosen.items():  # the route point rp1 is at when each window starts
        route_index = facts[key].route_index
        chosen[key] = [(w, int(route_index[w.start])) for w in windows]
    return chosen


def _save_choice(path: Path, plans: list[RecordingPlan], chosen: dict) -> None:
    doc = {f"{p.condition}/{p.route.name}": [{"kind": w.kind, "start": w.start, "scored": w.scored,
                                              "route_index": i} for w, i in chosen[_key(p)]] for p in plans}
    with atomic_write(path, "w") as f:
        yaml.safe_dump(doc, f, sort_keys=False)


def _load_choice(path: Path, plans: list[RecordingPlan]) -> dict | None:
    """The saved choice, or None if absent, damaged (it is then chosen again) or not for these recordings."""
    if not path.is_file():
        return None
    try:
        doc = yaml.safe_load(path.read_text()) or {}
        names = [f"{p.condition}/{p.route.name}" for p in plans]
        if not isinstance(doc, dict) or sorted(doc) != sorted(names):
            return None
        return {_key(p): [(Window(w["kind"], int(w["start"]), int(w["scored"])), int(w["route_index"]))
                          for w in doc[f"{p.condition}/{p.route.name}"]] for p in plans}
    except (yaml.YAMLError, UnicodeDecodeError, KeyError, TypeError, ValueError):
        return None


def record_windows(plan: RecordingPlan, windows: list[tuple[Window, int]], root: Path, preset: Preset,
                   lidar_config: LidarConfig, progress: bool = False) -> RecordingResult:
    """Pass 2 for one recording: drive it again and write its windows (earlier copies are removed).

    Parameters
    ----------
    plan : RecordingPlan
    windows : list of (Window, int)
        Each window with the route index of rp1 at its first frame.
    root : Path
        Output root.
    preset : Preset
        The windowed preset (``preset.windows.future_scans``: scans on the future-pose frames too).
    lidar_config : LidarConfig
    progress : bool
        A tqdm bar over the frames driven.
    """
    source = plan.recording(root)
    condition_dir = source.path.parent
    if condition_dir.is_dir():
        for old in condition_dir.glob(f"{source.route}_*"):
            shutil.rmtree(old)
    lat, lon = plan.route.gnss()
    recs = {}
    for w, route_index in windows:
        recs[w] = Recording(Path(root), source.split, source.condition, w.folder(source.route))
        write_route(recs[w].route_file, lat[route_index:], lon[route_index:])
    result = RecordingResult(str(source), 0, False, windows=[
        {"kind": w.kind, "start": w.start, "scored": w.scored, "folder": w.folder(source.route)}
        for w, _ in windows])
    end = max((w.end for w, _ in windows), default=0)
    if end == 0:
        result.finished = True
        return result
    scans_to = {w: w.end if preset.windows.future_scans else w.start + w.scored for w, _ in windows}
    frames = record_frames(plan, lidar_config, preset.recovery is not None, max_frames=end)
    for index, obs, action, meta in tqdm(frames, total=end, desc=str(source), unit="frame", leave=False,
                                         disable=not progress):
        for w, rec in recs.items():
            if w.start <= index < w.end:
                local = index - w.start
                if index < scans_to[w]:
                    write_frame(rec, local, obs, meta, preset.labels)
                else:  # a future-pose frame: its meta only
                    write_meta(rec.meta_path(frame_name(local)), meta)
                result.frames += 1
                result.collisions += int(obs.collision)
                result.off_road += int(obs.off_road)
                result.stops += int(action.obstacle is not None and action.target_speed < STOP_SPEED)
    result.finished = result.frames == sum(w.end - w.start for w, _ in windows)
    return result


def record_condition(plans: list[RecordingPlan], root: Path, preset: Preset, lidar_config: LidarConfig,
                     progress: bool = False) -> list[RecordingResult]:
    """Record the windows of one condition's recordings, resumably (see the module docstring).

    Returns
    -------
    list of RecordingResult
        One per plan, in ``plans`` order (read from its done marker when it was already recorded).
    """
    root = Path(root)
    group = condition_group(plans[0].condition)
    results = [trusted_done(root, p.recording(root)) for p in plans]  # markers checked against the files
    todo = [i for i, result in enumerate(results) if result is None]
    if todo:
        path = root / STATE_DIR / WINDOWS_DIR / f"{group}.yml"
        chosen = _load_choice(path, plans)
        if chosen is None:
            chosen = choose(plans, preset, lidar_config, progress)
            _save_choice(path, plans, chosen)
        for i in todo:
            plan, source = plans[i], plans[i].recording(root)
            result = record_windows(plan, chosen[_key(plan)], root, preset, lidar_config, progress)
            write_done(root, source, result, [source.path.parent / w["folder"] for w in result.windows])
            results[i] = result
    return results

