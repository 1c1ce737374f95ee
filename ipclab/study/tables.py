"""The tables of ``ipclab reproduce``: the paper's Tables 1, 3 and 4 beside ipclab's numbers, and rankings.

Tables 3 and 4 (offline test, Sec. IV-A) put each variant's TM, MAE_WP, MAE_ST and MAE_TH per condition
(mean and std over the test runs) next to the published values of ``ipclab.deepipcv2.metrics.PAPER_TABLE3``
and ``ipclab.deepipcv2.metrics.PAPER_TABLE4`` ([comparison_rows][ipclab.study.tables.comparison_rows]);
[orderings][ipclab.study.tables.orderings] ranks the variants as the data ranked them and as the paper did
and says in a sentence whether the two agree. Table 1 (Model Specification) compares parameter counts
([parameter_rows][ipclab.study.tables.parameter_rows]).
"""

from __future__ import annotations

import csv
import functools
import io
from dataclasses import dataclass

from ipclab.baselines.evaluate import BASELINE_VARIANTS
from ipclab.dataset.layout import TRAIN_CONDITIONS
from ipclab.deepipcv2.metrics import METRICS, PAPER_TABLE3, PAPER_TABLE4, EvaluationResult, PaperScore, Score
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config
from ipclab.runs import count_parameters
from ipclab.sim.presets import PAPER_SAMPLES
from ipclab.study.variants import VARIANTS

# Paper Table 1 (Model Specification): trainable parameters in millions, as printed.
PAPER_PARAMETERS = {"dep": 5.91, "seg": 5.95, "segdep": 5.96}  # [M] DeepIPCv2, both views
POLARNET_PARAMETERS = 14.0  # [M] "around 14 million", the segmenter the seg and segdep variants add
TRANSFUSER_PARAMETERS = {"Late Fusion": 32.64, "Transformer": 66.23}  # [M] the paper's camera baseline
TABLES = {"table3": ("dep", "seg", "segdep"), "table4": ("front", "bev", "both")}  # paper row order
TABLE_TITLES = {"table3": "Table 3 (input sets, front + BEV)", "table4": "Table 4 (segmentation, views)"}
METRIC_LABELS = {"tm": "TM", "mae_wp": "MAE_WP [m]", "mae_st": "MAE_ST", "mae_th": "MAE_TH"}
PAPER_TEST_SAMPLES = PAPER_SAMPLES["test_routes"]  # Table 2: samples of the paper's offline test


def in_table(table: str, inputs: str, views: str) -> str | None:
    """The row key of a variant in a paper table (Table 3: inputs with both views; 4: views with seg)."""
    if table == "table3":
        return inputs if views == "both" else None
    return views if inputs == "seg" else None


def condition_score(result: EvaluationResult, condition: str) -> Score | None:
    """A result's score of one condition (``"noon"``: mean and std over its runs), None if it has none."""
    return next((c for c in result.conditions if c.name == condition), None)


def paper_score(table: str, key: str, condition: str) -> PaperScore | None:
    """The published score of one row of Table 3 (key = inputs) or 4 (key = views) for a condition."""
    source = {k[1]: v for k, v in PAPER_TABLE3.items() if k[0] == "DeepIPCv2"} if table == "table3" \
        else PAPER_TABLE4
    return source.get(key, {}).get(condition)


def conditions(repro) -> list[str]:
    """Conditions present in the results, in the paper's order (noon, evening, night), then others."""
    found = {c.name for r in repro.results.values() for c in r.conditions}
    return [c for c in TRAIN_CONDITIONS if c in found] + sorted(found - set(TRAIN_CONDITIONS))


def table_runs(repro, table: str) -> list:
    """The variant runs that belong to a table, in the paper's row order."""
    runs = [r for r in repro.runs if in_table(table, r.inputs, r.views) is not None]
    return sorted(runs, key=lambda r: TABLES[table].index(in_table(table, r.inputs, r.views)))


