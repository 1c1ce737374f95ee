"""Recording presets of ``ipclab simulate``: how many routes, how long, which LiDAR, how much recovery.

Every preset keeps the paper's split structure (Section III-B, Table 2): a train-val area whose routes are
recorded once per condition (noon, evening, night) and split into ``train_routes`` and ``val_routes``, and a
separate test area whose routes are recorded three times per condition (``noon0..2``, ``evening0..2``,
``night0..2``) with different traffic. They differ in size:

======= =========== =========== ======== ======= ======== ==============================================
preset  train / val test routes frames   LiDAR   recovery use
======= =========== =========== ======== ======= ======== ==============================================
tiny    1 / 1       1 (x1)      144      2.0 deg off      tests: a few seconds
samples 0 / 0       2 (x3)      582      1.0 deg (on)     ``data_samples/campus_test``: windows of campus
campus  6 / 2       2 (x3)      ~30,200  1.0 deg on       the default: a laptop-sized set, about 5.0 GB
c.-v1   8 / 4       6 (x3)      ~14,700  1.0 deg off      ``campus-v1``: the bundled checkpoints' data
c.-v2   6 / 2       2 (x3)      ~29,700  1.0 deg on       ``campus-v2``: campus without staged situations
paper   8 / 4       6 (x3)      ~58,900  0.4 deg on       the paper's 19,781 / 9,695 / 29,123 samples, 23 GB
======= =========== =========== ======== ======= ======== ==============================================

Routes: ``campus`` and ``paper`` drive routes as long as the paper's (about 250 m train-val, 163 m test, from
``_paper_length``) chosen for a balanced mix of left and right turns
([make_balanced_routes][ipclab.sim.world.World.make_balanced_routes]); ``campus`` has fewer of them than
``paper`` so that it stays about twice the size of its earlier 60 m / 40 m version (12 / 6 routes, 14,721
frames) and simulates in about 10 minutes. That earlier ``campus``, on which the bundled checkpoints were
trained, is the preset ``campus-v1`` (the same routes and seeds; the expert's later fix for a mutual wait with
a stopped car can change a recording where that wait happened).

Windows: ``samples`` (``Preset.windows``, a [WindowConfig][ipclab.sim.windows.WindowConfig]) records
exactly the ``campus`` preset's test recordings (the same routes, seeds and sensor settings: every file it
writes is byte for byte a file of ``ipclab simulate --preset campus``'s test split, renamed) and keeps only
windows of them ([ipclab.sim.windows][]): per condition a left and a right turn, an obstacle stop, an
obstacle passed, and one straight run a recording, 74 scored frames, chosen so that the scored frames mix
situations roughly as the whole split does. The 12 frames after a window that only supply its waypoint
ground truth are written without a scan. That is 222 scored frames (582 in all) and 36.7 MB: small enough
for git, and close enough to the full split that ``ipclab reproduce`` can say how far its numbers lie from
the full split's ([ipclab.study.agreement][]). It has no train or val routes, so its recovery setting
(campus's) only decides which meta keys are written.

Recovery (``Preset.recovery``, a [RecoveryConfig][ipclab.sim.recovery.RecoveryConfig] or None): while the
train and val routes are recorded the vehicle executes a perturbed command and the data set records the
expert's correction ([ipclab.sim.recovery][]), so a cloned driver sees how to come back to its lane. The
test routes are always driven clean: the offline test scores the model against the expert's own driving.
``tiny`` has none, and records exactly what it recorded before recovery existed.

Staged situations (``Preset.situations``): ``campus`` and ``paper`` also place the online test's encounters
([ipclab.sim.situations][]) on every train and val recording, at places drawn from the recording's own seed:
two pedestrians stepping out from the far sidewalk, a truck stopped half on the left sidewalk and a car parked
at the kerb (``TRAIN_SITUATIONS``). The background traffic only has pedestrians at zebra crossings, so without
them a cloned driver has never seen a person step out in front of it, nor passed a truck narrowing its lane.
The test routes get none: the offline test's split is the same with or without them, byte for byte.

Sizes: a binary_compressed PCD barely compresses (LZF finds little to repeat in float coordinates), so a
frame costs about 16 bytes a point plus 1 byte of lidseg: 160 kB at 1.0 deg (9,000 points), 390 kB at 0.4 deg
(22,700 points). Time: about 20-27 ms of one core a frame at 1.0 deg, 35 ms at 0.4 deg (scan, traffic,
expert, writing), so ``campus`` takes about 10-13 minutes of CPU and ``paper`` about 35.

Route lengths of ``paper`` follow from the sample counts: a train-val recording holds 19,781 / 24 = 824 and
9,695 / 12 = 808 frames, a test recording 29,123 / 54 = 539; at 4 Hz and 1.25 m/s that is about 258 m and
168 m of route, less what the expert's start and stop, turns and waits add (``START_FRAMES``,
``SLOWDOWN``, measured over the ``campus`` and ``paper`` routes).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

from ipclab.control.vehicle import CRUISE_SPEED, DT
from ipclab.sim.recovery import RecoveryConfig
from ipclab.sim.situations import SITUATION_KINDS as SITUATION_KINDS
from ipclab.sim.windows import WAYPOINT_HORIZON, WINDOW_KINDS, WindowConfig

FRAMES_PER_METRE = 1.0 / (CRUISE_SPEED * DT)  # [1/m] frames recorded per metre at cruise speed (3.2)
SLOWDOWN = 1.02  # [-] measured frames per metre over FRAMES_PER_METRE on long routes (turns, stops)
START_FRAMES = 9  # [frames] measured extra frames of each recording: starting from and ending at a standstill
POINTS_PER_DEGREE = 9_070  # [points x deg] measured: a campus scan holds about this / azimuth step points
BYTES_PER_POINT = 17  # [B] 16 in the PCD (4 float32, LZF finds little to compress) + 1 of lidseg (uint8)
LABEL_BYTES_PER_POINT = 4  # [B] of a SemanticKITTI .label (uint32)
META_BYTES = 1_200  # [B] one meta YAML
IMAGE_BYTES = 70_400  # [B] a 256 x 128 camera PNG, the campus preset's mean (noise compresses badly)
PAPER_SAMPLES = {"train_routes": 19_781, "val_routes": 9_695, "test_routes": 29_123}  # Table 2


@dataclass(frozen=True)
class Preset:
    """One recording plan.

    Attributes
    ----------
    name : str
    description : str
    train_routes, val_routes : int
        Routes of the train-val area assigned to each split (recorded once per condition).
    test_routes : int
        Routes of the test area (recorded ``test_repeats`` times per condition).
    route_length : float
        Length of each train-val route [m].
    test_route_length : float
        Length of each test route [m].
    test_repeats : int
        Recordings of each test route per condition, with different traffic seeds (3 in the paper).
    max_frames : int or None
        Stop a recording after this many frames even if the route goes on (None = drive to the end).
    azimuth_step_deg : float
        LiDAR azimuth step [deg] (the HDL-32E's own is 0.166 deg; coarser is faster and smaller).
    labels : bool
        Also write SemanticKITTI ``.label`` files.
    first_turn_within : float or None
        Only use routes whose first turn at an intersection lies within this arc length of the start [m]
        (so that short recordings include a turn); None = any route.
    balance_turns : bool
        Choose the routes of each area for a balanced mix of left and right turns
        ([make_balanced_routes][ipclab.sim.world.World.make_balanced_routes]); False = the first drawn.
    recovery : RecoveryConfig or None
        Perturb the executed command while the train and val routes are recorded, recording the expert's
        correction ([ipclab.sim.recovery][]); None = clean driving. Test routes are always clean.
    windows : WindowConfig or None
        Keep only windows of each test recording ([ipclab.sim.windows][]), each written as its own
        recording folder; None = every frame.
    situations : tuple of str
        Staged encounters ([ipclab.sim.situations][], kinds of ``ipclab.sim.situations.SITUATION_KINDS``, one
        per entry) placed on every train and val recording, at places drawn from the recording's own seed
        ([draw_situations][ipclab.sim.situations.draw_situations]; one that finds no room is left out);
        () = background traffic only. Test routes never get any.
    camera : bool
        Also record the front camera ([ipclab.sim.camera][]) as ``stereolabs/rgb/<frame>.png``, for the
        camera baselines; off by default, and no other file changes with it. Not with ``windows``.
    """

    name: str
    description: str
    train_routes: int
    val_routes: int
    test_routes: int
    route_length: float
    test_route_length: float
    test_repeats: int = 3
    max_frames: int | None = None
    azimuth_step_deg: float = 0.4
    labels: bool = False
    first_turn_within: float | None = None
    balance_turns: bool = False
    recovery: RecoveryConfig | None = None
    windows: WindowConfig | None = None
    situations: tuple[str, ...] = ()
    camera: bool = False

    def __post_init__(self) -> None:
        for name in ("train_routes", "val_routes", "test_routes", "test_repeats"):
            if getattr(self, name) < 0:
                raise ValueError(f"Preset.{name} must be >= 0, got {getattr(self, name)}")
        if self.train_routes + self.val_routes + self.test_routes == 0:
            raise ValueError("a preset needs at least one route")
        for name in ("route_length", "test_route_length", "azimuth_step_deg"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"Preset.{name} must be a finite number > 0, got {value}")
        if self.first_turn_within is not None and not self.first_turn_within > 0:
            raise ValueError(f"Preset.first_turn_within must be > 0 or None, got {self.first_turn_within}")
        if self.max_frames is not None and self.max_frames < 1:
            raise ValueError(f"Preset.max_frames must be >= 1 or None, got {self.max_frames}")
        if self.recovery is not None and not isinstance(self.recovery, RecoveryConfig):
            raise ValueError(f"Preset.recovery must be a RecoveryConfig or None, "
                             f"got {type(self.recovery).__name__}")
        if self.balance_turns and self.first_turn_within is not None:
            raise ValueError("Preset.balance_turns and Preset.first_turn_within cannot be combined")
        if self.windows is not None and not isinstance(self.windows, WindowConfig):
            raise ValueError(f"Preset.windows must be a WindowConfig or None, "
                             f"got {type(self.windows).__name__}")
        bad = [k for k in self.situations if k not in SITUATION_KINDS]
        if not isinstance(self.situations, tuple) or bad:
            raise ValueError(f"Preset.situations must be a tuple of {SITUATION_KINDS}, "
                             f"got {self.situations!r}")
        if self.windows is not None and (self.train_routes or self.val_routes or self.max_frames is not None):
            raise ValueError("Preset.windows cuts test recordings only: train_routes and val_routes must be "
                             "0 and max_frames None")
        if self.camera and self.windows is not None:
            raise ValueError("Preset.camera is not available with Preset.windows (a windowed preset records "
                             "no camera); record the full preset with the camera instead")

    @property
    def train_val_routes(self) -> int:
        """Routes in the train-val area."""
        return self.train_routes + self.val_routes

    def recordings(self) -> dict[str, int]:
        """Recordings per split: 3 per train-val route, 3 x ``test_repeats`` per test route."""
        return {"train_routes": 3 * self.train_routes, "val_routes": 3 * self.val_routes,
                "test_routes": 3 * self.test_repeats * self.test_routes}

    def window_frames(self) -> tuple[int, int]:
        """Scored frames and future-pose frames of the windows of a windowed preset (0, 0 without windows).

        Per condition: one window of each kind but ``straight`` (left, right, stop, obstacle) and one
        straight window per recording; a condition may lack a kind its recordings do not hold.
        """
        w = self.windows
        if w is None:
            return 0, 0
        per_recording = self.test_routes * self.test_repeats
        kinds = {"left": w.turn_frames, "right": w.turn_frames, "stop": w.stop_frames,
                 "obstacle": w.obstacle_frames}
        scored = 3 * (sum(kinds[k] for k in WINDOW_KINDS if k != "straight")
                      + per_recording * w.straight_frames)
        windows = 3 * (len(WINDOW_KINDS) - 1 + per_recording)
        return scored, windows * WAYPOINT_HORIZON

    def estimated_frames(self) -> dict[str, int]:
        """Expected frames per split (route length, cruise speed, ``SLOWDOWN``, ``START_FRAMES``; windows)."""
        if self.windows is not None:
            return {"train_routes": 0, "val_routes": 0, "test_routes": sum(self.window_frames())}
        out = {}
        for split, n in self.recordings().items():
            length = self.test_route_length if split == "test_routes" else self.route_length
            frames = math.ceil(length * FRAMES_PER_METRE * SLOWDOWN) + START_FRAMES
            if self.max_frames is not None:
                frames = min(frames, self.max_frames)
            out[split] = n * frames
        return out

    def estimated_bytes(self) -> int:
        """Expected size [bytes] from [estimated_frames][ipclab.sim.presets.Preset.estimated_frames] and the
        measured sizes above (a windowed preset's future-pose frames: meta only)."""
        per_point = BYTES_PER_POINT + (LABEL_BYTES_PER_POINT if self.labels else 0)
        per_frame = per_point * POINTS_PER_DEGREE / self.azimuth_step_deg + META_BYTES
        per_frame += IMAGE_BYTES if self.camera else 0
        if self.windows is not None:
            scored, future = self.window_frames()
            return int(scored * per_frame + future * (per_frame if self.windows.future_scans else META_BYTES))
        return int(sum(self.estimated_frames().values()) * per_frame)

    def to_dict(self) -> dict:
        """Plain mapping of every field, tuples as lists (written to the data set's manifest).

        ``balance_turns``, ``recovery``, ``windows``, ``situations`` and ``camera`` are left out while they
        are off, so the manifest of a preset without them reads as it did before they existed.
        """
        out = asdict(self)
        offs = (("balance_turns", False), ("recovery", None), ("windows", None), ("situations", ()),
                ("camera", False))
        for name, off in offs:
            if out[name] == off:
                del out[name]
        if "situations" in out:
            out["situations"] = list(out["situations"])
        if out.get("recovery") is not None:
            out["recovery"] = {k: list(v) if isinstance(v, tuple) else v for k, v in out["recovery"].items()}
        return out


def _paper_length(samples: int, recordings: int) -> float:
    """Route length [m] that gives ``samples`` frames over ``recordings`` recordings."""
    return round((samples / recordings - START_FRAMES) / (FRAMES_PER_METRE * SLOWDOWN), 1)


# staged on every train/val recording: the online test's situations (a route there meets one of each), the
# crossing twice, since a pedestrian stepping out is the encounter a clone must learn to stop for
TRAIN_SITUATIONS = ("crossing", "crossing", "stopped-truck", "parked-car")
CAMPUS = Preset("campus", "a laptop-sized data set: the paper's route lengths and splits, fewer routes, "
                "recovery and staged situations on train/val (the default)", 6, 2, 2,
                route_length=_paper_length(PAPER_SAMPLES["train_routes"], 24),
                test_route_length=_paper_length(PAPER_SAMPLES["test_routes"], 54), azimuth_step_deg=1.0,
                balance_turns=True, recovery=RecoveryConfig(), situations=TRAIN_SITUATIONS)
SIM_PRESETS: dict[str, Preset] = {
    "tiny": Preset("tiny", "one train, one val and one test route, 16 frames each (4 with waypoint ground "
                   "truth); for tests", 1, 1, 1,
                   route_length=40.0, test_route_length=40.0, test_repeats=1, max_frames=16,
                   azimuth_step_deg=2.0),
    # the bundled test split: exactly campus's test recordings, windows only (see the module docstring)
    "samples": replace(CAMPUS, name="samples", train_routes=0, val_routes=0,
                       description="the bundled test split data_samples/campus_test: windows of the campus "
                       "preset's test recordings (turns, stops, straight runs)",
                       windows=WindowConfig(source="campus"), situations=()),
    "campus": CAMPUS,
    "campus-v1": Preset("campus-v1", "the campus preset before recovery and long routes (ipclab 0.1 as "
                        "first released): the data the bundled checkpoints were trained on", 8, 4, 6,
                        route_length=60.0, test_route_length=40.0, azimuth_step_deg=1.0),
    # campus as it was between recovery and staged situations: the data of the runs in checkpoints/training
    # and of checkpoints/polarnet_lite.pt (byte for byte; only the manifest's preset name differs)
    "campus-v2": replace(CAMPUS, name="campus-v2", situations=(),
                         description="the campus preset with recovery, before staged situations: the data "
                         "the recovery runs and the bundled PolarNet were trained on"),
    "paper": Preset("paper", "route lengths giving the paper's 19,781 / 9,695 / 29,123 samples, recovery and "
                    "staged situations on train/val", 8, 4, 6,
                    route_length=_paper_length(PAPER_SAMPLES["train_routes"], 24),
                    test_route_length=_paper_length(PAPER_SAMPLES["test_routes"], 54), azimuth_step_deg=0.4,
                    balance_turns=True, recovery=RecoveryConfig(), situations=TRAIN_SITUATIONS),
}
DEFAULT_PRESET = "campus"


def get_preset(name: str) -> Preset:
    """The preset called ``name``; raises ValueError naming the known ones otherwise."""
    try:
        return SIM_PRESETS[name]
    except KeyError:
        raise ValueError(f"unknown preset {name!r}; expected one of {', '.join(SIM_PRESETS)}") from None
