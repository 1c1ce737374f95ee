"""What ``ipclab reproduce`` prints and draws: caveats, the zoomed waypoint figure, its one-line errors."""

from __future__ import annotations

import contextlib
import io
import textwrap
from types import SimpleNamespace

import numpy as np
import pytest

from ipclab import _hash, cli
from ipclab.deepipcv2.metrics import METRICS, Score
from ipclab.study.figures import ZOOM_AHEAD, ZOOM_HALF_WIDTH, ZOOM_MARGIN, edge_point, zoom_box
from ipclab.study.tables import caveat, disagrees, training_note


def _cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(list(argv))
    return rc, out.getvalue(), err.getvalue()


def test_outside_the_repository_root_it_says_how_to_point_it_at_the_bundle(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc, stdout, err = _cli("reproduce", "--quiet")
    assert rc == 2 and stdout == ""
    assert err.count("\n") == 1 and err.startswith("ipclab reproduce: error: "), err
    assert "--checkpoints" in err and "--data" in err and "data_samples/campus_test" in err


def test_the_caveat_names_data_networks_and_frames():
    zero = dict.fromkeys(METRICS, 0.0)
    result = SimpleNamespace(conditions=[Score("noon", 80, 3, zero, zero), Score("night", 79, 3, zero, zero)])
    run = SimpleNamespace(parameters=181_896, checkpoint=SimpleNamespace(
        epoch=6, train_config=SimpleNamespace(preset="lite", max_epochs=30)))
    repro = SimpleNamespace(runs=[run], results={"seg_both": result}, settings={"data": {"simulation": {
        "seed": 0, "preset": {"name": "samples"}}}})
    text = caveat(repro)
    for part in ("simulated data", "preset `samples`, seed 0", "lite networks", "181,896", "5.91M",
                 "trained for 6 epochs", "159 scored frames", "noon 80", "night 79", "29,123"):
        assert part in text, part
    assert "\n" not in text and "159 scored frames" in caveat(repro, short=True)
    rows = [{"condition": "noon", "variant": "seg_both", "source": "ipclab", "tm": 0.30, "tm_std": 0.01},
            {"condition": "noon", "variant": "seg_both", "source": "paper", "tm": 0.168, "tm_std": 0.005}]
    assert disagrees(rows)
    rows[0]["tm"] = 0.17
    assert not disagrees(rows)


def test_variants_trained_differently_are_named_under_the_orderings():
    def run(name, data, epoch, init=None):
        provenance = {"data": data, **({"init": init} if init else {})}
        return SimpleNamespace(name=name, provenance=provenance, checkpoint=SimpleNamespace(epoch=epoch))

    alike = SimpleNamespace(runs=[run("seg_both", "sim campus-v1", 6), run("dep_both", "sim campus-v1", 6)])
    assert training_note(alike) == ""
    mixed = SimpleNamespace(runs=[run("seg_both", "sim campus", 7, init="train recovery"),
                                  run("dep_both", "sim campus-v1", 6), run("seg_bev", "sim campus-v1", 6)])
    note = training_note(mixed)
    assert note.startswith("Note: the variants were not trained alike")
    assert "seg_both: 7 epochs on `sim campus`, warm-started from `train recovery`" in note
    assert "dep_both, seg_bev: 6 epochs on `sim campus-v1`" in note and "\n" not in note


def test_the_zoom_keeps_every_waypoint_in_view_with_the_vehicle_centred():
    (x0, x1), (y0, y1) = zoom_box(np.array([[0.0, 0.0], [0.2, 1.2], [0.5, 2.5], [1.0, 3.7]]))
    assert (x0, x1) == (-ZOOM_HALF_WIDTH, ZOOM_HALF_WIDTH) and y1 == ZOOM_AHEAD and y0 < 0 < y1
    (x0, x1), (y0, y1) = zoom_box(np.array([[-6.0, 2.0], [1.0, 9.0]]))
    assert (x0, x1) == (-6.0 - ZOOM_MARGIN, 6.0 + ZOOM_MARGIN) and y1 == 9.0 + ZOOM_MARGIN


def test_a_route_point_outside_the_crop_is_marked_on_its_edge():
    inside, ok = edge_point(np.array([1.0, 2.0]), (-4, 4), (-1, 6))
    assert ok and inside.tolist() == [1.0, 2.0]
    at, ok = edge_point(np.array([-8.0, 10.0]), (-4, 4), (-1, 6), inset=0.0)
    assert not ok and at.tolist() == pytest.approx([-4.0, 5.0])  # the ray to it leaves through x = -4
    at, _ = edge_point(np.array([0.0, 12.0]), (-4, 4), (-1, 6), inset=0.5)
    assert at.tolist() == pytest.approx([0.0, 5.5])


def test_the_evaluation_cache_ignores_docstrings_and_comments(tmp_path, monkeypatch):
    code = '''
        """A module."""
        X = 1  # a comment


        def f(a):
            """Twice a."""
            return 2 * a
        '''
    reworded = code.replace("Twice a.", "Doubles a.").replace("comment", "note")
    for name, text in (("m_a", code), ("m_b", reworded), ("m_c", code.replace("2 * a", "3 * a"))):
        (tmp_path / f"{name}.py").write_text(textwrap.dedent(text))
    monkeypatch.syspath_prepend(str(tmp_path))
    a, b, c = (_hash.code_digest(m) for m in ("m_a", "m_b", "m_c"))
    assert a == b != c
