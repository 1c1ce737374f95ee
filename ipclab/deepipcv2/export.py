"""DeepIPCv2's deployment network as an ONNX file, and a runner that drives it through ONNX Runtime.

What is exported is the network a vehicle runs (paper Fig. 2-3, Eq. 7): the
[fuse_for_inference][ipclab.deepipcv2.network.fuse_for_inference] copy of a trained model, in eval mode with
BatchNorm folded into the convolutions. The graph has a dynamic batch axis and these inputs and outputs (a
single-view model lacks the other view's input):

| name | shape | type | meaning |
|---|---|---|---|
| ``front`` | (B, C, 64, 512) | float32 | front-view projection |
| ``bev`` | (B, C, 128, 256) | float32 | bird's-eye-view projection |
| ``rp1``, ``rp2`` | (B, 2) | float32 | next two route points, ego frame [m] |
| ``wheels`` | (B, 2) | float32 | wheel angular speeds (w_l, w_r) [rad/s] |
| ``command`` | (B,) | int64 | 0 straight, 1 left, 2 right |
| ``waypoints`` | (B, 3, 2) | float32 | waypoints 1, 2, 3 s ahead, ego frame [m] |
| ``steering``, ``throttle`` | (B,) | float32 | the command MLP's 2 o0 - 1 and o1 |

The file's ``metadata_props`` say what it is: ``ipclab.deepipcv2.network`` (JSON), and for a checkpoint's
export ``ipclab.checkpoint_sha256``, ``ipclab.loss_weights``, ``ipclab.projection_config`` and
``ipclab.epoch``; [read_metadata][ipclab.deepipcv2.export.read_metadata] reads them back.

The exporter is PyTorch's TorchScript tracer (``torch.onnx.export(..., dynamo=False)``), opset 18
(``OPSET``). It records [DeepIPCv2.forward][ipclab.deepipcv2.network.DeepIPCv2.forward] itself, so
there is one definition of the network: the input checks run on the example batch and stay out of the graph.
The torch.export-based exporter (the default since torch 2.9) refuses that forward, because its checks
branch on tensor values (``bool(torch.isfinite(x).all())``), and would need a second, unchecked copy of the
network plus ``onnxscript``; the tracer has been in every torch 2 release (PyTorch has marked
it deprecated since 2.9 and still ships it in 2.13; its notice is silenced here). Every export is checked
against PyTorch on a random batch of 3: no output may differ by more than 1e-5 (``TOLERANCE``).

onnx and onnxruntime are the optional extra ``onnx`` (``pip install "ipclab[onnx]"``) and load only when
used.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import io
import json
import os
import warnings
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

import ipclab
from ipclab._atomic import atomic_write
from ipclab.deepipcv2.network import DeepIPCv2, DeepIPCv2Config, DeepIPCv2Output, fuse_for_inference

OPSET = 18  # ONNX opset: onnxruntime >= 1.14 runs it; torch.export's default too, should ipclab move there
TOLERANCE = 1e-5  # largest |ONNX Runtime - PyTorch| allowed on any output (float32 rounding is about 1e-6)
CHECK_BATCH = 3  # random samples an export is checked on (not the traced example's batch of 2)
EXTRA = 'the optional extra "onnx" (pip install "ipclab[onnx]")'
FORMAT = "ipclab.deepipcv2.onnx"  # the value of metadata "ipclab.format"
ROUTE_INPUTS = ("rp1", "rp2", "wheels", "command")
OUTPUT_NAMES = ("waypoints", "steering", "throttle")
JSON_KEYS = ("ipclab.deepipcv2.network", "ipclab.projection_config", "ipclab.loss_weights", "ipclab.epoch",
             "ipclab.opset", "ipclab.inputs", "ipclab.outputs")  # metadata values stored as JSON


def require(module: str) -> Any:
    """Import ``onnx`` or ``onnxruntime``; a missing one raises ``ModuleNotFoundError`` naming the extra."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        raise ModuleNotFoundError(f"{module} is not installed: it comes with {EXTRA}", name=module) from exc


def input_names(config: DeepIPCv2Config) -> tuple[str, ...]:
    """The graph's input names for ``config``: its views in ``config.view_names`` order, then the route."""
    return (*config.view_names, *ROUTE_INPUTS)


