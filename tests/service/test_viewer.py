"""The viewer page: its routes and geometry endpoint, then end to end in headless Chromium.

The browser test runs the real server (``lscnn serve`` on 127.0.0.1), uploads a
shape through the page's file input, clicks on the canvas and reads the canvas
pixels back. It skips, saying why, when Chromium or Playwright is missing
(``.ci/run`` installs Debian's ``chromium``).
"""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np
import pytest
import trimesh
from conftest import bumpy
from fastapi.testclient import TestClient

from lscnn.io import load_shape
from lscnn.service.app import create_app
from lscnn.service.settings import Settings
from web.screenshots import find_chromium, launch, serve, wait_status

ROOT = Path(__file__).resolve().parents[2]
STATIC = ROOT / "lscnn" / "service" / "static"


def _ply(shape) -> bytes:
    return trimesh.Trimesh(shape.vertices, shape.faces, process=False).export(file_type="ply")


def _xyz(shape) -> bytes:
    return "\n".join(f"{x:.9g} {y:.9g} {z:.9g}" for x, y, z in shape.vertices).encode()


@pytest.fixture()
def client(tmp_path):
    settings = Settings(model_dir=tmp_path / "no-models", cache_dir=tmp_path / "cache")
    with TestClient(create_app(settings)) as c:
        yield c


# ---------------------------------------------------------------- routes


def test_page_and_assets_are_served_offline(client):
    r = client.get("/")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    page = r.text
    assets = re.findall(r'(?:src|href)="(/static/[^"]+)"', page)
    assert {"/static/viewer.js", "/static/viewer.css"} <= set(assets)
    assert "http://" not in page and "https://" not in page, "the page must not need a CDN"
    types = {".js": "text/javascript", ".css": "text/css"}
    for asset in assets:
        a = client.get(asset)
        assert a.status_code == 200, asset
        assert a.headers["content-type"].startswith(types[Path(asset).suffix])
    assert client.head("/static/viewer.js").status_code == 200
    assert "three.js" in client.get("/static/THIRD-PARTY-LICENSES.txt").text


def test_built_page_matches_its_source():
    """lscnn/service/static/ is the build of web/ (rerun `npm run build` in web/ after editing)."""
    assert (STATIC / "index.html").read_text() == (ROOT / "web" / "index.html").read_text()
    assert (STATIC / "viewer.js").stat().st_size > 100_000  # three.js is bundled in


@pytest.mark.parametrize(
    "name", ["nope.js", ".hidden.js", "..%2Fviewer.py", "viewer.py", "..%2F..%2FREADME.md"]
)
def test_static_serves_only_built_files(client, name):
    r = client.get(f"/static/{name}")
    assert r.status_code == 404
    assert "import" not in r.text


def test_geometry_is_the_servers_vertex_order(client):
    data = _ply(bumpy(2))
    s = load_shape(data, "ply")  # what the server parsed, in its order
    sid = client.post("/shapes", files={"file": ("a.ply", data)}).json()["shape_id"]
    g = client.get(f"/shapes/{sid}/geometry")
    assert g.status_code == 200, g.text
    body = g.json()
    assert body["shape_id"] == sid and not body["is_point_cloud"]
    assert body["n_vertices"] == s.n_vertices and body["n_faces"] == len(s.faces)
    np.testing.assert_array_equal(np.array(body["vertices"]), s.vertices)
    np.testing.assert_array_equal(np.array(body["faces"]), s.faces)

    pid = client.post("/shapes", files={"file": ("a.xyz", _xyz(s))}).json()["shape_id"]
    cloud = client.get(f"/shapes/{pid}/geometry").json()
    assert cloud["is_point_cloud"] and cloud["faces"] == [] and cloud["n_faces"] == 0
    np.testing.assert_array_equal(np.array(cloud["vertices"]), load_shape(_xyz(s), "xyz").vertices)

    missing = client.get(f"/shapes/{'0' * 32}/geometry")
    assert missing.status_code == 404 and missing.json()["error"] == "shape_not_found"


def test_geometry_endpoint_is_in_the_openapi_schema(client):
    paths = client.get("/openapi.json").json()["paths"]
    assert "/shapes/{shape_id}/geometry" in paths
    assert "/" not in paths and "/static/{name}" not in paths


# --------------------------------------------------------------- browser


def _browser():
    exe = find_chromium()
    if exe is None:
        pytest.skip("no Chromium installed (apt-get install chromium); .ci/run installs it")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("the playwright Python package is not installed (it is in the [dev] extra)")
    return exe, sync_playwright


def _pixels(page, selector: str) -> np.ndarray:
    """The element's pixels as an (H, W, 3) float array in [0, 1]."""
    from matplotlib.image import imread

    return np.asarray(imread(io.BytesIO(page.locator(selector).screenshot()), format="png"))[
        ..., :3
    ]


def _coloured(px: np.ndarray) -> float:
    """Fraction of pixels with a clear hue (background white and base grey have none)."""
    return float(np.mean(px.max(axis=2) - px.min(axis=2) > 0.12))


def _click(page, selector: str, fx: float, fy: float) -> None:
    box = page.locator(selector).bounding_box()
    assert box is not None
    page.mouse.click(box["x"] + fx * box["width"], box["y"] + fy * box["height"])


