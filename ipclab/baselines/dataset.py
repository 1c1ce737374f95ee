"""Training samples of the camera-LiDAR baselines (TransFuser and late fusion) from the published layout
([Conventions: layout][conventions-layout]), as the DeepIPCv2 authors' code builds them.

One sample per recorded frame that has 4 s of future:

- ``image``: the front camera frame ``stereolabs/rgb/<frame>.png``, (3, 128, 256) float32, **BGR** and
  0-255, as OpenCV reads it in the authors' code (the normalisation is inside the model:
  [normalize_image][ipclab.baselines.parts.normalize_image]). A frame of another size (the ZED's 1280 x 720)
  is resized to 256 x 128 by nearest neighbour with OpenCV's rule, as the authors do;
- ``lidar``: the authors' 2-bin histogram of the scan, (2, 128, 256)
  ([histogram_bev][ipclab.perception.projection.histogram_bev] with
  [HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors]);
- ``velocity``: |w_l|, |w_r|, the rear wheels' angular speeds [rad/s], unnormalised;
- ``rp1``, ``rp2``: the next two route points in the ego frame [m], exactly as
  [DrivingDataset][ipclab.dataset.driving.DrivingDataset] computes them
  ([index_recording][ipclab.dataset.driving.index_recording]);
- ``waypoints``: the ground truth, the odometry positions 4, 8, 12 and 16 frames later (1, 2, 3 and 4 s at
  4 Hz) in the current ego frame ([waypoint_targets][ipclab.dataset.driving.waypoint_targets]); the last 16
  frames of each recording have no sample and are counted in ``skipped``.

Nothing is cached: a scan's histogram costs about 1 ms on one core (reading the PCD and binning it; a
cached one would still cost a third of that to load), and a whole sample, PNG decode included, about 2 ms,
a tenth of a lite training step (15-21 ms a sample on one core). The index (route points, ground truth) is
read from the meta files when the dataset is built, about 0.4 ms a frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset
from tqdm.auto import tqdm

from ipclab.dataset.driving import Sample, index_recording, resolve_split
from ipclab.dataset.layout import list_recordings
from ipclab.perception.projection import HistogramConfig, histogram_bev
from ipclab.perception.scans import load_scan
from ipclab.sim.png import read_png

BASELINE_OFFSETS = (4, 8, 12, 16)  # frames ahead of the 4 waypoints: 1, 2, 3, 4 s at 4 frames/s
IMAGE_SIZE = (128, 256)  # (H, W) of the camera input: the ZED frame resized to 256 x 128, no crop
RGB_FOLDER = Path("stereolabs") / "rgb"


def resize_nearest(image: np.ndarray, size: tuple[int, int] = IMAGE_SIZE) -> np.ndarray:
    """Nearest-neighbour resize as OpenCV's ``cv2.resize(..., interpolation=cv2.INTER_NEAREST)`` does it.

    Destination pixel (r, c) takes source pixel (floor(r H_in / H), floor(c W_in / W)) (OpenCV's rule: not
    the pixel centres). A frame already of ``size`` is returned as it is.

    Parameters
    ----------
    image : ndarray, shape (H_in, W_in, C)
    size : (int, int)
        (H, W) wanted; (128, 256) by default.

    Returns
    -------
    ndarray, shape (H, W, C), the dtype of ``image``
    """
    if image.ndim != 3:
        raise ValueError(f"image must have shape (H, W, C), got {image.shape}")
    h_in, w_in = image.shape[:2]
    if (h_in, w_in) == tuple(size):
        return image
    rows = np.minimum((np.arange(size[0]) * (h_in / size[0])).astype(np.int64), h_in - 1)
    cols = np.minimum((np.arange(size[1]) * (w_in / size[1])).astype(np.int64), w_in - 1)
    return image[rows[:, None], cols[None, :]]


def image_input(image: np.ndarray, size: tuple[int, int] = IMAGE_SIZE) -> np.ndarray:
    """A camera frame as the baselines read it: BGR, (3, H, W) float32, 0-255.

    What [BaselineDataset.image][ipclab.baselines.dataset.BaselineDataset.image] makes of the frame's PNG
    (which holds the RGB frame losslessly) and [BaselineDriver][ipclab.baselines.driver.BaselineDriver] of the
    rendered frame: channels reversed to OpenCV's BGR, resized by
    [resize_nearest][ipclab.baselines.dataset.resize_nearest] if it is not (H, W) already, channels first.

    Parameters
    ----------
    image : ndarray, shape (H_in, W_in, 3), uint8
        RGB frame ([Camera.render][ipclab.sim.camera.Camera.render]).
    size : (int, int)
        (H, W) of the network's input; (128, 256).

    Returns
    -------
    ndarray, shape (3, H, W), float32
    """
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
        raise ValueError(f"image must be a uint8 RGB frame of shape (H, W, 3), got {image.dtype} "
                         f"{image.shape}")
    bgr = resize_nearest(image[..., ::-1], size)
    return np.ascontiguousarray(bgr.transpose(2, 0, 1), dtype=np.float32)



class BaselineDataset(Dataset):
    """PyTorch dataset of TransFuser / late-fusion samples over one split of the published layout.

    Parameters
    ----------
    root : str or Path
        Dataset root holding ``train_routes/``, ``val_routes/``, ``test_routes/``; every recording needs its
        ``stereolabs/rgb/<frame>.png`` camera frames (``ipclab simulate --camera`` writes them).
    split : {"train", "val", "test"} or a split folder name
        Which split to read.
    histogram : HistogramConfig, optional
        LiDAR grid; [HistogramConfig.authors][ipclab.perception.projection.HistogramConfig.authors] when
        ``None``.
    progress : bool
        Show a tqdm bar while indexing.

    Attributes
    ----------
    samples : list of Sample
        One per item, in record order within each recording.
    skipped : int
        Frames left out because fewer than 16 frames (4 s) follow them in their recording.
    rp1, rp2 : ndarray, shape (N, 2)
        Route points in the ego frame [m].
    waypoints : ndarray, shape (N, 4, 2)
        Ground truth 1, 2, 3, 4 s ahead in the ego frame [m].
    wheels : ndarray, shape (N, 2)
        Recorded wheel angular speeds (left, right) [rad/s], signed.
    steering, throttle : ndarray, shape (N,)
        The recorded controls (for the test metric).

    Items are dicts of tensors: ``image`` (3, 128, 256) and ``lidar`` (2, 128, 256) float32; ``velocity``,
    ``rp1``, ``rp2`` (2,); ``waypoints`` (4, 2); ``steering``, ``throttle`` float32 scalars; ``index`` int64.

    Raises
    ------
    FileNotFoundError
        A recording without ``stereolabs/rgb`` (one line naming it), or a frame without its scan or image.
    ValueError
        No recordings in the split, or none long enough for a sample.
    """

    def __init__(self, root: str | Path, split: str = "train", histogram: HistogramConfig | None = None,
                 progress: bool = True) -> None:
        self.root, self.split = Path(root), resolve_split(split)
        self.histogram = histogram if histogram is not None else HistogramConfig.authors()
        self.recordings = list_recordings(self.root, [self.split])
        if not self.recordings:
            raise ValueError(f"no recordings under {self.root / self.split} "
                             "(expected <split>/<condition>/<route>/meta/*.yml)")
        for rec in self.recordings:
            if not (rec.path / RGB_FOLDER).is_dir():
                raise FileNotFoundError(f"{rec.path / RGB_FOLDER}: no camera folder; the camera baselines "
                                        "need the front camera's images: record with `ipclab simulate "
                                        "--camera`")
        parts = [index_recording(r, offsets=BASELINE_OFFSETS)
                 for r in tqdm(self.recordings, desc=f"indexing {self.split}", disable=not progress,
                               leave=False)]
        self.samples = [Sample(r, f, i)
                        for r, p in zip(self.recordings, parts) for i, f in enumerate(p.frames)]
        if not self.samples:
            raise ValueError(f"{self.root / self.split}: every recording is shorter than "
                             f"{max(BASELINE_OFFSETS) + 1} frames, so no sample has 4 s of ground truth")
        self.skipped = sum(p.skipped for p in parts)
        for name in ("rp1", "rp2", "waypoints", "wheels", "steering", "throttle"):
            setattr(self, name, np.concatenate([getattr(p, name) for p in parts]))
        for sample in self.samples:  # fail now, not in the middle of an epoch
            rec = sample.recording
            for path in (rec.pcd_path(sample.frame), rec.rgb_path(sample.frame)):
                if not path.is_file():
                    raise FileNotFoundError(f"{rec}: frame {sample.frame} has meta but no "
                                            f"{path.relative_to(rec.path)}")

    def __len__(self) -> int:
        return len(self.samples)

    def image(self, index: int) -> np.ndarray:
        """Sample ``index``'s camera frame, (3, 128, 256) float32, BGR 0-255."""
        sample = self.samples[index]
        return image_input(read_png(sample.recording.rgb_path(sample.frame)))

    def lidar(self, index: int) -> np.ndarray:
        """Sample ``index``'s 2-bin LiDAR histogram, (2, 128, 256) float32 in [0, 1]."""
        sample = self.samples[index]
        return histogram_bev(load_scan(sample.recording.pcd_path(sample.frame)).points, self.histogram)

    def __getitem__(self, index: int) -> dict[str, torch.Tensor]:
        if not -len(self) <= index < len(self):
            raise IndexError(f"index {index} out of range for a dataset of {len(self)} samples")
        index = int(index) % len(self)
        f32 = torch.float32
        return {"image": torch.from_numpy(self.image(index)), "lidar": torch.from_numpy(self.lidar(index)),
                "velocity": torch.as_tensor(np.abs(self.wheels[index]), dtype=f32),
                "rp1": torch.as_tensor(self.rp1[index], dtype=f32),
                "rp2": torch.as_tensor(self.rp2[index], dtype=f32),
                "waypoints": torch.as_tensor(self.waypoints[index], dtype=f32),
                "steering": torch.as_tensor(self.steering[index], dtype=f32),
                "throttle": torch.as_tensor(self.throttle[index], dtype=f32),
                "index": torch.as_tensor(index, dtype=torch.int64)}

    def __repr__(self) -> str:
        return (f"BaselineDataset({self.root}, split={self.split!r}: {len(self)} samples from "
                f"{len(self.recordings)} recordings, {self.skipped} skipped)")