def io_description(config: DeepIPCv2Config) -> dict[str, list[dict[str, Any]]]:
    """Name, shape (``"B"`` for the batch axis), type and meaning of every input and output."""
    shapes = {"front": ["B", config.in_channels, *config.front_size],
              "bev": ["B", config.in_channels, *config.bev_size], "rp1": ["B", 2], "rp2": ["B", 2],
              "wheels": ["B", 2], "command": ["B"], "waypoints": ["B", config.num_waypoints, 2],
              "steering": ["B"], "throttle": ["B"]}
    meaning = {"front": "front-view projection", "bev": "bird's-eye-view projection",
               "rp1": "route point 1, ego frame [m]", "rp2": "route point 2, ego frame [m]",
               "wheels": "wheel speeds (w_l, w_r) [rad/s]", "command": "0 straight, 1 left, 2 right",
               "waypoints": "waypoints 1, 2, 3 s ahead, ego frame [m]", "steering": "2 o0 - 1, positive left",
               "throttle": "o1"}

    def entry(name: str) -> dict[str, Any]:
        dtype = "int64" if name == "command" else "float32"
        return {"name": name, "shape": shapes[name], "type": dtype, "meaning": meaning[name]}

    return {"inputs": [entry(n) for n in input_names(config)], "outputs": [entry(n) for n in OUTPUT_NAMES]}


class _Graph(nn.Module):
    """The forward with only the used views as inputs and a plain tuple out: what the tracer records."""

    def __init__(self, model: DeepIPCv2) -> None:
        super().__init__()
        self.model = model
        self.views = model.config.view_names

    def forward(self, *inputs: torch.Tensor) -> tuple[torch.Tensor, ...]:
        views = dict(zip(self.views, inputs))
        return tuple(self.model(views.get("front"), views.get("bev"), *inputs[len(self.views):]))


def example_inputs(config: DeepIPCv2Config, batch: int, seed: int = 0) -> tuple[torch.Tensor | None, ...]:
    """Random forward arguments (front, bev, rp1, rp2, wheels, command); None for a view ``config`` lacks.

    Views are 5% ones, route points within 20 m, wheel speeds 0..8 rad/s, commands cycling 0, 1, 2.
    """
    g = torch.Generator().manual_seed(seed)
    c = config.in_channels
    front = (torch.rand(batch, c, *config.front_size, generator=g) < 0.05).float()
    bev = (torch.rand(batch, c, *config.bev_size, generator=g) < 0.05).float()
    route = [20 * torch.rand(batch, 2, generator=g) - 10 for _ in range(2)]
    wheels = 8 * torch.rand(batch, 2, generator=g)
    command = torch.arange(batch) % config.num_commands
    views = config.view_names
    return (front if "front" in views else None, bev if "bev" in views else None, *route, wheels, command)


def export_onnx(model: DeepIPCv2, metadata: Mapping[str, Any] | None = None, opset: int = OPSET,
                check: bool = True) -> bytes:
    """The deployment network of ``model`` as a serialized ONNX model (see the module docstring).

    Parameters
    ----------
    model : DeepIPCv2
        A trained network; it is exported through
        [fuse_for_inference][ipclab.deepipcv2.network.fuse_for_inference] (on the CPU) unless it is such a
        copy already. ``model`` itself is left as it is.
    metadata : mapping, optional
        More ``metadata_props``: ``str`` values as they are, others as JSON.
    opset : int
        ONNX opset version.
    check : bool
        Run the graph with ONNX Runtime on a random batch of 3 and raise ``RuntimeError`` when an output
        differs from PyTorch's by more than ``TOLERANCE`` (1e-5).

    Returns
    -------
    bytes
        The ``.onnx`` file's content.
    """
    if not isinstance(model, DeepIPCv2):
        raise TypeError(f"model must be a DeepIPCv2, got {type(model).__name__}")
    onnx = require("onnx")
    if check:
        require("onnxruntime")
    deployed = fuse_for_inference(model).cpu()  # a copy (of a fused copy too): ``model`` stays where it is
    config = deployed.config
    names = input_names(config)
    example = tuple(x for x in example_inputs(config, 2) if x is not None)
    kwargs: dict[str, Any] = {"input_names": list(names), "output_names": list(OUTPUT_NAMES),
                              "dynamic_axes": {n: {0: "batch"} for n in (*names, *OUTPUT_NAMES)},
                              "opset_version": opset, "do_constant_folding": True}
    if "dynamo" in inspect.signature(torch.onnx.export).parameters:  # torch >= 2.5
        kwargs["dynamo"] = False  # the tracer, on purpose: see the module docstring
    buffer = io.BytesIO()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", torch.jit.TracerWarning)  # the input checks, left out of the graph
        warnings.simplefilter("ignore", DeprecationWarning)  # the TorchScript exporter's notice
        warnings.filterwarnings("ignore", message=".*advanced indexing.*")  # the command MLP's gather
        torch.onnx.export(_Graph(deployed).eval(), example, buffer, **kwargs)
    graph = onnx.load_from_string(buffer.getvalue())
    props = {"ipclab.format": FORMAT, "ipclab.version": ipclab.__version__, "ipclab.opset": opset,
             "ipclab.exporter": f"torch {torch.__version__} torch.onnx.export (TorchScript tracer)",
             "ipclab.network": "ipclab.deepipcv2.network.fuse_for_inference: eval mode, BatchNorm folded",
             "ipclab.deepipcv2.network": config.to_dict()}
    props.update({f"ipclab.{k}": v for k, v in io_description(config).items()})
    props.update(metadata or {})
    for key, value in props.items():
        entry = graph.metadata_props.add()
        entry.key, entry.value = key, value if isinstance(value, str) else json.dumps(value)
    graph.doc_string = f"DeepIPCv2 deployment network (ipclab {ipclab.__version__}); see metadata_props"
    onnx.checker.check_model(graph)
    data = graph.SerializeToString()
    if check:
        deviation = max_deviation(deployed, OnnxRunner(data))
        if not deviation <= TOLERANCE:
            raise RuntimeError(f"the exported graph differs from PyTorch by {deviation:.2e} "
                               f"(more than {TOLERANCE:.0e}); please report this with your torch version")
    return data


