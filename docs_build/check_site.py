"""Load every page of a built site in headless Chromium and fail on what a reader would see broken.

Usage::

    mkdocs build --strict --site-dir build/site
    python docs_build/check_site.py build/site [--screenshots build/screenshots]

The site is served on 127.0.0.1 (a free port) for the check only. Each page is loaded, MathJax is waited for,
and the page fails when:

- math is left raw in the rendered text (``$...$``, ``\\(``, ``\\[``, a TeX command) or MathJax reports an
  error;
- a Sphinx role (``:func:`...```) is printed literally;
- an image does not load, or an internal link points at a missing page or a missing anchor;
- the browser console reports an error;
- a tutorial page (``notebooks/``) shows no figure.

A screenshot of every page is saved under ``--screenshots`` for a reviewer. Exit code 0 when every page
passes, 1 otherwise; the summary line states how many pages were checked. Needs Debian's ``chromium`` and
``chromium-driver`` and the ``selenium`` package (the docs extra).
"""

from __future__ import annotations

import argparse
import functools
import http.server
import re
import sys
import threading
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
RAW_MATH = re.compile(r"\\\(|\\\[|\$[^$\s][^$\n]{0,200}\$"
                      r"|\\(frac|theta|times|operatorname|mathrm|sum|sqrt)\b")
SPHINX_ROLE = re.compile(r":(func|class|meth|mod|attr|data|obj|exc|const|ref|py:\w+):\s*`")

# The rendered text a reader sees, without code, scripts and typeset math.
VISIBLE_TEXT_JS = """
const clone = document.querySelector('article, .md-content, body').cloneNode(true);
clone.querySelectorAll('pre, code, script, style, .MathJax, .MathJax_Display, .MathJax_Preview, '
  + '.MJX_Assistive_MathML, .jp-OutputArea-output pre, .highlight').forEach(e => e.remove());
return clone.innerText;
"""
WAIT_MATHJAX_JS = """
const done = arguments[arguments.length - 1];
if (!window.MathJax || !window.MathJax.Hub) { setTimeout(() => done(false), 50); return; }
MathJax.Hub.Queue(() => done(true));
"""
PAGE_FACTS_JS = """
const images = [...document.images].map(i => ({src: i.currentSrc || i.src, ok: i.complete && i.naturalWidth >
0,
  figure: !!i.closest('.jp-OutputArea, .output_area, .jp-Cell-outputWrapper')}));
const links = [...document.querySelectorAll('a[href]')].map(a => a.href);
const ids = [...document.querySelectorAll('[id]')].map(e => e.id).concat(
  [...document.querySelectorAll('a[name]')].map(e => e.name));
const mathErrors = document.querySelectorAll('.MathJax_Error, merror, .mjx-merror').length;
return {images, links, ids, mathErrors};
"""


def _serve(site: Path) -> tuple[http.server.ThreadingHTTPServer, str]:
    handler = functools.partial(_QuietHandler, directory=str(site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}/"


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def _pages(site: Path) -> list[str]:
    """Site-relative URLs of every page (one per index.html; the 404 page apart)."""
    urls = []
    for path in sorted(site.rglob("index.html")):
        rel = path.parent.relative_to(site).as_posix()
        if rel.startswith(("javascripts", "assets")):
            continue
        urls.append("" if rel == "." else rel + "/")
    return urls


def _browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--window-size=1280,900", "--lang=en-US"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_script_timeout(60)
    return driver


@functools.cache
def _fetch(url: str) -> str | None:
    try:
        with urllib.request.urlopen(url, timeout=10) as reply:
            return reply.read().decode("utf-8", "replace")
    except (urllib.error.URLError, OSError):
        return None


def _broken_link(href: str, base: str, page_ids: set[str], page_url: str) -> str | None:
    if not href.startswith(base):
        return None  # outside the site: not checked (no network here)
    target, _, fragment = href.partition("#")
    if target == page_url or target == page_url.rstrip("/"):
        ids = page_ids
    else:
        html = _fetch(target)
        if html is None:
            return f"{href}: missing page"
        if not fragment:
            return None
        ids = set(re.findall(r'\b(?:id|name)="([^"]+)"', html))
    if fragment and urllib.parse.unquote(fragment) not in ids:
        return f"{href}: missing anchor"
    return None


def check_page(driver, base: str, rel: str, screenshots: Path | None) -> list[str]:
    """Every problem found on one page, as one line each (empty when the page passes)."""
    url = base + rel
    driver.get(url)
    driver.execute_async_script(WAIT_MATHJAX_JS)
    problems = []
    text = driver.execute_script(VISIBLE_TEXT_JS)
    for pattern, what in ((RAW_MATH, "raw math"), (SPHINX_ROLE, "Sphinx role")):
        for match in list(pattern.finditer(text))[:3]:
            snippet = text[max(0, match.start() - 30): match.end() + 30].replace("\n", " ")
            problems.append(f"{what}: ...{snippet}...")
    facts = driver.execute_script(PAGE_FACTS_JS)
    if facts["mathErrors"]:
        problems.append(f"{facts['mathErrors']} MathJax errors")
    problems += [f"broken image: {img['src'][:80]}" for img in facts["images"] if not img["ok"]]
    ids = set(facts["ids"])
    for href in sorted(set(facts["links"])):
        broken = _broken_link(href, base, ids, url)
        if broken:
            problems.append(f"broken link {broken}")
    for entry in driver.get_log("browser"):
        if entry["level"] == "SEVERE":
            problems.append(f"console: {entry['message'][:160]}")
    if rel.startswith("notebooks/") and not any(img["figure"] for img in facts["images"]):
        problems.append("tutorial page without a rendered figure")
    if screenshots is not None:
        name = rel.strip("/").replace("/", "__") or "index"
        driver.save_screenshot(str(screenshots / f"{name}.png"))
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("site", type=Path, help="a built site (mkdocs build --site-dir)")
    parser.add_argument("--screenshots", type=Path, default=None,
                        help="folder for one screenshot per page (default: SITE/../screenshots)")
    args = parser.parse_args(argv)
    if not (args.site / "index.html").is_file():
        print(f"check_site: {args.site} holds no built site (no index.html)", file=sys.stderr)
        return 2
    screenshots = args.screenshots or args.site.resolve().parent / "screenshots"
    screenshots.mkdir(parents=True, exist_ok=True)
    server, base = _serve(args.site)
    driver = _browser()
    failed = 0
    pages = _pages(args.site)
    tutorials = 0
    try:
        for rel in pages:
            problems = check_page(driver, base, rel, screenshots)
            tutorials += rel.startswith("notebooks/")
            if problems:
                failed += 1
                print(f"FAIL /{rel}")
                for line in problems:
                    print(f"    {line}")
    finally:
        driver.quit()
        server.shutdown()
    print(f"check_site: {len(pages)} pages checked ({tutorials} tutorial pages), {failed} with problems; "
          f"screenshots in {screenshots}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
