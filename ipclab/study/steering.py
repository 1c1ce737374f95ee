"""Choosing Algorithm 1's tuning on the online-validation area, never on the test (paper Algorithm 1;
the loop's analysis is in [ipclab.control.steering_loop][] and notebook 12).

Three stages, each a set of closed-loop drives of the bundled network on the ``online_val`` area
([ipclab.online.routes][]: other streets, other seeds than the test's), one run of every route under every
condition (18 drives per candidate):

0. **Identify.** The network's MLP drives alone; from its logs, how its predicted waypoints follow the true
   deviation ([ipclab.online.steering.waypoint_response][]: gain and lag) and the vehicle's steering lag
   ([ipclab.online.steering.yaw_response][]). The identified plant is the one the PID branch drives.
1. **Gains.** The PID branch drives alone with the paper's gains and with PDs designed
   ([ipclab.control.steering_loop.design_steering_pd][]) on the nominal plant and on the identified one (two
   noise gains), each for the strictest margins of ``MARGIN_LADDER`` its plant allows (a loop that lags two
   frames cannot keep 50 deg). The candidate with the fewest interventions per km wins (then the smaller RMS
   offset).
2. **Blend.** Algorithm 1 drives with the winning gains under each blend rule
   ([ipclab.deepipcv2.blend.BlendRule][]); the same rule picks the winner. Algorithm 1 as printed (the paper's
   gains, ``literal``) drives beside it for reference.

[select_steering][ipclab.study.steering.select_steering] runs them (resumable: each candidate is an online
test folder, [ipclab.online.campaign.run_online][]) and returns what it chose;
``python -m ipclab.study.steering --out DIR`` writes ``selection.json`` there.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import yaml

from ipclab._atomic import atomic_write
from ipclab.control.gains import designed_steering
from ipclab.control.steering_loop import DESIGN_GAIN_MARGIN, DESIGN_PHASE_MARGIN, DesignChoice
from ipclab.control.vehicle import DT
from ipclab.online.campaign import DRIVES, ONLINE_MANIFEST, rounded_json, run_online
from ipclab.online.drive import DriveLog
from ipclab.online.routes import ONLINE_CONDITIONS, ROUTES, online_routes
from ipclab.online.spec import DriverSpec
from ipclab.online.steering import branch_statistics, waypoint_response, yaw_response

SELECTION_AREA = "online_val"
CHECKPOINT = "checkpoints/seg_both/best.pt"
NOISE_GAINS = (3.0, 5.0)  # [1/rad] the two noise gains tried on the identified plant (design_steering_pd)
GAIN_STEP = 0.05  # the identified waypoint gain is rounded to this before a design uses it [-]
SELECTION = "selection.json"
# (phase margin [deg], gain margin [-]) tried in turn, strictest first: the common rules of thumb (30-60 deg,
# 2 or more), then a little less for loops whose lag leaves no more to be had
MARGIN_LADDER = ((DESIGN_PHASE_MARGIN, DESIGN_GAIN_MARGIN), (45.0, 2.0), (40.0, 2.0), (35.0, 1.8),
                 (30.0, 1.5))


def achievable_design(delay_frames: int, waypoint_gain: float, noise_gain: float) -> DesignChoice:
    """The design choice for the strictest margins of ``MARGIN_LADDER`` that a PD can keep on this plant
    with this noise gain ([ipclab.control.gains.designed_steering][]).

    Raises
    ------
    ValueError
        Not even the last margins can be kept.
    """
    for phase_margin, gain_margin in MARGIN_LADDER:
        choice = DesignChoice(delay_frames, waypoint_gain, phase_margin, gain_margin, noise_gain)
        try:
            designed_steering(choice)
        except ValueError:
            continue
        return choice
    raise ValueError(f"no PD keeps even {MARGIN_LADDER[-1]} (deg, -) on a plant lagging {delay_frames} "
                     f"frames with waypoint gain {waypoint_gain} and noise gain {noise_gain}")


@dataclass(frozen=True)
class Candidate:
    """One way of driving, in words an online test's manifest holds.

    Attributes
    ----------
    name : str
        Folder name and label.
    mode : str
        ``"mlp"``, ``"pid"`` or ``"blend"``.
    gains : str
        A gains option ([ipclab.control.gains.controllers][]): ``"paper"`` or a design's name.
    blend : str
        A blend rule kind ([ipclab.deepipcv2.blend.BlendRule][]).
    """

    name: str
    mode: str
    gains: str = "paper"
    blend: str = "literal"

    def spec(self, checkpoint: str) -> DriverSpec:
        return DriverSpec("checkpoint", checkpoint, mode=self.mode, gains=self.gains, name=self.name,
                          blend=self.blend)


@dataclass(frozen=True)
class CandidateScore:
    """A candidate's drives summed up.

    Attributes
    ----------
    name, mode, gains, blend : str
        As in [Candidate][ipclab.study.steering.Candidate].
    drives, completed, interventions, collisions : int
    per_route : float
        Interventions per drive [-].
    per_km : float
        Interventions per km covered (driven and credited) [1/km].
    rms_lateral : float
        RMS offset from the lane centre over every frame of every drive [m].
    steering_rate : float
        RMS change of the applied steering from frame to frame, per second, where the driver drove [1/s]:
        how smooth the commands are.
    switches_per_minute : float
        Algorithm 1's case changes on straights per minute (NaN for one half alone).
    jerk : float
        RMS lateral jerk where the driver drove [m/s^3]: the change per second of the lateral acceleration
        v times the yaw rate, what a rider feels of a weave.
    """

    name: str
    mode: str
    gains: str
    blend: str
    drives: int
    completed: int
    interventions: int
    collisions: int
    per_route: float
    per_km: float
    rms_lateral: float
    steering_rate: float
    switches_per_minute: float
    jerk: float = math.nan


def _rms(parts: list[np.ndarray]) -> float:
    values = np.concatenate(parts) if parts else np.zeros(0)
    return float(np.sqrt(np.mean(values**2))) if len(values) else math.nan


def score(candidate: Candidate, folder: Path) -> CandidateScore:
    """The [CandidateScore][ipclab.study.steering.CandidateScore] of a finished candidate folder."""
    results = [json.loads(p.read_text()) for p in sorted((folder / DRIVES).glob("*.json"))]
    logs = [DriveLog.load(p) for p in sorted((folder / DRIVES).glob("*.npz"))]
    if not results or len(results) != len(logs):
        raise ValueError(f"{folder} holds no finished drives (or a drive without its log)")
    km = sum(r["distance"] + r["credited_distance"] for r in results) / 1000.0
    interventions = sum(r["interventions"] for r in results)
    lateral = np.concatenate([log.lateral for log in logs])
    rates, jerks = [], []
    for log in logs:
        driven = ~log.expert_drives[:-1]  # the driver's command held from frame k to k + 1
        both = driven[1:] & driven[:-1]
        rates.append((np.diff(log.steering[:-1]) / DT)[both])
        yaw_rate = np.angle(np.exp(1j * np.diff(log.heading))) / DT  # frame k to k + 1 [rad/s]
        accel = log.speed[:-1] * yaw_rate  # lateral acceleration over each frame [m/s^2]
        jerks.append((np.diff(accel) / DT)[both])
    reported = any((log.branch != "").any() for log in logs)  # logs older than ipclab 0.2 hold no case
    switches = (branch_statistics(logs).switches_per_minute if candidate.mode == "blend" and reported
                else math.nan)
    return CandidateScore(candidate.name, candidate.mode, candidate.gains, candidate.blend, len(results),
                          sum(bool(r["completed"]) for r in results), interventions,
                          sum(r["collisions"] for r in results), interventions / len(results),
                          interventions / km if km > 0 else math.nan, float(np.sqrt(np.mean(lateral**2))),
                          _rms(rates), switches, _rms(jerks))


def score_record(score: CandidateScore) -> dict:
    """``score`` as a JSON-ready dict (NaN, which JSON lacks, as None)."""
    return {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in asdict(score).items()}


def score_folder(folder: str | Path) -> CandidateScore:
    """[score][ipclab.study.steering.score] of any finished online-test folder of a DeepIPCv2 checkpoint,
    its candidate read from the folder's manifest (named after the folder)."""
    folder = Path(folder)
    path = folder / ONLINE_MANIFEST
    if not path.is_file():
        raise FileNotFoundError(f"{folder} is not an online-test folder (no {ONLINE_MANIFEST})")
    driver = yaml.safe_load(path.read_text())["driver"]
    if driver.get("kind") != "checkpoint":
        raise ValueError(f"{folder} was driven by {driver.get('kind')!r}; scores are for DeepIPCv2 "
                         "checkpoints")
    candidate = Candidate(folder.name, driver.get("mode", "blend"), driver.get("gains", "paper"),
                          driver.get("blend", "literal"))
    return score(candidate, folder)


