"""``ipclab reproduce``: the paper's offline study (Tables 1, 3, 4) from bundled checkpoints, or from nothing.

::

    ipclab reproduce                                  # bundled checkpoints/ on data_samples/campus_test
    ipclab reproduce --checkpoints runs/mine --data data/campus --out reports/mine
    ipclab reproduce --from-scratch                   # simulate campus, train five variants, evaluate
    ipclab reproduce --from-scratch --data /data/deepipcv2 --epochs 30 --device cuda   # the paper's data
    ipclab reproduce --data data/campus --write-reference   # full split: the bundled split's reference

Prints per condition the Table 3 and Table 4 analogues beside the paper's numbers, the orderings of the
variants (here and in the paper), and the Table 1 parameter counts, with a caveat line under results that
differ from the paper's; on the bundled split also how its numbers compare with the full simulated test
split's (``checkpoints/full_test_reference.json``, [ipclab.study.agreement][]). Writes the report folder
(tables as markdown and CSV, figures, ``versions.json``, ``README.md``). ``--from-scratch`` resumes where it
stopped. Run without ``--checkpoints`` and ``--data`` outside the repository root, it says in one line
which options point it at the bundled folders (exit code 2).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import shlex
import sys
from pathlib import Path

from ipclab._lock import hold_output
from ipclab.commands.options import HOME_VALUES

EVAL_THREADS = 1  # torch CPU threads of an evaluation without --threads (timings: data_samples/README.md)
EVAL_JOBS = min(2, os.cpu_count() or 1)  # processes evaluating variants side by side without --jobs


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``reproduce`` subcommand to the ``ipclab`` parser."""
    # the defaults and choices, copied from ipclab.study, ipclab.sim.presets and ipclab.deepipcv2.blend
    # (ipclab.commands.options.HOME_VALUES: the parser is built without loading torch or the simulator)
    offline = {name: HOME_VALUES[f"ipclab.study.offline:str({name})"]
               for name in ("REPRODUCE_OUT", "SCRATCH_DATA", "SCRATCH_CHECKPOINTS", "SCRATCH_OUT")}
    scratch = {name: HOME_VALUES[f"ipclab.study.from_scratch:{name}"]
               for name in ("SCRATCH_PRESET", "SCRATCH_EPOCHS", "SCRATCH_NETWORK")}
    presets = tuple(HOME_VALUES["ipclab.sim.presets:{name: preset.description for name, preset in "
                                "SIM_PRESETS.items()}"])
    p = subparsers.add_parser(
        "reproduce",
        help="re-run the paper's offline study (Tables 1, 3, 4) and write a report",
        description="Re-run " + __doc__.splitlines()[0].split(": ", 1)[1],
        epilog="Defaults without --from-scratch: --checkpoints checkpoints --data data_samples/campus_test "
        f"--out {offline['REPRODUCE_OUT']}; with it: --data {offline['SCRATCH_DATA']} --checkpoints "
        f"{offline['SCRATCH_CHECKPOINTS']} --out {offline['SCRATCH_OUT']}.",
    )
    p.add_argument("--checkpoints", type=Path, help="folder with one subfolder per variant holding best.pt")
    p.add_argument("--data", type=Path, help="data set root in the published layout")
    p.add_argument("--out", type=Path, help="report folder")
    p.add_argument("--variants", nargs="+", metavar="NAME",
                   help="variant folders to evaluate (default: "
                   f"{' '.join(HOME_VALUES['ipclab.study.variants:tuple(VARIANTS)'])})")
    p.add_argument("--split", default="test", choices=("train", "val", "test"), help="default test")
    p.add_argument("--device", default="cpu", help="cpu, cuda, cuda:N or mps (default cpu)")
    p.add_argument("--batch-size", type=int, default=1,
                   help="frames per network call (default 1, the paper's; the PID always steps in order)")
    p.add_argument("--gains", default="paper", help="PID gain preset of the policy (default paper)")
    p.add_argument("--frames", type=int, default=3, metavar="N",
                   help="frames per condition drawn over the BEV (default 3)")
    p.add_argument("--cache-dir", type=Path, help="projection cache folder (default <DATA>/.ipclab_cache)")
    p.add_argument("--recompute", action="store_true", help="ignore the cached evaluations in <OUT>/.cache")
    p.add_argument("--segmenter", default="oracle", metavar="CKPT",
                   help="per-point classes of every view, offline and online: oracle (the recorded or "
                   "simulated exact classes, default) or a PolarNet checkpoint that labels every scan")
    p.add_argument("--threads", type=int, metavar="N",
                   help=f"torch CPU threads (default {EVAL_THREADS} when only evaluating: a lite network at "
                   "batch 1 gains nothing from more, and a busy machine loses much; torch's own default with "
                   "--from-scratch)")
    p.add_argument("--jobs", type=int, default=EVAL_JOBS, metavar="N",
                   help=f"processes evaluating variants side by side on the CPU, one torch thread each "
                   f"(default {EVAL_JOBS}; the numbers are the same with any N)")
    p.add_argument("--write-reference", action="store_true",
                   help="also write the scores as the full-split reference of the checkpoints "
                   "(<CHECKPOINTS>/full_test_reference.json) that the bundled split is compared with; "
                   "--data must be a full test split such as data/campus")
    g = p.add_argument_group("--from-scratch", "simulate, train and evaluate; resumes an interrupted run")
    g.add_argument("--from-scratch", action="store_true", help="make data and checkpoints first")
    g.add_argument("--preset", default=scratch["SCRATCH_PRESET"], choices=presets,
                   help=f"simulator preset (default {scratch['SCRATCH_PRESET']})")
    g.add_argument("--seed", type=int, default=0, help="simulation and training seed (default 0)")
    g.add_argument("--epochs", type=int, default=scratch["SCRATCH_EPOCHS"],
                   help=f"epoch cap per variant (default {scratch['SCRATCH_EPOCHS']}; early stopping may "
                   "end sooner)")
    g.add_argument("--network", default=scratch["SCRATCH_NETWORK"],
                   choices=HOME_VALUES["ipclab.deepipcv2.training:NETWORK_PRESETS"],
                   help=f"network preset to train (default {scratch['SCRATCH_NETWORK']})")
    o = p.add_argument_group("--online", "also the online test (Table 5): seg_both, the GNSS route follower "
                             "and the expert drive the simulated campus in closed loop")
    o.add_argument("--online", action="store_true",
                   help="6 routes x 3 conditions x 3 runs per driver (about half an hour on one core)")
    o.add_argument("--online-quick", action="store_true",
                   help="one drive per condition and driver, no figures")
    o.add_argument("--online-seed", type=int, default=0,
                   help="routes and traffic of the online test (default 0)")
    o.add_argument("--online-modes", nargs="+", choices=HOME_VALUES["ipclab.deepipcv2.blend:MODES"],
                   default=["blend", "mlp"], metavar="MODE",
                   help="the checkpoint's controllers, one row each: blend (Algorithm 1, as the paper "
                   "drives), mlp or pid alone (default blend mlp)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Evaluate (and with --from-scratch first make) the checkpoints; print the summary; write the report."""
    from ipclab.commands.options import check_at_least, check_gains_option, check_seed

    # every option first: nothing is simulated, trained or scored with one of them wrong; those that need no
    # file before torch loads
    check_at_least(args.batch_size, 1, "--batch-size")
    check_at_least(args.threads, 1, "--threads")
    check_at_least(args.jobs, 1, "--jobs")
    check_at_least(args.frames, 0, "--frames")
    check_at_least(args.epochs, 1, "--epochs")
    check_seed(args.seed)
    check_seed(args.online_seed, "--online-seed")
    if len(set(args.online_modes)) != len(args.online_modes):
        raise ValueError(f"--online-modes names a mode twice: {' '.join(args.online_modes)}")
    if args.online and args.online_quick:
        raise ValueError("--online and --online-quick exclude each other: choose one")
    if args.write_reference and args.from_scratch:
        raise ValueError("--write-reference evaluates existing checkpoints: run it without --from-scratch")
    check_gains_option(args.gains)

    from ipclab.dataset.labels import resolve_labels
    from ipclab.runs import resolve_device
    from ipclab.study import offline as r
    from ipclab.study import variants

    resolve_device(args.device)
    for name in args.variants or ():
        variants.variant_spec(name)
    labels = resolve_labels(args.segmenter, args.device)  # a missing or foreign file: one line, exit 2
    if not args.from_scratch and args.checkpoints is None and args.data is None:
        r.check_defaults(r.DEFAULT_CHECKPOINTS, r.DEFAULT_DATA)  # run outside the repository root?
    if args.threads or not args.from_scratch:
        import torch

        torch.set_num_threads(args.threads or EVAL_THREADS)
    command = "ipclab " + shlex.join(sys.argv[1:]) if sys.argv[1:2] == ["reproduce"] else None
    common = dict(variants=args.variants, split=args.split, device=args.device, batch_size=args.batch_size,
                  gains=args.gains, cache_dir=args.cache_dir, recompute=args.recompute, frames=args.frames,
                  command=command, progress=not args.quiet,
                  online="full" if args.online else "quick" if args.online_quick else None,
                  online_seed=args.online_seed, online_modes=tuple(args.online_modes), jobs=args.jobs,
                  segmenter=labels)
    if args.from_scratch:
        data, checkpoints = args.data or r.SCRATCH_DATA, args.checkpoints or r.SCRATCH_CHECKPOINTS
        out, written = args.out or r.SCRATCH_OUT, (data, checkpoints)  # it simulates and trains into them too
    else:
        data, checkpoints = args.data or r.DEFAULT_DATA, args.checkpoints or r.DEFAULT_CHECKPOINTS
        out, written = args.out or r.REPRODUCE_OUT, (checkpoints,) if args.write_reference else ()
    with contextlib.ExitStack() as locks:  # one writer per folder, taken before any folder is looked at
        for folder in (out, *written):
            locks.enter_context(hold_output(folder))
        if args.from_scratch:
            repro = r.from_scratch(data, checkpoints, out, preset=args.preset, seed=args.seed,
                                   epochs=args.epochs, network=args.network, **common)
        else:
            repro = r.reproduce(checkpoints, data, out, write_reference=args.write_reference, **common)
    from ipclab.study.report import summary_text

    print(summary_text(repro), end="")
    print(f"\nreport: {repro.out_dir / 'README.md'} ({len(repro.files)} files)")
    if args.write_reference:
        from ipclab.study.agreement import REFERENCE_FILE

        print(f"reference: {(args.checkpoints or r.DEFAULT_CHECKPOINTS) / REFERENCE_FILE}")
    return 0
