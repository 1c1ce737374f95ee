"""DeepIPCv2: the network, its multi-task training with MGN, Algorithm 1's controller and the driver, and
the offline metrics (paper Sec. III-A to III-D, Fig. 2-3, Eq. 7-8 and 13-15, Algorithm 1; notebooks 06-08).

- [ipclab.deepipcv2.network][]: the network and its config, ``paper`` and ``lite`` presets (Eq. 7);
- [ipclab.deepipcv2.sparse][]: the encoders' first conv, whose training gradient skips the views' empty
  pixels;
- [ipclab.deepipcv2.mgn][]: the multi-task loss and Modified Gradient Normalization (Eq. 8);
- [ipclab.deepipcv2.training][]: a training run, its options and its checkpoints;
- [ipclab.deepipcv2.distributed][]: the same run on several processes (DistributedDataParallel);
- [ipclab.deepipcv2.blend][]: Algorithm 1's blend of the MLP's and the PIDs' controls, and the rules that
  tell its cases apart (literal, hysteresis, smooth);
- [ipclab.deepipcv2.policy][]: the control policy and ``DeepIPCv2Driver``, a trained network ready to
  drive;
- [ipclab.deepipcv2.export][]: the deployment network as ONNX, and a runner for ONNX Runtime;
- [ipclab.deepipcv2.metrics][]: the offline metrics (Eq. 13-15) and the paper's Tables 3 and 4;
- [ipclab.deepipcv2.evaluate][]: the offline test of a checkpoint, or of the driver.

Names load on first use: ``import ipclab.deepipcv2`` imports no torch until a name that needs it is asked
for.

```python
from ipclab.deepipcv2 import DeepIPCv2Driver

driver = DeepIPCv2Driver.from_checkpoint("checkpoints/seg_both/best.pt", mode="mlp")
driver.set_route(route_lat, route_lon)
out = driver.step(points, classes, lat, lon, heading, wheel_speeds)  # out.steering, out.throttle
```
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "BLEND_KINDS": "blend", "blend_betas": "blend", "Blender": "blend", "BlendRule": "blend",
    "MODES": "blend",
    "evaluate_checkpoint": "evaluate", "evaluate_driver": "evaluate", "replay_driver": "evaluate",
    "export_checkpoint": "export", "OnnxRunner": "export",
    "EvaluationResult": "metrics", "METRICS": "metrics", "PAPER_TABLE3": "metrics", "PAPER_TABLE4": "metrics",
    "MGN": "mgn", "multitask_loss": "mgn", "multitask_losses": "mgn",
    "conv_taps": "network", "DeepIPCv2": "network", "DeepIPCv2Config": "network",
    "fuse_for_inference": "network", "receptive_fields": "network", "shape_trace": "network",
    "SparseInputConv2d": "sparse",
    "ControlPolicy": "policy", "DeepIPCv2Driver": "policy",
    "load_checkpoint": "training", "PLATEAU_PATIENCE": "training", "train": "training",
    "TrainConfig": "training", "Trainer": "training",
})
