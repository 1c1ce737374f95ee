"""The whole online test: every route, condition and run of one driver, resumable, summed up as Table 5.

[`run_online`][ipclab.online.campaign.run_online] drives the
[`online_routes`][ipclab.online.routes.online_routes] under each condition and run
(6 x 3 x 3 = 54 drives by default, ``QUICK`` for a one-minute subset) and writes
into its output folder:

```text
online.yml          what was asked for: driver (checkpoint hash; network of a baseline), labels (oracle,
                    or the PolarNet checkpoint and its hash), seed, sensor settings, safety rule
drives/<route>_<condition><run>.json / .npz     each finished drive's numbers and frame log
summary.json        every drive and the per-condition table, byte-identical for the same settings
table5.md, .csv     the Table 5 analogue beside the paper's numbers
timing.json         wall-clock figures (frames per second), which naturally differ between runs
```

A killed run continues with the next unfinished drive; a folder written with other settings, or by other code
(the manifest holds a fingerprint of the source of every module a drive depends on, read from the imports of
``ONLINE_ROOTS``), is refused unless ``overwrite`` is given, so no result is silently reused when it no longer
applies.

The table follows the paper's arithmetic ([`condition_table`][ipclab.online.tables.condition_table]).
"""

from __future__ import annotations

import json
import shutil
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import yaml
from tqdm.auto import tqdm

import ipclab
from ipclab._atomic import atomic_write
from ipclab._hash import import_closure, sha256_file, source_fingerprint
from ipclab.online.drive import DIGITS, DriveLog, DriveResult, drive_route
from ipclab.online.drivers import ExpertDriver
from ipclab.online.routes import (
    ONLINE_AREAS,
    ONLINE_CONDITIONS,
    ROUTE_LENGTH,
    ROUTES,
    RUNS,
    drive_seed,
    online_routes,
)
from ipclab.online.safety import SafetyRule
from ipclab.online.spec import (
    DriverSpec,
    load_driver,
    sensor_setup,
)
from ipclab.online.tables import condition_table, table5_csv, table5_markdown

ONLINE_MANIFEST, SUMMARY, TIMING, DRIVES = "online.yml", "summary.json", "timing.json", "drives"
QUICK = ((0, "noon", 0), (1, "evening", 0), (2, "night", 0))  # (route, condition, run): one drive each
# The modules whose source decides a drive are those the drive, the drivers and the routes import: a change to
# any of them makes earlier drives stale (ipclab._hash.import_closure reads them from the imports).
ONLINE_ROOTS = ("ipclab.online.drive", "ipclab.online.spec", "ipclab.online.routes")


@dataclass
class OnlineReport:
    """What [`run_online`][ipclab.online.campaign.run_online] returns: settings, every drive's result, the
    table and notes."""

    out_dir: Path
    settings: dict
    results: list[DriveResult]
    table: list[dict]
    notes: list[str] = field(default_factory=list)
    frames_per_second: float = float("nan")
    files: list[Path] = field(default_factory=list)


def plan_drives(routes: tuple[int, ...] = tuple(range(ROUTES)),
                conditions: tuple[str, ...] = ONLINE_CONDITIONS, runs: int = RUNS,
                quick: bool = False) -> list[tuple[int, str, int]]:
    """The (route index, condition, run) of every drive, in driving order."""
    if quick:
        return list(QUICK)
    bad = [c for c in conditions if c not in ONLINE_CONDITIONS]
    if bad or not conditions:
        raise ValueError(f"conditions must be some of {ONLINE_CONDITIONS}, got {list(conditions)}")
    bad_routes = [r for r in routes if not (isinstance(r, (int, np.integer)) and 0 <= r < ROUTES)]
    if bad_routes or not routes:
        raise ValueError(f"routes must be indices 0..{ROUTES - 1} (route00..route{ROUTES - 1:02d}), "
                         f"got {list(routes)}")
    if not isinstance(runs, (int, np.integer)) or not 1 <= runs <= RUNS:
        raise ValueError(f"runs must be an integer from 1 to {RUNS}, got {runs!r}")
    return [(r, c, k) for c in conditions for r in routes for k in range(runs)]


def _drive_name(route: str, condition: str, run: int) -> str:
    return f"{route}_{condition}{run}"


