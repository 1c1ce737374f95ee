"""Content hashes of files and of code: checkpoint provenance in reports, and the keys that make a cached
result stale when the code that computed it changes.

Which modules decide a result is read from the imports themselves
([import_closure][ipclab._hash.import_closure]), never kept in a hand-written list, so a module that moves or
a new import is always counted.
"""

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


def module_file(module: str) -> Path:
    """The source file of an ipclab module, found without importing it (``ipclab.heading.ekf`` ->
    ``.../ipclab/heading/ekf.py``; a package -> its ``__init__.py``).

    Raises
    ------
    ModuleNotFoundError
        If ``module`` is not an ipclab module.
    """
    parts = module.split(".")
    if parts[0] != "ipclab":
        raise ModuleNotFoundError(f"not an ipclab module: {module!r}", name=module)
    base = Path(__file__).resolve().parent.joinpath(*parts[1:])
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    raise ModuleNotFoundError(f"no module named {module!r}", name=module)


def _imported(module: str, tree: ast.Module) -> set[str]:
    """The ipclab modules one module's source imports, at module level or deferred in a function."""
    package = module if module_file(module).name == "__init__.py" else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "ipclab"}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            if base.split(".")[0] != "ipclab":
                continue
            found.add(base)
            for alias in node.names:  # ``from ipclab.x import submodule``
                try:
                    module_file(f"{base}.{alias.name}")
                    found.add(f"{base}.{alias.name}")
                except ModuleNotFoundError:
                    pass
    return found


def import_closure(*roots: str) -> tuple[str, ...]:
    """Every ipclab module the ``roots`` import, directly or through others, at module level or deferred in a
    function, read from the source (nothing is run), with the packages that hold them; sorted.

    This is what decides a result computed by the roots, so caches keyed on
    [source_fingerprint][ipclab._hash.source_fingerprint] of it go stale whenever any of that code changes.
    A name a package's face loads lazily is not seen; ipclab's own modules import from the home of a name,
    never from a face (``tests/test_package.py`` checks), so nothing is missed.
    """
    seen: set[str] = set()
    todo = list(roots)
    while todo:
        module = todo.pop()
        if module in seen:
            continue
        seen.add(module)
        parts = module.split(".")
        todo += [".".join(parts[:i]) for i in range(1, len(parts))]  # importing a module runs its packages
        todo += sorted(_imported(module, ast.parse(module_file(module).read_text(encoding="utf-8"))) - seen)
    return tuple(sorted(seen))


def source_fingerprint(modules: tuple[str, ...]) -> str:
    """Hex SHA-256 over the code of each module (full dotted names, e.g. from
    [import_closure][ipclab._hash.import_closure]): results computed by other code carry another fingerprint,
    so caches keyed on it are never reused after the code changed. Docstrings, comments and formatting do not
    count (an edit to the documentation keeps finished results valid)."""
    h = hashlib.sha256()
    for name in modules:
        h.update(name.encode())
        h.update(code_only(module_file(name).read_text(encoding="utf-8")).encode())
    return h.hexdigest()


def code_digest(module: str) -> str:
    """SHA-256 of a module's code without its docstrings and comments (``code_only``).

    Rewording a docstring leaves it alone; any change to what the code does changes it.
    """
    import importlib

    source = Path(importlib.import_module(module).__file__).read_text(encoding="utf-8")
    return hashlib.sha256(code_only(source).encode()).hexdigest()
