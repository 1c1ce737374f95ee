"""The camera's frames on disk: 8-bit RGB PNG files (``stereolabs/rgb/<frame>.png``), written fast.

A PNG (ISO/IEC 15948, the W3C PNG specification) is an 8-byte signature and a list of chunks, each its
length, a 4-letter type, the data and a CRC-32 of type and data. A truecolour image needs three: ``IHDR``
(width, height, bit depth 8, colour type 2, compression 0, filter 0, interlace 0), ``IDAT`` (the zlib stream
of the rows, each preceded by its filter byte) and the empty ``IEND``.

[encode_png][ipclab.sim.png.encode_png] gives every row filter 1 (``Sub``: each byte minus the byte of the
same channel one pixel to the left, modulo 256), which a camera's smooth, noisy image compresses well after,
and deflates it with zlib's run-length strategy at level 1. Pillow's encoder at its default level 6, which
tries the five filters on every row, makes files about 1 % smaller and takes about five times as long on
these frames (``benchmarks/bench_camera.py``); the pixels are the same either way, and any PNG reader decodes
them.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import numpy as np

from ipclab._atomic import atomic_write

SIGNATURE = b"\x89PNG\r\n\x1a\n"
FILTER_SUB = 1  # the PNG row filter this encoder uses


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def encode_png(image: np.ndarray) -> bytes:
    """The PNG file of a uint8 RGB image, shape (H, W, 3), as bytes (module docstring: filter ``Sub``,
    zlib level 1 with run-length strategy)."""
    image = np.asarray(image)
    if image.dtype != np.uint8 or image.ndim != 3 or image.shape[2] != 3 or 0 in image.shape:
        raise ValueError(f"image must be uint8 of shape (H, W, 3) with H, W > 0, got {image.dtype} "
                         f"{image.shape}")
    h, w, _ = image.shape
    rows = image.reshape(h, 3 * w)
    raw = np.empty((h, 3 * w + 1), np.uint8)
    raw[:, 0] = FILTER_SUB
    raw[:, 1:4] = rows[:, :3]
    np.subtract(rows[:, 3:], rows[:, :-3], out=raw[:, 4:])  # uint8 arithmetic wraps modulo 256
    deflate = zlib.compressobj(1, zlib.DEFLATED, 15, 9, zlib.Z_RLE)
    stream = deflate.compress(raw.tobytes()) + deflate.flush()
    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return SIGNATURE + _chunk(b"IHDR", header) + _chunk(b"IDAT", stream) + _chunk(b"IEND", b"")


def write_png(path: str | Path, image: np.ndarray) -> None:
    """Write a uint8 RGB image (H, W, 3) as a PNG file, atomically
    ([encode_png][ipclab.sim.png.encode_png]; a camera frame: ``stereolabs/rgb``)."""
    data = encode_png(image)
    with atomic_write(Path(path), "wb") as f:
        f.write(data)


def read_png(path: str | Path, bgr: bool = False) -> np.ndarray:
    """Read a camera frame as uint8 (H, W, 3): RGB, or BGR (OpenCV's order, which the authors' code reads).

    Parameters
    ----------
    path : str or Path
        A PNG file (``stereolabs/rgb/<frame>.png``); any image Pillow reads is converted to RGB.
    bgr : bool
        Give the channels in BGR order.

    Returns
    -------
    ndarray, shape (H, W, 3), uint8

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ValueError
        If it is not a readable image (truncated, corrupt, not an image), as ``<path>: ...``: Pillow's own
        messages (``image file is truncated``) do not name the file.
    """
    from PIL import Image  # Pillow comes with matplotlib

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"camera image not found: {path}")
    with open(path, "rb") as handle:  # a PermissionError names the file as it is
        try:
            with Image.open(handle) as im:
                rgb = np.asarray(im.convert("RGB"))
        except (OSError, SyntaxError, ValueError, struct.error, zlib.error,
                Image.DecompressionBombError) as exc:  # what Pillow raises on damaged data
            reason = ("no image format recognised" if isinstance(exc, Image.UnidentifiedImageError)
                      else str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__)
            raise ValueError(f"{path}: not a readable camera image, expected a PNG file "
                             f"({path.stat().st_size} bytes; {reason})") from exc
    return np.ascontiguousarray(rgb[..., ::-1]) if bgr else rgb