def prepare_folder(out: Path, manifest: dict, overwrite: bool) -> None:
    """Make ``out`` ready: new, or the same test resumed, or (``overwrite``) cleared of an earlier one.

    Raises
    ------
    FileExistsError
        ``out`` holds an online test with other settings, a manifest that is not valid YAML (the message
        names the file), or files of something else; ``overwrite`` replaces them.
    NotADirectoryError
        ``out`` is a file.
    """
    path = out / ONLINE_MANIFEST
    if out.exists() and not out.is_dir():
        raise NotADirectoryError(f"output folder {out} is a file")
    if path.is_file() and not overwrite:
        try:
            with open(path) as f:
                old = yaml.safe_load(f)
        except (yaml.YAMLError, UnicodeDecodeError) as exc:  # a damaged manifest: one line, not a traceback
            reason = (f"expected UTF-8 text ({exc.reason} at byte {exc.start})"
                      if isinstance(exc, UnicodeDecodeError) else str(exc).splitlines()[0])
            raise FileExistsError(f"{path}: not valid YAML ({reason}), so the online test in {out} cannot be "
                                  "resumed; pass --overwrite to replace it or choose another --out") from None
        if old != manifest:
            old = old if isinstance(old, dict) else {}
            differ = sorted(k for k in set(old) | set(manifest) if old.get(k) != manifest.get(k))
            raise FileExistsError(f"{out} holds an online test with other settings ({', '.join(differ)}); "
                                  "pass --overwrite to replace it or choose another --out")
    elif out.is_dir() and any(out.iterdir()) and not path.is_file() and not overwrite:
        raise FileExistsError(f"{out} exists and is not an online-test folder; choose another --out or pass "
                              "--overwrite")
    if overwrite:  # everything an earlier test wrote here goes, so nothing of it is mistaken for new
        for name in (DRIVES, "figures"):
            if (out / name).is_dir():
                shutil.rmtree(out / name)
        written = (SUMMARY, TIMING, "table5.md", "table5.csv")
        for p in (*out.glob("animation_*.gif"), *(out / n for n in written)):
            p.unlink(missing_ok=True)
    out.mkdir(parents=True, exist_ok=True)
    with atomic_write(path, "w") as f:
        yaml.safe_dump(manifest, f, sort_keys=False)