def comparison_rows(repro, table: str) -> list[dict]:
    """Rows of a Table 3 or 4 analogue: per condition, each variant's scores (ipclab) and the paper's.

    Every row has ``table, condition, source ("ipclab" | "paper"), variant, inputs, views, runs, frames``
    and the four metrics with their std over runs (``tm_std``, ...); paper rows have only ``tm_std``.
    Table 3 also lists the paper's TransFuser rows, beside ipclab's where ``repro.baselines`` scored them
    ([ipclab.baselines.evaluate][]: MAE_WP over 4 waypoints); when the baselines could not be scored, a last
    row of source ``"note"`` carries the one line saying why in ``variant``.
    """
    rows = []
    baselines = {BASELINE_VARIANTS[r.inputs]: r for r in getattr(repro, "baselines", {}).values()}
    for cond in conditions(repro):
        for run in table_runs(repro, table):
            score = condition_score(repro.results[run.name], cond)
            if score is not None:
                rows.append(_ipclab_row(table, cond, run.name, run.inputs, run.views, score))
            paper = paper_score(table, in_table(table, run.inputs, run.views), cond)
            if paper is not None:
                rows.append(_paper_row(table, cond, run.name, run.inputs, run.views, paper))
        for (m, v), s in PAPER_TABLE3.items():
            if table != "table3" or m != "TransFuser":
                continue
            score = condition_score(baselines[v], cond) if v in baselines else None
            if score is not None:
                rows.append(_ipclab_row(table, cond, f"TransFuser {v}", baselines[v].inputs,
                                        baselines[v].views, score))
            if cond in s:
                rows.append(_paper_row(table, cond, f"TransFuser {v}", "", "", s[cond]))
    note = getattr(repro, "baseline_note", None) if table == "table3" else None
    return rows + ([{**dict.fromkeys(rows[0] if rows else ()), "table": table, "source": "note",
                     "variant": note}] if note else [])


def _ipclab_row(table, cond, variant, inputs, views, score: Score) -> dict:
    return {"table": table, "condition": cond, "source": "ipclab", "variant": variant, "inputs": inputs,
            "views": views, "runs": score.runs, "frames": score.frames, **{m: score.mean[m] for m in METRICS},
            **{f"{m}_std": score.std[m] for m in METRICS}}


def _paper_row(table, cond, variant, inputs, views, p: PaperScore) -> dict:
    return {"table": table, "condition": cond, "source": "paper", "variant": variant, "inputs": inputs,
            "views": views, "runs": 3, "frames": None, "tm": p.tm, "mae_wp": p.mae_wp, "mae_st": p.mae_st,
            "mae_th": p.mae_th, "tm_std": p.tm_std, "mae_wp_std": None, "mae_st_std": None,
            "mae_th_std": None}


def rows_to_csv(rows: list[dict]) -> str:
    """CSV text of rows (floats with 6 decimals, as ``ipclab evaluate`` writes them; None as empty)."""
    buf = io.StringIO()
    if rows:
        writer = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        writer.writeheader()
        for r in rows:
            writer.writerow({k: "" if v is None else f"{v:.6f}" if isinstance(v, float) else v
                             for k, v in r.items()})
    return buf.getvalue()


def _fmt(row: dict | None, metric: str, std: bool = False) -> str:
    if row is None:
        return "–"
    text = f"{row[metric]:.3f}"
    return text + (f" ± {row[metric + '_std']:.3f}" if std and row.get(metric + "_std") is not None else "")


def table_markdown(rows: list[dict]) -> str:
    """A Table 3/4 analogue as markdown: one line per condition and variant, ipclab beside the paper."""
    head = "| Condition | Variant | " + " | ".join(f"{METRIC_LABELS[m]} ipclab | paper" for m in METRICS)
    lines = [head + " | runs | frames |", "|---|---|" + "---|---|" * len(METRICS) + "---|---|"]
    notes = [r["variant"] for r in rows if r["source"] == "note"]  # printed under the table
    rows = [r for r in rows if r["source"] != "note"]
    keyed = {(r["condition"], r["variant"], r["source"]): r for r in rows}
    for cond, variant in dict.fromkeys((r["condition"], r["variant"]) for r in rows):
        ours, paper = keyed.get((cond, variant, "ipclab")), keyed.get((cond, variant, "paper"))
        cells = [f"{_fmt(ours, m, std=True)} | {_fmt(paper, m, std=m == 'tm')}" for m in METRICS]
        n = f"{ours['runs']} | {ours['frames']}" if ours else "– | –"
        lines.append(f"| {cond} | {variant} | " + " | ".join(cells) + f" | {n} |")
    return "\n".join(lines) + "\n" + "".join(f"\n{n}\n" for n in notes)


