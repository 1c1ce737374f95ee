"""The 20 SemanticKITTI learning classes: names, colours and the map from raw label ids
([Conventions: classes][conventions-classes]).

DeepIPCv2's segmentation channels are the 20 learning classes of SemanticKITTI (0 = unlabeled, the paper's
"None"). One table holds, per class, its name (``CLASS_NAMES``), the RGB colour ipclab draws it in
(``CLASS_COLORS``, shape (20, 3) uint8) and the raw SemanticKITTI semantic ids that map to it
(``LEARNING_MAP``, exactly SemanticKITTI's learning map; ``LEARNING_MAP_INV`` the other way).
[raw_to_class][ipclab.perception.classes.raw_to_class] and
[class_to_raw][ipclab.perception.classes.class_to_raw] apply the maps to arrays.

The file formats that carry these labels (``.label``, lidseg ``.npy``) are read and written by
[ipclab.perception.scans][].
"""

from __future__ import annotations

import numpy as np

NUM_CLASSES = 20  # SemanticKITTI learning classes, 0 = unlabeled (the paper's "None")

# One line per learning class (docs: Conventions, learning classes): name, RGB colour, raw SemanticKITTI ids
# that map to it.
# Colours chosen for ipclab: vehicles in blues, people in reds, drivable ground in purples and pinks, natural
# surfaces in greens and olive, structures in oranges and browns, thin vertical things in yellow; unlabeled
# is a mid grey so it stays visible on a black background.
_CLASS_TABLE = (
    ("unlabeled", (128, 128, 128), (0, 1, 52, 99)),  # grey
    ("car", (40, 110, 240), (10, 252)),  # blue
    ("bicycle", (120, 220, 250), (11,)),  # sky blue
    ("motorcycle", (40, 60, 160), (15,)),  # navy
    ("truck", (90, 40, 190), (18, 258)),  # indigo
    ("other-vehicle", (140, 120, 255), (13, 16, 20, 256, 257, 259)),  # lavender
    ("person", (240, 40, 40), (30, 254)),  # red
    ("bicyclist", (250, 60, 200), (31, 253)),  # magenta
    ("motorcyclist", (160, 40, 100), (32, 255)),  # plum
    ("road", (150, 60, 160), (40, 60)),  # purple
    ("parking", (245, 160, 240), (44,)),  # light pink
    ("sidewalk", (225, 90, 140), (48,)),  # rose
    ("other-ground", (120, 20, 60), (49,)),  # maroon
    ("building", (240, 160, 40), (50,)),  # orange
    ("fence", (170, 120, 70), (51,)),  # tan
    ("vegetation", (40, 170, 60), (70,)),  # green
    ("trunk", (110, 60, 20), (71,)),  # dark brown
    ("terrain", (170, 200, 90), (72,)),  # olive
    ("pole", (250, 240, 80), (80,)),  # yellow
    ("traffic-sign", (250, 80, 0), (81,)),  # red-orange
)
CLASS_NAMES: tuple[str, ...] = tuple(name for name, _, _ in _CLASS_TABLE)
CLASS_COLORS = np.array([colour for _, colour, _ in _CLASS_TABLE], dtype=np.uint8)  # (20, 3) RGB
# Raw SemanticKITTI semantic id -> learning class (exactly SemanticKITTI's learning map).
LEARNING_MAP: dict[int, int] = {raw: c for c, (_, _, raws) in enumerate(_CLASS_TABLE) for raw in raws}

# Learning class -> raw id for writing .label files (the inverse map in docs: Conventions, learning classes;
# plus 0 -> 0 for unlabeled points).
LEARNING_MAP_INV: dict[int, int] = {
    0: 0, 1: 10, 2: 11, 3: 15, 4: 18, 5: 20, 6: 30, 7: 31, 8: 32, 9: 40, 10: 44,
    11: 48, 12: 49, 13: 50, 14: 51, 15: 70, 16: 71, 17: 72, 18: 80, 19: 81,
}  # fmt: skip

_RAW_TO_CLASS = np.zeros(max(LEARNING_MAP) + 1, dtype=np.int64)
_RAW_TO_CLASS[list(LEARNING_MAP)] = list(LEARNING_MAP.values())
_CLASS_TO_RAW = np.array([LEARNING_MAP_INV[c] for c in range(NUM_CLASSES)], dtype=np.uint32)


def raw_to_class(raw: np.ndarray) -> np.ndarray:
    """Map raw SemanticKITTI semantic ids to learning classes through ``LEARNING_MAP``.

    Parameters
    ----------
    raw : array_like of int, any shape
        Raw semantic ids (the low 16 bits of a ``.label`` entry).

    Returns
    -------
    ndarray of int64, same shape
        Learning classes 0..19; ids not in the map (including negative ones) become 0, unlabeled.
    """
    raw = np.asarray(raw)
    if raw.dtype.kind not in "iu":
        raise ValueError(f"raw labels must be integers, got dtype {raw.dtype}")
    raw = raw.astype(np.int64, copy=False)
    out = np.zeros(raw.shape, dtype=np.int64)
    known = (raw >= 0) & (raw < len(_RAW_TO_CLASS))
    out[known] = _RAW_TO_CLASS[raw[known]]
    return out


def class_to_raw(classes: np.ndarray) -> np.ndarray:
    """Map learning classes 0..19 to raw SemanticKITTI ids through ``LEARNING_MAP_INV``.

    Parameters
    ----------
    classes : array_like of int, any shape
        Learning classes; each must lie in 0..19.

    Returns
    -------
    ndarray of uint32, same shape
    """
    classes = check_classes(np.asarray(classes), "classes")
    return _CLASS_TO_RAW[classes]


def check_classes(classes: np.ndarray, what: str) -> np.ndarray:
    """``classes`` (any shape) as int64 if they are learning classes 0..19; else a ValueError naming
    ``what``."""
    if classes.dtype.kind not in "iu":
        raise ValueError(f"{what} must be integers 0..{NUM_CLASSES - 1}, got dtype {classes.dtype}")
    if classes.size and (classes.min() < 0 or classes.max() >= NUM_CLASSES):
        bad = classes[(classes < 0) | (classes >= NUM_CLASSES)][0]
        raise ValueError(f"{what} must lie in 0..{NUM_CLASSES - 1}, got {int(bad)}")
    return classes.astype(np.int64, copy=False)
