"""Does the bundled test split tell the truth? Its scores against the full simulated test split's.

The bundled split ``data_samples/campus_test`` holds windows cut from the recordings of the ``campus``
preset's test split (``data_samples/README.md``, ``ipclab.sim.presets``), small enough for git. Whether it
stands in for the whole split is a measurement, not a hope: ``ipclab reproduce --data data/campus
--write-reference`` evaluates the checkpoints on the full split and writes their scores to
``REFERENCE_FILE`` in the checkpoint folder ([write_reference][ipclab.study.agreement.write_reference]); every
later ``ipclab reproduce`` on the bundled split compares its numbers with them
([compare][ipclab.study.agreement.compare]) and prints the comparison:

- each variant's TM over the split (the mean of its runs' TMs, so each condition weighs equally, as in the
  paper's Tables 3 and 4) should lie within ``TM_TOLERANCE`` (15%) of its TM on the full split;
- where the full split separates two variants by more than their seed spread (how much a variant's TM moves
  when only the training seed changes), the bundled split should order them the same. The spreads come
  from ``SPREAD_FILE`` beside the reference ([read_spreads][ipclab.study.agreement.read_spreads]); a pair's
  spread is the larger of its two variants' measured spreads, a variant without its own measurement takes
  the largest one measured, and with none measured every pair is reported with its gap and "spread
  unknown".

A reference belongs to exact checkpoints (their SHA-256) and to the data it was made on (the simulation's
preset and seed, and a SHA-256 over its files); the comparison applies to data cut from that preset and
seed, and names every variant whose checkpoint no longer matches.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from datetime import datetime, timezone
from itertools import combinations
from pathlib import Path

import ipclab
from ipclab._atomic import atomic_write
from ipclab.deepipcv2.metrics import METRICS, EvaluationResult

REFERENCE_FILE = "full_test_reference.json"  # in the checkpoint folder: the variants' full-split scores
SPREAD_FILE = "seed_spread.json"  # in the checkpoint folder: TM spread over training seeds, per variant
REFERENCE_FORMAT = 1  # bump when the reference file's layout changes
TM_TOLERANCE = 0.15  # [-] largest relative TM difference, bundled split against the full split
WRITE_COMMAND = "ipclab reproduce --data data/campus --write-reference"  # how a reference is made


def split_tm(result: EvaluationResult) -> float:
    """TM over a whole split: the mean of its runs' TMs (each run the mean over its frames, Eq. 15)."""
    return float(sum(r.mean["tm"] for r in result.runs) / len(result.runs))


def reference_entry(sha256: str, result: EvaluationResult) -> dict:
    """One variant's reference entry: checkpoint hash, split TM, scores per condition, run and recording."""
    def scores(s) -> dict:
        return {"frames": s.frames, "runs": s.runs, **{m: s.mean[m] for m in METRICS},
                "tm_std": s.std["tm"]}

    return {"sha256": sha256, "tm": split_tm(result), "frames": int(len(result.errors)),
            "conditions": {c.name: scores(c) for c in result.conditions},
            "runs": {r.name: scores(r) for r in result.runs},
            "recordings": {r.name: scores(r) for r in result.recordings}}


