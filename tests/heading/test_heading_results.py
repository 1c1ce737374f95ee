"""The committed heading comparison (issue 30): what README and notebook 03 quote, one drive of it re-made."""

import importlib.util
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from ipclab.heading.adaptive import run_adaptive_heading
from ipclab.heading.trace import MISSPECIFIED_WORLD, simulate_imu_trace
from ipclab.route.geodesy import wrap_angle

ROOT = Path(__file__).resolve().parents[2]
COMPARISON = ROOT / "results" / "heading" / "comparison.json"


def bench():
    spec = importlib.util.spec_from_file_location("bench_heading", ROOT / "benchmarks" / "bench_heading.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def comparison() -> dict:
    return json.loads(COMPARISON.read_text(encoding="utf-8"))


def test_readme_heading_table_is_the_committed_comparison(comparison):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    marker = "<!-- heading-table: results/heading/comparison.json -->\n"
    block = re.search(re.escape(marker) + r"(.*?)<!-- /heading-table -->", text, re.S)
    assert block, "README.md has no heading-table block"
    assert block.group(1) == bench().markdown_table(comparison), \
        "README's heading table is not what results/heading/comparison.json gives " \
        "(python benchmarks/bench_heading.py --markdown results/heading/comparison.json)"


def test_committed_comparison_medians_and_wins(comparison):
    worlds = comparison["worlds"]
    assert list(worlds) == ["matched", "mis-specified", "drawn-1", "drawn-2"]
    for name, r in worlds.items():
        assert r["seeds"] == list(range(10))
        for method, values in r["rmse_deg"].items():  # the medians are the medians of the drives
            assert r["median_deg"][method] == pytest.approx(float(np.median(values)))
        peers = [m for m in ("ahrs EKF", "ahrs Madgwick", "ahrs Mahony", "x-io Fusion") if m in r["rmse_deg"]]
        assert len(peers) == 4, f"{name}: the comparison was written without the peers"
        best = np.min([r["rmse_deg"][p] for p in peers], axis=0)
        wins = int(np.sum(np.array(r["rmse_deg"]["ipclab adaptive"]) < best))
        assert wins == r["adaptive_below_every_peer"] == 10
        if name != "matched":
            assert r["median_deg"]["ipclab adaptive"] <= 1.0  # issue 30's target, IMU only


def test_one_committed_drive_re_made(comparison):
    d = simulate_imu_trace(3, world=MISSPECIFIED_WORLD)
    track = run_adaptive_heading(d.gyro, d.accel, d.mag, d.dt, None, None, None, d.calibration)
    rmse = math.degrees(math.sqrt(np.mean(wrap_angle(track.heading - d.heading) ** 2)))
    assert rmse == pytest.approx(comparison["worlds"]["mis-specified"]["rmse_deg"]["ipclab adaptive"][3],
                                 abs=1e-9)