def test_viewer_end_to_end_in_chromium(tmp_path):
    exe, sync_playwright = _browser()
    pytest.importorskip("matplotlib", reason="matplotlib (the [dev] extra) decodes the PNGs")
    a, b = bumpy(3), bumpy(3, seed=1)
    (tmp_path / "a.ply").write_bytes(_ply(a))
    (tmp_path / "b.ply").write_bytes(_ply(b))
    (tmp_path / "a.xyz").write_bytes(_xyz(a))
    errors: list[str] = []
    with (
        serve(tmp_path / "cache", model_dir=tmp_path / "no-models") as base,
        sync_playwright() as p,
    ):
        browser = launch(p, exe)
        try:
            page = browser.new_page(viewport={"width": 1000, "height": 760})
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(f"{base}/")
            page.wait_for_selector("body[data-ready=true]", timeout=20_000)
            assert page.evaluate("() => !!document.createElement('canvas').getContext('webgl2')")
            models = page.eval_on_selector_all("#sim-model option", "os => os.map(o => o.value)")
            assert {"hks", "wks", "gps"} <= set(models)
            page.select_option("#sim-model", "hks")

            # similarity: upload, draw, click twice
            canvas = "#sim-view canvas"
            page.set_input_files("#sim-picker input[type=file]", str(tmp_path / "a.ply"))
            assert "642 vertices" in wait_status(page, "sim", "ready")
            grey = _pixels(page, canvas)
            assert np.mean(grey.min(axis=2) < 0.95) > 0.1, "the shape was not drawn"
            assert _coloured(grey) < 0.01

            _click(page, canvas, 0.5, 0.5)
            first = wait_status(page, "sim", "done")
            v1 = int(re.search(r"vertex (\d+)", first).group(1))
            one = _pixels(page, canvas)
            assert _coloured(one) > 0.1, "no similarity colours after the click"
            assert page.is_visible("#sim-colorbar") and page.text_content("#sim-min") == "0.00"

            _click(page, canvas, 0.33, 0.56)
            page.wait_for_function(
                "v => !document.querySelector('#sim-status').textContent"
                ".startsWith(`vertex ${v},`) && document.querySelector('#sim-status')"
                ".dataset.state === 'done'",
                arg=v1,
                timeout=30_000,
            )
            two = _pixels(page, canvas)
            shape = one.min(axis=2) < 0.95  # not the white background
            changed = np.mean(np.abs(two - one).max(axis=2)[shape] > 0.1)
            assert changed > 0.2, f"the colouring barely changed ({changed:.3f} of the shape)"

            # a point cloud is drawn as points and picked too
            page.set_input_files("#sim-picker input[type=file]", str(tmp_path / "a.xyz"))
            wait_status(page, "sim", "ready")
            _click(page, canvas, 0.5, 0.5)
            wait_status(page, "sim", "done")
            assert _coloured(_pixels(page, canvas)) > 0.03

            # correspondence: two uploads, nn, the target coloured through the map
            page.click("#tab-correspondence")
            page.select_option("#corr-model", "hks")
            page.select_option("#corr-method", "nn")
            page.set_input_files("#src-picker input[type=file]", str(tmp_path / "a.ply"))
            wait_status(page, "corr", "ready")
            page.set_input_files("#tgt-picker input[type=file]", str(tmp_path / "b.ply"))
            wait_status(page, "corr", "ready")
            assert _coloured(_pixels(page, "#tgt-view canvas")) < 0.01
            page.click("#corr-run")
            assert "642 target vertices" in wait_status(page, "corr", "done")
            assert _coloured(_pixels(page, "#src-view canvas")) > 0.1
            assert _coloured(_pixels(page, "#tgt-view canvas")) > 0.1

            # API errors reach the page
            page.fill("#tgt-picker input[type=text]", "f" * 32)
            page.press("#tgt-picker input[type=text]", "Enter")
            assert "shape_not_found" in (
                page.wait_for_selector("#corr-status[data-state=error]").text_content() or ""
            )
        finally:
            browser.close()
    assert not errors, errors


def test_viewer_asks_for_the_api_key(tmp_path):
    if "api_key" not in Settings.model_fields:
        pytest.skip("this service has no API-key setting")
    exe, sync_playwright = _browser()
    (tmp_path / "a.ply").write_bytes(_ply(bumpy(2)))
    env = {"LSCNN_API_KEY": "s3cret-viewer-key"}
    with (
        serve(tmp_path / "cache", model_dir=tmp_path / "no-models", env=env) as base,
        sync_playwright() as p,
    ):
        browser = launch(p, exe)
        try:
            page = browser.new_page()
            page.goto(f"{base}/")  # the page and its assets need no key
            page.wait_for_selector("#sim-status[data-state=error]")
            assert "unauthorized" in (page.text_content("#sim-status") or "")
            page.fill("#api-key", "s3cret-viewer-key")
            page.press("#api-key", "Enter")
            page.wait_for_selector("body[data-ready=true]", timeout=20_000)
            page.set_input_files("#sim-picker input[type=file]", str(tmp_path / "a.ply"))
            assert "162 vertices" in wait_status(page, "sim", "ready")
        finally:
            browser.close()