def best(scores: list[CandidateScore]) -> CandidateScore:
    """The selection rule: fewest interventions per km, then the smaller RMS offset."""
    return min(scores, key=lambda s: (round(s.per_km, 9), s.rms_lateral))


def _drive(candidate: Candidate, out: Path, checkpoint: str, seed: int, progress: bool) -> CandidateScore:
    run_online(candidate.spec(checkpoint), out / candidate.name, seed=seed, runs=1, progress=progress,
               figures=False, animation=False, area=SELECTION_AREA)
    return score(candidate, out / candidate.name)


def select_steering(out: str | Path, checkpoint: str = CHECKPOINT, seed: int = 0,
                    progress: bool = True) -> dict:
    """Run the three stages of the module docstring and return what they found and chose.

    Parameters
    ----------
    out : str or Path
        Folder for the candidates' online tests (resumed if there) and ``selection.json``.
    checkpoint : str
        The DeepIPCv2 checkpoint (the bundled ``seg_both`` by default).
    seed : int
        Routes, situations and traffic of the online-validation drives.
    progress : bool

    Returns
    -------
    dict
        ``identification`` (waypoint response, yaw response, the identified design plant), ``gains`` and
        ``blend`` (every candidate's score, the winner) and ``references``; also written to
        ``out/selection.json``.
    """
    out = Path(out)
    routes = {r.name: r.route.xy for r in online_routes(seed, area=SELECTION_AREA)}
    mlp = Candidate("mlp", "mlp")
    mlp_score = _drive(mlp, out, checkpoint, seed, progress)
    paths = sorted((out / mlp.name / DRIVES).glob("*.npz"))
    logs = [DriveLog.load(p) for p in paths]
    response = waypoint_response([(log, routes[p.name[:7]]) for log, p in zip(logs, paths)])
    yaw = yaw_response(logs)
    gain = max(GAIN_STEP, round(response.gain / GAIN_STEP) * GAIN_STEP)
    nominal = achievable_design(0, 1.0, NOISE_GAINS[0])
    identified = [achievable_design(response.lag, round(gain, 2), n) for n in NOISE_GAINS]
    gain_candidates = [Candidate("pid-paper", "pid", "paper"), Candidate("pid-nominal", "pid", nominal.name)]
    gain_candidates += [Candidate(f"pid-identified-noise{n:g}", "pid", c.name)
                        for n, c in zip(NOISE_GAINS, identified)]
    gain_scores = [_drive(c, out, checkpoint, seed, progress) for c in gain_candidates]
    gains = best(gain_scores)
    blend_candidates = [Candidate(f"blend-{kind}", "blend", gains.gains, kind)
                        for kind in ("literal", "hysteresis", "smooth")]
    blend_scores = [_drive(c, out, checkpoint, seed, progress) for c in blend_candidates]
    reference = _drive(Candidate("blend-paper-literal", "blend", "paper", "literal"), out, checkpoint, seed,
                       progress)
    selection = {
        "area": SELECTION_AREA, "seed": int(seed), "checkpoint": checkpoint,
        "drives_per_candidate": ROUTES * len(ONLINE_CONDITIONS),
        "identification": {"waypoints": asdict(response), "yaw": {
            "yaw_gain": yaw.plant.yaw_gain, "time_constant": yaw.plant.time_constant,
            "delay_frames": yaw.plant.delay_frames, "samples": yaw.samples},
            "design_plant": {"delay_frames": response.lag, "waypoint_gain": round(gain, 2)}},
        "gains": {"candidates": [score_record(s) for s in gain_scores], "chosen": gains.gains},
        "blend": {"candidates": [score_record(s) for s in blend_scores], "chosen": best(blend_scores).blend},
        "references": [score_record(mlp_score), score_record(reference)],
        "rule": "fewest interventions per km, then the smaller RMS offset from the lane centre",
    }
    with atomic_write(out / SELECTION, "w") as f:
        json.dump(rounded_json(selection), f, indent=1)
    return selection