def run_online(spec: DriverSpec, out: str | Path, seed: int = 0,
               routes: tuple[int, ...] = tuple(range(ROUTES)),
               conditions: tuple[str, ...] = ONLINE_CONDITIONS, runs: int = RUNS, quick: bool = False,
               rule: SafetyRule | None = None, azimuth_step_deg: float | None = None,
               route_length: float = ROUTE_LENGTH, device: str = "cpu", overwrite: bool = False,
               figures: bool = True, animation: bool = True, progress: bool = True,
               area: str = "test") -> OnlineReport:
    """Run (or resume) the online test of one driver and write its folder (module docstring).

    Parameters
    ----------
    spec : DriverSpec
    out : str or Path
        Output folder.
    seed : int
        Draws the routes, their situations and every drive's traffic and noise.
    routes : tuple of int
        Route indices 0..5.
    conditions : tuple of str
        Some of noon, evening, night.
    runs : int
        Runs of each route per condition (1..3).
    quick : bool
        Only the three drives of ``QUICK`` (one per condition).
    rule : SafetyRule, optional
    azimuth_step_deg : float, optional
        LiDAR azimuth step [deg]; default the checkpoint's training data's.
    route_length : float
        Route length [m] (the paper's ~162 m by default).
    device : str
    overwrite : bool
        Replace a folder written with other settings.
    figures : bool
        Draw each route's drives over the map (``figures/<route>.png``, with the expert's drive beside).
    animation : bool
        Animate the first drive of a DeepIPCv2 checkpoint driver (``animation_<route>_<condition><run>.gif``;
        a camera-LiDAR baseline's BEV is a point histogram, not classes: no animation).
    progress : bool
    area : str
        ``"test"`` (the final figures) or ``"online_val"`` (the validation drives every selection uses;
        [ipclab.online.routes][]).

    Returns
    -------
    OnlineReport
    """
    rule = rule or SafetyRule()
    if area not in ONLINE_AREAS:
        raise ValueError(f"area must be one of {tuple(ONLINE_AREAS)}, got {area!r}")
    drives = plan_drives(tuple(routes), tuple(conditions), runs, quick)
    if not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**63:
        raise ValueError(f"seed must be an integer from 0 to 2**63 - 1, got {seed!r}")
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise NotADirectoryError(f"output folder {out} is a file")
    driver, sensor = load_driver(spec, device)
    lidar, notes = sensor_setup(sensor, azimuth_step_deg)
    driver_info = asdict(spec)
    if spec.speed_input is None:
        del driver_info["speed_input"]  # manifests written before the option existed stay valid
    if spec.blend == "literal":
        del driver_info["blend"]  # the same for Algorithm 1's own blend rule
    if spec.kind == "checkpoint":
        driver_info["sha256"] = sha256_file(spec.checkpoint)
    if getattr(driver, "uses_camera", False):
        driver_info["network"] = driver.network  # "transfuser" or "latefusion": a camera-LiDAR baseline
    labels = getattr(driver, "labels", None)  # a DeepIPCv2Driver's: which per-point classes it projects
    if labels is not None and not labels.oracle:
        notes.append(f"per-point classes predicted by {labels.describe()}, not the simulator's exact ones")
    manifest = {"ipclab_online": 1, "ipclab_version": ipclab.__version__, "driver": driver_info,
                "labels": None if labels is None else labels.to_dict(), "area": area, "seed": int(seed),
                "route_length_m": float(route_length),
                "azimuth_step_deg": float(lidar.azimuth_step_deg), "sensor": sensor, "rule": rule.to_dict(),
                "code": source_fingerprint(import_closure(*ONLINE_ROOTS))}
    prepare_folder(out, manifest, overwrite)
    test_routes = online_routes(int(seed), length=route_length, area=area)
    from ipclab.sim.env import CampusEnv
    from ipclab.sim.world import World

    # the expert and the route follower never look at a scan: skip casting them
    env = CampusEnv(World.generate(area, 0), lidar_config=lidar, scan=spec.kind == "checkpoint")
    results, frames, busy = [], 0, 0.0
    with tqdm(drives, desc=f"online {spec.label}", unit="drive", disable=not progress) as bar:
        for r, condition, run in bar:
            tr = test_routes[r]
            name = _drive_name(tr.name, condition, run)
            path = out / DRIVES / f"{name}.json"
            if path.is_file():
                results.append(DriveResult.from_dict(json.loads(path.read_text())))
                continue
            bar.set_postfix_str(name)
            start = time.perf_counter()
            result, log = drive_route(env, tr.route, driver, f"{condition}{run}",
                                      drive_seed(seed, r, condition, run), tr.situations, rule,
                                      progress=progress)
            busy += time.perf_counter() - start
            frames += result.frames
            log.save(out / DRIVES / f"{name}.npz")
            with atomic_write(path, "w") as f:
                json.dump(result.to_dict(), f, indent=1)
            results.append(result)
    table = condition_table(results)
    report = OnlineReport(out, {**manifest, "routes": [t.describe() for t in test_routes]}, results, table,
                          notes, frames / busy if busy > 0 else float("nan"))
    write_summary(report)
    if figures:
        report.files += write_figures(report, test_routes, env, progress)
    if animation and labels is not None and drives:  # a DeepIPCv2's BEV classes, animated
        report.files.append(write_animation(report, spec, test_routes, env, drives[0], rule, device))
    if frames:
        with atomic_write(out / TIMING, "w") as f:
            json.dump({"frames": frames, "seconds": round(busy, 3),
                       "frames_per_second": round(report.frames_per_second, 2)}, f, indent=1)
    return report


def _cached_drive(out: Path, name: str, make) -> tuple[DriveResult, DriveLog]:
    """A drive from ``out/drives`` if it is there, else ``make()`` and stored."""
    path = out / DRIVES / f"{name}.json"
    if path.is_file() and path.with_suffix(".npz").is_file():
        return DriveResult.from_dict(json.loads(path.read_text())), DriveLog.load(path.with_suffix(".npz"))
    result, log = make()
    log.save(path.with_suffix(".npz"))
    with atomic_write(path, "w") as f:
        json.dump(result.to_dict(), f, indent=1)
    return result, log