def max_deviation(model: DeepIPCv2, runner: OnnxRunner, batch: int = CHECK_BATCH, seed: int = 1) -> float:
    """Largest |ONNX Runtime - PyTorch| over all outputs on a random batch
    ([example_inputs][ipclab.deepipcv2.export.example_inputs]); ``model`` runs as it is (give it in eval mode
    or fused), under ``torch.inference_mode``."""
    args = example_inputs(model.config, batch, seed)
    device = next(model.parameters()).device
    with torch.inference_mode():
        ref = model(*(None if a is None else a.to(device) for a in args))
    out = runner(*args)
    return max(float((r.cpu() - o).abs().max()) for r, o in zip(ref, out))


def check_output(path: str | Path, overwrite: bool = False) -> Path:
    """``path`` if an ``.onnx`` file may be written there, else the error a user should see.

    Raises ``ValueError`` for another suffix, ``FileExistsError`` for an existing file (unless ``overwrite``),
    ``IsADirectoryError`` for a folder, ``NotADirectoryError`` when a file stands where a folder must be
    and ``PermissionError`` for a folder that cannot be written.
    """
    path = Path(path)
    if path.suffix.lower() != ".onnx":
        raise ValueError(f"the output must be a .onnx file, got {str(path)!r}")
    if path.is_dir():
        raise IsADirectoryError(f"{path} is a folder, expected a .onnx file name")
    if path.exists() and not overwrite:
        raise FileExistsError(f"{path} exists; pass overwrite=True to replace it")
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise NotADirectoryError(f"cannot write {path}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise PermissionError(f"cannot write {path}: no permission to write in {parent}")
    return path


def export_checkpoint(checkpoint: str | Path, out: str | Path, overwrite: bool = False,
                      opset: int = OPSET) -> Path:
    """Write the deployment network of an ``ipclab train`` checkpoint to ``out`` (atomically).

    The file's metadata holds the checkpoint's file name, SHA-256, epoch, model and projection configs and
    MGN loss weights, besides what [export_onnx][ipclab.deepipcv2.export.export_onnx] stores. ``out`` is
    checked first ([check_output][ipclab.deepipcv2.export.check_output]); an existing file is replaced only
    when ``overwrite``. Returns ``out`` as a Path.
    """
    from ipclab._hash import sha256_file
    from ipclab.deepipcv2.training import load_checkpoint

    out = check_output(out, overwrite)
    require("onnx")
    require("onnxruntime")
    ckpt = load_checkpoint(checkpoint)
    metadata = {"ipclab.runs": Path(checkpoint).name,
                "ipclab.checkpoint_sha256": sha256_file(checkpoint), "ipclab.epoch": ckpt.epoch,
                "ipclab.loss_weights": ckpt.loss_weights.tolist(),
                "ipclab.projection_config": dataclasses.asdict(ckpt.projection)}
    data = export_onnx(ckpt.model, metadata, opset)
    with atomic_write(out) as f:
        f.write(data)
    return out


def read_metadata(source: str | Path | bytes) -> dict[str, Any]:
    """An ONNX file's ``metadata_props`` as a dict, the ``JSON_KEYS`` decoded (``ipclab.deepipcv2.network`` a
    dict, ``ipclab.loss_weights`` a list, ...). ``source`` is a path or the file's bytes."""
    onnx = require("onnx")
    if isinstance(source, bytes):
        graph = onnx.load_from_string(source)
    else:
        if not Path(source).is_file():
            raise FileNotFoundError(f"ONNX file not found: {source}")
        graph = onnx.load(str(source))
    return _decode({p.key: p.value for p in graph.metadata_props})


def _decode(props: Mapping[str, str]) -> dict[str, Any]:
    return {k: json.loads(v) if k in JSON_KEYS else v for k, v in props.items()}


def _array(x: Any, dtype: type | None = np.float32) -> np.ndarray:
    if isinstance(x, torch.Tensor):
        x = x.detach().cpu().numpy()
    return np.ascontiguousarray(x, dtype=dtype)


class OnnxRunner:
    """An exported DeepIPCv2 run by ONNX Runtime on the CPU, called like the model itself.

    Parameters
    ----------
    source : str, Path or bytes
        An ``.onnx`` file written by ``ipclab export`` or [export_onnx][ipclab.deepipcv2.export.export_onnx],
        or its bytes.
    threads : int, optional
        ONNX Runtime's intra-op threads; torch's ``torch.get_num_threads()`` when None.

    Attributes
    ----------
    config : DeepIPCv2Config
        The network's config, from the file's metadata.
    metadata : dict
        The file's metadata ([read_metadata][ipclab.deepipcv2.export.read_metadata]).
    """

    def __init__(self, source: str | Path | bytes, threads: int | None = None) -> None:
        ort = require("onnxruntime")
        if not isinstance(source, bytes):
            if not Path(source).is_file():
                raise FileNotFoundError(f"ONNX file not found: {source}")
            source = str(source)
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads if threads is not None else torch.get_num_threads()
        options.inter_op_num_threads = 1
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        try:
            self.session = ort.InferenceSession(source, options, providers=["CPUExecutionProvider"])
        except Exception as exc:  # onnxruntime's own exception types: not a readable ONNX model
            first = (str(exc).strip().splitlines() or [type(exc).__name__])[0][:200]
            raise ValueError(f"{source if isinstance(source, str) else 'bytes'}: not a readable ONNX model "
                             f"({first})") from exc
        self.metadata = _decode(self.session.get_modelmeta().custom_metadata_map)
        if self.metadata.get("ipclab.format") != FORMAT:
            raise ValueError(f"not an ipclab DeepIPCv2 export (metadata ipclab.format is "
                             f"{self.metadata.get('ipclab.format')!r}, expected {FORMAT!r})")
        self.config = DeepIPCv2Config.from_dict(self.metadata["ipclab.deepipcv2.network"])
        self.input_names = input_names(self.config)

    @classmethod
    def from_model(cls, model: DeepIPCv2, threads: int | None = None) -> OnnxRunner:
        """Export ``model``'s deployment network in memory
        ([export_onnx][ipclab.deepipcv2.export.export_onnx],
        checked against PyTorch) and run that."""
        return cls(export_onnx(model), threads)

    def __call__(self, front: Any, bev: Any, rp1: Any, rp2: Any, wheels: Any,
                 command: Any) -> DeepIPCv2Output:
        """Run the network; arguments and result as
        [DeepIPCv2.forward][ipclab.deepipcv2.network.DeepIPCv2.forward]
        (tensors or arrays in, float32 CPU tensors out). An unused view's argument is ignored."""
        cfg = self.config
        feed = {n: _array(x) for n, x in (("rp1", rp1), ("rp2", rp2), ("wheels", wheels))}
        batch = feed["rp1"].shape[0] if feed["rp1"].ndim == 2 else -1
        for name, x in feed.items():
            if x.ndim != 2 or x.shape != (batch, 2) or batch < 1:
                raise ValueError(f"{name} must have shape (B, 2) with B >= 1 like rp1, got {x.shape}")
            if not np.all(np.isfinite(x)):
                raise ValueError(f"{name} contains NaN or inf: {x.tolist()}")
        cmd = _array(command, None)
        if cmd.shape != (batch,) or not np.issubdtype(cmd.dtype, np.integer):
            raise ValueError(f"command must be integers of shape ({batch},), got {cmd.dtype} {cmd.shape}")
        if np.any((cmd < 0) | (cmd >= cfg.num_commands)):
            raise ValueError(f"command values must be in 0..{cfg.num_commands - 1}, got {cmd.tolist()}")
        feed["command"] = cmd.astype(np.int64)
        for name, x in (("front", front), ("bev", bev)):
            if name not in cfg.view_names:
                continue
            size = cfg.front_size if name == "front" else cfg.bev_size
            expected = (batch, cfg.in_channels, *size)
            view = None if x is None else _array(x)
            if view is None or view.shape != expected:
                got = None if view is None else view.shape
                raise ValueError(f"{name} must have shape {expected} for inputs={cfg.inputs!r}, got {got}")
            if not np.isfinite(view.sum()):
                raise ValueError(f"{name} contains NaN or inf")
            feed[name] = view
        out = self.session.run(list(OUTPUT_NAMES), {n: feed[n] for n in self.input_names})
        return DeepIPCv2Output(*(torch.from_numpy(o) for o in out))
