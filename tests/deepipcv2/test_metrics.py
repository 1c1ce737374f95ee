"""Offline metrics (Eq. 13-15): hand-made predictions, the paper's tables, a checkpoint's evaluation, CLI."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest
import torch

from ipclab import cli
from ipclab.dataset.driving import DrivingDataset
from ipclab.deepipcv2.evaluate import evaluate_checkpoint, evaluate_model
from ipclab.deepipcv2.metrics import (
    METRICS,
    PAPER_TABLE3,
    PAPER_TABLE4,
    frame_errors,
    paper_reference,
    summarize,
)
from ipclab.deepipcv2.policy import ControlPolicy
from ipclab.deepipcv2.training import load_checkpoint
from ipclab.runs import BEST, LAST


def test_frame_errors_by_hand():
    true_wp = np.array([[[0.0, 1.25], [0.0, 2.5], [0.0, 3.75]]])
    pred_wp = true_wp + [[[0.1, -0.2], [0.3, 0.0], [0.0, -0.6]]]  # |errors| sum 1.2 over 6 coordinates
    out = frame_errors(pred_wp, true_wp, [0.15], [0.1], [0.5], [0.75])
    np.testing.assert_allclose(out, [[0.2 + 0.05 + 0.25, 0.2, 0.05, 0.25]], atol=1e-12)


def test_frame_errors_rejects_bad_input():
    wp = np.zeros((2, 3, 2))
    with pytest.raises(ValueError, match=r"shape \(N, 3, 2\)"):
        frame_errors(np.zeros((2, 2, 2)), np.zeros((2, 2, 2)), [0, 0], [0, 0], [0, 0], [0, 0])
    with pytest.raises(ValueError, match=r"must have shape \(2,\)"):
        frame_errors(wp, wp, [0], [0, 0], [0, 0], [0, 0])
    with pytest.raises(ValueError, match="finite"):
        frame_errors(wp, wp, [np.nan, 0], [0, 0], [0, 0], [0, 0])


def test_summarize_mean_and_std_over_runs():
    # noon0: two frames of TM 0.3; noon1: one frame of TM 0.5; evening0: one frame of TM 0.2
    rows = {"noon0": [0.3, 0.1, 0.1, 0.1], "noon1": [0.5, 0.2, 0.2, 0.1], "evening0": [0.2, 0.1, 0.05, 0.05]}
    runs = ["noon0", "noon0", "noon1", "evening0"]
    errors = np.array([rows[r] for r in runs])
    run_scores, conditions = summarize(errors, runs)
    assert [r.name for r in run_scores] == ["noon0", "noon1", "evening0"]
    assert [c.name for c in conditions] == ["noon", "evening"]
    noon = conditions[0]
    assert (noon.runs, noon.frames) == (2, 3)
    assert noon.mean["tm"] == pytest.approx(0.4)  # mean over runs (0.3, 0.5), not over frames
    assert noon.std["tm"] == pytest.approx(0.1)
    assert noon.mean["mae_st"] == pytest.approx(0.15) and noon.std["mae_st"] == pytest.approx(0.05)
    assert conditions[1].std["tm"] == 0.0
    with pytest.raises(ValueError, match=r"shape \(N, 4\)"):
        summarize(errors[:, :3], runs)


def test_paper_tables_match_the_paper():
    for table in (*PAPER_TABLE3.values(), *PAPER_TABLE4.values()):
        for score in table.values():  # TM = MAE_WP + MAE_ST + MAE_TH (Eq. 15), to the paper's rounding
            assert score.tm == pytest.approx(score.mae_wp + score.mae_st + score.mae_th, abs=0.0015)
    seg = PAPER_TABLE3[("DeepIPCv2", "seg")]
    assert [seg[c].tm for c in ("noon", "evening", "night")] == [0.168, 0.167, 0.170]
    assert [PAPER_TABLE3[("TransFuser", "Transformer")][c].tm for c in ("noon", "evening", "night")] == \
        [0.192, 0.193, 0.197]
    assert [PAPER_TABLE4["front"][c].tm for c in ("noon", "evening", "night")] == [0.258, 0.258, 0.263]
    assert paper_reference("seg", "bev", "night") == ("Table 4", PAPER_TABLE4["bev"]["night"])
    assert paper_reference("segdep", "both", "noon")[1].tm == 0.196
    assert paper_reference("dep", "front", "noon") is None


@pytest.fixture(scope="module")
def test_split(synthetic_root, trained_run):
    ck = load_checkpoint(trained_run / BEST)
    return ck, DrivingDataset(synthetic_root, "test", projection=ck.projection, progress=False)


def test_evaluation_uses_network_waypoints_and_blended_controls(test_split):
    ck, data = test_split
    result = evaluate_model(ck.model, ck.loss_weights, data, progress=False)
    assert [c.name for c in result.conditions] == ["noon", "evening"]
    assert [r.name for r in result.runs] == ["noon0", "noon1", "evening0"]  # the paper's condition order
    # MAE_WP from the network directly, batched, must equal the per-frame evaluation
    batch = next(iter(torch.utils.data.DataLoader(data, batch_size=len(data))))
    with torch.no_grad():
        out = ck.model(batch["front"], batch["bev"], batch["rp1"], batch["rp2"], batch["wheels"],
                       batch["command"])
    wp = np.abs(out.waypoints.double().numpy() - data.waypoints).mean(axis=(1, 2))
    np.testing.assert_allclose(result.errors[:, 1], wp, rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(result.errors[:, 0], result.errors[:, 1:].sum(axis=1), atol=1e-12)
    # steering/throttle errors are on Algorithm 1's output, stepped in record order, PID reset per recording
    first = data.recording_slices()[0][1]
    policy = ControlPolicy(ck.loss_weights, gains="paper")
    for i in range(first.start, first.stop):
        act = policy.act(out.waypoints[i].double().numpy(), float(out.steering[i]), float(out.throttle[i]),
                         data.wheels[i])
        assert result.steering[i] == pytest.approx(act.steering, abs=1e-6)
        assert result.throttle[i] == pytest.approx(act.throttle, abs=1e-6)
    np.testing.assert_allclose(result.errors[:, 2], np.abs(result.steering - data.steering), atol=1e-12)
    # noon: mean and population std of the two runs noon0 and noon1
    noon_runs = [r for r in result.runs if r.name.startswith("noon")]
    tms = [r.mean["tm"] for r in noon_runs]
    assert result.conditions[0].mean["tm"] == pytest.approx(np.mean(tms))
    assert result.conditions[0].std["tm"] == pytest.approx(abs(tms[0] - tms[1]) / 2)


def test_pid_state_is_reset_per_recording_and_batching_changes_nothing(test_split, synthetic_root):
    ck, data = test_split
    whole = evaluate_model(ck.model, ck.loss_weights, data, progress=False)
    batched = evaluate_model(ck.model, ck.loss_weights, data, batch_size=4, progress=False)
    np.testing.assert_allclose(batched.errors, whole.errors, atol=1e-5)
    for run in ("noon1", "evening0"):  # evaluated alone, a recording scores as inside the whole split
        alone = DrivingDataset(synthetic_root, "test", projection=ck.projection, conditions=[run],
                               progress=False)
        part = evaluate_model(ck.model, ck.loss_weights, alone, progress=False)
        rows = [i for i, s in enumerate(data.samples) if s.recording.condition == run]
        np.testing.assert_allclose(part.errors, whole.errors[rows], atol=1e-6)


def test_tables_markdown_and_csv(test_split, tmp_path):
    ck, _ = test_split
    result = evaluate_checkpoint(ck, test_split[1].root, progress=False)
    md = result.to_markdown()
    header = "| Condition | Model | Variant | Total Metric ↓ | MAE_WP ↓ | MAE_ST ↓ | MAE_TH ↓ |"
    assert md.splitlines()[0] == header
    assert "| Noon | DeepIPCv2 (paper Table 3) | Segmentation | 0.168 ± 0.005 | 0.059 | 0.085 | 0.024 |" in md
    rows = list(csv.DictReader(io.StringIO(result.to_csv())))
    levels = [r["level"] for r in rows]
    assert levels.count("condition") == 2 and levels.count("run") == 3 and levels.count("recording") == 3
    noon = next(r for r in rows if r["level"] == "condition" and r["name"] == "noon")
    assert float(noon["tm"]) == pytest.approx(result.conditions[0].mean["tm"], abs=1e-6)
    csv_path, md_path = result.save(tmp_path, "x_eval")
    assert md_path.read_text() == md and csv_path.read_text() == result.to_csv()
    assert set(METRICS) <= set(rows[0])


def test_cli_evaluate_prints_and_writes_beside_the_checkpoint(trained_run, synthetic_root, capsys):
    assert cli.main(["evaluate", "--checkpoint", str(trained_run / LAST), "--data", str(synthetic_root),
                     "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "| Condition | Model |" in out and "| Evening |" in out
    assert (trained_run / "last_eval.csv").is_file() and (trained_run / "last_eval.md").is_file()


def test_cli_evaluate_bad_input_exits_2(trained_run, synthetic_root, tmp_path, capsys):
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    assert cli.main(["evaluate", "--checkpoint", str(bad), "--data", str(synthetic_root)]) == 2
    assert "not a readable ipclab checkpoint" in capsys.readouterr().err
    assert cli.main(["evaluate", "--checkpoint", str(tmp_path / "no.pt"), "--data", str(synthetic_root)]) == 2
    assert "checkpoint not found" in capsys.readouterr().err
    assert cli.main(["evaluate", "--checkpoint", str(trained_run / LAST), "--data", str(tmp_path / "x")]) == 2
    with pytest.raises(SystemExit) as exc:
        cli.main(["evaluate", "--checkpoint", str(trained_run / LAST), "--data", str(synthetic_root),
                  "--split", "dev"])
    assert exc.value.code == 2
