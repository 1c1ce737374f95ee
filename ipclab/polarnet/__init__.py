"""PolarNet, the LiDAR segmenter of the DeepIPCv2 paper (Sec. III-A), in plain PyTorch.

DeepIPCv2 never sees true classes: every scan is first segmented by PolarNet (Zhang et al., CVPR 2020) and
the projections are drawn from its predictions. The modules, in the order they depend on each other:

- [ipclab.polarnet.voxel][]: the polar grid and the 9 point features;
- [ipclab.polarnet.presets][]: the released model's size (``paper``) and a CPU-sized ``lite`` one;
- [ipclab.polarnet.network][]: the network (point MLP, per-cell max pool, circular U-Net, height-folded head);
- [ipclab.polarnet.keymap][]: the released ``SemKITTI_PolarSeg.pt`` and its class order;
- [ipclab.polarnet.checkpoint][]: ipclab's checkpoint and weights files;
- [ipclab.polarnet.segment][]: one scan to per-point labels, a whole data set to ``velodyne/lidseg``;
- [ipclab.polarnet.losses][], [ipclab.polarnet.evaluate][], [ipclab.polarnet.train][]: training and scoring;
- [ipclab.polarnet.figures][]: the grid, labels and a confusion matrix drawn.

One call labels a scan read from a PCD (sensor frame, x forward, y left, z up):

```python
from ipclab.perception.scans import read_pcd
from ipclab.polarnet import Segmenter

segmenter = Segmenter.from_checkpoint("checkpoints/polarnet_lite.pt")
classes = segmenter(read_pcd("velodyne/lidar/00000.pcd"))  # (N,) learning classes 1..19
```
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "load_polarnet": "checkpoint",
    "accuracy_by_range": "evaluate", "evaluate_segmenter": "evaluate", "RANGE_EDGES": "evaluate",
    "draw_labels": "figures", "draw_polar_grid": "figures", "plot_confusion": "figures",
    "fold_heights": "network", "PolarNet": "network",
    "PolarNetConfig": "presets",
    "segment_scan": "segment", "Segmenter": "segment",
    "FEATURE_NAMES": "voxel", "polar_voxelize": "voxel", "PolarGrid": "voxel",
})
