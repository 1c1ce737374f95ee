"""Perception: a LiDAR scan, its 20 classes, and the two views DeepIPCv2 reads (paper Sec. III-A, Eq. 1-6;
notebook 01).

The modules, in the order they build on each other:

- [ipclab.perception.classes][]: the 20 SemanticKITTI learning classes, their names, colours and raw ids;
- [ipclab.perception.scans][]: scans and labels on disk (PCD, KITTI ``.bin``/``.label``, lidseg ``.npy``),
  and the sensor-to-ego frame change;
- [ipclab.perception.projection][]: the bird's-eye and front views (Eq. 1-6) and TransFuser's two-bin
  histogram;
- [ipclab.perception.synthetic_street][]: a small street ray-cast with the HDL-32E's 32 lasers, the source
  of the bundled scans.

Where a scan's classes come from in a data set (the recorded ones or PolarNet's) is
[ipclab.dataset.labels][]; PolarNet itself is [ipclab.polarnet][].

```python
from ipclab.perception import load_scan, project_views

scan = load_scan("data_samples/scans/scan_000.pcd")  # ego frame: x right, y forward, z up [m]
front, bev = project_views(scan.points, scan.classes, inputs="segdep")  # (21, 64, 512), (21, 128, 256)
```
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "CLASS_COLORS": "classes", "CLASS_NAMES": "classes", "NUM_CLASSES": "classes", "raw_to_class": "classes",
    "bev_indices": "projection", "class_image": "projection", "front_indices": "projection",
    "HDL32E_ELEVATIONS_DEG": "projection", "histogram_bev": "projection", "HistogramConfig": "projection",
    "INPUT_SETS": "projection", "project_bev": "projection", "project_front": "projection",
    "project_views": "projection", "ProjectionConfig": "projection", "VIEWS": "projection",
    "ego_to_kitti": "scans", "kitti_to_ego": "scans", "load_scan": "scans", "read_lidseg": "scans",
    "read_pcd": "scans", "write_pcd": "scans",
    "LIDAR_HEIGHT": "synthetic_street", "scan_street": "synthetic_street",
})
