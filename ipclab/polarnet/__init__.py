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
from ipclab.io import read_pcd
from ipclab.polarnet import Segmenter

segmenter = Segmenter.from_checkpoint("checkpoints/polarnet_lite.pt")
classes = segmenter(read_pcd("velodyne/lidar/00000.pcd"))  # (N,) learning classes 1..19
```
"""

from ipclab.polarnet.checkpoint import load_polarnet
from ipclab.polarnet.network import PolarNet
from ipclab.polarnet.presets import PolarNetConfig
from ipclab.polarnet.segment import Segmenter, segment_scan
from ipclab.polarnet.voxel import PolarGrid, polar_voxelize

__all__ = ["PolarGrid", "PolarNet", "PolarNetConfig", "Segmenter", "load_polarnet", "polar_voxelize",
           "segment_scan"]
