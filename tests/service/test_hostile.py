"""Hostile and broken uploads through the HTTP API: a clear 4xx, fast, in bounded memory.

tests/core/test_io.py checks the parsers one by one; this file sends a corpus of bad
files in every supported format through ``POST /shapes`` (parse and validate
only, no eigensolver) and requires, for each one, a 4xx whose JSON body is
``{"error": <code>, "detail": <text>}`` within a second. Files naming external
resources must not make the server open a file or a socket.
"""

from __future__ import annotations

import io
import json
import socket
import struct
import threading
import time
import tracemalloc
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from conftest import bumpy
from fastapi.testclient import TestClient

from lscnn.service.app import create_app
from lscnn.service.settings import Settings

MAX_VERTICES = 5000
MAX_UPLOAD = 1_000_000
HUGE = 10**10

SPHERE = trimesh.creation.icosphere(subdivisions=1)  # 42 vertices, 80 faces
V = np.round(np.asarray(SPHERE.vertices) * 64) / 64
F = np.asarray(SPHERE.faces, dtype=np.int64)


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    settings = Settings(
        model_dir=tmp_path_factory.mktemp("no-models"),
        cache_dir=tmp_path_factory.mktemp("cache"),
        max_upload_bytes=MAX_UPLOAD,
        max_vertices=MAX_VERTICES,
        workers=2,
        queue_size=4,
    )
    with TestClient(create_app(settings)) as c:
        yield c


# ---------------------------------------------------------------------------
# writers


def _export(m: trimesh.Trimesh, fmt: str, **kw: Any) -> bytes:
    out = m.export(file_type=fmt, **kw)
    return out.encode() if isinstance(out, str) else bytes(out)


def _mesh(v: np.ndarray = V, f: np.ndarray = F) -> trimesh.Trimesh:
    return trimesh.Trimesh(v, f, process=False, validate=False)


def _off(v: np.ndarray, f: np.ndarray | None = None) -> bytes:
    f = np.zeros((0, 3), np.int64) if f is None else f
    lines = ["OFF", f"{len(v)} {len(f)} 0"]
    lines += [" ".join(repr(float(c)) for c in row) for row in v]
    lines += ["3 " + " ".join(str(int(i)) for i in row) for row in f]
    return ("\n".join(lines) + "\n").encode()


def _xyz(v: np.ndarray) -> bytes:
    return "".join(" ".join(repr(float(c)) for c in row) + "\n" for row in v).encode()


def _obj(v: np.ndarray, f: np.ndarray | None = None, head: str = "") -> bytes:
    lines = [head] if head else []
    lines += ["v " + " ".join(repr(float(c)) for c in row) for row in v]
    lines += ["f " + " ".join(str(int(i) + 1) for i in row) for row in (f if f is not None else [])]
    return ("\n".join(lines) + "\n").encode()


def _ply_binary_raw(v: np.ndarray, f: np.ndarray) -> bytes:
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
        f"element face {len(f)}\nproperty list uchar int vertex_indices\nend_header\n"
    ).encode()
    rows = np.zeros(len(f), dtype=[("n", "u1"), ("i", "<i4", (3,))])
    rows["n"], rows["i"] = 3, f
    return header + np.asarray(v, "<f4").tobytes() + rows.tobytes()


def _gltf(uri: str | None = None) -> dict[str, Any]:
    """A one-triangle glTF whose geometry buffer lives at ``uri``."""
    blob = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "<f4").tobytes()
    buffer: dict[str, Any] = {"byteLength": len(blob)}
    if uri is not None:
        buffer["uri"] = uri
    return {
        "asset": {"version": "2.0"},
        "scenes": [{"nodes": [0]}],
        "scene": 0,
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 4}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(blob)}],
        "buffers": [buffer],
    }


def _glb(tree: dict[str, Any], blob: bytes = b"") -> bytes:
    js = json.dumps(tree).encode()
    js += b" " * (-len(js) % 4)
    chunks = struct.pack("<II", len(js), 0x4E4F534A) + js
    if blob:
        blob += b"\0" * (-len(blob) % 4)
        chunks += struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def _cut_mid_line(data: bytes, frac: float = 0.5) -> bytes:
    """Cut a text file after the first coordinate of a line near ``frac`` of its length."""
    start = data.index(b"\n", int(len(data) * frac)) + 1
    return data[: data.index(b" ", data.index(b" ", start) + 1)]


# ---------------------------------------------------------------------------
# the corpus: name -> (bytes, upload file name, expected status, expected error code)

