"""The API reference, generated from the package tree at build time, so that no page or nav line can drift.

One page per public module (``api/<dotted name>.md`` holding ``::: <dotted name>``), grouped by package in
the order of the stage table in ``ipclab/__init__.py`` (the one stage table; README and ``docs/index.md``
carry copies that a test holds equal to it). A package's own page renders its face's docstring only
(``members: false``): the faces load their names lazily, and every name is documented on its home module's
page. Private modules (a leading underscore) get no page.

The tree is read from the file system, not imported, so building the docs needs no torch.
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "ipclab"
API_DIR = "api"
STAGE_ROW = re.compile(r"^\|[^|]*\|\s*`(ipclab\.[a-z0-9_]+)`\s*\|", re.M)


def stage_order() -> list[str]:
    """The packages of the stage table in ``ipclab/__init__.py``, in its order."""
    return STAGE_ROW.findall((PACKAGE / "__init__.py").read_text(encoding="utf-8"))


def module_name(path: Path) -> str:
    """``ipclab/heading/ekf.py`` -> ``ipclab.heading.ekf``; a package's ``__init__.py`` -> the package."""
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def public_modules(package: Path = PACKAGE) -> dict[str, list[str]]:
    """Every public module, by the package that holds it (``"ipclab"`` for the top-level ones)."""
    tree: dict[str, list[str]] = {}
    for path in sorted(package.rglob("*.py")):
        name = module_name(path)
        if any(part.startswith("_") for part in name.split(".")):
            continue
        owner = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        tree.setdefault(owner, [])
        if path.name != "__init__.py":
            tree[owner].append(name)
    return tree


def page_text(name: str, is_package: bool) -> str:
    if is_package and name != "ipclab":
        return f"::: {name}\n    options:\n      members: false\n"
    if name == "ipclab":
        return "::: ipclab\n    options:\n      members: false\n"
    return f"::: {name}\n"


def pages() -> dict[str, str]:
    """``{src_uri: markdown}`` of every API page."""
    out = {}
    for owner, modules in public_modules().items():
        out[f"{API_DIR}/{owner}.md"] = page_text(owner, True)
        for name in modules:
            out[f"{API_DIR}/{name}.md"] = page_text(name, False)
    return out


def nav() -> list:
    """The ``API reference`` section of the nav: the top level, then each package in stage order."""
    tree = public_modules()
    order = [p for p in stage_order() if p in tree]
    order += sorted(p for p in tree if p not in order and p != "ipclab")
    section: list = [{"ipclab": f"{API_DIR}/ipclab.md"}]
    section += [{name: f"{API_DIR}/{name}.md"} for name in tree["ipclab"]]
    for package in order:
        entries = [{package: f"{API_DIR}/{package}.md"}]
        entries += [{name: f"{API_DIR}/{name}.md"} for name in tree[package]]
        section.append({package: entries})
    return section
