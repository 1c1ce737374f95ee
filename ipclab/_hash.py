"""Content hashes of files (checkpoint provenance in reports and in the online test's settings)."""

from __future__ import annotations

import ast
import hashlib
from pathlib import Path


def sha256_file(path: str | Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def code_only(source: str) -> str:
    """The module's syntax tree with docstrings removed, as text: comments, docstrings and layout drop out."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if (isinstance(body, list) and body and isinstance(body[0], ast.Expr)
                and isinstance(body[0].value, ast.Constant) and isinstance(body[0].value.value, str)):
            node.body = body[1:] or [ast.Pass()]
    return ast.dump(tree)


def source_fingerprint(modules: tuple[str, ...]) -> str:
    """Hex SHA-256 over the code of ``ipclab.<module>`` for each name: results computed by other code carry
    another fingerprint, so caches keyed on it are never reused after the code changed. Docstrings, comments
    and formatting do not count (an edit to the documentation keeps finished results valid)."""
    import importlib

    h = hashlib.sha256()
    for name in modules:
        h.update(name.encode())
        source = Path(importlib.import_module(f"ipclab.{name}").__file__).read_text(encoding="utf-8")
        h.update(code_only(source).encode())
    return h.hexdigest()


def code_digest(module: str) -> str:
    """SHA-256 of a module's code without its docstrings and comments (``code_only``).

    Rewording a docstring leaves it alone; any change to what the code does changes it.
    """
    import importlib

    source = Path(importlib.import_module(module).__file__).read_text(encoding="utf-8")
    return hashlib.sha256(code_only(source).encode()).hexdigest()