GARBAGE = np.random.default_rng(7).integers(0, 256, 4000, dtype=np.uint8).tobytes()
PLY_XYZ = b"property float x\nproperty float y\nproperty float z\n"


def _truncated() -> dict[str, tuple[bytes, str]]:
    m = _mesh()
    ply_b = _export(m, "ply", encoding="binary")
    glb = _export(m, "glb")
    gltf = trimesh.exchange.gltf.export_gltf(trimesh.Scene(m), embed_buffers=True)["model.gltf"]
    stl_b = _export(m, "stl")
    stl_a = trimesh.exchange.stl.export_stl_ascii(m).encode()
    ply_a = _export(m, "ply", encoding="ascii")
    return {
        "off": (_off(V, F)[: len(_off(V, F)) // 2], "t.off"),
        "ply-ascii": (ply_a[: len(ply_a) * 2 // 3], "t.ply"),
        "ply-binary": (ply_b[:-101], "t.ply"),
        "obj": (_cut_mid_line(_obj(V, F), 0.2), "t.obj"),
        "stl-binary": (stl_b[:-7], "t.stl"),
        "stl-ascii": (stl_a[: len(stl_a) // 2], "t.stl"),
        "glb": (glb[: len(glb) // 2], "t.glb"),
        "gltf": (bytes(gltf)[: len(gltf) // 2], "t.gltf"),
        "xyz": (_cut_mid_line(_xyz(V)), "t.xyz"),
    }


def _corpus() -> dict[str, tuple[bytes, str, int, str]]:
    cases: dict[str, tuple[bytes, str, int, str]] = {}
    for fmt, (data, name) in _truncated().items():
        cases[f"truncated-{fmt}"] = (data, name, 422, "bad_format")
    for ext in ("off", "ply", "obj", "stl", "glb", "gltf", "xyz"):
        cases[f"garbage-{ext}"] = (GARBAGE, f"g.{ext}", 422, "bad_format")
        cases[f"text-garbage-{ext}"] = (b"not a shape at all\n" * 20, f"g.{ext}", 422, "bad_format")
    cases["garbage-unknown-extension"] = (GARBAGE, "g.bin", 422, "bad_format")
    cases["empty"] = (b"", "e.ply", 422, "empty_shape")

    huge = {
        "huge-ply-ascii": b"ply\nformat ascii 1.0\nelement vertex %d\n" % HUGE
        + PLY_XYZ
        + b"end_header\n0 0 0\n1 0 0\n0 1 0\n",
        "huge-ply-binary": b"ply\nformat binary_little_endian 1.0\nelement vertex %d\n" % HUGE
        + PLY_XYZ
        + b"end_header\n"
        + b"\0" * 36,
        "huge-off": b"OFF\n%d 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" % HUGE,
    }
    for name, data in huge.items():
        cases[name] = (data, "h." + name.rsplit("-", 2)[1], 413, "too_many_vertices")
    stl = bytearray(_export(_mesh(), "stl"))
    stl[80:84] = struct.pack("<I", 2**32 - 1)
    cases["huge-stl-count"] = (bytes(stl), "h.stl", 422, "bad_format")  # cannot fit the bytes
    tree = _gltf()
    tree["accessors"][0]["count"] = HUGE
    cases["huge-glb-accessor"] = (_glb(tree, b"\0" * 36), "h.glb", 413, "too_many_vertices")

    past = F.copy()
    past[5, 1] = len(V) + 100
    cases["face-past-end-off"] = (_off(V, past), "f.off", 422, "face_index_out_of_range")
    cases["face-past-end-ply"] = (
        _ply_binary_raw(V, past),
        "f.ply",
        422,
        "face_index_out_of_range",
    )
    cases["face-past-end-obj"] = (_obj(V, past), "f.obj", 422, "face_index_out_of_range")
    neg = F.copy()
    neg[0, 0] = -1
    cases["face-negative-off"] = (_off(V, neg), "f.off", 422, "face_index_out_of_range")

    for bad in ("nan", "inf", "-inf"):
        v = V.copy()
        v[3, 1] = float(bad)
        cases[f"{bad}-off"] = (_off(v, F), "n.off", 422, "non_finite_coordinates")
        cases[f"{bad}-xyz"] = (_xyz(v), "n.xyz", 422, "non_finite_coordinates")
        cases[f"{bad}-ply-binary"] = (
            _ply_binary_raw(v, F),
            "n.ply",
            422,
            "non_finite_coordinates",
        )
    cases["nan-obj"] = (
        _obj(V, F).replace(b"v ", b"v nan ", 1),
        "n.obj",
        422,
        "non_finite_coordinates",
    )
    cases["overflowing-coordinates"] = (
        _off(V * 1e300, F),
        "o.off",
        422,
        "non_finite_coordinates",
    )

    same = np.ones((50, 3))
    cases["all-equal-mesh"] = (_off(same, F[:40] % 50), "s.off", 422, "degenerate_shape")
    cases["all-equal-cloud"] = (_xyz(same), "s.xyz", 422, "degenerate_shape")
    t = np.linspace(0, 1, 400)[:, None]
    cases["collinear-cloud"] = (_xyz(t * [1.0, 2.0, 3.0] + 5), "c.xyz", 422, "degenerate_shape")
    cases["collinear-mesh"] = (_off(t * [1.0, 2.0, 3.0], F % 400), "c.off", 422, "degenerate_shape")

    big = np.random.default_rng(0).normal(size=(MAX_VERTICES + 1, 3))
    cases["too-many-vertices-xyz"] = (_xyz(big), "b.xyz", 413, "too_many_vertices")
    cases["too-many-vertices-obj"] = (_obj(big), "b.obj", 413, "too_many_vertices")
    cases["too-many-vertices-ply"] = (
        _export(trimesh.PointCloud(big), "ply"),
        "b.ply",
        413,
        "too_many_vertices",
    )
    return cases


CORPUS = _corpus()


def _post(client: TestClient, data: bytes, name: str, **form: str) -> Any:
    return client.post(
        "/shapes", files={"file": (name, data, "application/octet-stream")}, data=form
    )


@pytest.mark.parametrize("case", sorted(CORPUS))
def test_hostile_file_gets_a_clear_4xx_fast(client: TestClient, case: str) -> None:
    data, name, status, code = CORPUS[case]
    t0 = time.perf_counter()
    r = _post(client, data, name)
    elapsed = time.perf_counter() - t0
    assert r.status_code == status, r.text
    body = r.json()
    assert set(body) == {"error", "detail"} and body["error"] == code, body
    assert len(body["detail"]) > 10
    assert elapsed < 1.0, f"{case}: {elapsed:.2f} s"


def test_every_format_is_in_the_corpus() -> None:
    kinds = {case.split("-", 1)[1] for case in CORPUS if case.startswith("truncated-")}
    assert {"off", "ply-ascii", "ply-binary", "obj", "stl-binary", "glb", "gltf", "xyz"} <= kinds


@pytest.mark.parametrize("case", ["huge-ply-ascii", "huge-ply-binary", "huge-off"])
def test_huge_header_allocates_nothing(client: TestClient, case: str) -> None:
    """A header that claims 10^10 vertices is refused before any array is made."""
    data, name, status, _ = CORPUS[case]
    _post(client, data, name)  # warm up imports and caches outside the measurement
    tracemalloc.start()
    try:
        r = _post(client, data, name)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert r.status_code == status
    assert peak < 50 * 2**20, f"peak {peak / 2**20:.1f} MiB"
    # without a vertex limit the byte length refuses it, still before allocation
    from lscnn.errors import ShapeFormatError
    from lscnn.io import load_shape

    with pytest.raises(ShapeFormatError, match="10000000000"):
        load_shape(data, name.rsplit(".", 1)[1])


def test_forced_format_on_garbage(client: TestClient) -> None:
    for fmt in ("off", "ply", "obj", "stl", "glb", "gltf", "xyz"):
        r = _post(client, GARBAGE, "upload.bin", format=fmt)
        assert r.status_code == 422 and r.json()["error"] == "bad_format", (fmt, r.text)


def test_upload_over_the_limit_is_refused(client: TestClient) -> None:
    r = _post(client, b"0 0 0\n" * (MAX_UPLOAD // 6 + 10), "big.xyz")
    assert r.status_code == 413 and r.json()["error"] == "upload_too_large"

    def chunks() -> Iterator[bytes]:  # no Content-Length: counted while streaming
        for _ in range(40):
            yield b"x" * 65536

    r = client.post(
        "/shapes", content=chunks(), headers={"Content-Type": "multipart/form-data; boundary=b"}
    )
    assert r.status_code == 413 and r.json()["error"] == "upload_too_large"


def test_triangle_soup_descriptors_never_500(client: TestClient) -> None:
    """Disjoint triangles (each shrunk towards its centre, so no two share a corner):
    K or more components, all λ = 0.

    This was an HTTP 500 (a bare ValueError from the HKS scales).
    """
    b = bumpy(2)  # 320 triangles
    tri = b.vertices[b.faces]
    tri = 0.9 * tri + 0.1 * tri.mean(axis=1, keepdims=True)
    stl = _export(_mesh(tri.reshape(-1, 3), np.arange(tri.shape[0] * 3).reshape(-1, 3)), "stl")
    for model in ("hks", "wks", "gps"):
        r = client.post("/descriptors", files={"file": ("soup.stl", stl)}, data={"model": model})
        assert r.status_code in (200, 422), r.text
        if r.status_code == 422:  # all components refused, or the largest one kept (too small)
            assert r.json()["error"] in ("degenerate_shape", "too_few_vertices"), r.text


# ---------------------------------------------------------------------------
# external references: never opened, never fetched


class _Listener:
    """A TCP listener that records every connection made to it."""

    def __init__(self) -> None:
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(8)
        self.sock.settimeout(0.1)
        self.port = int(self.sock.getsockname()[1])
        self.connections = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                conn, _ = self.sock.accept()
            except (TimeoutError, OSError):
                continue
            self.connections += 1
            conn.close()

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2)
        self.sock.close()


def test_external_references_are_never_opened(
    client: TestClient, tmp_path: Path, opened: list[str]
) -> None:
    blob = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "<f4").tobytes()
    sentinel = tmp_path / "sentinel_buffer.bin"
    sentinel.write_bytes(blob)  # would load fine if anyone read it
    mtl = tmp_path / "sentinel.mtl"
    mtl.write_text("newmtl a\nmap_Kd sentinel.png\n")
    opened.clear()  # the writes above
    listener = _Listener()
    url = f"http://127.0.0.1:{listener.port}"
    try:
        uris = [
            sentinel.name,
            str(sentinel),
            sentinel.as_uri(),
            f"{url}/sentinel_buffer.bin",
            "../../../../etc/passwd",
        ]
        for uri in uris:
            for data, name in (
                (json.dumps(_gltf(uri)).encode(), "x.gltf"),
                (_glb(_gltf(uri)), "x.glb"),
            ):
                r = _post(client, data, name)
                assert r.status_code == 422, r.text
                assert r.json()["error"] == "bad_format"
                assert "external resources are not loaded" in r.json()["detail"]
        for lib in (str(mtl), mtl.name, f"{url}/sentinel.mtl"):
            r = _post(client, _obj(V, F, head=f"mtllib {lib}\nusemtl a"), "x.obj")
            assert r.status_code == 201, r.text  # the geometry is fine; the library is ignored
            assert r.json()["n_vertices"] == len(V)
        time.sleep(0.3)  # let the listener see a late connection, if there were one
    finally:
        listener.close()
    assert listener.connections == 0
    touched = [p for p in opened if Path(p).name in {sentinel.name, mtl.name, "passwd"}]
    assert touched == []


# ---------------------------------------------------------------------------
# issue 24: /similarity answers are bounded


def test_similarity_values_are_bounded(tmp_path: Path) -> None:
    """The answer has len(vertex) x N values: past LSCNN_MAX_SIMILARITY_VALUES a clear 422
    before any descriptor is computed (997 values on a 5K shape were a 92 MB body)."""
    from conftest import icosphere

    s = icosphere(3)  # 642 vertices
    ply = _export(_mesh(s.vertices, s.faces), "ply")
    settings = Settings(
        model_dir=tmp_path / "no-models",
        cache_dir=tmp_path / "cache",
        max_similarity_values=3 * 642,
    )
    with TestClient(create_app(settings)) as c:
        ok = c.post(
            "/similarity",
            files={"file": ("s.ply", ply)},
            data={"model": "hks", "vertex": ["0", "5", "641"]},
            headers={"Accept": "application/x-npy"},
        )
        assert ok.status_code == 200, ok.text
        dist = np.load(io.BytesIO(ok.content), allow_pickle=False)
        assert dist.shape == (3, 642) and dist.dtype == np.float32
        assert np.all(dist[[0, 1, 2], [0, 5, 641]] == 0)
        r = c.post(
            "/similarity",
            files={"file": ("s.ply", ply)},
            data={"model": "hks", "vertex": ["0", "1", "2", "3"]},
        )
        assert r.status_code == 422, r.text
        body = r.json()
        assert body["error"] == "too_many_values"
        assert "4 x 642 = 2568" in body["detail"] and "at most 3 vertex values" in body["detail"]
