"""Content hashes of files (checkpoint provenance in reports and in the online test's settings)."""

from __future__ import annotations

import hashlib
from pathlib import Path


def sha256_file(path: str | Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def source_fingerprint(modules: tuple[str, ...]) -> str:
    """Hex SHA-256 over the source files of ``ipclab.<module>`` for each name: results computed by other
    code carry another fingerprint, so caches keyed on it are never reused after the code changed."""
    import importlib

    h = hashlib.sha256()
    for name in modules:
        h.update(name.encode())
        h.update(Path(importlib.import_module(f"ipclab.{name}").__file__).read_bytes())
    return h.hexdigest()
