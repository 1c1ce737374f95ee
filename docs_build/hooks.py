"""mkdocs hooks: tutorial pages from executed notebooks, and MathJax served by the site itself.

- ``on_files``: every ``notebooks/*.ipynb`` page is rendered from its executed copy
  (``docs_build/notebook_cache.py``: made by the tests or, on a cache miss, here), so the site shows each
  notebook's outputs and figures while the committed notebooks stay output-free. ``IPCLAB_DOCS_EXECUTE=0``
  skips this for a quick draft build (the notebook pages then show code only); ``IPCLAB_DOCS_EXECUTE=latest``
  shows the most recent executed copy of each notebook even when the code has changed since (drafts only).
- ``on_config`` and ``on_files``: the API reference, one page per public module, generated from the package
  tree (``docs_build/api_pages.py``), its nav in the order of the stage table.
- ``on_post_build``: MathJax 2.7 (the copy the ``jupyter-server-mathjax`` package ships) is copied to
  ``javascripts/mathjax/`` in the site with ipclab's configuration (``docs_build/mathjax-ipclab.js``), so math
  renders with no network.
"""

from __future__ import annotations

import logging
import os
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import api_pages  # noqa: E402
import notebook_cache  # noqa: E402

log = logging.getLogger("mkdocs.hooks.ipclab")


def on_config(config):
    nav = config["nav"]
    for i, entry in enumerate(nav):
        if isinstance(entry, dict) and "API reference" in entry:
            nav[i] = {"API reference": api_pages.nav()}
            break
    else:
        nav.append({"API reference": api_pages.nav()})
    return config


def on_files(files, config):
    from mkdocs.structure.files import File

    for uri, text in api_pages.pages().items():
        files.append(File.generated(config, uri, content=text))
    mode = os.environ.get("IPCLAB_DOCS_EXECUTE", "1")
    if mode == "0":
        log.info("IPCLAB_DOCS_EXECUTE=0: notebook pages show code only")
        return files
    digest = notebook_cache.inputs_digest()
    for file in files:
        if file.src_uri.startswith("notebooks/") and file.src_uri.endswith(".ipynb"):
            draft = notebook_cache.latest(file.abs_src_path) if mode == "latest" else None
            if draft is not None:
                log.info("notebook %s: latest executed copy %s (a draft)", file.src_uri, draft.name)
                file.abs_src_path = str(draft)
                continue
            cached = notebook_cache.cache_path(Path(file.abs_src_path), digest).exists()
            log.info("notebook %s: %s", file.src_uri, "cached" if cached else "executing")
            file.abs_src_path = str(notebook_cache.executed(file.abs_src_path, digest))
    return files


def on_post_build(config):
    import jupyter_server_mathjax

    static = Path(jupyter_server_mathjax.__file__).parent / "static"
    target = Path(config["site_dir"]) / "javascripts" / "mathjax"
    shutil.copytree(static, target, dirs_exist_ok=True)
    (target / "config" / "local").mkdir(parents=True, exist_ok=True)
    shutil.copyfile(Path(__file__).with_name("mathjax-ipclab.js"), target / "config" / "local" / "ipclab.js")
