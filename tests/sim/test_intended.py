"""The intended waypoints against the recorded ones (ipclab.sim.intended)."""

import math

import numpy as np
import pytest

from ipclab.sim import LabelGap, get_preset, label_gap, plan_recordings
from ipclab.sim.intended import OFFSETS
from ipclab.study.labels import label_response


@pytest.fixture(scope="module")
def plans():
    return plan_recordings(get_preset("campus"))


def test_without_a_perturbation_the_intended_path_is_the_one_driven(plans):
    clean = next(p for p in plans if p.recovery is None)  # a test route: driven clean
    gap = label_gap(clean, max_frames=100)
    assert len(gap.perturbed) == 100 - max(OFFSETS) and not gap.perturbed.any()
    # the expert's copy decides what the expert decided: only the traffic, held still in the look-ahead,
    # can make the two differ, and it does not come near on this stretch
    assert np.abs(gap.recorded - gap.intended).max() < 1e-6
    # 1, 2, 3 s ahead at about the cruise speed (1.25 m/s), straight ahead in the ego frame (y forward)
    forward = gap.recorded[:, :, 1].mean(axis=0)
    assert np.all(np.diff(forward) > 0) and 0.8 < forward[0] < 1.4


def test_a_perturbation_moves_the_recorded_labels_away_from_the_intended(plans):
    hand = next(p for p in plans if p.recovery is not None)
    gap = label_gap(hand, max_frames=160)
    lateral = np.abs(gap.lateral_gap())
    assert gap.perturbed.any() and (~gap.perturbed).any()
    assert lateral[~gap.perturbed].max() < 1e-6  # no perturbation within the labels' 3 s: the same path
    assert lateral[gap.perturbed, 2].max() > 0.05  # 3 s ahead a drift shows
    assert np.all(lateral[gap.perturbed].mean(axis=0)[:-1] <= lateral[gap.perturbed].mean(axis=0)[1:])


def test_label_response_by_hand():
    # aim angles of -0.2 .. 0.2 rad: recorded waypoints show half the ideal angle, intended ones all of it
    ideal_angle = np.linspace(-0.2, 0.2, 41)
    y = np.array([1.25, 2.5, 3.75])

    def waypoints(angle):  # points whose (wp1 + wp2) / 2 lies at ``angle`` left of straight ahead
        r = y[:2].mean()
        out = np.zeros((len(angle), 3, 2))
        out[:, :, 0] = -r * np.sin(angle)[:, None]
        out[:, :, 1] = r * np.cos(angle)[:, None]
        return out

    perturbed = np.arange(41) % 2 == 0
    recorded_angle = np.where(perturbed, 0.5 * ideal_angle, ideal_angle)
    gap = LabelGap(waypoints(recorded_angle), waypoints(ideal_angle), waypoints(ideal_angle), perturbed,
                   np.zeros(41))
    fits = label_response([gap])
    assert fits["perturbed"]["recorded"]["gain"] == pytest.approx(0.5)
    assert fits["clean"]["recorded"]["gain"] == pytest.approx(1.0)
    assert fits["perturbed"]["intended"]["gain"] == pytest.approx(1.0)
    assert fits["perturbed_share"] == pytest.approx(21 / 41)
    # across the lane: r sin(a) - r sin(a / 2), averaged over the perturbed frames
    r = y[:2].mean()
    expected = np.mean(np.abs(r * np.sin(ideal_angle[perturbed]) - r * np.sin(0.5 * ideal_angle[perturbed])))
    assert fits["lateral_gap_m"][0] == pytest.approx(expected)
    assert math.isclose(fits["all"]["intended"]["gain"], 1.0)
    with pytest.raises(ValueError, match="at least one"):
        label_response([])