@dataclass(frozen=True)
class Ordering:
    """How one table's variants rank (lowest TM first) on one condition, here and in the paper."""

    table: str
    condition: str
    ours: list[tuple[str, float, float]]  # (variant, TM mean, TM std over runs), best first
    paper: list[tuple[str, float]]  # (paper row key, TM), best first
    agree: bool  # the data's ranking never contradicts the paper's
    sentence: str


def orderings(repro) -> list[Ordering]:
    """Rank each table's variants per condition, beside the paper's ranking of the same rows."""
    out = []
    for table in TABLES:
        runs = table_runs(repro, table)
        if len(runs) < 2:
            continue
        for cond in conditions(repro):
            scored = [(r, condition_score(repro.results[r.name], cond)) for r in runs]
            ours = sorted(((r.name, s.mean["tm"], s.std["tm"]) for r, s in scored if s), key=lambda t: t[1])
            keys = {r.name: in_table(table, r.inputs, r.views) for r in runs}
            paper = sorted(((k, paper_score(table, k, cond).tm) for k in dict.fromkeys(keys.values())
                            if paper_score(table, k, cond) is not None), key=lambda t: t[1])
            if len(ours) < 2 or len(paper) < 2:
                continue
            rank = {k: i for i, (k, _) in enumerate(paper)}
            ranks = [rank[keys[name]] for name, _, _ in ours if keys[name] in rank]
            agree = all(a <= b for a, b in zip(ranks, ranks[1:]))
            out.append(Ordering(table, cond, ours, paper, agree, _sentence(table, cond, ours, paper, agree)))
    return out


def _sentence(table, cond, ours, paper, agree) -> str:
    here = " < ".join(f"{n} {tm:.3f}" for n, tm, _ in ours)
    there = " < ".join(f"{k} {tm:.3f}" for k, tm in paper)
    verdict = "The ranking agrees with the paper's." if agree else "The ranking differs from the paper's."
    close = [f"{a[0]} and {b[0]}" for a, b in zip(ours, ours[1:]) if b[1] - a[1] < max(a[2], b[2])]
    if close:
        verdict += " Within one std over runs: " + "; ".join(close) + "."
    return f"{TABLE_TITLES[table]}, {cond}: here {here}; paper {there}. {verdict}"


def parameter_rows(repro=None) -> list[dict]:
    """Paper Table 1 beside ipclab's counts: every variant in the paper and lite presets (and checkpoints)."""
    rows = []
    bundled = {} if repro is None else {(r.inputs, r.views): r for r in repro.runs}
    for name, (inputs, views) in VARIANTS.items():
        counts = {p: preset_parameters(p, inputs, views) for p in ("paper", "lite")}
        run = bundled.get((inputs, views))
        published = PAPER_PARAMETERS.get(inputs) if views == "both" else None
        rows.append({"variant": name, "inputs": inputs, "views": views, "paper_preset": counts["paper"],
                     "lite_preset": counts["lite"], "checkpoint": None if run is None else run.parameters,
                     "checkpoint_preset": None if run is None else run.checkpoint.train_config.preset,
                     "paper_table1_M": published,
                     "segmenter_M": POLARNET_PARAMETERS if published and "seg" in inputs else None})
    return rows


@functools.cache
def preset_parameters(preset: str, inputs: str, views: str) -> int:
    """Trainable parameters of a freshly built network of a preset (``"paper"`` or ``"lite"``)."""
    return count_parameters(DeepIPCv2(getattr(DeepIPCv2Config, preset)(inputs, views)))


def parameters_markdown(rows: list[dict]) -> str:
    """Table 1 analogue as markdown (TransFuser's published counts in a note)."""
    lines = ["| Variant | ipclab paper preset | ipclab lite preset | evaluated checkpoint | paper Table 1 |",
             "|---|---|---|---|---|"]
    for r in rows:
        ck = f"{r['checkpoint']:,} ({r['checkpoint_preset']})" if r["checkpoint"] else "–"
        paper = "–" if r["paper_table1_M"] is None else f"{r['paper_table1_M']:.2f}M" + (
            f" + {r['segmenter_M']:.0f}M PolarNet" if r["segmenter_M"] else "")
        lines.append(f"| {r['variant']} | {r['paper_preset']:,} | {r['lite_preset']:,} | {ck} | {paper} |")
    note = ", ".join(f"{k} {v:.2f}M" for k, v in TRANSFUSER_PARAMETERS.items())
    return "\n".join(lines) + (f"\n\nThe paper's TransFuser baselines (Table 2): {note}; the `paper` "
                                "presets of `ipclab.baselines` have exactly 32,644,482 and 66,233,922.\n")



