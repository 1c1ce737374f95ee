"""PolarNet: polar grid and features worked by hand, the released layout, the head, bad input."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch

from ipclab.polarnet.checkpoint import load_polarnet
from ipclab.polarnet.keymap import from_official, load_official, read_listing
from ipclab.polarnet.network import DropBlock2D, PolarNet, collate, fold_heights
from ipclab.polarnet.presets import PolarNetConfig
from ipclab.polarnet.voxel import PolarGrid, grid_index, polar_voxelize, voxel_labels
from ipclab.runs import count_parameters

SHARED_LISTING = Path(__file__).resolve().parents[2].parent / "shared" / "polarnet_state_dict.tsv"
PAPER_PARAMETERS = 13_642_450  # the released SemanticKITTI model (PolarSeg README: "around 14 million")

# a grid whose cells are round numbers: rho 1 m, phi pi/4, z 1 m (range / (N - 1))
SMALL = PolarGrid(size=(11, 9, 5), rho_range=(0.0, 10.0), phi_range=(-math.pi, math.pi), z_range=(-2.0, 2.0))


def tiny_config(**changes) -> PolarNetConfig:
    base = dict(grid=PolarGrid(size=(16, 16, 4)), point_channels=(8,), point_features=8, compressed=4,
                unet_channels=(4, 4, 4, 4, 4), dropblock_prob=0.0)
    return PolarNetConfig(**{**base, **changes})


# ------------------------------------------------------------------------------------------ polar grid
def test_cell_sizes_are_range_over_n_minus_one():
    assert SMALL.cell_size == pytest.approx([1.0, math.pi / 4, 1.0])
    paper = PolarGrid()
    assert paper.cell_size == pytest.approx([47 / 479, 2 * math.pi / 359, 4.5 / 31])


def test_point_on_a_cell_edge_belongs_to_that_cell():
    # rho = 4 m is the lower edge of rho cell 4; phi = 0 is (0 + pi) / (pi / 4) = 4, the edge of cell 4;
    # z = 0.5 m is in the middle of z cell 2 ([0, 1) above -2 + 2)
    vox = polar_voxelize(np.array([[4.0, 0.0, 0.5, 0.25]]), SMALL)
    assert vox.index.tolist() == [[4, 4, 2]]
    # centre (4.5 m, 4.5 * pi/4 - pi = pi/8, 2.5 - 2 = 0.5 m): offsets (-0.5, -pi/8, 0)
    expected = [-0.5, -math.pi / 8, 0.0, 4.0, 0.0, 0.5, 4.0, 0.0, 0.25]
    np.testing.assert_allclose(vox.features[0], expected, atol=1e-6)


def test_phi_wraps_at_plus_minus_pi():
    # straight behind: atan2(+0, -5) = +pi -> the last cell (8, it holds only phi = +pi), atan2(-0, -5) = -pi
    # -> cell 0; a hair to the left of behind is just below +pi -> cell 7, a hair to the right -> cell 0
    points = np.array([[-5.0, 0.0, 0, 0], [-5.0, -0.0, 0, 0], [-5.0, 1e-6, 0, 0], [-5.0, -1e-6, 0, 0]])
    assert polar_voxelize(points, SMALL).index[:, 1].tolist() == [8, 0, 7, 0]
    assert polar_voxelize(points, PolarGrid()).index[:, 1].tolist() == [359, 0, 358, 0]


def test_points_outside_the_volume_are_clipped_onto_its_edge():
    grid = PolarGrid()  # rho 3..50 m, z -3..1.5 m
    points = np.array([[2.0, 0.0, -4.0, 0.1],  # too near, too low
                       [60.0, 0.0, 5.0, 0.1],  # too far, too high
                       [50.0, 0.0, 1.5, 0.1]])  # on the upper bounds
    vox = polar_voxelize(points, grid)
    # the released code's float64 arithmetic: 47 / (47 / 479) = 478.99999999999994 and 4.5 / (4.5 / 31) =
    # 30.999999999999996, so the upper bounds land one cell short of the last one
    assert 47 / (47 / 479) < 479 and 4.5 / (4.5 / 31) < 31
    assert vox.index[:, 0].tolist() == [0, 478, 478]
    assert vox.index[:, 2].tolist() == [0, 30, 30]
    # the offset keeps the unclipped coordinate: 2 m - (3 m + half a cell of 47/479 m)
    assert vox.features[0, 0] == pytest.approx(2.0 - (3.0 + 0.5 * 47 / 479), abs=1e-6)
    assert vox.features[1, 0] == pytest.approx(60.0 - (3.0 + 478.5 * 47 / 479), abs=1e-5)


def test_nine_features_of_a_hand_placed_point():
    # (3, 4) m: rho 5 m, phi atan2(4, 3) = 0.9273 rad; z -1 m, remission 0.7, on the released grid
    vox = polar_voxelize(np.array([[3.0, 4.0, -1.0, 0.7]]), PolarGrid())
    # rho cell floor(2 / (47/479)) = floor(20.38) = 20; phi cell floor((0.9273 + pi) / (2 pi/359)) = 232;
    # z cell floor(2 / (4.5/31)) = floor(13.78) = 13
    assert vox.index.tolist() == [[20, 232, 13]]
    centre = (3 + 20.5 * 47 / 479, -math.pi + 232.5 * 2 * math.pi / 359, -3 + 13.5 * 4.5 / 31)
    phi = math.atan2(4, 3)
    expected = [5 - centre[0], phi - centre[1], -1 - centre[2], 5.0, phi, -1.0, 3.0, 4.0, 0.7]
    np.testing.assert_allclose(vox.features[0], expected, atol=1e-6)
    assert abs(expected[0]) <= 0.5 * 47 / 479 and abs(expected[1]) <= math.pi / 359


def test_majority_label_per_voxel():
    index = np.array([[0, 0, 0], [0, 0, 0], [0, 0, 0], [1, 0, 0], [1, 0, 0]])
    cells, majority = voxel_labels(index, np.array([9, 11, 9, 0, 0]))
    assert cells.tolist() == [[0, 0, 0], [1, 0, 0]] and majority.tolist() == [9, 0]
    _, tie = voxel_labels(index[3:], np.array([17, 11]))
    assert tie.tolist() == [11]  # a tie goes to the smaller class


@pytest.mark.parametrize("points, message", [
    (np.array([[1.0, 2.0, np.nan, 0.1]]), "finite; row 0"),
    (np.zeros((0, 4)), "empty"),
    (np.zeros((5, 3)), r"\(N, 4\)"),
])
def test_bad_scans_raise_clear_errors(points, message):
    with pytest.raises(ValueError, match=message):
        polar_voxelize(points)


def test_grid_index_never_leaves_the_grid():
    rng = np.random.default_rng(0)
    polar = np.column_stack([rng.uniform(0, 80, 1000), rng.uniform(-math.pi, math.pi, 1000),
                             rng.uniform(-5, 5, 1000)])
    index = grid_index(polar, PolarGrid())
    assert index.min() >= 0 and (index.max(axis=0) <= np.array([479, 359, 31])).all()


# ------------------------------------------------------------------------------- the released layout
def test_paper_preset_has_the_released_parameter_count():
    assert count_parameters(PolarNet(PolarNetConfig.paper())) == PAPER_PARAMETERS


@pytest.mark.skipif(not SHARED_LISTING.is_file(), reason="../shared/polarnet_state_dict.tsv is not here")
def test_state_dict_keys_and_shapes_equal_the_released_listing():
    listing = read_listing(SHARED_LISTING)
    mine = [(k, tuple(v.shape)) for k, v in PolarNet(PolarNetConfig.paper()).state_dict().items()]
    assert len(listing) == 163
    assert mine == listing  # same keys, same shapes, same order


def released_like_state(seed: int = 0) -> dict:
    generator = torch.Generator().manual_seed(seed)
    state = {}
    for k, v in PolarNet(PolarNetConfig.paper()).state_dict().items():
        state[k] = (torch.randint(0, 100, (), dtype=torch.int64) if v.dtype == torch.int64
                    else torch.randn(v.shape, generator=generator))
    return state


def test_a_random_state_dict_with_the_released_keys_loads_strictly(tmp_path):
    state = released_like_state()
    path = tmp_path / "SemKITTI_PolarSeg.pt"
    torch.save(state, path)
    model = load_official(path)
    assert torch.equal(model.state_dict()["BEV_model.network.outc.conv.weight"],
                       state["BEV_model.network.outc.conv.weight"])
    wrapped = tmp_path / "wrapped.pt"  # as saved from nn.DataParallel
    torch.save({f"module.{k}": v for k, v in state.items()}, wrapped)
    loaded = load_polarnet(wrapped)
    assert loaded.source == "official" and loaded.config == PolarNetConfig.paper()
    assert torch.equal(loaded.model.state_dict()["PPmodel.1.weight"], state["PPmodel.1.weight"])


def test_foreign_checkpoints_are_refused(tmp_path):
    state = released_like_state()
    state["PPmodel.1.weight"] = torch.zeros(64, 8)
    with pytest.raises(ValueError, match=r"wrong shape \['PPmodel.1.weight \(64, 8\) \(expected \(64, 9\)\)"):
        from_official(state)
    foreign = tmp_path / "driving.pt"
    torch.save({"format": "ipclab.deepipcv2", "model_state": {}}, foreign)
    with pytest.raises(ValueError, match="not a PolarNet checkpoint"):
        load_polarnet(foreign)
    broken = tmp_path / "broken.pt"
    broken.write_bytes(b"PK\x03\x04 not really a zip")
    with pytest.raises(ValueError, match="not a readable"):
        load_polarnet(broken)
    with pytest.raises(FileNotFoundError):
        load_polarnet(tmp_path / "missing.pt")


# ---------------------------------------------------------------------------------------- the network
def test_grouped_head_equals_a_direct_reading_of_the_channel_layout():
    # the released layout: channel c = h * 19 + k holds class k's logit at height cell h
    b, k, z, r, p = 2, 19, 3, 4, 5
    head = torch.randn(b, z * k, r, p, generator=torch.Generator().manual_seed(0))
    direct = torch.empty(b, k, r, p, z)
    for bi in range(b):
        for ki in range(k):
            for h in range(z):
                direct[bi, ki, :, :, h] = head[bi, h * k + ki]
    assert torch.equal(fold_heights(head, k), direct)


def small_batch(config: PolarNetConfig, n: int = 300, seed: int = 0):
    rng = np.random.default_rng(seed)
    scans = []
    for _ in range(2):
        xyz = np.column_stack([rng.uniform(-40, 40, (n, 2)), rng.uniform(-2.5, 1.0, n)])
        scans.append(polar_voxelize(np.column_stack([xyz, rng.uniform(0, 1, n)]), config.grid))
    return collate(scans)


def test_point_logits_equal_the_full_output_at_the_points():
    torch.manual_seed(0)
    model = PolarNet(tiny_config()).eval()
    batch = small_batch(model.config)
    with torch.no_grad():
        full = model(batch)  # (B, 19, R, P, Z)
        picked = model.point_logits(batch)
    assert full.shape == (2, 19, 16, 16, 4)
    expected = full[batch.batch, :, batch.index[:, 0], batch.index[:, 1], batch.index[:, 2]]
    torch.testing.assert_close(picked, expected, rtol=1e-5, atol=1e-5)


def test_max_pool_per_cell_equals_a_loop_over_cells():
    torch.manual_seed(0)
    model = PolarNet(tiny_config()).eval()
    batch = small_batch(model.config, n=200)
    with torch.no_grad():
        image = model.bev_input(batch)
        encoded = model.PPmodel(batch.features)
        b, r, p = batch.batch[0], batch.index[0, 0], batch.index[0, 1]
        same = (batch.batch == b) & (batch.index[:, 0] == r) & (batch.index[:, 1] == p)
        expected = model.fea_compression(encoded[same].max(dim=0).values)
    torch.testing.assert_close(image[b, :, r, p], expected)
    occupied = {(int(x), int(y), int(w))
                for x, y, w in zip(batch.batch, batch.index[:, 0], batch.index[:, 1])}
    assert int((image.abs().sum(dim=1) > 0).sum()) <= len(occupied)  # empty cells stay zero


def test_at_most_the_cap_of_points_per_cell_and_repeatable():
    config = tiny_config(max_points_per_cell=2)
    model = PolarNet(config).eval()
    points = np.array([[10.0, 0.0, 0.0, v] for v in (0.1, 0.2, 0.3, 0.4, 0.5)])  # five points, one cell
    batch = collate([polar_voxelize(points, config.grid)])
    with torch.no_grad():
        one = model.bev_input(batch, torch.Generator().manual_seed(3))
        two = model.bev_input(batch, torch.Generator().manual_seed(3))
    assert torch.equal(one, two)
    from ipclab.polarnet.network import _cap_per_cell

    cell = torch.tensor([7, 7, 7, 7, 7, 1])
    kept = _cap_per_cell(cell, 2, torch.Generator().manual_seed(0))
    assert int((cell[kept] == 7).sum()) == 2 and 5 in kept.tolist()


def test_dropblock_is_identity_in_eval_and_drops_blocks_in_training():
    block = DropBlock2D(block_size=3, drop_prob=0.5)
    x = torch.ones(1, 2, 20, 20)
    assert torch.equal(block.eval()(x), x)
    torch.manual_seed(0)
    y = block.train()(x)
    dropped = y[0, 0] == 0
    assert dropped.any() and torch.equal(dropped, y[0, 1] == 0)  # the same blocks in every channel
    assert float(y.sum()) == pytest.approx(float(x.sum()), rel=1e-5)  # rescaled by cells / kept cells


def test_cells_outside_the_grid_are_refused():
    model = PolarNet(tiny_config())
    batch = small_batch(model.config)
    bad = batch._replace(index=batch.index + torch.tensor([16, 0, 0]))
    with pytest.raises(ValueError, match="inside the grid"):
        model(bad)


def test_paper_preset_runs_on_a_small_scan():
    torch.manual_seed(0)
    model = PolarNet(PolarNetConfig.paper()).eval()
    rng = np.random.default_rng(1)
    points = np.column_stack([rng.uniform(-30, 30, (500, 2)), rng.uniform(-2, 1, 500),
                              rng.uniform(0, 1, 500)])
    batch = collate([polar_voxelize(points)])
    with torch.no_grad():
        logits = model.point_logits(batch)
    assert logits.shape == (500, 19) and torch.isfinite(logits).all()
