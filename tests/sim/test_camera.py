"""The simulated front camera (ipclab.sim.camera): pinhole geometry by hand, light per condition, shadows,
determinism, PNG in the published layout, and the recorder's opt-in ``camera``."""

from __future__ import annotations

import hashlib
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from ipclab.dataset.layout import Recording
from ipclab.sim import record
from ipclab.sim.camera import Camera, CameraConfig
from ipclab.sim.camera_light import luma, sun_visibility
from ipclab.sim.geometry import BOX, CYLINDER, MATERIAL_INDEX, Primitives
from ipclab.sim.png import read_png, write_png
from ipclab.sim.presets import SIM_PRESETS
from ipclab.sim.traffic import Traffic
from ipclab.sim.world import World

# The default camera by hand: 85 deg across 256 px, the 16:9 frame's height across 128 px.
FX = 128 / math.tan(math.radians(42.5))  # 139.69 px
FY = 64 * (16 / 9) / math.tan(math.radians(42.5))  # 124.17 px
POSE = (0.0, -0.5, 0.0)  # heading north: the camera (0.5 m ahead of the pose point) sits at the origin


def _luminance(img: np.ndarray) -> float:
    return float((0.299 * img[..., 0] + 0.587 * img[..., 1] + 0.114 * img[..., 2]).mean())


@pytest.fixture(scope="module")
def wall_world() -> World:
    # a concrete wall across the view: centre 10 m north, 6 m long, 0.2 m thick (front face at y = 9.9), 2 m
    # high; a pole 0.25 m in radius, 3 m high, 2 m east and 20 m north
    return World.custom(Primitives.from_rows([
        (BOX, 0.0, 10.0, np.pi / 2, 3.0, 0.1, 0.0, 2.0, "concrete-wall", 1),
        (CYLINDER, 2.0, 20.0, 0.0, 0.25, 0.25, 0.0, 3.0, "metal-pole", 2),
    ]), ground="asphalt")


@pytest.fixture(scope="module")
def campus_pose():
    world = World.generate("train_val", 0)
    route = world.make_routes(1, 60.0, seed=0)[0]
    return world, (*route.xy[20], route.headings[20]), route


def test_intrinsics_match_the_hand_computation():
    c = CameraConfig()
    assert (c.width, c.height) == (256, 128)
    assert c.fx == pytest.approx(FX) and c.fx == pytest.approx(139.69, abs=0.01)
    assert c.fy == pytest.approx(FY) and c.fy == pytest.approx(124.17, abs=0.01)
    assert c.vfov_deg == pytest.approx(2 * math.degrees(math.atan(math.tan(math.radians(42.5)) * 9 / 16)))
    # the wall's top right corner (3, 9.9, 2.0 - 1.2) in the camera frame
    uv = Camera().project(np.array([[3.0, 9.9, 0.8], [0.0, -1.0, 0.0]]))
    assert uv[0] == pytest.approx([128 + FX * 3 / 9.9, 64 - FY * 0.8 / 9.9])
    assert uv[0] == pytest.approx([170.33, 53.97], abs=0.01)
    assert np.isnan(uv[1]).all()  # behind the camera


def test_a_wall_and_a_pole_land_on_the_pixels_the_pinhole_predicts(wall_world):
    hits = Camera().cast(wall_world, POSE)
    wall = hits.material == MATERIAL_INDEX["concrete-wall"]
    rows, cols = np.nonzero(wall)
    # by hand: the face spans u in (128 - FX 3/9.9, 128 + FX 3/9.9) = (85.67, 170.33) and v from
    # 64 - FY 0.8/9.9 = 53.97 (top, 0.8 m above the camera) to 64 + FY 1.2/9.9 = 79.05 (the ground);
    # pixel centres sit at +0.5, so columns 86..169 and rows 54..78
    assert (cols.min(), cols.max(), rows.min(), rows.max()) == (86, 169, 54, 78)
    assert wall.sum() == (169 - 86 + 1) * (78 - 54 + 1)
    assert hits.depth[60, 128] == pytest.approx(9.9)
    assert hits.normal[60, 128] == pytest.approx([0.0, -1.0, 0.0])  # the face looks back at the camera
    # the pole: centre u = 128 + FX 2/20 = 141.97, half width FX 0.25/20 = 1.75 px -> columns 140..143
    pole = hits.material == MATERIAL_INDEX["metal-pole"]
    assert sorted(set(np.nonzero(pole)[1])) == [140, 141, 142, 143]
    # the ground below the wall at row 100: depth 1.2 / ((100.5 - 64) / FY) = 4.08 m
    assert hits.depth[100, 20] == pytest.approx(1.2 * FY / 36.5)
    assert hits.material[100, 20] == MATERIAL_INDEX["asphalt"]
    assert hits.material[5, 5] == -1 and np.isinf(hits.depth[5, 5])  # sky


