"""Security settings: optional API key, optional CORS, no pickles, no paths from requests."""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import trimesh
from fastapi.testclient import TestClient
from pydantic import SecretStr, ValidationError

import lscnn.service.security
from lscnn.service.app import create_app
from lscnn.service.settings import Settings

ROOT = Path(__file__).resolve().parents[2]
KEY = "s3cret-key-for-tests"
MESH = trimesh.creation.icosphere(subdivisions=1).export(file_type="ply")


def _settings(tmp_path: Path, **kw: Any) -> Settings:
    return Settings(
        model_dir=tmp_path / "no-models",
        cache_dir=tmp_path / "cache",
        max_upload_bytes=200_000,
        **kw,
    )


@pytest.fixture
def keyed(tmp_path: Path) -> Iterator[TestClient]:
    with TestClient(create_app(_settings(tmp_path, api_key=SecretStr(KEY)))) as c:
        yield c


PROTECTED = [
    ("GET", "/models"),
    ("GET", "/metrics"),
    ("GET", "/shapes/" + "0" * 32),
    ("DELETE", "/shapes/" + "0" * 32),
    ("POST", "/shapes"),
    ("POST", "/descriptors"),
    ("POST", "/similarity"),
    ("POST", "/correspond"),
    ("GET", "/openapi.json"),
    ("GET", "/docs"),
    ("GET", "/no/such/path"),
]


def test_api_key_is_off_by_default(tmp_path: Path) -> None:
    assert Settings().api_key is None and Settings().cors_origins == []
    with TestClient(create_app(_settings(tmp_path))) as c:
        assert c.get("/models").status_code == 200
        r = c.post("/shapes", files={"file": ("a.ply", MESH)})
        assert r.status_code == 201


@pytest.mark.parametrize(("method", "path"), PROTECTED)
def test_every_other_endpoint_needs_the_key(keyed: TestClient, method: str, path: str) -> None:
    for headers in ({}, {"X-API-Key": "wrong"}, {"X-API-Key": KEY[:-1]}, {"X-API-Key": KEY + "x"}):
        r = keyed.request(method, path, headers=headers)
        assert r.status_code == 401, (headers, r.text)
        body = r.json()
        assert body["error"] == "unauthorized" and "X-API-Key" in body["detail"]
        assert "WWW-Authenticate" in r.headers
    r = keyed.request(method, path, headers={"X-API-Key": KEY})
    assert r.status_code != 401


def test_probes_and_viewer_need_no_key(keyed: TestClient) -> None:
    assert keyed.get("/healthz").status_code == 200
    assert keyed.get("/readyz").status_code == 200
    assert keyed.get("/").status_code != 401
    assert keyed.get("/static/no-such-asset.js").status_code != 401
    assert keyed.get("/staticky").status_code == 401  # a prefix match needs the slash


def test_key_holder_gets_normal_answers(keyed: TestClient) -> None:
    h = {"X-API-Key": KEY}
    r = keyed.post("/shapes", files={"file": ("a.ply", MESH)}, headers=h)
    assert r.status_code == 201
    assert keyed.get(f"/shapes/{r.json()['shape_id']}", headers=h).status_code == 200
    assert keyed.get("/models", headers=h).json()["default"]


def test_refused_upload_is_not_read(keyed: TestClient) -> None:
    """No key: 401 even for a body far over the size limit (it is never read)."""
    r = keyed.post("/shapes", content=b"x" * 1_000_000, headers={"Content-Type": "text/plain"})
    assert r.status_code == 401


