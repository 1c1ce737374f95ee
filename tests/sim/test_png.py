"""The camera frames' PNG writer (ipclab.sim.png): the file layout of the PNG specification by hand, the Sub
filter by hand, and a decoder (Pillow's) reading back the very pixels, of a rendered frame too."""

from __future__ import annotations

import io
import struct
import zlib

import numpy as np
import pytest
from PIL import Image

from ipclab.sim.camera import Camera
from ipclab.sim.png import SIGNATURE, encode_png, read_png, write_png
from ipclab.sim.world import World


def _chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    assert data[:8] == SIGNATURE
    out, at = [], 8
    while at < len(data):
        (n,) = struct.unpack(">I", data[at:at + 4])
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + n]
        (crc,) = struct.unpack(">I", data[at + 8 + n:at + 12 + n])
        assert crc == zlib.crc32(kind + body)
        out.append((kind, body))
        at += 12 + n
    return out


def test_the_file_is_the_three_chunks_the_specification_needs():
    data = encode_png(np.zeros((3, 5, 3), np.uint8))
    assert data[:8] == b"\x89PNG\r\n\x1a\n"  # the PNG signature
    assert [k for k, _ in _chunks(data)] == [b"IHDR", b"IDAT", b"IEND"]
    header = _chunks(data)[0][1]
    assert struct.unpack(">IIBBBBB", header) == (5, 3, 8, 2, 0, 0, 0)  # 5 x 3, 8-bit truecolour
    assert data[-12:] == bytes.fromhex("0000000049454e44ae426082")  # the empty IEND chunk, its CRC known


def test_rows_carry_the_sub_filter_computed_by_hand():
    image = np.array([[[10, 20, 30], [15, 10, 40]], [[0, 0, 0], [255, 1, 2]]], np.uint8)  # 2 x 2
    raw = zlib.decompress(_chunks(encode_png(image))[1][1])
    # per row: filter byte 1, the first pixel as is, then each byte minus the one 3 bytes left, mod 256
    assert list(raw) == [1, 10, 20, 30, 5, 246, 10,
                         1, 0, 0, 0, 255, 1, 2]


def test_a_decoder_reads_back_the_pixels(tmp_path):
    rng = np.random.default_rng(0)
    noise = rng.integers(0, 256, (37, 53, 3), dtype=np.uint8)
    assert np.array_equal(np.asarray(Image.open(io.BytesIO(encode_png(noise)))), noise)
    world = World.generate("train_val", 0)
    route = world.make_routes(1, 60.0, seed=0)[0]
    frame = Camera(seed=1).render(world, (*route.xy[10], route.headings[10]), None, "evening", 0)
    write_png(tmp_path / "f.png", frame)
    assert np.array_equal(read_png(tmp_path / "f.png"), frame)
    with Image.open(tmp_path / "f.png") as im:
        assert im.format == "PNG" and im.mode == "RGB" and im.size == (256, 128)
    assert encode_png(frame) == (tmp_path / "f.png").read_bytes()  # the same image, the same bytes


@pytest.mark.parametrize("bad", [np.zeros((4, 4), np.uint8), np.zeros((4, 4, 3), np.float32),
                                 np.zeros((4, 4, 4), np.uint8), np.zeros((0, 4, 3), np.uint8)])
def test_bad_images_are_refused_in_one_line(tmp_path, bad):
    with pytest.raises(ValueError, match=r"uint8 of shape \(H, W, 3\)"):
        write_png(tmp_path / "x.png", bad)
    assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("cut", ["half", "signature only", "empty", "not a png"])
def test_a_damaged_frame_is_refused_by_its_file_name(tmp_path, cut):
    data = encode_png(np.random.default_rng(0).integers(0, 256, (40, 60, 3), dtype=np.uint8))
    damaged = {"half": data[:len(data) // 2], "signature only": data[:8], "empty": b"",
               "not a png": b"GIF89a, or anything else"}[cut]
    path = tmp_path / "00007.png"
    path.write_bytes(damaged)
    with pytest.raises(ValueError, match="not a readable camera image") as caught:
        read_png(path)
    assert str(caught.value).startswith(f"{path}: ") and f"({len(damaged)} bytes; " in str(caught.value)
    if cut == "half":
        assert "image file is truncated" in str(caught.value)  # Pillow's reason, kept
