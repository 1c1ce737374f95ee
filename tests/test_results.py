"""Every headline number reruns from a committed result (``results/README.md`` says which command wrote each).

- The quick online test of the bundled ``seg_both`` (blend and MLP alone), the route follower and the expert
  are driven again by notebook 09, which ``tests/test_notebooks.py`` runs: each must give its committed
  ``summary.json`` number for number (table and drives), so a change to the drive stack that moves a number
  fails there; driving them twice per CI run would cost minutes.
- The PolarNet lite score on the bundled test split is computed again and must equal its committed file.
- Every Table 5 block of the README is what its committed summaries give (``docs_build/readme_tables.py``).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"


def test_the_polarnet_lite_score_on_the_bundled_split_gives_its_committed_file():
    from ipclab.polarnet.evaluate import evaluate_segmenter
    from ipclab.polarnet.segment import Segmenter

    committed = json.loads((RESULTS / "polarnet" / "polarnet_lite-campus_test.json").read_text())
    segmenter = Segmenter.from_checkpoint(ROOT / "checkpoints" / "polarnet_lite.pt")
    score = evaluate_segmenter(segmenter, ROOT / "data_samples" / "campus_test", every=committed["every"],
                               progress=False)
    assert {**score.to_dict(), "every": committed["every"]} == committed
    assert 0.7 < committed["miou"] < 1.0


def test_the_readme_tables_are_generated_from_the_committed_results():
    sys.path.insert(0, str(ROOT / "docs_build"))
    try:
        import readme_tables
    finally:
        sys.path.pop(0)
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = readme_tables.BLOCK.findall(text)
    assert len(blocks) >= 6  # quick, the full test, its scores, the other drivers, online_val, the two rules
    assert readme_tables.expected(text) == text, "run: python docs_build/readme_tables.py"


@pytest.mark.parametrize("folder", sorted(p.parent.relative_to(RESULTS).as_posix()
                                           for p in RESULTS.glob("online/**/summary.json")))
def test_every_committed_online_summary_names_what_it_was_measured_with(folder):
    summary = json.loads((RESULTS / folder / "summary.json").read_text())
    s = summary["settings"]
    assert {"driver", "rule", "seed", "area", "code"} <= set(s)
    if s["driver"]["kind"] == "checkpoint":
        assert len(s["driver"]["sha256"]) == 64
    expected_drives = 3 if folder.startswith("online/quick") else 54
    assert len(summary["drives"]) == expected_drives
    area, _, rule = folder.split("/")[1].partition("-rule")
    if not folder.startswith("online/quick"):
        assert s["area"] == area and str(s["rule"]["version"]) == rule


def test_every_bundled_checkpoint_says_what_it_was_selected_on():
    import yaml

    for command in sorted((ROOT / "checkpoints").glob("*/command.txt")):
        provenance = yaml.safe_load(command.read_text())
        assert "selected_on" in provenance, command
    seg_both = yaml.safe_load((ROOT / "checkpoints" / "seg_both" / "command.txt").read_text())
    assert "test area" in seg_both["selected_on"] and "online_val" in seg_both["selected_on"]


def test_the_tuned_gains_are_the_design_the_steering_selection_chose():
    from ipclab.control.steering_loop import TUNED_DESIGN, DesignChoice

    selection = json.loads((RESULTS / "steering" / "selection.json").read_text())
    assert selection["area"] == "online_val"  # chosen apart from the test
    assert DesignChoice.parse(selection["gains"]["chosen"]) == TUNED_DESIGN
    for stage in ("gains", "blend"):  # the rule picked what the file says it picked
        rows = selection[stage]["candidates"]
        winner = min(rows, key=lambda r: (round(r["per_km"], 9), r["rms_lateral"]))
        assert winner[stage] == selection[stage]["chosen"]
        assert all(r["drives"] == selection["drives_per_candidate"] == 18 for r in rows)
