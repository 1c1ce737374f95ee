"""The data set: the published DeepIPCv2 layout, its checker, and the training samples drawn from it
(paper Sec. III-B; notebooks 05 and 07).

- [ipclab.dataset.layout][]: the layout as published (recordings, frames, meta keys, route files), for
  reading and writing;
- [ipclab.dataset.check][]: validate a data set in that layout, ipclab's or the paper's;
- [ipclab.dataset.labels][]: where a scan's per-point classes come from: the recorded ones, or PolarNet's;
- [ipclab.dataset.driving][]: one training sample per frame (both views, route points, waypoint ground
  truth, the recorded controls) as a PyTorch dataset, ``DrivingDataset``;
- [ipclab.dataset.synthetic][]: a toy data set in the layout, written without the simulator.

The simulated campus that records such data sets is [ipclab.sim][].
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "check_dataset": "check",
    "DrivingDataset": "driving", "Sample": "driving",
    "resolve_labels": "labels",
    "list_recordings": "layout", "Recording": "layout",
    "write_synthetic_dataset": "synthetic",
})