def orderings_markdown(repro) -> str:
    """The [orderings][ipclab.study.tables.orderings] as a markdown list with a count of agreements."""
    found = orderings(repro)
    if not found:
        return "(fewer than two variants of a table were evaluated)\n"
    agree = sum(o.agree for o in found)
    return "\n".join(f"- {o.sentence}" for o in found) + (
        f"\n\nIn {agree} of {len(found)} comparisons the data ranks the variants as the paper does.\n")


# ----------------------------------------------------------------------------------------------- caveats
def training_note(repro) -> str:
    """One line when the variants were not trained alike (another data set, a warm start, another number of
    epochs), read from each checkpoint folder's ``command.txt`` and the checkpoint; empty when they were.

    An ordering of variants trained differently compares their training as much as their inputs.
    """
    def recipe(run) -> tuple:
        p = run.provenance or {}
        return (p.get("data"), p.get("init"), run.checkpoint.epoch)

    groups: dict[tuple, list[str]] = {}
    for run in repro.runs:
        groups.setdefault(recipe(run), []).append(run.name)
    if len(groups) < 2:
        return ""
    described = []
    for (data, init, epochs), names in groups.items():
        how = f"{epochs} epochs on `{data}`" if data else f"{epochs} epochs (data not recorded)"
        described.append(f"{', '.join(names)}: {how}" + (f", warm-started from `{init}`" if init else ""))
    return ("Note: the variants were not trained alike (" + "; ".join(described) + "), so an ordering "
            "compares their training as well as their inputs.")


def disagrees(rows: list[dict]) -> bool:
    """Whether a table's ipclab TM differs from the paper's by more than the larger std over runs anywhere."""
    keyed = {(r["condition"], r["variant"], r["source"]): r for r in rows}
    for (cond, variant, source), ours in keyed.items():
        paper = keyed.get((cond, variant, "paper"))
        if source == "ipclab" and paper is not None and abs(ours["tm"] - paper["tm"]) > max(
                ours["tm_std"], paper["tm_std"] or 0.0):
            return True
    return False


def caveat(repro, short: bool = False) -> str:
    """The one line that says what ipclab's numbers are, printed under results that differ from the paper's.

    It names the data (ipclab's simulated campus and its preset, or a data set ipclab did not simulate),
    the networks (preset, trainable parameters against the paper's Table 1, epochs each checkpoint completed;
    a warm start is named by [training_note][ipclab.study.tables.training_note]) and how many frames
    were scored per condition (against the paper's 29,123 test samples, Table 2). ``short`` gives the same
    facts in a few words, for a second mention.
    """
    data = repro.settings["data"]
    sim = data.get("simulation")
    source = (f"simulated data (ipclab's campus, preset `{sim['preset']['name']}`, seed {sim['seed']})" if sim
              else "a data set ipclab did not simulate")
    presets = "/".join(sorted({r.checkpoint.train_config.preset for r in repro.runs}))
    params = sorted(r.parameters for r in repro.runs)
    counts = f"{params[0]:,}" if params[0] == params[-1] else f"{params[0]:,} to {params[-1]:,}"
    trained = sorted(r.checkpoint.epoch for r in repro.runs)  # completed epochs of each checkpoint
    epochs = f"{trained[0]}" if trained[0] == trained[-1] else f"{trained[0]} to {trained[-1]}"
    first = next(iter(repro.results.values()))
    per_condition = ", ".join(f"{c.name} {c.frames:,}" for c in first.conditions)
    frames = sum(c.frames for c in first.conditions)
    if short:
        kind = "simulated" if sim else "other"
        return (f"Caveat: {kind} data, {presets} networks trained {epochs} epochs, {frames:,} scored "
                "frames (see the tables' caveat).")
    return (f"Caveat: ipclab's numbers, not the paper's experiment: {source}; {presets} networks "
            f"({counts} trainable parameters, the paper's 5.91M to 5.96M in Table 1) "
            f"trained for {epochs} epochs; {frames:,} scored frames ({per_condition}; the paper "
            f"scores {PAPER_TEST_SAMPLES:,} test samples, Table 2).")
