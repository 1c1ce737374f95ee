"""How much of a deviation the waypoint labels show: recorded against intended, on recovery frames and clean
ones (paper Sec. III-B's waypoint ground truth; notebook 12, section 2).

The PID branch of Algorithm 1 drives a plant whose measurement is the network's waypoints, and those show
only part of the vehicle's true deviation from the lane centre ([ipclab.online.steering.waypoint_response][]).
Two causes are possible, and the labels separate them:

- **what waypoints are**: the expert's future positions. An expert off the centre comes back gently, so even
  its unperturbed continuation 1-2 s ahead is partly off the centre: the *intended* waypoints
  ([ipclab.sim.intended.intended_waypoints][]) already show less than the whole deviation;
- **what a recovery recording labels**: the odometry of the path actually driven, perturbation included
  ([ipclab.sim.recovery][]). Where a perturbation acts within the labels' 3 s, the *recorded* waypoints show
  less of the correction than the expert meant.

For each recording of a preset with recovery, [label_response][ipclab.study.labels.label_response] fits the
aim-point angle of both label sets to the one of perfect waypoints, as the network's is fitted
([ipclab.control.steering_loop.identify_waypoint_response][], lag 0), on perturbed and on clean frames.
``python -m ipclab.study.labels --out FILE`` writes the fits.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from ipclab._atomic import atomic_write
from ipclab.control.steering_loop import identify_waypoint_response
from ipclab.online.campaign import rounded_json
from ipclab.sim.intended import LabelGap, label_gap
from ipclab.sim.presets import get_preset
from ipclab.sim.record import plan_recordings

PRESET = "campus"  # the preset the bundled networks were trained on
RECORDINGS = 6  # recovery recordings measured by default (the first training routes, every condition)


def label_response(gaps: list[LabelGap]) -> dict:
    """Fit recorded and intended aim-point angles to the ideal one on perturbed, clean and all frames.

    Parameters
    ----------
    gaps : list of LabelGap
        One per rollout ([label_gap][ipclab.sim.intended.label_gap]).

    Returns
    -------
    dict
        ``{frames: {"perturbed", "clean", "all"} -> {labels: {"recorded", "intended"} -> WaypointResponse
        as a dict}}`` (gain, lag 0, bias [rad], residual [rad], correlation, samples), plus
        ``perturbed_share`` (of all frames) and ``lateral_gap_m`` (mean |recorded - intended| across the lane
        at 1, 2, 3 s on perturbed frames [m]).
    """
    if not gaps:
        raise ValueError("label_response needs at least one rollout")
    angles = [g.aim_angles() for g in gaps]
    joined = {k: np.concatenate([a[k] for a in angles]) for k in ("recorded", "intended", "ideal")}
    perturbed = np.concatenate([g.perturbed for g in gaps])
    out: dict = {}
    for name, mask in (("perturbed", perturbed), ("clean", ~perturbed), ("all", np.ones_like(perturbed))):
        out[name] = {k: asdict(identify_waypoint_response(joined[k], joined["ideal"], max_lag=0, mask=mask))
                     for k in ("recorded", "intended")}
    out["perturbed_share"] = float(perturbed.mean())
    gap = np.concatenate([np.abs(g.lateral_gap()[g.perturbed]) for g in gaps])
    out["lateral_gap_m"] = gap.mean(axis=0).tolist() if len(gap) else [0.0, 0.0, 0.0]
    return out


def label_study(preset: str = PRESET, recordings: int = RECORDINGS, seed: int = 0,
                max_frames: int | None = None, progress: bool = True) -> dict:
    """[label_response][ipclab.study.labels.label_response] over the first ``recordings`` recovery
    recordings of ``preset`` (in [plan_recordings][ipclab.sim.record.plan_recordings]' order).

    Returns
    -------
    dict
        The fits and which recordings (split, route, condition, frames) they came from.
    """
    plans = [p for p in plan_recordings(get_preset(preset), seed) if p.recovery is not None]
    if not plans:
        raise ValueError(f"preset {preset!r} records no recovery")
    if not 1 <= recordings <= len(plans):
        raise ValueError(f"recordings must be 1..{len(plans)} for preset {preset!r}, got {recordings}")
    gaps, used = [], []
    for plan in tqdm(plans[:recordings], desc="recordings", disable=not progress):
        gap = label_gap(plan, max_frames)
        gaps.append(gap)
        used.append({"split": plan.split, "route": plan.route_index, "condition": plan.condition,
                     "frames": len(gap.perturbed)})
    return {"preset": preset, "seed": int(seed), "recordings": used, **label_response(gaps)}


def main(argv: list[str] | None = None) -> int:
    """``python -m ipclab.study.labels --out FILE``: measure, write the fits, print the gains."""
    parser = argparse.ArgumentParser(prog="python -m ipclab.study.labels", description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, required=True, help="the JSON file to write")
    parser.add_argument("--recordings", type=int, default=RECORDINGS, help=f"default {RECORDINGS}")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    study = label_study(recordings=args.recordings, progress=not args.quiet)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(args.out, "w") as f:
        json.dump(rounded_json(study), f, indent=1)
    print(json.dumps({k: {s: round(v["gain"], 3) for s, v in study[k].items()}
                      for k in ("perturbed", "clean", "all")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