def test_key_is_compared_in_constant_time(
    keyed: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[tuple[bytes, bytes]] = []
    real = lscnn.service.security.hmac.compare_digest

    def spy(a: bytes, b: bytes) -> bool:
        calls.append((a, b))
        return real(a, b)

    monkeypatch.setattr(lscnn.service.security.hmac, "compare_digest", spy)
    assert keyed.get("/models", headers={"X-API-Key": "guess"}).status_code == 401
    assert keyed.get("/models", headers={"X-API-Key": KEY}).status_code == 200
    assert calls == [(b"guess", KEY.encode()), (KEY.encode(), KEY.encode())]


def test_key_settings_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("LSCNN_API_KEY", KEY)
    monkeypatch.setenv("LSCNN_CORS_ORIGINS", '["https://viewer.example"]')
    st = Settings()
    assert st.api_key is not None and st.api_key.get_secret_value() == KEY
    assert KEY not in repr(st) and KEY not in str(st.model_dump())
    assert st.cors_origins == ["https://viewer.example"]
    monkeypatch.setenv("LSCNN_API_KEY", "  ")
    with pytest.raises(ValidationError, match="non-blank API key"):
        Settings()


def test_openapi_documents_the_key() -> None:
    yaml = pytest.importorskip("yaml")
    spec = yaml.safe_load((ROOT / "openapi.yaml").read_text())
    scheme = spec["components"]["securitySchemes"]["ApiKeyHeader"]
    assert scheme == {**scheme, "type": "apiKey", "in": "header", "name": "X-API-Key"}
    for path, item in spec["paths"].items():
        for op in item.values():
            if path in ("/healthz", "/readyz", "/") or path.startswith("/static/"):
                assert "security" not in op, path
            else:
                assert op["security"] == [{"ApiKeyHeader": []}], path
                assert "401" in op["responses"], path


# ---------------------------------------------------------------------------
# CORS


def test_cors_is_off_by_default(tmp_path: Path) -> None:
    with TestClient(create_app(_settings(tmp_path))) as c:
        r = c.get("/healthz", headers={"Origin": "https://evil.example"})
        assert not any(h.lower().startswith("access-control-") for h in r.headers)
        r = c.options(
            "/shapes",
            headers={"Origin": "https://evil.example", "Access-Control-Request-Method": "POST"},
        )
        assert "access-control-allow-origin" not in r.headers


def test_cors_allows_exactly_the_configured_origins(tmp_path: Path) -> None:
    st = _settings(tmp_path, api_key=SecretStr(KEY), cors_origins=["https://viewer.example"])
    with TestClient(create_app(st)) as c:
        ok = {"Origin": "https://viewer.example"}
        r = c.get("/models", headers={**ok, "X-API-Key": KEY})
        assert r.headers["access-control-allow-origin"] == "https://viewer.example"
        r = c.get("/models", headers={"Origin": "https://evil.example", "X-API-Key": KEY})
        assert "access-control-allow-origin" not in r.headers
        # a preflight carries no key; it is answered by CORS, before the key check
        pre = {
            "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "x-api-key",
        }
        r = c.options("/shapes", headers={**ok, **pre})
        assert (
            r.status_code == 200
            and "x-api-key" in r.headers["access-control-allow-headers"].lower()
        )
        r = c.options("/shapes", headers={"Origin": "https://evil.example", **pre})
        assert r.status_code == 400
        # the actual request still needs the key
        assert c.post("/shapes", headers=ok).status_code == 401


# ---------------------------------------------------------------------------
# nothing from a request reaches the file system or the network


def test_ids_and_file_names_never_become_paths(tmp_path: Path, opened: list[str]) -> None:
    target = tmp_path / "outside.npz"
    target.write_bytes(b"not for you")
    hostile_ids = [
        "../outside",
        "../../outside.npz",
        str(target),
        "%2e%2e%2foutside",
        "0" * 31 + "/",
        "0" * 32 + ".npz",
        "file:///etc/passwd",
        "http://127.0.0.1:9/x",
    ]
    with TestClient(create_app(_settings(tmp_path))) as c:
        opened.clear()
        for sid in hostile_ids:
            r = c.post("/descriptors", data={"shape_id": sid, "model": "hks"})
            assert r.status_code == 404 and r.json()["error"] == "shape_not_found", r.text
            assert c.get(f"/shapes/{sid}").status_code in (404, 405)
            assert c.delete(f"/shapes/{sid}").status_code in (404, 405)
        for name in ("../../outside.ply", str(tmp_path / "x" / "evil.ply"), "/etc/passwd.ply"):
            r = c.post("/shapes", files={"file": (name, MESH)})
            assert r.status_code == 201, r.text
    seen = list(opened)
    assert target.read_bytes() == b"not for you"
    cache = (tmp_path / "cache").resolve()
    for p in seen:
        assert Path(p).resolve().is_relative_to(cache), f"opened {p} outside the cache"
    assert not (tmp_path / "x").exists()
    names = {p.name for p in (cache / "shapes").iterdir()}
    assert names and all(len(n) == 36 and n.endswith(".npz") for n in names), names


# ---------------------------------------------------------------------------
# static checks of the source tree

ALL_CODE = ["lscnn", "benchmarks", "tests"]
#: the training stack (torch checkpoints) is not served
NOT_SERVED = [ROOT / "lscnn" / "training", ROOT / "lscnn" / "export"]


def _files(folders: list[str]) -> list[Path]:
    return [p for f in folders for p in sorted((ROOT / f).rglob("*.py"))]


def _served() -> list[Path]:
    """What the web service imports: the package without its training stack."""
    return [p for p in _files(["lscnn"]) if not any(p.is_relative_to(n) for n in NOT_SERVED)]


def _calls(paths: list[Path]) -> Iterator[tuple[Path, ast.Call]]:
    for path in paths:
        tree = ast.parse(path.read_text(), filename=str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                yield path, node


def _name(func: ast.expr) -> str:
    parts = []
    while isinstance(func, ast.Attribute):
        parts.append(func.attr)
        func = func.value
    if isinstance(func, ast.Name):
        parts.append(func.id)
    return ".".join(reversed(parts))


def test_np_load_never_allows_pickles() -> None:
    """No np.load anywhere passes allow_pickle other than False; served code says so explicitly."""
    served = set(_served())
    for path, call in _calls(_files(ALL_CODE)):
        if _name(call.func) not in ("np.load", "numpy.load"):
            continue
        kw = {k.arg: k.value for k in call.keywords}
        where = f"{path.relative_to(ROOT)}:{call.lineno}"
        if "allow_pickle" in kw:
            value = kw["allow_pickle"]
            assert isinstance(value, ast.Constant) and value.value is False, where
        else:
            assert path not in served, f"{where}: allow_pickle=False"


def test_served_code_never_unpickles() -> None:
    banned = {"pickle.load", "pickle.loads", "torch.load", "joblib.load", "dill.load"}
    assert len(_served()) > 30
    for path, call in _calls(_served()):
        assert _name(call.func) not in banned, f"{path.relative_to(ROOT)}:{call.lineno}"
    for path in _served():
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import | ast.ImportFrom):
                names = [a.name for a in node.names] + [getattr(node, "module", "") or ""]
                assert not {"pickle", "dill", "joblib"} & set(names), path


# ---------------------------------------------------------------------------
# issue 24: bounded metrics labels, JSON for refused preflights, Accept with q values


def test_made_up_methods_and_paths_add_no_metric_series(tmp_path: Path) -> None:
    """2000 requests with methods M1..M2000 gave 2144 series; an 8000-character method
    became a label. Unknown methods are one label, unknown paths another."""
    with TestClient(create_app(_settings(tmp_path))) as c:

        def series() -> set[str]:
            text = c.get("/metrics").text
            return {ln.rsplit(" ", 1)[0] for ln in text.splitlines() if ln.startswith("lscnn_")}

        series()  # /metrics itself gets its labels
        for i in range(10):  # each kind once: the labels they get
            c.request(f"M{i}", "/models")
            c.get(f"/no/such/path/{i}")
        c.request("X" * 8000, "/healthz")
        before = series()
        for i in range(10, 2000):
            c.request(f"M{i}", "/models")
            c.get(f"/no/such/path/{i}")
        c.request("Y" * 8000, "/healthz")
        assert series() == before  # no new series
        assert all(len(s) < 200 for s in before), max(before, key=len)
        text = c.get("/metrics").text
        assert 'method="other"' in text and 'route="unmatched"' in text
        assert "M17" not in text and "/no/such/path" not in text


def test_refused_preflight_gets_the_json_error_body(tmp_path: Path) -> None:
    st = _settings(tmp_path, cors_origins=["https://viewer.example"])
    with TestClient(create_app(st)) as c:
        r = c.options(
            "/shapes",
            headers={"Origin": "https://evil.example", "Access-Control-Request-Method": "PUT"},
        )
        assert r.status_code == 400 and r.headers["content-type"] == "application/json"
        body = r.json()
        assert body["error"] == "cors_refused"
        assert "https://viewer.example" in body["detail"]
        assert "'https://evil.example'" in body["detail"] and "'PUT'" in body["detail"]


def test_accept_header_q_values_are_honoured() -> None:
    from lscnn.service.encoding import JSON, NPY, PLY, negotiate

    offered = (JSON, NPY, PLY)
    assert negotiate(f"{NPY};q=0, {PLY};q=0", offered) == JSON  # was PLY
    assert negotiate(f"{PLY};q=0.2, {NPY};q=0.9", offered) == NPY
    assert negotiate(f"{NPY}, {JSON}", offered) == NPY  # equal q: the one listed first
    assert negotiate("application/*;q=0.5, application/json;q=0.1", offered) == NPY
    assert negotiate("*/*", offered) == JSON and negotiate(None, offered) == JSON
    assert negotiate(f"{NPY};q=bogus", offered) == JSON