def main(argv: list[str] | None = None) -> int:
    """``python -m ipclab.study.steering --out DIR``: run the selection, print what it chose;
    ``--score FOLDER ... --out FILE``: the scores of finished online tests, written to a JSON file."""
    parser = argparse.ArgumentParser(prog="python -m ipclab.study.steering",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, required=True,
                        help="folder for the candidates and selection.json (with --score: the JSON file)")
    parser.add_argument("--checkpoint", default=CHECKPOINT, help=f"default {CHECKPOINT}")
    parser.add_argument("--score", type=Path, nargs="+", metavar="FOLDER",
                        help="score these finished online-test folders instead of selecting")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    if args.score:
        try:
            scores = [score_record(score_folder(f)) for f in args.score]
        except (OSError, ValueError, KeyError) as exc:  # not a finished online test: one line, no traceback
            print(f"python -m ipclab.study.steering: {exc}", file=sys.stderr)
            return 2
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with atomic_write(args.out, "w") as f:
            json.dump(rounded_json({"folders": [str(p) for p in args.score], "scores": scores}), f, indent=1)
        for s in scores:
            print(f"{s['name']}: {s['per_route']:.3f}/route {s['per_km']:.2f}/km "
                  f"RMS {s['rms_lateral']:.3f} m jerk {s['jerk']:.3f} m/s^3")
        return 0
    import torch

    torch.set_num_threads(1)
    selection = select_steering(args.out, args.checkpoint, progress=not args.quiet)
    print(json.dumps({k: selection[k]["chosen"] for k in ("gains", "blend")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
