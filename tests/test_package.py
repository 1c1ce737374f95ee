"""The house by stage: one home per name, faces that only point, imports that run down the layers.

These tests read the package's source (nothing of it is run but the faces and ``import ipclab``), so a
rename that leaves a stale import, a re-export or a private name crossing modules fails here, not at a
user's run time.
"""

from __future__ import annotations

import ast
import importlib
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from ipclab._hash import import_closure, module_file

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "ipclab"
PROTOCOL_NAMES = {
    "register", "run",  # every subcommand module of ipclab.commands implements the same two functions
    "main",  # a module that runs as a script (python -m) has a main
}


def _name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}
FACES = {m for m, p in MODULES.items() if p.name == "__init__.py" and m != "ipclab"}


def _tree(module: str) -> ast.Module:
    return ast.parse(MODULES[module].read_text(encoding="utf-8"))


def _defined(tree: ast.Module) -> set[str]:
    """Names a module binds at its top level by a def, a class or an assignment (not by an import)."""
    names = set()

    def visit(body):
        for node in body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(node.name)
            elif isinstance(node, ast.Assign):
                for target in node.targets:
                    for leaf in (target.elts if isinstance(target, ast.Tuple) else [target]):
                        if isinstance(leaf, ast.Name):
                            names.add(leaf.id)
            elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                names.add(node.target.id)
            elif isinstance(node, (ast.If, ast.Try)):
                visit(node.body)
                visit(node.orelse)
                for handler in getattr(node, "handlers", []):
                    visit(handler.body)

    visit(tree.body)
    return names


DEFINED = {m: _defined(_tree(m)) for m in MODULES}


def _face_map(face: str) -> dict[str, str]:
    """The name -> home submodule map a face hands to ``lazy_face`` (read from its source)."""
    for node in ast.walk(_tree(face)):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "lazy_face":
            return ast.literal_eval(node.args[1])
    return {}


def _imports(tree: ast.Module):
    """Every ``from ipclab... import name`` of a tree, at any depth: (line, source module, name)."""
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").startswith("ipclab"):
            for alias in node.names:
                yield node.lineno, node.module, alias.name


def _is_module(name: str) -> bool:
    return name in MODULES


# ------------------------------------------------------------------------------------------ one home
def test_no_private_name_crosses_modules():
    crossings = [f"{m}:{line}: {src}.{name}" for m in MODULES for line, src, name in _imports(_tree(m))
                 if name.startswith("_") and not name.startswith("__") and not _is_module(f"{src}.{name}")]
    assert not crossings, crossings


def _resolves(src: str, name: str) -> bool:
    """``from src import name`` takes ``name`` from its home, a face's map, or is a submodule."""
    if _is_module(f"{src}.{name}") or name == "__version__":
        return True
    if src in FACES:
        return name in _face_map(src)
    return name in DEFINED.get(src, set())


@pytest.mark.parametrize("where", ["ipclab", "tests", "benchmarks", "docs_build"])
def test_every_import_takes_a_name_from_its_home_or_a_face(where):
    stray = []
    for path in sorted((ROOT / where).rglob("*.py")):
        for line, src, name in _imports(ast.parse(path.read_text(encoding="utf-8"))):
            if src in MODULES and not _resolves(src, name):
                stray.append(f"{path.relative_to(ROOT)}:{line}: {name} from {src}")
    assert not stray, stray


def test_the_package_imports_from_homes_never_from_faces():
    # ipclab._hash.import_closure reads imports to key caches: a name pulled through a lazy face would hide
    # its module from it
    through_faces = [f"{m}:{line}: {name} from {src}" for m in MODULES for line, src,
                     name in _imports(_tree(m))
                     if src in FACES and not _is_module(f"{src}.{name}")]
    assert not through_faces, through_faces


def test_every_public_name_is_defined_once():
    homes: dict[str, list[str]] = {}
    for m, names in DEFINED.items():
        if m in FACES:
            continue
        for name in names:
            if not name.startswith("_") and name not in PROTOCOL_NAMES:
                homes.setdefault(name, []).append(m)
    twice = {name: ms for name, ms in homes.items() if len(ms) > 1}
    assert not twice, twice


def test_no_module_reexports_what_it_imports():
    # a name a module imports but never uses is there for others to import: a re-export outside a face
    kept = []
    for m in MODULES:
        if m in FACES or m == "ipclab":
            continue
        tree = _tree(m)
        used = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
        used |= {n.value.id for n in ast.walk(tree) if isinstance(n, ast.Attribute) and isinstance(n.value,
                                                                                                   ast.Name)}
        text = MODULES[m].read_text(encoding="utf-8")
        for node in tree.body:
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("ipclab"):
                for alias in node.names:
                    bound = alias.asname or alias.name
                    if bound not in used and f'"{bound}"' not in text:  # names in type strings count as used
                        kept.append(f"{m}: {bound}")
    assert not kept, kept


# ------------------------------------------------------------------------------------------- faces
def test_faces_point_at_names_their_homes_define():
    for face in sorted(FACES):
        tree = _tree(face)
        assert not (_defined(tree) - {"__getattr__", "__dir__", "__all__"}), f"{face} defines names itself"
        for name, home in _face_map(face).items():
            assert name in DEFINED[f"{face}.{home}"], f"{face}: {name} is not defined in {face}.{home}"
            assert not _is_module(f"{face}.{name}"), f"{face}: {name} is also a submodule's name"