def write_figures(report: OnlineReport, test_routes, env, progress: bool = False) -> list[Path]:
    """``figures/<route>.png`` for every route driven: the first run of each condition, the expert's drive
    of the route (noon, run 0, same seed; driven once and kept in ``drives/``) and the interventions."""
    from ipclab.online.figures import figure_route

    out, seed = report.out_dir, int(report.settings["seed"])
    files = []
    for tr in test_routes:
        mine = [r for r in report.results if r.route == tr.name]
        if not mine:
            continue
        first = {}
        for r in sorted(mine, key=lambda r: r.condition):
            first.setdefault(r.condition.rstrip("0123456789"), r)
        drives = {r.condition: (drive_log(out, tr.name, r.condition[:-1], int(r.condition[-1])), r.events)
                  for r in first.values()}
        expert = None
        if report.settings["driver"]["kind"] != "expert":
            def make(tr=tr):
                return drive_route(env, tr.route, ExpertDriver(), "noon0",
                                   drive_seed(seed, tr.index, "noon", 0), tr.situations,
                                   SafetyRule(**report.settings["rule"]), progress=progress)
            expert = _cached_drive(out, f"expert_{tr.name}_noon0", make)[1]
        title = f"{tr.name} ({tr.route.length:.0f} m): {_label(report.settings['driver'])}"
        files.append(figure_route(env.world, tr, drives, out / "figures" / f"{tr.name}.png", expert, title))
    return files


def write_animation(report: OnlineReport, spec: DriverSpec, test_routes, env, drive: tuple[int, str, int],
                    rule: SafetyRule, device: str = "cpu") -> Path:
    """Drive ``drive`` (route, condition, run) again with the BEV inputs kept and animate it; the drive is
    deterministic, so it is the one in ``drives/``."""
    from ipclab.online.figures import animate_drive

    r, condition, run = drive
    tr = test_routes[r]
    name = _drive_name(tr.name, condition, run)
    path = report.out_dir / f"animation_{name}.gif"
    if path.is_file():
        return path
    driver, _ = load_driver(spec, device, keep_bev=True)
    _, log = drive_route(env, tr.route, driver, f"{condition}{run}",
                         drive_seed(int(report.settings["seed"]), r, condition, run), tr.situations, rule)
    return animate_drive(env.world, tr, log, path, driver.projection,
                         title=f"{_label(report.settings['driver'])}, {name}:")


def rounded_json(x):
    """``x`` (JSON-ready: dicts, lists, numbers, strings) with every float rounded to ``DIGITS`` decimals, so
    that summaries are byte-identical across platforms."""
    if isinstance(x, float):
        return round(x, DIGITS)
    if isinstance(x, dict):
        return {k: rounded_json(v) for k, v in x.items()}
    if isinstance(x, list):
        return [rounded_json(v) for v in x]
    return x


def write_summary(report: OnlineReport) -> None:
    """``summary.json`` (deterministic), ``table5.md`` and ``table5.csv`` in the report's folder."""
    summary = {"settings": report.settings, "table": report.table,
               "drives": sorted((r.to_dict() for r in report.results),
                                key=lambda d: (d["condition"], d["route"]))}
    with atomic_write(report.out_dir / SUMMARY, "w") as f:
        json.dump(rounded_json(summary), f, indent=1, sort_keys=True)
        f.write("\n")
    name = _label(report.settings["driver"])
    with atomic_write(report.out_dir / "table5.md", "w") as f:
        f.write(table5_markdown({name: report.table}))
    with atomic_write(report.out_dir / "table5.csv", "w") as f:
        f.write(table5_csv({name: report.table}))


def _label(driver: dict) -> str:
    return DriverSpec(**{k: v for k, v in driver.items() if k in DriverSpec.__dataclass_fields__}).label


def load_report(out: str | Path) -> OnlineReport:
    """Read a finished online test's ``summary.json`` back."""
    out = Path(out)
    path = out / SUMMARY
    if not path.is_file():
        raise FileNotFoundError(f"no online test in {out} ({SUMMARY} missing)")
    data = json.loads(path.read_text())
    results = [DriveResult.from_dict(d) for d in data["drives"]]
    return OnlineReport(out, data["settings"], results, data["table"])


def drive_log(out: str | Path, route: str, condition: str, run: int) -> DriveLog:
    """The frame log of one finished drive of an online-test folder."""
    return DriveLog.load(Path(out) / DRIVES / f"{_drive_name(route, condition, run)}.npz")


