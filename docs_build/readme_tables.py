"""The README's result tables, generated from the committed result files: no number lives in prose only.

A block in ``README.md`` reads::

    <!-- table5: results/online/test-rule2/seg_both-mlp results/online/test-rule2/expert -->
    ...the generated table...
    <!-- /table5 -->

``python docs_build/readme_tables.py`` rewrites every such block from the ``summary.json`` of each folder
named (ipclab's drivers in the order given, the paper's two models after them, per condition, as
``ipclab online`` prints it); ``tests/test_results.py`` fails when a block is not what its files give.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BLOCK = re.compile(r"(<!-- table5: (?P<folders>[^>]*?) -->\n)(?P<body>.*?)(<!-- /table5 -->)", re.S)


def driver_label(settings: dict) -> str:
    """How ``ipclab online`` names the driver of a summary's settings."""
    from ipclab.online.spec import DriverSpec

    fields = {k: v for k, v in settings["driver"].items() if k in DriverSpec.__dataclass_fields__}
    return DriverSpec(**fields).label


def render(folders: list[str], root: Path = ROOT) -> str:
    """The Table 5 markdown of the committed summaries in ``folders`` (relative to ``root``)."""
    from ipclab.online.tables import table5_markdown

    tables = {}
    for folder in folders:
        summary = json.loads((root / folder / "summary.json").read_text(encoding="utf-8"))
        tables[driver_label(summary["settings"])] = summary["table"]
    lines = table5_markdown(tables).splitlines()
    return "\n".join(line for line in lines if not line.startswith("## ")).strip("\n") + "\n"


def expected(text: str, root: Path = ROOT) -> str:
    """``text`` with every table5 block regenerated."""
    return BLOCK.sub(lambda m: m.group(1) + render(m.group("folders").split(), root) + m.group(4), text)


def main() -> int:
    path = ROOT / "README.md"
    text = path.read_text(encoding="utf-8")
    new = expected(text)
    if new != text:
        path.write_text(new, encoding="utf-8")
        print(f"rewrote {len(BLOCK.findall(text))} table(s) in {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
