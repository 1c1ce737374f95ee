"""Executed copies of the tutorial notebooks, made once and shared by the tests and the docs build.

The notebooks in ``notebooks/`` are committed without outputs. ``tests/test_notebooks.py`` runs each one top
to bottom through ``executed``, which writes the executed copy (outputs and figures included) to
``.cache/notebooks/``; the docs build (``docs_build/hooks.py``) shows that copy. The copy is keyed on
everything its outputs depend on: the notebook itself, ipclab's source, the bundled data and checkpoints, the
committed results, and the versions of Python and of the numerical libraries. A change to any of them makes
a new copy; an unchanged tree reuses it, so a docs rebuild after the tests, or a second test run, executes
nothing.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import sys
import time
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
CACHE = ROOT / ".cache" / "notebooks"
# What a notebook's outputs depend on besides its own cells.
INPUT_DIRS = ("ipclab", "data_samples", "checkpoints", "results")  # notebooks 09 and 12 read results/
PACKAGES = ("numpy", "torch", "matplotlib", "control", "filterpy")
CELL_TIMEOUT_S = 600


def _tree_digest(h: hashlib._Hash, folder: Path) -> None:
    for path in sorted(p for p in folder.rglob("*") if p.is_file()):
        rel = path.relative_to(ROOT).as_posix()
        if "__pycache__" in rel or rel.endswith((".pyc", "last.pt")):
            continue
        h.update(rel.encode())
        h.update(path.read_bytes())


def inputs_digest() -> str:
    """SHA-256 (hex) over ipclab's source, the bundled data and checkpoints, the committed results and the
    library versions."""
    h = hashlib.sha256()
    for name in INPUT_DIRS:
        _tree_digest(h, ROOT / name)
    h.update(sys.version.encode())
    for package in PACKAGES:
        try:
            h.update(f"{package}=={metadata.version(package)}".encode())
        except metadata.PackageNotFoundError:
            h.update(f"{package} missing".encode())
    return h.hexdigest()


def cache_path(notebook: Path, digest: str | None = None) -> Path:
    """Where the executed copy of ``notebook`` lives for the current inputs."""
    h = hashlib.sha256(Path(notebook).read_bytes())
    h.update((digest or inputs_digest()).encode())
    return CACHE / f"{Path(notebook).stem}-{h.hexdigest()[:16]}" / Path(notebook).name


def executed(notebook: str | Path, digest: str | None = None) -> Path:
    """The executed copy of ``notebook``: from the cache, or made now by running every cell in order.

    Parameters
    ----------
    notebook
        Path of a committed, output-free notebook.
    digest
        ``inputs_digest()``, when the caller already has it.

    Returns
    -------
    Path
        The executed notebook under ``.cache/notebooks/``. Copies made for other inputs are removed once they
        are a day old.

    Raises
    ------
    nbclient.exceptions.CellExecutionError
        When a cell raises (an assert in the notebook included); nothing is cached then.
    """
    import nbformat
    from nbclient import NotebookClient

    notebook = Path(notebook).resolve()
    out = cache_path(notebook, digest)
    if out.exists():
        return out
    nb = nbformat.read(notebook, as_version=4)
    # Figures as inline images, whatever backend the calling process was told to use (CI sets Agg).
    previous = os.environ.get("MPLBACKEND")
    os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
    try:
        NotebookClient(nb, timeout=CELL_TIMEOUT_S, kernel_name="python3",
                       resources={"metadata": {"path": str(notebook.parent)}}).execute()
    finally:
        if previous is None:
            os.environ.pop("MPLBACKEND", None)
        else:
            os.environ["MPLBACKEND"] = previous
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".tmp")
    nbformat.write(nb, tmp)
    os.replace(tmp, out)
    # Copies for older inputs go after a day (not at once: a docs build may still be reading one).
    for old in CACHE.glob(f"{notebook.stem}-*/{notebook.name}"):
        if old != out and time.time() - old.stat().st_mtime > 86400:
            shutil.rmtree(old.parent, ignore_errors=True)
    return out


def latest(notebook: str | Path) -> Path | None:
    """The most recently executed copy of ``notebook`` whatever inputs it was made with (drafts only)."""
    name = Path(notebook).name
    copies = sorted(CACHE.glob(f"{Path(notebook).stem}-*/{name}"), key=lambda p: p.stat().st_mtime)
    return copies[-1] if copies else None
