"""Drive the viewer in headless Chromium; write the screenshots of docs/reference.md.

    python web/screenshots.py   # writes docs/viewer-similarity.png, docs/viewer-correspondence.png

Needs Debian's ``chromium`` (``apt-get install chromium``), the ``playwright``
Python package (the ``[dev]`` extra) and the benchmark data at ``../shared/data``
(FAUST and FAUST_r, see its README). The helpers here (server process, browser
launch) are shared with ``tests/service/test_viewer.py``.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
log = logging.getLogger("screenshots")

#: Headless Chromium with software WebGL and no network chatter.
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def find_chromium() -> str | None:
    """The system Chromium (Debian's package), if installed."""
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return "/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None


@contextlib.contextmanager
def serve(
    cache_dir: Path,
    model_dir: Path | None = None,
    env: dict[str, str] | None = None,
) -> Iterator[str]:
    """``lscnn serve`` on a free port of 127.0.0.1, until the block ends; yields its URL."""
    if str(ROOT) not in sys.path:  # run as a script: the repository's benchmarks package
        sys.path.insert(0, str(ROOT))
    from benchmarks.live import server

    extra = {**(env or {}), "LSCNN_CACHE_DIR": str(cache_dir)}
    if model_dir is not None:
        extra["LSCNN_MODEL_DIR"] = str(model_dir)
    with server(extra) as (base, _):
        yield base


def launch(playwright: Any, executable: str) -> Any:
    return playwright.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)


def wait_status(page: Any, panel: str, state: str, timeout_ms: float = 120_000) -> str:
    """Wait until ``#<panel>-status`` reaches ``state``; fail early on an error."""
    sel = f"#{panel}-status"
    page.wait_for_function(
        "([sel, state]) => ['error', state].includes(document.querySelector(sel).dataset.state)",
        arg=[sel, state],
        timeout=timeout_ms,
    )
    text = page.text_content(sel) or ""
    if page.get_attribute(sel, "data-state") != state:
        raise AssertionError(f"{panel}: expected state {state!r}, page says: {text}")
    return text


def click_vertex(page: Any, view: str, vertex: int) -> None:
    """A real mouse click where vertex ``vertex`` of a view is drawn."""
    xy = page.evaluate(f"(i) => window.lscnnViewer.{view}.project(i)", vertex)
    page.mouse.click(xy["x"], xy["y"])


def take(base: str, executable: str, out: Path) -> None:
    from playwright.sync_api import sync_playwright

    faust = DATA / "FAUST" / "off"
    faust_r = DATA / "FAUST_r" / "off"
    if not faust.is_dir() or not faust_r.is_dir():
        raise SystemExit(f"benchmark data not found at {DATA}")
    out.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as p:
        browser = launch(p, executable)
        page = browser.new_page(viewport={"width": 1280, "height": 860})
        page.goto(f"{base}/")
        page.wait_for_selector("body[data-ready=true]")

        page.select_option("#sim-model", "lscnn2")
        page.set_input_files("#sim-picker input[type=file]", str(faust / "tr_reg_080.off"))
        wait_status(page, "sim", "ready")
        click_vertex(page, "similarity", 1029)  # the front of the left knee
        log.info("%s", wait_status(page, "sim", "done"))
        page.screenshot(path=out / "viewer-similarity.png")

        page.click("#tab-correspondence")
        page.select_option("#corr-model", "lscnn2")
        page.select_option("#corr-method", "fmap")
        page.set_input_files("#src-picker input[type=file]", str(faust_r / "tr_reg_080.off"))
        wait_status(page, "corr", "ready")
        page.set_input_files("#tgt-picker input[type=file]", str(faust_r / "tr_reg_091.off"))
        wait_status(page, "corr", "ready")
        page.click("#corr-run")
        log.info("%s", wait_status(page, "corr", "done"))
        page.screenshot(path=out / "viewer-correspondence.png")
        browser.close()


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    executable = find_chromium()
    if executable is None:
        raise SystemExit("chromium is not installed (apt-get install chromium)")
    import tempfile

    with tempfile.TemporaryDirectory() as tmp, serve(Path(tmp) / "cache") as base:
        take(base, executable, args.out)
    log.info("wrote %s", ", ".join(str(p) for p in sorted(args.out.glob("viewer-*.png"))))


if __name__ == "__main__":
    main()
