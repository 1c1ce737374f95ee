"""The bundled checkpoints and test split still give the numbers the README prints (a stale bundle fails)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from ipclab import report
from ipclab.reproduce import reproduce

ROOT = Path(__file__).resolve().parents[1]


def _readme_rows() -> list[str]:
    """The Table 4 rows of the README's excerpt of the offline report (the code block after its title)."""
    text = (ROOT / "README.md").read_text()
    start = text.index("## Table 4 (segmentation, views) analogue")
    block = text[start:text.index("```", start)]
    return [line for line in block.splitlines() if re.match(r"^\| (noon|evening|night) \| seg_", line)]


@pytest.mark.skipif(not (ROOT / "checkpoints" / "seg_both" / "best.pt").is_file(), reason="no bundle")
def test_bundled_checkpoints_reproduce_the_readme_excerpt(tmp_path):
    rows = _readme_rows()
    assert len(rows) >= 3, "the README's excerpt of the Table 4 analogue is missing"
    repro = reproduce(ROOT / "checkpoints", ROOT / "data_samples" / "campus_test", tmp_path / "report",
                      variants=["seg_front", "seg_bev", "seg_both"], frames=0, cache_dir=tmp_path / "cache",
                      progress=False)
    table = report.table_markdown(report.comparison_rows(repro, "table4"))
    now = {tuple(c[:2]): c for c in map(_cells, table.splitlines()) if len(c) > 2}
    for row in rows:  # the README shortens the rows (no frame counts) and pads the names
        cells = _cells(row)
        assert now[tuple(cells[:2])][: len(cells)] == cells, f"README row not reproduced:\n{row}\n{table}"


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]
