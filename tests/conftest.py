"""Shared fixtures: a tiny synthetic data set in the published layout and a tiny trained checkpoint.

``synthetic_root`` is written once per session by :func:`ipclab.dataset.synthetic.write_synthetic_dataset`
(through ipclab.dataset.layout and ipclab.perception.scans): 2 train, 1 val and 3 test recordings of 20 frames
(8 samples each once the last 12 frames are skipped), 800 ground points a scan. ``trained_run`` trains the
lite preset on it for two epochs through ``ipclab train`` and gives the run folder (``last.pt``, ``best.pt``,
``log.csv``). Tests that modify files must use ``synthetic_copy``, a private copy.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import torch

SYNTH_FRAMES = 20  # frames per synthetic recording (8 samples after the 12 skipped at the end)
SYNTH_POINTS = 800  # ground points per synthetic scan: enough to fill the views, cheap to project
TRAIN_EPOCHS = 2
ROOT = Path(__file__).resolve().parents[1]
# a holder in its own process: takes ipclab's output lock of argv[1], says so, and sleeps until it is killed
LOCK_HOLDER = ("import sys, time\nfrom ipclab._lock import hold_output\nwith hold_output(sys.argv[1]):\n"
               "    print('held', flush=True)\n    time.sleep(120)\n")


def pytest_collection_modifyitems(config, items):
    """The notebooks first, the later (longer) ones first of all: each takes 15 s to 3 minutes where most
    tests take under a second, so starting them early lets the workers of ``-n auto`` (pytest-xdist hands
    tests out in this order) finish together instead of one running the longest notebook alone at the end."""
    is_notebook = [item.nodeid.startswith("tests/test_notebooks.py::test_notebook_runs[") for item in items]
    notebooks = [item for item, yes in zip(items, is_notebook) if yes]
    rest = [item for item, yes in zip(items, is_notebook) if not yes]
    items[:] = sorted(notebooks, key=lambda item: item.nodeid, reverse=True) + rest


@pytest.fixture(scope="session", autouse=True)
def _one_thread():
    torch.set_num_threads(1)


@pytest.fixture(scope="session")
def synthetic_root(tmp_path_factory) -> Path:
    from ipclab.dataset.synthetic import write_synthetic_dataset

    root = tmp_path_factory.mktemp("synthetic") / "data"
    write_synthetic_dataset(root, n_frames=SYNTH_FRAMES, points=SYNTH_POINTS, seed=0)
    return root


@pytest.fixture
def synthetic_copy(synthetic_root, tmp_path) -> Path:
    dst = tmp_path / "data"
    shutil.copytree(synthetic_root, dst, ignore=shutil.ignore_patterns(".ipclab_cache"))
    return dst


@pytest.fixture(scope="session")
def trained_run(synthetic_root, tmp_path_factory) -> Path:
    from ipclab import cli

    out = tmp_path_factory.mktemp("run") / "lite"
    rc = cli.main(["train", "--data", str(synthetic_root), "--out", str(out), "--preset", "lite",
                   "--epochs", str(TRAIN_EPOCHS), "--seed", "0", "--quiet"])
    assert rc == 0, "ipclab train failed on the synthetic data set"
    return out


@pytest.fixture
def start_holder():
    """``start_holder(output)``: a process that holds ipclab's output lock of ``output`` once it returns
    (``ipclab._lock``); every holder still alive is killed when the test ends."""
    holders: list[subprocess.Popen] = []

    def start(output: Path) -> subprocess.Popen:
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        holder = subprocess.Popen([sys.executable, "-c", LOCK_HOLDER, str(output)], cwd=ROOT,
                                  stdout=subprocess.PIPE, text=True, env=env)
        holders.append(holder)
        assert holder.stdout.readline().strip() == "held"
        return holder

    yield start
    for holder in holders:
        holder.kill()
        holder.wait()
        holder.stdout.close()
