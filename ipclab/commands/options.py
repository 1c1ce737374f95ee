"""What every ``ipclab`` subcommand's options share: errors a user caused, reported in one line, and the
checks every subcommand applies with the same rules before any work starts.

[`check_seed`][ipclab.commands.options.check_seed], [`check_at_least`][ipclab.commands.options.check_at_least]
and [`check_gains_option`][ipclab.commands.options.check_gains_option] raise a
[`UserError`][ipclab.commands.options.UserError], which [ipclab.cli.main][] prints as one line with exit
code 2. ``HOME_VALUES`` holds the values the parsers show (choices, defaults) whose homes are heavy to import,
so that a parser is built without numpy, torch or the simulator.
"""

from __future__ import annotations

from ipclab._config import is_seed


class UserError(Exception):
    """An error caused by the user's input that the CLI reports in one line (exit code 2)."""


def check_seed(value: int, option: str = "--seed") -> int:
    """``value`` if it is a seed every ipclab stage accepts (0 .. 2**63 - 1), else a UserError."""
    if not is_seed(value):
        raise UserError(f"{option} must be from 0 to 2**63 - 1, got {value}")
    return value


def check_at_least(value: int | None, low: int, option: str) -> int | None:
    """``value`` (None passes: the default applies) if it is at least ``low``, else a UserError."""
    if value is not None and value < low:
        raise UserError(f"{option} must be >= {low}, got {value}")
    return value


def check_counts(args: object, rules: tuple[tuple[str, str, int], ...]) -> None:
    """A UserError for the first of ``rules`` (option, config field, least value) whose option was given with
    a value below its least, in the words of the config's own check: ``--batch-size: batch_size must be an
    integer >= 1, got 0``. For the numbers a config (``TrainConfig``) checks again, so that the command line
    refuses them before the config's module (and torch) loads."""
    for option, field, low in rules:
        value = getattr(args, option.lstrip("-").replace("-", "_"))
        if value is not None and value < low:
            raise UserError(f"{option}: {field} must be an integer >= {low}, got {value}")


def check_gains_option(value: str, option: str = "--gains") -> str:
    """``value`` if it names PID gains ([ipclab.control.gains.check_gains][]), else a UserError naming
    ``option``."""
    from ipclab.control.gains import check_gains as check

    try:
        return check(value, name=option)
    except ValueError as exc:
        raise UserError(str(exc)) from None


# What the parsers show before any work starts: copies of the values whose home module loads numpy, torch or
# the simulator, so that ``ipclab <command> --help`` and an argument error answer at once (issue 29). Each
# key names the home as ``"module:expression"``; tests/commands/test_cli_speed.py evaluates every expression
# in its module and checks that the copy is equal, so a home that changes without its copy fails the tests.
HOME_VALUES: dict[str, object] = {
    "ipclab.control.gains:gain_names()": (
        "paper", "reference", "paper_radians", "transfuser", "p", "pi", "pd", "classic_pid",
        "pessen_integral", "some_overshoot", "no_overshoot", "tuned"),
    "ipclab.deepipcv2.blend:BLEND_KINDS": ("literal", "hysteresis", "smooth"),
    "ipclab.deepipcv2.blend:MODES": ("blend", "mlp", "pid"),
    "ipclab.deepipcv2.network:PRECISIONS": ("fp32", "bf16"),
    "ipclab.deepipcv2.training:NETWORK_PRESETS": ("lite", "paper"),
    "ipclab.deepipcv2.training:PROJECTIONS": ("paper", "reference"),
    "ipclab.deepipcv2.training:tuple(PLATEAU_PATIENCE)": ("paper", "reference"),
    "ipclab.deepipcv2.training:TrainConfig().inputs": "seg",
    "ipclab.deepipcv2.training:TrainConfig().views": "both",
    "ipclab.deepipcv2.training:TrainConfig().preset": "lite",
    "ipclab.deepipcv2.training:TrainConfig().max_epochs": 300,
    "ipclab.deepipcv2.training:TrainConfig().early_stop_patience": 30,
    "ipclab.deepipcv2.training:TrainConfig().batch_size": 10,
    "ipclab.deepipcv2.training:TrainConfig().seed": 0,
    "ipclab.online.routes:tuple(ONLINE_AREAS)": ("test", "online_val"),
    "ipclab.online.routes:ONLINE_CONDITIONS": ("noon", "evening", "night"),
    "ipclab.online.routes:ROUTES": 6,
    "ipclab.online.routes:RUNS": 3,
    "ipclab.online.safety:RULE_VERSIONS": (1, 2),
    "ipclab.online.safety:SafetyRule().version": 2,
    "ipclab.online.safety:SafetyRule().clearance": 0.5,
    "ipclab.online.safety:SafetyRule.v1().lateral_limit": 2.0,
    "ipclab.online.spec:DRIVER_KINDS": ("checkpoint", "expert", "route-follower"),
    "ipclab.perception.projection:INPUT_SETS": ("seg", "dep", "segdep"),
    "ipclab.perception.projection:VIEWS": ("front", "bev", "both"),
    "ipclab.polarnet.presets:tuple(POLARNET_PRESETS)": ("paper", "lite"),
    "ipclab.runs:LAST": "last.pt",
    "ipclab.sim.presets:DEFAULT_PRESET": "campus",
    "ipclab.sim.presets:{name: preset.description for name, preset in SIM_PRESETS.items()}": {
        "tiny": "one train, one val and one test route, 16 frames each (4 with waypoint ground truth); for "
                "tests",
        "samples": "the bundled test split data_samples/campus_test: windows of the campus preset's test "
                   "recordings (turns, stops, straight runs)",
        "campus": "a laptop-sized data set: the paper's route lengths and splits, fewer routes, recovery and "
                  "staged situations on train/val (the default)",
        "campus-v1": "the campus preset before recovery and long routes (ipclab 0.1 as first released): the "
                     "data the bundled checkpoints were trained on",
        "campus-v2": "the campus preset with recovery, before staged situations: the data the recovery runs "
                     "and the bundled PolarNet were trained on",
        "paper": "route lengths giving the paper's 19,781 / 9,695 / 29,123 samples, recovery and staged "
                 "situations on train/val"},
    "ipclab.study.from_scratch:SCRATCH_PRESET": "campus",
    "ipclab.study.from_scratch:SCRATCH_EPOCHS": 10,
    "ipclab.study.from_scratch:SCRATCH_NETWORK": "lite",
    "ipclab.study.offline:str(REPRODUCE_OUT)": "reports/reproduce",
    "ipclab.study.offline:str(SCRATCH_DATA)": "data/campus",
    "ipclab.study.offline:str(SCRATCH_CHECKPOINTS)": "runs/reproduce",
    "ipclab.study.offline:str(SCRATCH_OUT)": "reports/reproduce_from_scratch",
    "ipclab.study.variants:tuple(VARIANTS)": ("seg_both", "segdep_both", "dep_both", "seg_front", "seg_bev"),
}
