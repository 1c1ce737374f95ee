"""Choosing a run's epoch by validation drives (ipclab.study.epochs): every kept epoch drives, the rule picks,
the choice is written and copied; the drives are stood in for by folders whose scores a hand count gives."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

import ipclab.study.epochs as epochs
from ipclab.online.drive import DriveLog


def _fake_drive(interventions_by_epoch: dict[int, int], lateral_by_epoch: dict[int, float], calls: list):
    """A stand-in for run_online: one 200 m drive whose interventions and offset depend on the epoch."""

    def run_online(spec, out, **kwargs):
        epoch = int(spec.checkpoint.rsplit("-", 1)[1][:2])
        calls.append((epoch, kwargs["area"], kwargs["seed"], spec.mode))
        frames = 8
        log = DriveLog(xy=np.zeros((frames, 2)), heading=np.zeros(frames), speed=np.ones(frames),
                       lateral=np.full(frames, lateral_by_epoch[epoch]),
                       progress=np.arange(frames, dtype=float), steering=np.zeros(frames),
                       throttle=np.ones(frames), proposed_steering=np.zeros(frames),
                       proposed_throttle=np.ones(frames), expert_drives=np.zeros(frames, bool),
                       collision=np.zeros(frames, bool), waypoints=np.zeros((frames, 3, 2)),
                       command=np.zeros(frames, np.int64), wheels=np.ones((frames, 2)))
        (out / "drives").mkdir(parents=True, exist_ok=True)
        log.save(out / "drives" / "route00_noon0.npz")
        result = {"distance": 150.0, "credited_distance": 50.0,
                  "interventions": interventions_by_epoch[epoch], "completed": True, "collisions": 0}
        (out / "drives" / "route00_noon0.json").write_text(json.dumps(result))
        (out / "online.yml").write_text(yaml.safe_dump({"driver": {"kind": "checkpoint", "mode": "mlp"}}))

    return run_online


def test_every_kept_epoch_drives_and_the_rule_picks_fewest_per_km_then_offset(tmp_path, monkeypatch):
    run = tmp_path / "stage2"
    run.mkdir()
    for e in (5, 6, 7, 10):
        (run / f"epoch-{e:02d}.pt").write_bytes(f"weights of epoch {e}".encode())
    (run / "last.pt").write_bytes(b"not a candidate")
    calls = []
    # epochs 6 and 10 tie on interventions (2 in 0.2 km: 10 per km); 10 keeps closer to the lane centre
    monkeypatch.setattr(epochs, "run_online", _fake_drive({5: 4, 6: 2, 7: 3, 10: 2},
                                                          {5: 0.1, 6: 0.3, 7: 0.1, 10: 0.2}, calls))
    selection = epochs.select_epoch(run, seed=0, progress=False)
    assert [c[0] for c in calls] == [5, 6, 7, 10]
    assert {c[1:] for c in calls} == {("online_val", 0, "mlp")}  # never the test area
    assert selection["chosen"] == 10
    per_km = {c["epoch"]: c["per_km"] for c in selection["candidates"]}
    assert per_km == {5: pytest.approx(20.0), 6: pytest.approx(10.0), 7: pytest.approx(15.0),
                      10: pytest.approx(10.0)}
    assert (run / epochs.SELECTED).read_bytes() == b"weights of epoch 10"
    written = json.loads((run / epochs.EPOCH_SELECTION).read_text())
    assert written["chosen"] == 10 and written["drives_per_candidate"] == 18


def test_a_run_without_kept_epochs_is_one_line_and_exit_2(tmp_path, capsys):
    (tmp_path / "run").mkdir()
    assert epochs.main(["--run", str(tmp_path / "run"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "holds no kept epochs" in err
    assert epochs.main(["--run", str(tmp_path / "nowhere"), "--quiet"]) == 2
    assert "run folder not found" in capsys.readouterr().err
