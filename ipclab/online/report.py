"""The online part of ``ipclab reproduce --online``: Table 5's drivers side by side in one report.

The paper's online test puts its best variant beside TransFuser (Table 5). ipclab drives the best offline
variant it has (``seg_both`` when present) twice, with Algorithm 1's blend of MLP and PIDs as the paper drives
and with its MLP alone (``STUDY_MODES``: on the simulated WHILL the blend hands the steering to the PIDs on
every straight, where they weave), the GNSS-only route follower (what perception adds) and the expert (the
sanity check: no intervention), each through
[`ipclab.online.campaign.run_online`][ipclab.online.campaign.run_online] into its own folder under
``<report>/online/``, and writes the combined Table 5 analogue and its markdown section.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ipclab._atomic import atomic_write
from ipclab.dataset.labels import ORACLE, resolve_labels
from ipclab.deepipcv2.blend import MODES as POLICY_MODES
from ipclab.online.campaign import OnlineReport, run_online
from ipclab.online.routes import ROUTE_LENGTH
from ipclab.online.spec import DriverSpec
from ipclab.online.tables import table5_csv, table5_markdown

BASELINES = ("route-follower", "expert")  # drivers the study adds beside the checkpoint
# the checkpoint's controllers: Algorithm 1 as the paper drives, and its MLP alone
STUDY_MODES = ("blend", "mlp")


@dataclass
class OnlineStudy:
    """The reports of every driver of the study, by name, and the files written."""

    out_dir: Path
    reports: dict[str, OnlineReport]
    quick: bool
    files: list[Path] = field(default_factory=list)

    def tables(self) -> dict[str, list[dict]]:
        return {name: rep.table for name, rep in self.reports.items()}

    def markdown(self) -> str:
        """The report's section: how it was run, the table, notes and the pictures."""
        first = next(iter(self.reports.values()))
        rule = first.settings["rule"]
        scope = ("the quick subset (one drive per condition)" if self.quick else
                 "6 routes x 3 conditions x 3 runs")
        lines = [table5_markdown(self.tables()).rstrip(), "",
                 f"Driven on the simulated campus's test area, {scope}, routes of "
                 f"{first.settings['route_length_m']:.0f} m with a stopped truck, a parked car and a "
                 f"crossing pedestrian each; safety driver: clearance {rule['clearance']} m, lateral limit "
                 f"{rule['lateral_limit']} m, stall {rule['stall_time']} s, handback after at least "
                 f"{rule['handback_time']} s (`ipclab.online.safety`).", ""]
        for name, rep in self.reports.items():
            lines += [f"- {name}: {note}" for note in rep.notes]
            if rep.frames_per_second == rep.frames_per_second:
                lines.append(f"- {name}: {rep.frames_per_second:.1f} closed-loop frames per second")
        pictures = [p for rep in self.reports.values() for p in rep.files]
        if pictures:
            lines += ["", "### Drives", ""]
            lines += [f"![{p.stem}]({p.relative_to(self.out_dir.parent).as_posix()})" for p in pictures]
        return "\n".join(lines) + "\n"


def _row_name(name: str, mode: str) -> str:
    return name if mode == "blend" else f"{name} ({mode} only)"


def online_study(checkpoint: str | Path, name: str, out: str | Path, quick: bool = False, seed: int = 0,
                 baselines: tuple[str, ...] = BASELINES, route_length: float = ROUTE_LENGTH,
                 device: str = "cpu", progress: bool = True, modes: tuple[str, ...] = STUDY_MODES,
                 segmenter=ORACLE) -> OnlineStudy:
    """Run the online test of a checkpoint and of ``baselines`` into ``out/<driver>`` (module docstring).

    Parameters
    ----------
    checkpoint : str or Path
        The variant's ``best.pt``.
    name : str
        Its name in the table (the variant's).
    out : str or Path
        Folder of the drivers' online tests (``<report>/online``).
    quick : bool
        The quick subset (``ipclab.online.campaign.QUICK``), without figures.
    seed : int
    baselines : tuple of str
        Driver kinds added beside the checkpoint.
    route_length : float
        Route length [m] (the paper's by default; shorter for a demonstration).
    device : str
    progress : bool
    modes : tuple of str
        Controllers the checkpoint drives with, one row each (``ipclab.deepipcv2.blend.MODES``): by default
        Algorithm 1's blend, as the paper drives, and its MLP alone (named ``<name> (mlp only)``).
    segmenter : str, Path or Labels
        The checkpoint drivers' per-point classes: ``"oracle"`` or a PolarNet checkpoint file
        ([`DriverSpec`][ipclab.online.spec.DriverSpec]; recorded in each driver's ``online.yml``).

    Returns
    -------
    OnlineStudy
    """
    bad = [m for m in modes if m not in POLICY_MODES]
    if not modes or bad or len(set(modes)) != len(modes):
        raise ValueError(f"modes must be distinct names of {POLICY_MODES}, got {modes!r}")
    labels = resolve_labels(segmenter, device)
    if not labels.oracle and labels.checkpoint is None:
        raise ValueError("the online test names its segmenter by checkpoint file, got a network in memory")
    out = Path(out)
    specs = [DriverSpec("checkpoint", str(checkpoint), mode=m, name=_row_name(name, m),
                        segmenter=ORACLE if labels.oracle else str(labels.checkpoint)) for m in modes]
    specs += [DriverSpec(b) for b in baselines]
    reports = {}
    for spec in specs:
        reports[spec.label] = run_online(spec, out / spec.label, seed=seed, quick=quick, device=device,
                                         route_length=route_length, figures=not quick, animation=not quick,
                                         progress=progress)
    study = OnlineStudy(out, reports, quick)
    for suffix, content in (("md", table5_markdown(study.tables())), ("csv", table5_csv(study.tables()))):
        path = out / f"table5.{suffix}"
        with atomic_write(path, "w") as f:
            f.write(content)
        study.files.append(path)
    return study