def test_a_wall_shades_the_ground_as_far_as_its_height_over_tan_elevation():
    # sun due ahead at 45 deg: the 2 m wall (faces y = 9.9 .. 10.1) shades the ground 2 m toward the camera
    prims = Primitives.from_rows([(BOX, 0.0, 10.0, np.pi / 2, 3.0, 0.1, 0.0, 2.0, "concrete-wall", 1)])
    sun = np.array([0.0, 1.0, 1.0]) / math.sqrt(2.0)
    ground = np.array([[0.0, 7.8, -1.2], [0.0, 8.0, -1.2], [0.0, 9.5, -1.2], [3.5, 9.0, -1.2]])
    vis = sun_visibility(ground, np.full(4, -1), prims, sun, mount_height=1.2)
    assert vis.tolist() == [1.0, 0.0, 0.0, 1.0]
    # the wall's own sunward face is lit; foliage lets 30 % through
    assert sun_visibility(np.array([[0.0, 10.1, 0.0]]), np.array([0]), prims, sun, 1.2).tolist() == [1.0]
    hedge = Primitives.from_rows([(BOX, 0.0, 10.0, np.pi / 2, 3.0, 0.1, 0.0, 2.0, "foliage", 1)])
    assert sun_visibility(ground[1:2], np.array([-1]), hedge, sun, 1.2) == pytest.approx([0.3])


def test_night_is_darker_than_noon_and_the_seed_fixes_the_bytes(campus_pose):
    world, pose, _ = campus_pose
    cam = Camera(seed=3)
    lum = {}
    for cond in ("noon", "evening", "night"):
        traffic = Traffic(world, cond, 0, ego=pose)
        img = cam.render(world, pose, traffic, cond, frame=5)
        assert img.dtype == np.uint8 and img.shape == (128, 256, 3)
        lum[cond] = _luminance(img)
        again = Camera(seed=3).render(world, pose, traffic, cond, frame=5)
        assert hashlib.sha256(img.tobytes()).digest() == hashlib.sha256(again.tobytes()).digest()
        assert not np.array_equal(img, Camera(seed=4).render(world, pose, traffic, cond, frame=5))
    # stated margins: night below 40 % of noon's mean luminance, evening between them
    assert lum["night"] < 0.4 * lum["noon"]
    assert lum["night"] < lum["evening"] < lum["noon"]
    assert 80 < lum["noon"] < 200


def test_png_round_trip_through_the_layout_path(tmp_path, campus_pose):
    world, pose, _ = campus_pose
    img = Camera().render(world, pose, None, "evening2", frame=0)
    rec = Recording(tmp_path, "test_routes", "evening2", "route00")
    write_png(rec.rgb_path("00000"), img)
    assert rec.rgb_path("00000") == tmp_path / "test_routes/evening2/route00/stereolabs/rgb/00000.png"
    assert np.array_equal(read_png(rec.rgb_path("00000")), img)
    assert np.array_equal(read_png(rec.rgb_path("00000"), bgr=True), img[..., ::-1])
    with pytest.raises(FileNotFoundError, match="camera image not found"):
        read_png(rec.rgb_path("00001"))
    with pytest.raises(ValueError, match="uint8 of shape"):
        write_png(tmp_path / "x.png", img[..., 0])


