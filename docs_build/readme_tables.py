"""The README's result tables, generated from the committed result files: no number lives in prose only.

A block in ``README.md`` reads::

    <!-- table5: results/online/test-rule2/seg_both-mlp results/online/test-rule2/expert -->
    ...the generated table...
    <!-- /table5 -->

and is rebuilt from the ``summary.json`` of each folder named (ipclab's drivers in the order given, the
paper's two models after them, per condition, as ``ipclab online`` prints it). Two more kinds:

- ``<!-- scores: results/steering/comparison-test.json -->``: the scores of Algorithm 1's halves and blends
  (``python -m ipclab.study.steering --score``, or the candidates of its ``selection.json``): interventions,
  RMS offset, steering rate, jerk;
- ``<!-- rules: results/online/test-rule1 results/online/test-rule2 expert seg_both-mlp -->``: the same
  drivers under two safety rules, per condition.

``python docs_build/readme_tables.py`` rewrites every block; ``tests/test_results.py`` fails when a block is
not what its files give.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BLOCK = re.compile(r"(<!-- (?P<kind>table5|scores|rules): (?P<folders>[^>]*?) -->\n)(?P<body>.*?)"
                   r"(<!-- /(?P=kind) -->)", re.S)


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


def render_scores(path: str, root: Path = ROOT) -> str:
    """The table of a ``--score`` file (one row per online test, in the file's order) or of the steering
    selection's ``selection.json`` (every candidate of its stages, then its references)."""
    data = json.loads((root / path).read_text(encoding="utf-8"))
    if "scores" in data:
        scores = data["scores"]
    else:
        scores = data["gains"]["candidates"] + data["blend"]["candidates"] + data["references"]
    lines = ["| Driver | Steering | Gains | Blend | Interventions / route | Interventions / km | Completed | "
             "Collisions | RMS offset [m] | Steering rate [1/s] | Lateral jerk [m/s³] | Case changes / min |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in scores:
        blend = s["blend"] if s["mode"] == "blend" else "—"
        gains = "—" if s["mode"] == "mlp" else s["gains"]
        switches = "—" if s["switches_per_minute"] is None else f"{s['switches_per_minute']:.1f}"
        jerk = "—" if s["jerk"] is None else f"{s['jerk']:.3f}"
        lines.append(f"| {s['name']} | {s['mode']} | {gains} | {blend} | {s['per_route']:.3f} | "
                     f"{s['per_km']:.2f} | {s['completed']}/{s['drives']} | {s['collisions']} | "
                     f"{s['rms_lateral']:.3f} | {s['steering_rate']:.3f} | {jerk} | {switches} |")
    return "\n".join(lines) + "\n"


def render_rules(args: list[str], root: Path = ROOT) -> str:
    """Per driver and condition, under two rules: interventions per route and per km, completion, the
    safety driver's time per route and the route's time."""
    old, new, *drivers = args
    per_rule = "per route | per km | completed | time / route [s] | route time [s]"
    lines = [f"| Driver | Condition | Rule 1: {per_rule} | Rule 2: {per_rule} | Rule 2: the reasons |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for driver in drivers:
        rows = [{r["condition"]: r for r in json.loads((root / folder / driver / "summary.json").read_text(
            encoding="utf-8"))["table"]} for folder in (old, new)]
        for condition in rows[1]:
            cells = []
            for r in (rows[0][condition], rows[1][condition]):
                done = f"{r['completed']}/{r['drives']}"
                cells += [f"{r['interventions_mean']:.3f}", f"{r['per_km']:.2f}", done,
                          f"{r['time_mean']:.2f}", f"{r['route_time']:.1f}"]
            reasons = ", ".join(f"{k} {v}" for k, v in rows[1][condition]["reasons"].items() if v) or "—"
            lines.append(f"| {driver} | {condition} | " + " | ".join(cells) + f" | {reasons} |")
    return "\n".join(lines) + "\n"


RENDER = {"table5": render, "scores": lambda args, root: render_scores(args[0], root), "rules": render_rules}


def expected(text: str, root: Path = ROOT) -> str:
    """``text`` with every block regenerated."""
    return BLOCK.sub(lambda m: m.group(1) + RENDER[m.group("kind")](m.group("folders").split(), root)
                     + f"<!-- /{m.group('kind')} -->", text)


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
