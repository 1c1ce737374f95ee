"""The bundled test split and checkpoints: the README's numbers, what the split holds, how true it is.

A stale bundle fails here: re-recorded data, retrained checkpoints or changed evaluation code that no longer
give the README's excerpt, a split that lost a situation or outgrew its budget, a full-split reference
(``checkpoints/full_test_reference.json``) that no longer belongs to the checkpoints or that the bundled
split no longer agrees with.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest
import yaml

from ipclab.control.pid import WHEEL_RADIUS
from ipclab.dataset.check import check_dataset
from ipclab.dataset.layout import condition_group, list_recordings, read_meta
from ipclab.sim.presets import SIM_PRESETS
from ipclab.sim.windows import WAYPOINT_HORIZON, WINDOW_KINDS
from ipclab.study import tables
from ipclab.study.agreement import REFERENCE_FILE
from ipclab.study.offline import reproduce

ROOT = Path(__file__).resolve().parents[2]
BUNDLE = ROOT / "data_samples" / "campus_test"
CHECKPOINTS = ROOT / "checkpoints"
FULL_DATA = Path(os.environ.get("IPCLAB_FULL_DATA", ROOT / "data" / "campus"))  # the campus preset, seed 0
BUDGET = 40e6  # [bytes] the bundled split's size limit
README_BLOCK = "## Table 4 (segmentation, views) analogue"  # the README's excerpt of the offline report

needs_bundle = pytest.mark.skipif(not (CHECKPOINTS / "seg_both" / "best.pt").is_file() or not BUNDLE.is_dir(),
                                  reason="no bundle")


def _readme_block() -> str:
    """The README's excerpt of the offline report: the code block that starts with the Table 4 title."""
    text = (ROOT / "README.md").read_text()
    start = text.index(README_BLOCK)
    return text[start:text.index("```", start)]


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


@pytest.fixture(scope="module")
def bundled(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("bundle")
    return reproduce(CHECKPOINTS, BUNDLE, tmp / "report", frames=0, cache_dir=tmp / "cache", progress=False)


@needs_bundle
def test_bundled_checkpoints_reproduce_the_readme_excerpt(bundled):
    block = _readme_block()
    rows = [line for line in block.splitlines() if re.match(r"^\| (noon|evening|night) \| seg_", line)]
    assert len(rows) >= 3, "the README's excerpt of the Table 4 analogue is missing"
    table = tables.table_markdown(tables.comparison_rows(bundled, "table4"))
    now = {tuple(c[:2]): c for c in map(_cells, table.splitlines()) if len(c) > 2}
    for row in rows:  # the README shortens the rows (no frame counts) and pads the names
        cells = _cells(row)
        assert now[tuple(cells[:2])][: len(cells)] == cells, f"README row not reproduced:\n{row}\n{table}"
    agreement = [line for line in block.splitlines() if re.match(r"^\| \w+ \| 0\.\d{3} \| 0\.\d{3} \|", line)]
    if bundled.agreement is not None:  # the excerpt's lines of the comparison with the full split
        now = bundled.agreement.markdown()
        for line in agreement:
            assert line in now, f"README line not reproduced:\n{line}\n{now}"


@needs_bundle
@pytest.mark.skipif(not (CHECKPOINTS / REFERENCE_FILE).is_file(), reason="no full-split reference")
def test_the_bundled_split_tells_the_truth_about_the_full_split(bundled):
    found = bundled.agreement
    assert found is not None, "the reference in checkpoints/ is not for the split the bundle is cut from"
    assert not found.stale, f"the reference is for other checkpoints: {found.stale}"
    assert len(found.variants) == 5
    for v in found.variants:
        assert v.within, f"{v.name}: TM {v.here:.3f} on the bundle, {v.full:.3f} on the full split"
    for p in found.pairs:
        if p.separated:
            assert p.same_order, f"{p.better} < {p.worse} on the full split (gap {p.gap:.3f}), not here"


@pytest.mark.skipif(not BUNDLE.is_dir(), reason="no bundle")
def test_the_bundled_split_is_the_samples_preset_and_holds_every_situation():
    manifest = yaml.safe_load((BUNDLE / ".ipclab" / "simulation.yml").read_text())
    assert manifest["seed"] == 0 and manifest["preset"] == SIM_PRESETS["samples"].to_dict()
    size = sum(p.stat().st_size for p in BUNDLE.rglob("*") if p.is_file() and ".ipclab_cache" not in p.parts)
    assert size <= BUDGET, f"{size / 1e6:.1f} MB"
    recordings = list_recordings(BUNDLE)
    assert sorted({r.condition for r in recordings}) == sorted(
        f"{c}{k}" for c in ("noon", "evening", "night") for k in range(3))
    kinds = {c: set() for c in ("noon", "evening", "night")}
    for rec in recordings:
        kind = rec.route.rsplit("_", 1)[1]
        kinds[condition_group(rec.condition)].add(kind)
        frames = rec.frames()
        first = read_meta(rec.meta_path(frames[0]))
        speed = sum(first["whill_LR_wheel_angular_velo"]) / 2 * WHEEL_RADIUS
        assert speed >= SIM_PRESETS["samples"].windows.rolling_speed, f"{rec} starts at {speed:.2f} m/s"
        scans = [f for f in frames if rec.pcd_path(f).is_file()]
        assert scans == frames[:-WAYPOINT_HORIZON]  # the future-pose frames hold meta only
    assert all(k == set(WINDOW_KINDS) for k in kinds.values()), kinds
    assert check_dataset(BUNDLE, read_scans=False).ok


@pytest.mark.skipif(not BUNDLE.is_dir() or not (FULL_DATA / "test_routes").is_dir(),
                    reason="no bundle or no full campus test split here")
def test_the_bundled_split_is_a_subset_of_the_full_split():
    done = BUNDLE / ".ipclab" / "done" / "test_routes"
    checked = 0
    for marker in sorted(done.glob("*/*.yml")):
        result = yaml.safe_load(marker.read_text())
        source = FULL_DATA / result["key"]
        for w in result["windows"]:
            folder = BUNDLE / Path(result["key"]).parent / w["folder"]
            for path in sorted(p for p in folder.rglob("*") if p.is_file() and "routepoint" not in p.name):
                name = f"{w['start'] + int(path.stem):05d}{path.suffix}"
                assert path.read_bytes() == (source / path.parent.relative_to(folder) / name).read_bytes()
                checked += 1
    assert checked > 0