def test_faces_load_names_on_first_use():
    from ipclab import deepipcv2, perception

    assert perception.project_views is importlib.import_module("ipclab.perception.projection").project_views
    assert "DeepIPCv2Driver" in dir(deepipcv2) and "load_checkpoint" in deepipcv2.__all__
    with pytest.raises(AttributeError, match="has no attribute 'nonsense'"):
        perception.nonsense  # noqa: B018


def test_import_ipclab_and_every_face_stay_light():
    faces = ", ".join(sorted(FACES))
    code = (f"import sys, ipclab, {faces}; "
            "print(json.dumps(sorted(m for m in ('torch', 'control', 'matplotlib') if m in sys.modules)))")
    out = subprocess.run([sys.executable, "-c", "import json; " + code], capture_output=True, text=True,
                         check=True, cwd=ROOT).stdout
    assert json.loads(out) == []


# ------------------------------------------------------------------------------------- the layers
def test_the_layer_contract_holds():
    lint = shutil.which("lint-imports") or str(Path(sys.executable).with_name("lint-imports"))
    if not Path(lint).exists():
        pytest.skip("import-linter is not installed (pip install -e '.[test]')")
    done = subprocess.run([lint], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stdout[-3000:]
    assert "Contracts: 1 kept, 0 broken." in done.stdout


def test_fingerprinted_roots_are_modules_and_their_closure_follows_imports():
    from ipclab.online.campaign import ONLINE_ROOTS
    from ipclab.study.offline import BASELINE_ROOTS, EVAL_ROOTS

    for root in (*ONLINE_ROOTS, *EVAL_ROOTS, *BASELINE_ROOTS):
        assert module_file(root).is_file()
    closure = import_closure("ipclab.online.drive")
    # online.drive imports the environment, which imports the LiDAR, which imports the projection grid
    assert {"ipclab.online.drive", "ipclab.sim.env", "ipclab.sim.lidar", "ipclab.perception.projection",
            "ipclab.online", "ipclab.sim", "ipclab"} <= set(closure)
    with pytest.raises(ModuleNotFoundError, match="ipclab.nowhere"):
        module_file("ipclab.nowhere")


def test_the_cli_names_its_commands_by_import_not_by_string():
    from ipclab import cli

    names = [c.__name__ for c in cli.COMMANDS]
    assert names[0] == "ipclab.commands.project" and len(names) == len(set(names)) == 10
    commands = {p.stem for p in (PACKAGE / "commands").glob("*.py")} - {"__init__", "options"}
    assert {n.rsplit(".", 1)[1] for n in names} == commands


# ----------------------------------------------------------------------- what names a module follows
def _stage_rows(text: str) -> list[str]:
    return re.findall(r"^\|[^|\n]*\| `ipclab\.[a-z0-9_]+` \|[^\n]*$", text, re.M)


def test_one_stage_table():
    reference = _stage_rows((PACKAGE / "__init__.py").read_text(encoding="utf-8"))
    assert len(reference) == 11
    for copy in ("README.md", "docs/index.md"):
        assert _stage_rows((ROOT / copy).read_text(encoding="utf-8")) == reference, copy


def test_the_api_reference_has_a_page_per_public_module():
    sys.path.insert(0, str(ROOT / "docs_build"))
    try:
        import api_pages
    finally:
        sys.path.pop(0)
    pages = api_pages.pages()
    public = {m for m in MODULES if not any(part.startswith("_") for part in m.split("."))}
    assert {f"api/{m}.md" for m in public} == set(pages)
    assert pages["api/ipclab.heading.ekf.md"] == "::: ipclab.heading.ekf\n"
    nav = api_pages.nav()
    packages = [next(iter(entry)) for entry in nav if isinstance(next(iter(entry.values())), list)]
    assert packages[:4] == ["ipclab.perception", "ipclab.route", "ipclab.heading", "ipclab.control"]


def test_where_did_it_go_names_every_old_module():
    page = (ROOT / "docs" / "where-did-it-go.md").read_text(encoding="utf-8")
    rows = dict(re.findall(r"^\| `(ipclab[\w.]*)` \| `(ipclab[\w.]*)`", page, re.M))
    assert len(rows) >= 55
    for old, new in rows.items():
        assert new in MODULES, f"{old} -> {new}: no such module"
        # dataset: a package now
        assert old not in MODULES or old == new or old in FACES, f"{old} still exists"


def test_bundled_checkpoints_name_no_module():
    # a checkpoint is a plain mapping read with weights_only=True; a class path in it would break with any
    # move
    import torch

    def strings(x):
        if isinstance(x, str):
            yield x
        elif isinstance(x, dict):
            for k, v in x.items():
                yield from strings(k)
                yield from strings(v)
        elif isinstance(x, (list, tuple)):
            for v in x:
                yield from strings(v)

    files = sorted((ROOT / "checkpoints").rglob("*.pt"))
    assert len(files) >= 8
    for path in files:
        state = torch.load(path, map_location="cpu", weights_only=True, mmap=True)
        assert isinstance(state, dict) and state["format"].startswith("ipclab.")
        paths = [s for s in strings({k: v for k, v in state.items() if "state" not in k})
                 if re.fullmatch(r"ipclab(\.[a-z_0-9]+){2,}", s)]
        assert not paths, (path, paths)