def write_reference(repro, path: str | Path | None = None) -> Path:
    """Write the full-split reference of a [Reproduction][ipclab.study.variants.Reproduction] (atomically).

    A reference already at ``path`` for the same data and evaluation settings keeps the entries of the
    variants this run did not score (``ipclab reproduce --variants seg_both --write-reference`` after
    retraining one variant); every entry records the command and time that scored it. A reference for other
    data or settings is replaced whole.

    Parameters
    ----------
    repro : Reproduction
        What [reproduce][ipclab.study.offline.reproduce] evaluated on the full test split.
    path : str or Path, optional
        Where to write (default ``<checkpoints>/full_test_reference.json``, beside the checkpoints).

    Raises
    ------
    ValueError
        If the data is itself a cut of windows (the bundled split): a reference describes a full split.
    """
    data = repro.settings["data"]
    sim = data.get("simulation") or {}
    check_full(data)
    path = Path(path) if path is not None else repro.runs[0].path.parent.parent / REFERENCE_FILE
    command = repro.settings.get("command") or WRITE_COMMAND
    now = datetime.now(timezone.utc).isoformat(timespec="seconds")
    described = {"preset": (sim.get("preset") or {}).get("name"), "seed": sim.get("seed"),
                 "split": data["split"], "recordings": data["recordings"], "frames": data["frames"],
                 "sha256": data["sha256"]}
    evaluation = {k: repro.settings[k] for k in ("batch_size", "gains")}
    variants = {}
    if path.is_file():
        try:
            old = read_reference(path)
        except ValueError:
            old = None
        if old is not None and old["data"] == described and old.get("evaluation") == evaluation:
            variants = {name: {"command": old.get("command"), "generated_utc": old.get("generated_utc"),
                               **entry} for name, entry in old["variants"].items()}
    for r in repro.runs:
        variants[r.name] = {"command": command, "generated_utc": now,
                            **reference_entry(r.sha256, repro.results[r.name])}
    doc = {"ipclab_reference": REFERENCE_FORMAT,
           "description": "TM of each variant on a full test split, the reference the bundled split is "
                          "compared with (ipclab.study.agreement)",
           "command": command, "ipclab_version": ipclab.__version__, "generated_utc": now,
           "data": described, "evaluation": evaluation, "variants": dict(sorted(variants.items()))}
    with atomic_write(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    return path


def check_full(data: dict) -> None:
    """Raise ValueError if ``data`` (a [data_fingerprint][ipclab.study.offline.data_fingerprint]) holds
    windows.

    A reference describes a full split; the bundled split (``Preset.windows``) is compared with one.
    """
    windows = ((data.get("simulation") or {}).get("preset") or {}).get("windows")
    if windows:
        source = windows.get("source")
        raise ValueError(f"--write-reference wants a full test split; {data['root']} holds windows cut from "
                         f"preset {source!r} (record that with `ipclab simulate --preset {source}`)")


def read_reference(path: str | Path) -> dict:
    """Read and check a reference file written by [write_reference][ipclab.study.agreement.write_reference].

    Raises
    ------
    ValueError
        If it is not JSON, or not a reference of the format this ipclab writes.
    """
    try:
        doc = json.loads(Path(path).read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not valid JSON ({exc})") from exc
    if not isinstance(doc, dict) or doc.get("ipclab_reference") != REFERENCE_FORMAT or not isinstance(
            doc.get("variants"), dict) or not isinstance(doc.get("data"), dict):
        raise ValueError(f"{path}: not an ipclab reference file of format {REFERENCE_FORMAT}; write it again "
                         f"with `{WRITE_COMMAND}`")
    return doc


def read_spreads(path: str | Path) -> dict[str, float]:
    """The measured TM seed spreads of a ``seed_spread.json``: variant -> spread (unmeasured ones left out).

    The file holds ``{"tm_spread": {variant: number or null}}``; alternatively ``{"tm_by_seed": {variant:
    {seed: TM}}}`` with at least two seeds, whose range (max - min) is the spread. A missing file means
    nothing is measured.

    Raises
    ------
    ValueError
        If the file is not JSON or a spread is not a number >= 0.
    """
    path = Path(path)
    if not path.is_file():
        return {}
    try:
        doc = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not valid JSON ({exc})") from exc
    out = {}
    for name, seeds in (doc.get("tm_by_seed") or {}).items():
        values = [float(v) for v in (seeds or {}).values() if v is not None]
        if len(values) >= 2:
            out[name] = max(values) - min(values)
    for name, value in (doc.get("tm_spread") or {}).items():
        if value is not None:
            out[name] = float(value)
    bad = {k: v for k, v in out.items() if not v >= 0}
    if bad:
        raise ValueError(f"{path}: seed spreads must be numbers >= 0, got {bad}")
    return out


def pair_spread(a: str, b: str, spreads: dict[str, float]) -> float | None:
    """The seed spread two variants must be separated by: the larger of theirs, else the largest measured."""
    own = [spreads[n] for n in (a, b) if n in spreads]
    if own:
        return max(own)
    return max(spreads.values()) if spreads else None


@dataclass(frozen=True)
class VariantAgreement:
    """One variant's TM over the full split and over the evaluated (bundled) split."""

    name: str
    full: float
    here: float

    @property
    def relative(self) -> float:
        """(here - full) / full."""
        return (self.here - self.full) / self.full

    @property
    def within(self) -> bool:
        """Whether the two lie within ``TM_TOLERANCE`` of each other (relative to the full split)."""
        return abs(self.relative) <= TM_TOLERANCE


@dataclass(frozen=True)
class PairAgreement:
    """Two variants, ``better`` the one with the lower TM on the full split."""

    better: str
    worse: str
    gap: float  # TM difference on the full split (>= 0)
    spread: float | None  # seed spread that separates them (None: not measured)
    same_order: bool  # the evaluated split ranks them as the full split does

    @property
    def separated(self) -> bool | None:
        """Whether the full split separates them by more than the seed spread (None: spread unknown)."""
        return None if self.spread is None else self.gap > self.spread


@dataclass
class Agreement:
    """The evaluated split against a full-split reference (see the module docstring)."""

    reference: Path
    data: dict  # the reference's data: preset, seed, frames, ...
    frames: int  # scored frames of the evaluated split
    full_frames: int  # scored frames of the full split
    variants: list[VariantAgreement]
    pairs: list[PairAgreement]
    stale: list[str] = field(default_factory=list)  # variants whose checkpoint the reference does not hold
    spreads_known: bool = False

    @property
    def ok(self) -> bool:
        """Every TM within tolerance, every pair separated beyond the seed spread in the same order."""
        return all(v.within for v in self.variants) and all(
            p.same_order for p in self.pairs if p.separated) and not self.stale

    def markdown(self) -> str:
        """The comparison as printed by ``ipclab reproduce``: a table, the pairs and a verdict."""
        src = f"preset `{self.data.get('preset')}`, seed {self.data.get('seed')}"
        lines = [f"Reference: `{self.reference}` (the full simulated test split, {src}, {self.full_frames:,} "
                 f"scored frames; made with `{WRITE_COMMAND}`); here {self.frames:,} scored frames. The "
                 "comparison is over the whole split (each variant's TM: the mean of its runs); per "
                 "condition the split is too small to rank variants whose TMs lie within one std over runs.",
                 "",
                 "| Variant | TM full split | TM here | difference | within 15% |", "|---|---|---|---|---|"]
        lines += [f"| {v.name} | {v.full:.3f} | {v.here:.3f} | {100 * v.relative:+.1f}% | "
                  f"{'yes' if v.within else 'NO'} |" for v in self.variants]
        lines += [f"- reference is for another checkpoint of {name}: not compared; write it again with "
                  f"`{WRITE_COMMAND}`" for name in self.stale]
        if self.pairs:
            lines += ["", "Pairs, lower full-split TM first (separated: the gap exceeds the seed spread, "
                          f"`{SPREAD_FILE}`):"]
            for p in self.pairs:
                spread = "spread unknown" if p.spread is None else (
                    f"{'separated' if p.separated else 'not separated'} (spread {p.spread:.3f})")
                lines.append(f"- {p.better} < {p.worse}: gap {p.gap:.3f}, {spread}; here "
                             f"{'the same order' if p.same_order else 'the other order'}")
        lines += ["", self.verdict()]
        return "\n".join(lines) + "\n"

    def verdict(self) -> str:
        """One sentence: how many TMs lie within tolerance, how many pairs keep their order."""
        within = sum(v.within for v in self.variants)
        same = sum(p.same_order for p in self.pairs)
        text = (f"TM within {100 * TM_TOLERANCE:.0f}% of the full split's: {within} of {len(self.variants)} "
                f"variants. Same order as the full split: {same} of {len(self.pairs)} pairs")
        if not self.spreads_known:
            return text + (f"; which pairs the full split separates beyond the seed spread is unknown until "
                           f"`{SPREAD_FILE}` gives a spread.")
        separated = [p for p in self.pairs if p.separated]
        kept = sum(p.same_order for p in separated)
        return text + f", {kept} of the {len(separated)} separated beyond the seed spread."


def compare(results: dict[str, EvaluationResult], hashes: dict[str, str], reference: dict,
            spreads: dict[str, float], reference_path: str | Path = REFERENCE_FILE) -> Agreement:
    """Compare evaluated results with a reference (see the module docstring).

    Parameters
    ----------
    results : dict
        Variant name -> [EvaluationResult][ipclab.deepipcv2.metrics.EvaluationResult] on the evaluated split.
    hashes : dict
        Variant name -> SHA-256 of the checkpoint evaluated.
    reference : dict
        A [read_reference][ipclab.study.agreement.read_reference] mapping.
    spreads : dict
        Variant -> TM seed spread ([read_spreads][ipclab.study.agreement.read_spreads]).
    reference_path : str or Path
        Where the reference was read, for the printout.
    """
    known = reference["variants"]
    stale = [n for n in results if n in known and known[n]["sha256"] != hashes[n]]
    names = [n for n in results if n in known and n not in stale]
    variants = [VariantAgreement(n, float(known[n]["tm"]), split_tm(results[n])) for n in names]
    by_full = sorted(variants, key=lambda v: v.full)
    pairs = [PairAgreement(a.name, b.name, b.full - a.full, pair_spread(a.name, b.name, spreads),
                           a.here < b.here) for a, b in combinations(by_full, 2)]
    frames = len(next(iter(results.values())).errors) if results else 0
    full_frames = int(known[names[0]]["frames"]) if names else 0
    return Agreement(Path(reference_path), reference["data"], frames, full_frames, variants, pairs, stale,
                     bool(spreads))


def applies(reference: dict, data: dict) -> bool:
    """Whether a reference describes the full split that ``data`` (a data fingerprint) was cut from.

    True for an ipclab simulation whose preset cuts windows (``Preset.windows``) from the reference's preset
    with the reference's seed, on the same split.
    """
    sim = data.get("simulation") or {}
    windows = (sim.get("preset") or {}).get("windows") or {}
    ref = reference["data"]
    return (bool(windows) and windows.get("source") == ref.get("preset")
            and sim.get("seed") == ref.get("seed") and data.get("split") == ref.get("split"))


def agreement_for(checkpoints: str | Path, results: dict[str, EvaluationResult], hashes: dict[str, str],
                  data: dict) -> Agreement | None:
    """The [Agreement][ipclab.study.agreement.Agreement] of ``results`` with the reference in ``checkpoints``.

    None when the folder holds no ``REFERENCE_FILE`` or its reference does not describe the split ``data``
    (a [data_fingerprint][ipclab.study.offline.data_fingerprint]) was cut from
    ([applies][ipclab.study.agreement.applies]).
    """
    path = Path(checkpoints) / REFERENCE_FILE
    if not path.is_file():
        return None
    reference = read_reference(path)
    if not applies(reference, data):
        return None
    return compare(results, hashes, reference, read_spreads(Path(checkpoints) / SPREAD_FILE), path)
