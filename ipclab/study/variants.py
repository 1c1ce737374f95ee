"""The five DeepIPCv2 variants of the paper's offline study (Sec. IV-A, Tables 3 and 4) and their checkpoints.

Three input sets with both views (Table 3: depth, segmentation, both) and segmentation with one view
(Table 4: front, BEV). A folder of checkpoints holds one subfolder per variant, named after it (optionally
with a suffix, ``seg_both_paper``), with ``best.pt``, the training ``log.csv`` and a ``command.txt`` saying
how it was made. [load_variant][ipclab.study.variants.load_variant] loads one and checks that its network is
the variant its folder names; [Reproduction][ipclab.study.variants.Reproduction] is what
[reproduce][ipclab.study.offline.reproduce] evaluated, the object the report modules read.

This module owns the names that [ipclab.study.offline][] and the report modules ([ipclab.study.report][],
[ipclab.study.tables][], [ipclab.study.figures][]) share, so that the imports run one way.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path

import yaml
from tqdm.auto import tqdm

from ipclab._hash import sha256_file
from ipclab.dataset.driving import DrivingDataset
from ipclab.deepipcv2.metrics import EvaluationResult
from ipclab.deepipcv2.training import Checkpoint, load_checkpoint
from ipclab.runs import BEST, LOG, count_parameters, sync_run

# Variant folder name -> (inputs, views): the five models of the paper's Tables 3 and 4.
VARIANTS = {"seg_both": ("seg", "both"), "segdep_both": ("segdep", "both"), "dep_both": ("dep", "both"),
            "seg_front": ("seg", "front"), "seg_bev": ("seg", "bev")}
COMMAND_FILE = "command.txt"  # provenance of a checkpoint folder, "key: value" lines (YAML)


@dataclass
class VariantRun:
    """One variant's checkpoint and how it was made.

    Attributes
    ----------
    name : str
        The variant folder's name (``seg_both``, or ``seg_both_paper`` for another run of it).
    inputs, views : str
        The network's input set (``seg``, ``dep``, ``segdep``) and views (``front``, ``bev``, ``both``).
    path : Path
        The ``best.pt`` evaluated.
    sha256 : str
        Its SHA-256 (hex, 64 characters).
    checkpoint : Checkpoint
        The loaded checkpoint ([load_checkpoint][ipclab.deepipcv2.training.load_checkpoint]).
    provenance : dict or None
        The parsed ``command.txt``; None for a folder without one (a user's own run).
    log : Path or None
        The training ``log.csv`` beside the checkpoint.
    """

    name: str
    inputs: str
    views: str
    path: Path
    sha256: str
    checkpoint: Checkpoint = field(repr=False)
    provenance: dict | None
    log: Path | None

    @property
    def parameters(self) -> int:
        """Trainable parameters of the checkpoint's network."""
        return count_parameters(self.checkpoint.model)

    def info(self) -> dict:
        """Plain mapping for ``versions.json``."""
        ck = self.checkpoint
        return {"path": str(self.path), "sha256": self.sha256, "inputs": self.inputs, "views": self.views,
                "preset": ck.train_config.preset, "seed": ck.train_config.seed, "epoch": ck.epoch,
                "best_val": ck.best_val, "loss_weights": [float(a) for a in ck.loss_weights],
                "parameters": self.parameters, "projection": asdict(ck.projection),
                "log": self.log and str(self.log), "provenance": self.provenance}


@dataclass
class Reproduction:
    """What [reproduce][ipclab.study.offline.reproduce] evaluated and wrote.

    Attributes
    ----------
    runs : list of VariantRun
    results : dict
        Variant name -> [EvaluationResult][ipclab.deepipcv2.metrics.EvaluationResult] of the offline test.
    data_root : Path
    split : str
        Split folder name, e.g. ``"test_routes"``.
    out_dir : Path
        The report folder.
    settings : dict
        Evaluation settings, data fingerprint and environment (``versions.json``).
    files : list of Path
        The report's files, once written.
    online : object
        The [OnlineStudy][ipclab.online.report.OnlineStudy] with ``--online`` (the Table 5 analogue).
    agreement : object
        The [Agreement][ipclab.study.agreement.Agreement] of these results with the full test split's
        reference numbers, when the checkpoint folder holds a reference for this data; else None.
    baselines : dict
        Baseline folder (``transfuser``, ``latefusion``) -> its
        [BaselineEvaluation][ipclab.baselines.evaluate.BaselineEvaluation] (Table 3's TransFuser rows).
    baseline_note : str or None
        The one line saying why baselines present in the checkpoints folder were not scored (no camera).
    baseline_runs : list
        The [BaselineRun][ipclab.baselines.evaluate.BaselineRun]s found beside the variants, scored or not
        (their checkpoints go into ``versions.json``).
    """

    runs: list[VariantRun]
    results: dict[str, EvaluationResult]
    data_root: Path
    split: str
    out_dir: Path
    settings: dict
    files: list[Path] = field(default_factory=list)
    online: object = None
    agreement: object = None
    baselines: dict = field(default_factory=dict)
    baseline_note: str | None = None
    baseline_runs: list = field(default_factory=list)


def variant_spec(name: str) -> tuple[str, str]:
    """(inputs, views) of a variant folder: a ``VARIANTS`` name, optionally with a suffix.

    ``"seg_bev"`` -> ``("seg", "bev")``; ``"seg_both_paper"`` (another seg_both run) -> ``("seg", "both")``.

    Raises
    ------
    ValueError
        If the name is none of the five, with or without a suffix.
    """
    for known, spec in VARIANTS.items():
        if name == known or name.startswith(known + "_"):
            return spec
    raise ValueError(f"unknown variant {name!r}; expected one of {', '.join(VARIANTS)}, optionally with a "
                     "suffix such as seg_both_paper")


def read_provenance(folder: str | Path) -> dict | None:
    """A checkpoint folder's ``command.txt`` as a mapping (None if absent; ``{"text": ...}`` if not YAML)."""
    path = Path(folder) / COMMAND_FILE
    if not path.is_file():
        return None
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError:
        data = None
    return data if isinstance(data, dict) else {"text": path.read_text().strip()}


def load_variant(checkpoints: str | Path, name: str, device: str = "cpu") -> VariantRun:
    """Load ``<checkpoints>/<name>/best.pt`` and check that it holds the variant its folder names.

    A run folder that also holds ``last.pt`` is first brought in line with it
    ([sync_run][ipclab.runs.sync_run]), so a run killed between its two checkpoint writes is scored with
    its best epoch's weights.

    Raises
    ------
    FileNotFoundError
        If the checkpoint is missing.
    ValueError
        If it is corrupt, or its network's inputs or views differ from the folder's variant.
    """
    inputs, views = variant_spec(name)
    path = Path(checkpoints) / name / BEST
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint not found: {path} (variant {name}); make it with `ipclab "
                                "reproduce --from-scratch`, or pass --checkpoints or --variants")
    for note in sync_run(path.parent):
        tqdm.write(f"ipclab reproduce: note: {note}")
    ck = load_checkpoint(path, device)
    if (ck.config.inputs, ck.config.views) != (inputs, views):
        raise ValueError(f"{path} holds a {ck.config.inputs}/{ck.config.views} network, but its folder names "
                         f"the {inputs}/{views} variant {name}")
    log = path.parent / LOG
    return VariantRun(name, inputs, views, path, sha256_file(path), ck, read_provenance(path.parent),
                      log if log.is_file() else None)


def evaluation_dataset(run: VariantRun, data_root: str | Path, split: str = "test",
                       cache_dir: str | Path | None = None, segmenter=None) -> DrivingDataset:
    """The dataset a variant is evaluated on (ground truth, route points, frames; projections cached), its
    views drawn from ``segmenter``'s classes ([resolve_labels][ipclab.dataset.labels.resolve_labels]; the
    oracle's by default)."""
    ck = run.checkpoint
    return DrivingDataset(data_root, split, inputs=ck.config.inputs, views=ck.config.views,
                          projection=ck.projection, cache_dir=cache_dir, progress=False, segmenter=segmenter)