def test_bad_input_is_refused(wall_world):
    with pytest.raises(ValueError, match="condition must be noon, evening or night"):
        Camera().render(wall_world, POSE, condition="dusk")
    with pytest.raises(ValueError, match="pose must be finite"):
        Camera().cast(wall_world, (0.0, 1.0))
    with pytest.raises(ValueError, match="width and height"):
        CameraConfig(width=3)
    with pytest.raises(ValueError, match="hfov_deg"):
        CameraConfig(hfov_deg=200.0)
    with pytest.raises(ValueError, match="not available with Preset.windows"):
        replace(SIM_PRESETS["samples"], camera=True)


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file() and ".ipclab" not in p.parts}


def test_the_recorder_adds_images_and_changes_no_other_file(tmp_path):
    preset = replace(SIM_PRESETS["tiny"], max_frames=3, train_routes=1, val_routes=0)
    assert "camera" not in preset.to_dict() and replace(preset, camera=True).to_dict()["camera"] is True
    plain = _hashes(record.simulate(preset, tmp_path / "plain", progress=False).root)
    with_camera = _hashes(record.simulate(preset, tmp_path / "rgb", progress=False, camera=True).root)
    images = {k for k in with_camera if "/stereolabs/rgb/" in k}
    assert {k: v for k, v in with_camera.items() if k not in images} == plain
    metas = [k for k in plain if "/meta/" in k]
    assert len(images) == len(metas) == 6 * 3
    assert images == {k.replace("/meta/", "/stereolabs/rgb/").replace(".yml", ".png") for k in metas}
    again = _hashes(record.simulate(preset, tmp_path / "rgb2", progress=False, camera=True).root)
    assert again == with_camera
    night = read_png(tmp_path / "rgb" / next(k for k in sorted(images) if "/night" in k))
    noon = read_png(tmp_path / "rgb" / next(k for k in sorted(images) if "/noon" in k))
    assert _luminance(night) < 0.4 * _luminance(noon)


def test_luma_weighs_the_channels_as_bt601():
    image = np.array([[[255, 255, 255], [100, 0, 0], [0, 100, 0], [0, 0, 100]]], np.uint8)  # (1, 4, 3)
    np.testing.assert_allclose(luma(image), [[255.0, 29.9, 58.7, 11.4]])  # ITU-R BT.601: 0.299, 0.587, 0.114
    with pytest.raises(ValueError, match=r"shape \(H, W, 3\)"):
        luma(image[..., :2])


def test_sensor_noise_is_standard_normal_and_fixed_by_seed_and_frame():
    cam = Camera(seed=2)
    noise = cam.noise(7)
    assert noise.shape == (128, 256, 3) and noise.dtype == np.float32
    # 98,304 deviates: the mean's standard error is 0.0032 and the variance's 0.0045 (2 / n)^0.5
    assert abs(float(noise.mean())) < 0.016 and abs(float(noise.var()) - 1.0) < 0.023
    assert np.array_equal(noise, Camera(seed=2).noise(7))
    other = cam.noise(8)
    assert not np.array_equal(noise, other)
    assert abs(float(np.corrcoef(noise.ravel(), other.ravel())[0, 1])) < 0.02
    assert not np.array_equal(noise, Camera(seed=3).noise(7))


def test_shadow_rays_are_cast_once_per_block_of_one_surface():
    from ipclab.sim.camera_light import _shadow_rays

    # a 4 x 4 image; sunward pixels (flat indices) and their surfaces' prisms (-1: ground)
    pixels = np.array([0, 1, 4, 5, 2, 3, 6, 7, 9, 13])
    prim = np.array([-1, -1, -1, -1, 3, -1, 3, 3, 5, 5])
    ray, leader = _shadow_rays(pixels, prim, 4, 4)
    # block (0, 0) is all ground: pixel 0's ray; block (0, 2): 2, 6, 7 on prism 3 take 2's, 3 (ground) its
    # own; block (2, 0): its first pixel 8 is not sunward, so 9 casts and 13 (same block, same prism) too
    assert pixels[ray].tolist() == [0, 2, 3, 9, 13]
    assert pixels[leader].tolist() == [0, 0, 0, 0, 2, 3, 2, 2, 9, 13]


def test_sensor_image_refuses_noise_of_another_shape():
    from ipclab.sim.camera_light import sensor_image

    with pytest.raises(ValueError, match="noise must have the radiance's shape"):
        sensor_image(np.zeros((4, 4, 3), np.float32), "noon", np.zeros((4, 4), np.float32))
