"""The bundled camera-LiDAR baselines: what the READMEs say of them is what the files hold.

Their offline and online rows were measured on the full simulated test split with images, which is not in the
repository; with ``IPCLAB_FULL_CAMERA_DATA`` pointing at it (``ipclab simulate --preset campus --seed 0
--camera``), TransFuser's noon TM in the README is scored again (about 10 minutes on one core).
"""

from __future__ import annotations

import csv
import os
import re
from pathlib import Path

import pytest
import yaml

from ipclab.baselines.train import TRAINING_ONLY, load_baseline_checkpoint

ROOT = Path(__file__).resolve().parents[2]
CHECKPOINTS = ROOT / "checkpoints"
FULL_CAMERA_DATA = os.environ.get("IPCLAB_FULL_CAMERA_DATA")
# folder -> (README driver name, trainable parameters, epoch of best.pt, epochs trained)
BUNDLED = {"transfuser": ("TransFuser (lite)", 913_170, 9, 12),
           "latefusion": ("late fusion (lite)", 632_370, 9, 12)}


@pytest.mark.parametrize("name", sorted(BUNDLED))
def test_bundled_baseline_is_what_its_readme_says(name):
    label, parameters, best_epoch, epochs = BUNDLED[name]
    folder = CHECKPOINTS / name
    ck = load_baseline_checkpoint(folder / "best.pt")
    assert ck.train_config.model == name and ck.train_config.preset == "lite" and ck.train_config.seed == 0
    assert sum(p.numel() for p in ck.model.parameters() if p.requires_grad) == parameters
    with open(folder / "log.csv", newline="") as f:
        log = list(csv.DictReader(f))
    assert len(log) == epochs and ck.epoch == best_epoch
    val = [float(r["val_wp"]) for r in log]
    assert val.index(min(val)) + 1 == best_epoch and ck.best_val == pytest.approx(min(val), rel=1e-7)
    assert not any(k in ck.state for k in TRAINING_ONLY)  # weights only, as checkpoints/README.md says
    assert ck.state["sensor"]["preset"] == "campus"
    provenance = yaml.safe_load((folder / "command.txt").read_text())
    assert f"--model {name}" in provenance["train"] and "--camera" in provenance["data"]
    rows = [line for line in (ROOT / "README.md").read_text().splitlines() if f"| {label} |" in line]
    assert len(rows) == 3  # noon, evening, night


@pytest.mark.skipif(not FULL_CAMERA_DATA, reason="no full campus test split with images here")
def test_the_readme_noon_tm_scores_again():
    from ipclab.baselines.evaluate import evaluate_baseline_checkpoint

    result = evaluate_baseline_checkpoint(CHECKPOINTS / "transfuser" / "best.pt", FULL_CAMERA_DATA,
                                          progress=False)
    noon = next(c for c in result.conditions if c.name == "noon")
    row = next(line for line in (ROOT / "README.md").read_text().splitlines()
               if line.startswith("| noon | TransFuser (lite) |"))
    assert f"{noon.mean['tm']:.3f}" == re.split(r"\s*\|\s*", row)[3].split(" ")[0]


def test_the_bundled_split_says_in_one_line_why_it_has_no_baseline_rows():
    from ipclab.baselines.evaluate import camera_note

    note = camera_note(ROOT / "data_samples" / "campus_test")
    assert note is not None and "\n" not in note
    assert "cut of windows from preset 'campus'" in note
    assert "ipclab simulate --preset campus --camera" in note
