"""Tests of :mod:`lscnn.io`: every format, sniffing, safety and bad files.

All test files are generated here, either by trimesh's exporters or by hand.
Coordinates are multiples of 1/64 so that float32 formats (PLY ``float``,
STL, glTF) and 8-digit text exports represent them exactly, which lets the
round trips compare with ``array_equal``.
"""

from __future__ import annotations

import base64
import builtins
import io
import json
import os
import socket
import struct
import time
import tracemalloc
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lscnn.errors import (
    DegenerateShapeError,
    EmptyShapeError,
    FaceIndexError,
    NonFiniteCoordinatesError,
    ShapeError,
    ShapeFormatError,
    TooFewVerticesError,
    TooManyFacesError,
    TooManyVerticesError,
)
from lscnn.io import SUPPORTED_FORMATS, load_shape, sniff_format

HUGE = 10**10


# ---------------------------------------------------------------------------
# test shapes and writers


def _mesh() -> tuple[np.ndarray, np.ndarray]:
    """A shuffled icosphere with a referenced duplicate and an unreferenced vertex."""
    m = trimesh.creation.icosphere(subdivisions=1)
    perm = np.random.default_rng(0).permutation(len(m.vertices))
    inverse = np.argsort(perm)
    v = np.round(m.vertices[perm] * 64) / 64
    f = inverse[m.faces]
    dup = len(v)
    v = np.vstack([v, v[f[0, 0]], [5.0, 5.0, 5.0]])  # duplicate of a vertex, stray point
    f = f.copy()
    f[0, 0] = dup  # the duplicate is used by a face; the stray point by none
    return v, f


V, F = _mesh()
N = len(V)


def _trimesh() -> trimesh.Trimesh:
    return trimesh.Trimesh(V, F, process=False)


def _as_bytes(data: Any) -> bytes:
    return data.encode() if isinstance(data, str) else bytes(data)


def _off(
    v: np.ndarray, faces: list[list[int]] | np.ndarray | None = None, kw: str = "OFF"
) -> bytes:
    faces = [] if faces is None else [list(map(int, f)) for f in faces]
    lines = [kw, f"{len(v)} {len(faces)} 0"]
    lines += [" ".join(repr(float(c)) for c in row) for row in v]
    lines += [" ".join(map(str, [len(f), *f])) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def _ply_ascii(v: np.ndarray, faces: list[list[int]] | np.ndarray | None = None) -> bytes:
    lines = ["ply", "format ascii 1.0", "comment made by test_io", f"element vertex {len(v)}"]
    lines += [f"property double {c}" for c in "xyz"]
    if faces is not None:
        lines += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
    lines.append("end_header")
    lines += [" ".join(repr(float(c)) for c in row) for row in v]
    if faces is not None:
        lines += [" ".join(map(str, [len(f), *map(int, f)])) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def _ply_binary(v: np.ndarray, faces: np.ndarray | None = None, endian: str = "<") -> bytes:
    name = "binary_little_endian" if endian == "<" else "binary_big_endian"
    header = ["ply", f"format {name} 1.0", f"element vertex {len(v)}"]
    header += [f"property double {c}" for c in "xyz"]
    body = np.asarray(v, dtype=f"{endian}f8").tobytes()
    if faces is not None:
        faces = np.asarray(faces)
        header += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
        rows = np.zeros(len(faces), dtype=[("n", "u1"), ("i", f"{endian}i4", (faces.shape[1],))])
        rows["n"] = faces.shape[1]
        rows["i"] = faces
        body += rows.tobytes()
    return ("\n".join([*header, "end_header"]) + "\n").encode() + body


def _xyz(v: np.ndarray) -> bytes:
    return "".join(" ".join(repr(float(c)) for c in row) + "\n" for row in v).encode()


def _obj(v: np.ndarray, faces: np.ndarray | None, extra: str = "") -> bytes:
    lines = [extra] if extra else []
    lines += ["v " + " ".join(repr(float(c)) for c in row) for row in v]
    if faces is not None:
        lines += ["f " + " ".join(str(int(i) + 1) for i in f) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def _export(fmt: str) -> bytes:
    """The test mesh exported by trimesh (``ply-ascii``/``ply-binary`` pick the encoding)."""
    m = _trimesh()
    if fmt == "ply-ascii":
        return _as_bytes(m.export(file_type="ply", encoding="ascii"))
    if fmt == "ply-binary":
        return _as_bytes(m.export(file_type="ply", encoding="binary"))
    if fmt == "stl-ascii":
        return _as_bytes(trimesh.exchange.stl.export_stl_ascii(m))
    if fmt == "gltf":
        out = trimesh.exchange.gltf.export_gltf(trimesh.Scene(m), embed_buffers=True)
        return _as_bytes(out["model.gltf"])
    if fmt == "xyz":
        return _xyz(V)
    return _as_bytes(m.export(file_type=fmt))


# hand-built glTF ------------------------------------------------------------

Prim = tuple[np.ndarray, "np.ndarray | None", int]  # vertices, triangles, mode


def _gltf_parts(
    meshes: list[list[Prim]],
    nodes: list[dict[str, Any]] | None = None,
    roots: list[int] | None = None,
) -> tuple[dict[str, Any], bytes]:
    """A glTF tree and its binary buffer, float32 positions and uint32 indices."""
    blob = b""
    accessors: list[dict[str, Any]] = []
    views: list[dict[str, Any]] = []

    def add(array: np.ndarray, kind: str, component: int) -> int:
        nonlocal blob
        data = array.tobytes()
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        blob += data + b"\0" * (-len(data) % 4)
        count = array.shape[0] if kind == "VEC3" else array.size
        accessors.append(
            {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
        )
        return len(accessors) - 1

    tree_meshes = []
    for prims in meshes:
        out = []
        for vertices, tris, mode in prims:
            prim: dict[str, Any] = {
                "attributes": {"POSITION": add(np.asarray(vertices, "<f4"), "VEC3", 5126)},
                "mode": mode,
            }
            if tris is not None:
                prim["indices"] = add(np.asarray(tris, "<u4").reshape(-1), "SCALAR", 5125)
            out.append(prim)
        tree_meshes.append({"primitives": out})
    tree: dict[str, Any] = {
        "asset": {"version": "2.0"},
        "meshes": tree_meshes,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob)}],
    }
    if nodes is not None:
        tree["nodes"] = nodes
        tree["scenes"] = [{"nodes": roots if roots is not None else list(range(len(nodes)))}]
        tree["scene"] = 0
    return tree, blob


def _gltf_bytes(tree: dict[str, Any], blob: bytes) -> bytes:
    tree = json.loads(json.dumps(tree))
    uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    tree["buffers"][0]["uri"] = uri
    return json.dumps(tree).encode()


def _glb_bytes(tree: dict[str, Any], blob: bytes) -> bytes:
    js = json.dumps(tree).encode()
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(js) + 8 + len(blob)
    return (
        struct.pack("<4sII", b"glTF", 2, total)
        + struct.pack("<II", len(js), 0x4E4F534A)
        + js
        + struct.pack("<II", len(blob), 0x004E4942)
        + blob
    )


# watching the file system and the network -----------------------------------


@pytest.fixture
def watch(monkeypatch: pytest.MonkeyPatch) -> Iterator[dict[str, list[Any]]]:
    """Record every ``open`` and every socket connection attempt (which fails)."""
    seen: dict[str, list[Any]] = {"opened": [], "connect": []}

    def recording(real: Callable[..., Any]) -> Callable[..., Any]:
        def wrapper(file: Any, *args: Any, **kwargs: Any) -> Any:
            seen["opened"].append(str(os.fspath(file)) if not isinstance(file, int) else file)
            return real(file, *args, **kwargs)

        return wrapper

    monkeypatch.setattr(builtins, "open", recording(builtins.open))
    monkeypatch.setattr(io, "open", recording(io.open))
    monkeypatch.setattr(os, "open", recording(os.open))

    def no_network(*args: Any, **kwargs: Any) -> Any:
        seen["connect"].append(args)
        raise OSError("network access in a test")

    monkeypatch.setattr(socket.socket, "connect", no_network)
    monkeypatch.setattr(socket, "create_connection", no_network)
    yield seen


def _touched(seen: dict[str, list[Any]], sentinel: Path) -> bool:
    return any(isinstance(p, str) and Path(p).name == sentinel.name for p in seen["opened"])


# ---------------------------------------------------------------------------
# round trips


@pytest.mark.parametrize("fmt", ["ply-ascii", "ply-binary", "off", "obj", "glb", "gltf"])
def test_round_trip_keeps_vertices_and_faces(fmt: str) -> None:
    shape = load_shape(_export(fmt))
    assert shape.vertices.dtype == np.float64
    assert shape.faces is not None and shape.faces.dtype == np.int64
    np.testing.assert_array_equal(shape.vertices, V)  # count, order, coordinates
    np.testing.assert_array_equal(shape.faces, F)
    assert shape.n_vertices == N
    assert (shape.vertices[-1] == 5.0).all()  # unreferenced vertex kept
    assert (shape.vertices[N - 2] == shape.vertices[F[1:]].reshape(-1, 3)).all(1).any()


@pytest.mark.parametrize("fmt", ["stl", "stl-ascii"])
def test_stl_lists_three_vertices_per_triangle(fmt: str) -> None:
    shape = load_shape(_export(fmt))
    np.testing.assert_array_equal(shape.vertices, V[F].reshape(-1, 3))
    np.testing.assert_array_equal(shape.faces, np.arange(3 * len(F)).reshape(-1, 3))


def test_binary_stl_whose_header_starts_with_solid() -> None:
    data = bytearray(_export("stl"))
    data[:16] = b"solid exporterX "
    assert sniff_format(bytes(data)) == "stl"
    shape = load_shape(bytes(data))
    np.testing.assert_array_equal(shape.vertices, V[F].reshape(-1, 3))


def test_xyz_round_trip() -> None:
    shape = load_shape(_xyz(V), "xyz")
    assert shape.faces is None
    np.testing.assert_array_equal(shape.vertices, V)


@pytest.mark.parametrize("fmt", ["ply-binary", "off", "stl", "glb", "xyz"])
def test_load_from_path(tmp_path: Path, fmt: str) -> None:
    ext = {"ply-binary": "PLY", "xyz": "pts"}.get(fmt, fmt)
    path = tmp_path / f"shape.{ext}"
    path.write_bytes(_export(fmt))
    a, b = load_shape(path), load_shape(str(path))
    np.testing.assert_array_equal(a.vertices, b.vertices)
    assert a.n_vertices == (3 * len(F) if fmt == "stl" else N)
    bare = tmp_path / "no_extension"
    bare.write_bytes(_export(fmt))
    assert load_shape(bare).n_vertices == a.n_vertices


def test_missing_path_is_file_not_found(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError):
        load_shape(tmp_path / "absent.ply")


def test_source_of_wrong_type() -> None:
    with pytest.raises(TypeError, match="path or bytes"):
        load_shape(12)  # type: ignore[arg-type]


def test_format_argument() -> None:
    data = _export("off")
    assert load_shape(bytearray(data), "OFF").n_vertices == N
    assert load_shape(memoryview(data), ".off").n_vertices == N
    with pytest.raises(ShapeFormatError, match="off, ply, obj, stl, glb, gltf, xyz"):
        load_shape(data, "dae")
    with pytest.raises(ShapeFormatError):
        load_shape(data, "ply")  # the stated format wins over the content


# ---------------------------------------------------------------------------
# PLY


@pytest.mark.parametrize("writer", [_ply_ascii, _ply_binary])
def test_ply_without_faces_is_a_point_cloud(writer: Callable[..., bytes]) -> None:
    shape = load_shape(writer(V))
    assert shape.faces is None and shape.is_point_cloud
    np.testing.assert_array_equal(shape.vertices, V)


@pytest.mark.parametrize("writer", [_ply_ascii, _ply_binary])
def test_ply_with_faces_exact(writer: Callable[..., bytes]) -> None:
    shape = load_shape(writer(V, F))
    np.testing.assert_array_equal(shape.vertices, V)
    np.testing.assert_array_equal(shape.faces, F)


def test_big_endian_ply() -> None:
    shape = load_shape(_ply_binary(V, F, endian=">"))
    np.testing.assert_array_equal(shape.vertices, V)
    np.testing.assert_array_equal(shape.faces, F)


QUAD_V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0], [2, 1, 0], [9, 9, 9.0]])
QUADS = np.array([[0, 1, 2, 3], [1, 4, 5, 2]])
QUAD_TRIS = {(0, 1, 2), (0, 2, 3), (1, 4, 5), (1, 5, 2)}


def _tri_set(faces: np.ndarray | None) -> set[tuple[int, ...]]:
    """Triangles up to rotation (orientation is kept)."""
    assert faces is not None
    out = set()
    for f in faces.tolist():
        k = f.index(min(f))
        out.add(tuple(f[k:] + f[:k]))
    return out


@pytest.mark.parametrize(
    "data",
    [
        _ply_ascii(QUAD_V, QUADS),
        _ply_binary(QUAD_V, QUADS),
        _off(QUAD_V, QUADS),
        _obj(QUAD_V, QUADS),
    ],
    ids=["ply-ascii", "ply-binary", "off", "obj"],
)
def test_quads_are_triangulated_vertices_untouched(data: bytes) -> None:
    shape = load_shape(data)
    np.testing.assert_array_equal(shape.vertices, QUAD_V)
    assert _tri_set(shape.faces) == QUAD_TRIS


def test_ascii_ply_with_mixed_polygons_and_extra_properties() -> None:
    header = (
        "ply\nformat ascii 1.0\nelement vertex 7\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
    )
    rows = [" ".join(str(c) for c in row) + " 255 0 0" for row in QUAD_V]
    faces = ["4 0 1 2 3", "3 1 4 5", "3 1 5 2"]
    shape = load_shape((header + "\n".join(rows + faces) + "\n").encode())
    np.testing.assert_array_equal(shape.vertices, QUAD_V)
    assert _tri_set(shape.faces) == QUAD_TRIS


def test_ply_texture_file_is_never_opened(tmp_path: Path, watch: dict[str, list[Any]]) -> None:
    sentinel = tmp_path / "sentinel_texture.png"
    sentinel.write_bytes(b"\x89PNG not really")
    data = _ply_ascii(V, F).replace(
        b"comment made by test_io", f"comment TextureFile {sentinel}".encode()
    )
    path = tmp_path / "textured.ply"
    path.write_bytes(data.replace(str(sentinel).encode(), sentinel.name.encode()))
    watch["opened"].clear()
    for source in (data, path):
        shape = load_shape(source)
        np.testing.assert_array_equal(shape.vertices, V)
    assert not _touched(watch, sentinel)


# ---------------------------------------------------------------------------
# OFF


def test_off_variants_and_comments() -> None:
    body = "# a comment\n\nCOFF\n# counts\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
    body += "0 1 0 0 0 255 255  # trailing comment\n3 0 1 2 128 128 128\n"
    shape = load_shape(body.encode())
    np.testing.assert_array_equal(shape.vertices, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_array_equal(shape.faces, [[0, 1, 2]])
    noff = b"NOFF 3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 2 1 0\n"
    np.testing.assert_array_equal(load_shape(noff).faces, [[2, 1, 0]])


def test_off_without_faces_is_a_point_cloud() -> None:
    shape = load_shape(_off(V))
    assert shape.faces is None
    np.testing.assert_array_equal(shape.vertices, V)


def test_binary_off_is_refused() -> None:
    with pytest.raises(ShapeFormatError, match="binary OFF"):
        load_shape(b"OFF BINARY\n" + b"\0" * 40)


def test_truncated_off() -> None:
    data = _off(V, F)
    lines = data.splitlines(keepends=True)
    with pytest.raises(ShapeFormatError, match=r"header declares 44 vertices and 80 faces"):
        load_shape(b"".join(lines[: len(lines) // 2]))


def test_bad_off_rows_name_the_line() -> None:
    with pytest.raises(ShapeFormatError, match="OFF line 4"):
        load_shape(b"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n")
    with pytest.raises(ShapeFormatError, match="OFF line 5"):
        load_shape(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 x\n3 0 1 2\n")
    with pytest.raises(ShapeFormatError, match="OFF line 6"):
        load_shape(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n")


# ---------------------------------------------------------------------------
# OBJ


def test_obj_with_texture_and_normal_indices_keeps_vertices() -> None:
    # trimesh would split vertices per (v, vt, vn) and drop the unreferenced one
    rng = np.random.default_rng(1)
    lines = ["o thing", "g group", "s 1"]
    lines += ["v " + " ".join(repr(float(c)) for c in row) for row in V]
    lines += [f"vt {u} {w}" for u, w in rng.random((3 * len(F), 2))]
    lines += ["vn 0 0 1", "usemtl red"]
    lines += [
        "f " + " ".join(f"{i + 1}/{3 * n + k + 1}/1" for k, i in enumerate(f))
        for n, f in enumerate(F)
    ]
    shape = load_shape("\n".join(lines).encode(), "obj")
    np.testing.assert_array_equal(shape.vertices, V)
    np.testing.assert_array_equal(shape.faces, F)


def test_obj_negative_indices_and_line_continuation() -> None:
    data = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 \\\n -1\nv 0 0 1\nf 1//1 2//1 -1//1\n"
    shape = load_shape(data)
    np.testing.assert_array_equal(shape.faces, [[0, 1, 2], [0, 1, 3]])
    assert shape.n_vertices == 4


def test_obj_without_faces_is_a_point_cloud() -> None:
    shape = load_shape(_obj(V, None))
    assert shape.faces is None
    np.testing.assert_array_equal(shape.vertices, V)


def test_obj_material_library_is_never_opened(tmp_path: Path, watch: dict[str, list[Any]]) -> None:
    sentinel = tmp_path / "sentinel.mtl"
    sentinel.write_text("newmtl red\nKd 1 0 0\nmap_Kd sentinel.png\n")
    absolute = _obj(V, F, extra=f"mtllib {sentinel}\nusemtl red")
    relative = _obj(V, F, extra="mtllib sentinel.mtl\nusemtl red")
    (tmp_path / "model.obj").write_bytes(relative)
    watch["opened"].clear()
    for source in (absolute, relative, tmp_path / "model.obj"):
        shape = load_shape(source)
        np.testing.assert_array_equal(shape.vertices, V)
    assert not _touched(watch, sentinel)
    assert any(str(p).endswith("model.obj") for p in watch["opened"])  # the watch works


def test_obj_bad_rows() -> None:
    with pytest.raises(ShapeFormatError, match="OBJ line 2"):
        load_shape(b"v 0 0 0\nv 1 0\n", "obj")
    with pytest.raises(ShapeFormatError, match="OBJ line 3"):
        load_shape(b"v 0 0 0\nv 1 0 0\nv 0 1 z\nf 1 2 3\n", "obj")
    with pytest.raises(ShapeFormatError, match="index 0"):
        load_shape(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "obj")
    with pytest.raises(FaceIndexError):
        load_shape(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "obj")


# ---------------------------------------------------------------------------
# XYZ


def test_xyz_comments_separators_and_extra_columns() -> None:
    data = (
        b"# scanner export\n"
        b"0.5 0.25 -1 0 0 1 255 0 0\n"
        b"\n"
        b"1,2,3,0.1,0.2\n"
        b"  4.5\t5.5\t6.5   # a point\n"
        b"7 8 9.75\n"
    )
    shape = load_shape(data, "xyz")
    assert shape.faces is None
    np.testing.assert_array_equal(
        shape.vertices, [[0.5, 0.25, -1], [1, 2, 3], [4.5, 5.5, 6.5], [7, 8, 9.75]]
    )


def test_pts_point_count_line_is_skipped() -> None:
    shape = load_shape(b"3\n0 0 0 10\n1 0 0 10\n0 1 0 10\n", "xyz")
    np.testing.assert_array_equal(shape.vertices, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])


def test_xyz_bad_rows_name_the_line() -> None:
    with pytest.raises(ShapeFormatError, match="XYZ line 3"):
        load_shape(b"0 0 0\n# c\n1 0\n0 1 0\n", "xyz")
    with pytest.raises(ShapeFormatError, match="XYZ line 2"):
        load_shape(b"0 0 0\n1 zero 0\n0 1 0\n", "xyz")


# ---------------------------------------------------------------------------
# glTF / GLB

TRI = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])
TRI2 = np.array([[0, 0, 1], [1, 0, 1], [0, 1, 1.0]])
SQUARE = np.array([[0, 0, 2], [2, 0, 2], [2, 2, 2], [0, 2, 2.0]])
SQUARE_F = np.array([[0, 1, 2], [0, 2, 3]])
ONE_TRI = np.array([[0, 1, 2]])


def _scene_tree() -> tuple[dict[str, Any], bytes]:
    c = np.sqrt(0.5)
    nodes: list[dict[str, Any]] = [
        {"mesh": 0, "translation": [10, 0, 0]},  # 0
        {"mesh": 1, "scale": [2, 2, 2]},  # 1
        {"children": [3, 1], "translation": [0, 100, 0]},  # 2, no mesh
        {"mesh": 2, "rotation": [0, 0, c, c]},  # 3, 90 degrees about z
        # 4: mesh 0 again, column-major matrix translating by (0, 0, -7)
        {"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -7, 1]},
    ]
    meshes: list[list[Prim]] = [
        [(TRI, ONE_TRI, 4)],
        [(TRI2, ONE_TRI, 4), (TRI, None, 4)],  # two primitives, the second unindexed
        [(SQUARE, SQUARE_F, 4)],
    ]
    return _gltf_parts(meshes, nodes, roots=[2, 0, 4])


def _expected_scene() -> tuple[np.ndarray, np.ndarray]:
    rz = lambda p: np.column_stack([-p[:, 1], p[:, 0], p[:, 2]])  # noqa: E731
    up = np.array([0, 100, 0])
    parts = [
        (rz(SQUARE) + up, SQUARE_F),  # node 3 (child of 2, listed first)
        (2 * TRI2 + up, ONE_TRI),  # node 1, primitive 0
        (2 * TRI + up, ONE_TRI),  # node 1, primitive 1
        (TRI + np.array([10, 0, 0]), ONE_TRI),  # node 0
        (TRI + np.array([0, 0, -7]), ONE_TRI),  # node 4
    ]
    offsets = np.cumsum([0] + [len(p[0]) for p in parts])
    vertices = np.vstack([p[0] for p in parts])
    faces = np.vstack([p[1] + o for p, o in zip(parts, offsets, strict=False)])
    return vertices, faces


@pytest.mark.parametrize("pack", [_gltf_bytes, _glb_bytes], ids=["gltf", "glb"])
def test_gltf_scene_order_and_transforms(pack: Callable[..., bytes]) -> None:
    data = pack(*_scene_tree())
    shape = load_shape(data)
    vertices, faces = _expected_scene()
    np.testing.assert_allclose(shape.vertices, vertices, atol=1e-12)
    np.testing.assert_array_equal(shape.faces, faces)


def test_gltf_without_scenes_takes_each_mesh_once() -> None:
    tree, blob = _gltf_parts([[(SQUARE, SQUARE_F, 4)], [(TRI, ONE_TRI, 4)]])
    shape = load_shape(_glb_bytes(tree, blob))
    np.testing.assert_array_equal(shape.vertices, np.vstack([SQUARE, TRI]))
    np.testing.assert_array_equal(shape.faces, np.vstack([SQUARE_F, ONE_TRI + 4]))


def test_trimesh_scene_export_matches_trimesh_transforms() -> None:
    scene = trimesh.Scene()
    rng = np.random.default_rng(3)
    for i in range(3):
        m = trimesh.creation.icosphere(subdivisions=1)
        m.vertices = np.round(m.vertices * 64) / 64
        transform = trimesh.transformations.random_rotation_matrix(rng.random(3))
        transform[:3, 3] = [3 * i, 0, 0]
        scene.add_geometry(m, node_name=f"n{i}", transform=transform)
    shape = load_shape(_as_bytes(scene.export(file_type="glb")))
    reference = scene.to_mesh()
    assert shape.n_vertices == len(reference.vertices)
    ours = np.sort(np.round(shape.vertices, 5), axis=0)
    theirs = np.sort(np.round(reference.vertices, 5), axis=0)
    np.testing.assert_allclose(ours, theirs, atol=1e-5)


def test_gltf_points_primitive_is_a_point_cloud() -> None:
    tree, blob = _gltf_parts([[(V, None, 0)]], nodes=[{"mesh": 0}])
    shape = load_shape(_gltf_bytes(tree, blob))
    assert shape.faces is None
    np.testing.assert_array_equal(shape.vertices, V)


def test_gltf_texture_and_material_are_ignored(tmp_path: Path, watch: dict[str, list[Any]]) -> None:
    sentinel_png = tmp_path / "sentinel.png"
    sentinel_png.write_bytes(b"\x89PNG\r\n\x1a\n not an image")
    sentinel_bin = tmp_path / "sentinel_image.bin"
    sentinel_bin.write_bytes(b"\0" * 64)
    tree, blob = _gltf_parts([[(V, F, 4)]], nodes=[{"mesh": 0}])
    tree["buffers"].append({"uri": "sentinel_image.bin", "byteLength": 64})
    tree["bufferViews"].append({"buffer": 1, "byteOffset": 0, "byteLength": 64})
    tree["images"] = [
        {"uri": str(sentinel_png)},
        {"uri": "http://127.0.0.1:9/texture.png"},
        {"bufferView": len(tree["bufferViews"]) - 1, "mimeType": "image/png"},
    ]
    tree["textures"] = [{"source": 0}, {"source": 1}, {"source": 2}]
    tree["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    tree["meshes"][0]["primitives"][0]["material"] = 0
    data = _gltf_bytes(tree, blob)
    (tmp_path / "model.gltf").write_bytes(data)
    watch["opened"].clear()
    for source in (data, tmp_path / "model.gltf"):
        shape = load_shape(source)
        np.testing.assert_array_equal(shape.vertices, V)
        np.testing.assert_array_equal(shape.faces, F)
    assert not _touched(watch, sentinel_png)
    assert not _touched(watch, sentinel_bin)
    assert watch["connect"] == []


@pytest.mark.parametrize("where", ["relative", "absolute", "url"])
def test_gltf_geometry_in_external_buffer_is_refused(
    tmp_path: Path, watch: dict[str, list[Any]], where: str
) -> None:
    tree, blob = _gltf_parts([[(V, F, 4)]], nodes=[{"mesh": 0}])
    sentinel = tmp_path / "sentinel_geometry.bin"
    sentinel.write_bytes(blob)  # a file that would load fine if it were read
    uri = {
        "relative": sentinel.name,
        "absolute": str(sentinel),
        "url": "http://127.0.0.1:9/sentinel_geometry.bin",
    }[where]
    tree["buffers"][0]["uri"] = uri
    path = tmp_path / "model.gltf"
    path.write_text(json.dumps(tree))
    watch["opened"].clear()
    for source in (path, path.read_bytes()):
        with pytest.raises(ShapeFormatError, match="external resources are not loaded"):
            load_shape(source)
    assert not _touched(watch, sentinel)
    assert watch["connect"] == []


def test_gltf_unsupported_variants() -> None:
    tree, blob = _gltf_parts([[(TRI, ONE_TRI, 6)]], nodes=[{"mesh": 0}])
    with pytest.raises(ShapeFormatError, match="TRIANGLE_FAN"):
        load_shape(_glb_bytes(tree, blob))
    tree, blob = _gltf_parts([[(TRI, ONE_TRI, 4)]], nodes=[{"mesh": 0}])
    tree["accessors"][0]["sparse"] = {"count": 1}
    with pytest.raises(ShapeFormatError, match="sparse"):
        load_shape(_glb_bytes(tree, blob))
    tree, blob = _gltf_parts([[(TRI, ONE_TRI, 4)]], nodes=[{"mesh": 0}])
    tree["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    with pytest.raises(ShapeFormatError, match="compressed"):
        load_shape(_glb_bytes(tree, blob))
    tree, blob = _gltf_parts([[(TRI, ONE_TRI, 4)]], nodes=[{"mesh": 0, "children": [0]}])
    with pytest.raises(ShapeFormatError, match="tree"):
        load_shape(_glb_bytes(tree, blob))
    tree, blob = _gltf_parts([[(TRI, ONE_TRI, 4)]], nodes=[{"mesh": 3}])
    with pytest.raises(ShapeFormatError, match="mesh 3"):
        load_shape(_glb_bytes(tree, blob))
    tree, blob = _gltf_parts([[(TRI, np.array([[0, 1, 3]]), 4)]], nodes=[{"mesh": 0}])
    with pytest.raises(FaceIndexError, match="primitive 0"):
        load_shape(_glb_bytes(tree, blob))


def test_gltf_instancing_bomb_is_refused_before_allocation() -> None:
    big = np.random.default_rng(5).random((2000, 3))
    nodes: list[dict[str, Any]] = [{"mesh": 0} for _ in range(5000)]
    tree, blob = _gltf_parts([[(big, None, 0)]], nodes=nodes)
    data = _glb_bytes(tree, blob)
    start = time.perf_counter()
    with pytest.raises(ShapeFormatError, match="declares 10000000 vertices"):
        load_shape(data)
    with pytest.raises(TooManyVerticesError, match="10000000"):
        load_shape(data, max_vertices=50_000)
    assert time.perf_counter() - start < 0.5
    tree["nodes"] = nodes[:3]
    tree["scenes"] = [{"nodes": [0, 1, 2]}]
    assert load_shape(_glb_bytes(tree, blob)).n_vertices == 6000  # honest instancing is fine


def test_gltf_scene_without_geometry_is_empty() -> None:
    tree, blob = _gltf_parts([[(TRI, ONE_TRI, 4)]], nodes=[{"name": "empty"}])
    with pytest.raises(EmptyShapeError):
        load_shape(_glb_bytes(tree, blob))


# ---------------------------------------------------------------------------
# sniffing

SNIFF_CASES = {
    "ply": _export("ply-binary"),
    "off": _export("off"),
    "obj": _export("obj"),
    "stl": _export("stl"),
    "glb": _export("glb"),
    "gltf": _export("gltf"),
    "xyz": _export("xyz"),
}


@pytest.mark.parametrize("fmt", SUPPORTED_FORMATS)
def test_sniff_from_content(fmt: str) -> None:
    assert sniff_format(SNIFF_CASES[fmt]) == fmt
    assert sniff_format(SNIFF_CASES[fmt], "upload.bin") == fmt  # unknown extension
    assert sniff_format(SNIFF_CASES[fmt], None) == fmt


@pytest.mark.parametrize("fmt", SUPPORTED_FORMATS)
def test_sniff_extension_wins(fmt: str) -> None:
    other = SNIFF_CASES["off" if fmt != "off" else "ply"]
    assert sniff_format(other, f"dir.v2/shape.{fmt.upper()}") == fmt
    assert sniff_format(other, f"shape.{fmt}") == fmt


@pytest.mark.parametrize(
    ("data", "fmt"),
    [
        (b"ply\r\nformat ascii 1.0\r\n", "ply"),
        (b"# made by hand\nCOFF\n3 1 0\n", "off"),
        (b"NOFF\n", "off"),
        (b"  \n# comment\nmtllib x.mtl\no a\nv 1 2 3\n", "obj"),
        (b"solid thing\n  facet normal 0 0 1\n", "stl"),
        (b' {"asset": {"version": "2.0"}, "meshes": []}', "gltf"),
        (b"1.5, 2.5, 3.5\n4 5 6\n", "xyz"),
        (b"# points\n1 2 3 4 5 6\n", "xyz"),
    ],
)
def test_sniff_small_samples(data: bytes, fmt: str) -> None:
    assert sniff_format(data) == fmt


def test_sniff_aliases_and_failures() -> None:
    assert sniff_format(b"", "cloud.TXT") == "xyz"
    assert sniff_format(b"", "cloud.pts") == "xyz"
    with pytest.raises(EmptyShapeError):
        sniff_format(b"")
    for junk in (b"\x00\x01\x02 binary junk", b"hello world\n", b'{"not": "gltf"}', b"1 2\n"):
        with pytest.raises(ShapeFormatError, match="off, ply, obj, stl, glb, gltf, xyz"):
            sniff_format(junk, "upload.dat")


# ---------------------------------------------------------------------------
# validation errors raised by bad files


def test_empty_file(tmp_path: Path) -> None:
    empty = tmp_path / "empty.ply"
    empty.write_bytes(b"")
    for source in (b"", empty):
        with pytest.raises(EmptyShapeError, match="0 bytes"):
            load_shape(source)


def test_nan_coordinates_in_off() -> None:
    data = b"OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"
    with pytest.raises(NonFiniteCoordinatesError, match="vertex 1"):
        load_shape(data)


def test_face_index_out_of_range_in_off() -> None:
    with pytest.raises(FaceIndexError, match=r"\[0, 3\)"):
        load_shape(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
    with pytest.raises(FaceIndexError):
        load_shape(b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n")


def test_all_zero_area_mesh() -> None:
    data = _off(np.ones((4, 3)), [[0, 1, 2], [1, 2, 3]])
    with pytest.raises(DegenerateShapeError, match="positive surface area"):
        load_shape(data)


def test_collinear_point_cloud() -> None:
    t = np.arange(10.0)[:, None]
    with pytest.raises(DegenerateShapeError, match="collinear"):
        load_shape(_xyz(t * [1.0, 2.0, 3.0]), "xyz")


@pytest.mark.parametrize("fmt", ["off", "ply-binary", "obj", "glb", "xyz"])
def test_too_few_vertices_for_k(fmt: str) -> None:
    assert load_shape(_export(fmt), k=N - 1).n_vertices == N
    with pytest.raises(TooFewVerticesError, match=f"K \\+ 1 = {N + 1}"):
        load_shape(_export(fmt), k=N)


@pytest.mark.parametrize(
    "fmt", ["off", "ply-ascii", "ply-binary", "obj", "stl", "stl-ascii", "glb", "gltf", "xyz"]
)
def test_too_many_vertices(fmt: str) -> None:
    data = _export(fmt)
    n = 3 * len(F) if fmt.startswith("stl") else N
    assert load_shape(data, max_vertices=n).n_vertices == n
    with pytest.raises(TooManyVerticesError, match=f"at most {n - 1} vertices"):
        load_shape(data, max_vertices=n - 1)


def _huge_headers() -> dict[str, bytes]:
    xyz = b"property float x\nproperty float y\nproperty float z\n"
    return {
        "ply-ascii": b"ply\nformat ascii 1.0\nelement vertex %d\n" % HUGE
        + xyz
        + b"end_header\n0 0 0\n1 0 0\n0 1 0\n",
        "ply-binary": b"ply\nformat binary_little_endian 1.0\nelement vertex %d\n" % HUGE
        + xyz
        + b"end_header\n"
        + b"\0" * 36,
        "off": b"OFF\n%d 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" % HUGE,
    }


@pytest.mark.parametrize("fmt", ["ply-ascii", "ply-binary", "off"])
def test_header_claiming_huge_vertex_count(fmt: str) -> None:
    data = _huge_headers()[fmt]
    tracemalloc.start()
    start = time.perf_counter()
    try:
        with pytest.raises(ShapeFormatError, match="header declares 10000000000 vertices"):
            load_shape(data)
        with pytest.raises(ShapeFormatError, match=r"only \d+ .*bytes"):
            load_shape(data)
        with pytest.raises(TooManyVerticesError, match="10000000000"):
            load_shape(data, max_vertices=100_000)
        elapsed = time.perf_counter() - start
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert elapsed < 0.5
    assert peak < 5 * 2**20


def test_ply_header_claiming_huge_face_count() -> None:
    data = _ply_binary(TRI, ONE_TRI).replace(b"element face 1", b"element face %d" % HUGE)
    with pytest.raises(ShapeFormatError, match="3 vertices and 10000000000 faces"):
        load_shape(data)


def test_binary_stl_and_glb_claiming_huge_counts() -> None:
    stl = bytearray(_export("stl"))
    stl[80:84] = struct.pack("<I", 2**32 - 1)
    with pytest.raises(ShapeFormatError, match="declares 4294967295 triangles"):
        load_shape(bytes(stl), "stl")
    tree, blob = _gltf_parts([[(TRI, ONE_TRI, 4)]], nodes=[{"mesh": 0}])
    tree["accessors"][0]["count"] = HUGE
    start = time.perf_counter()
    with pytest.raises(ShapeFormatError, match=r"declares 10000000000 (vertices|elements)"):
        load_shape(_glb_bytes(tree, blob))
    with pytest.raises(TooManyVerticesError, match="10000000000"):
        load_shape(_glb_bytes(tree, blob), max_vertices=1000)
    tree["accessors"][0]["count"] = 30
    with pytest.raises(ShapeFormatError, match="declares 30 elements"):
        load_shape(_glb_bytes(tree, blob))
    del tree["accessors"][0]["bufferView"]  # a bufferless accessor would be zero-filled
    tree["accessors"][0]["count"] = 2000
    with pytest.raises(ShapeFormatError, match="declares 2000 elements"):
        load_shape(_glb_bytes(tree, blob))
    assert time.perf_counter() - start < 0.5


@pytest.mark.parametrize("cut", [1, 10, 300, 700])
def test_truncated_binary_ply(cut: int) -> None:
    data = _export("ply-binary")
    with pytest.raises(ShapeFormatError, match="PLY"):
        load_shape(data[:-cut])


def test_truncated_binary_files() -> None:
    glb = _export("glb")
    with pytest.raises(ShapeFormatError, match="GLB header declares"):
        load_shape(glb[: len(glb) // 2])
    stl = _export("stl")
    with pytest.raises(ShapeFormatError, match="binary STL header declares 80 triangles"):
        load_shape(stl[:-7], "stl")
    ascii_stl = _export("stl-ascii")
    with pytest.raises(ShapeFormatError):
        load_shape(ascii_stl[: len(ascii_stl) // 2], "stl")


GARBAGE = np.random.default_rng(42).integers(0, 256, 3000, dtype=np.uint8).tobytes()
TEXT_GARBAGE = b"this is not a shape\nat all, honestly\n"


@pytest.mark.parametrize("fmt", SUPPORTED_FORMATS)
@pytest.mark.parametrize("junk", [GARBAGE, TEXT_GARBAGE], ids=["binary", "text"])
def test_garbage_for_each_format(fmt: str, junk: bytes) -> None:
    with pytest.raises(ShapeFormatError):
        load_shape(junk, fmt)


@pytest.mark.parametrize(
    ("fmt", "prefix"),
    [
        ("ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nend_header\n"),
        ("ply", b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n"),
        ("ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty zzz x\nend_header\n"),
        ("off", b"OFF\n"),
        ("off", b"OFF\n1 x 0\n"),
        ("glb", b"glTF\x02\x00\x00\x00\xff\x00\x00\x00"),
        ("glb", struct.pack("<4sIIII", b"glTF", 2, 40, 20, 0x4E4F534A) + b"{" * 20),
        ("gltf", b'{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": '),
        ("gltf", b'{"asset": {"version": "1.0"}}'),
        ("gltf", b'{"asset": {"version": "2.0"}, "meshes": [{"primitives": 7}]}'),
        ("stl", b"solid broken\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"),
    ],
)
def test_garbage_behind_a_valid_magic(fmt: str, prefix: bytes) -> None:
    with pytest.raises(ShapeFormatError) as info:
        load_shape(prefix + GARBAGE[:200], fmt)
    assert isinstance(info.value, ValueError)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")  # in validate_shape
@pytest.mark.parametrize("magnitude", ["1e150", "1e200", "1e307"])
def test_huge_coordinates_give_a_shape_or_a_shape_error(magnitude: str) -> None:
    data = f"OFF\n3 1 0\n0 0 0\n{magnitude} 0 0\n0 {magnitude} 0\n3 0 1 2\n".encode()
    try:
        shape = load_shape(data)
    except ShapeError:
        return
    assert shape.n_vertices == 3


def test_parser_errors_are_chained() -> None:
    with pytest.raises(ShapeFormatError) as info:
        load_shape(b'{"asset": {"version": "2.0"}, "meshes": [{"primitives": 7}]}', "gltf")
    assert info.value.__cause__ is not None


def _mutate(data: bytes, cuts: list[tuple[int, int]], truncate: int | None) -> bytes:
    buf = bytearray(data)
    for pos, value in cuts:
        buf[pos % len(buf)] = value
    if truncate is not None:
        buf = buf[: truncate % (len(buf) + 1)]
    return bytes(buf)


FUZZ_FORMATS = ["ply-ascii", "ply-binary", "off", "obj", "stl", "glb", "gltf", "xyz"]
FUZZ_DATA = {fmt: _export(fmt) for fmt in FUZZ_FORMATS}


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    fmt=st.sampled_from(FUZZ_FORMATS),
    cuts=st.lists(st.tuples(st.integers(0, 10**6), st.integers(0, 255)), max_size=4),
    truncate=st.none() | st.integers(0, 10**6),
)
def test_mutated_files_fail_only_with_shape_errors(
    fmt: str, cuts: list[tuple[int, int]], truncate: int | None
) -> None:
    data = _mutate(FUZZ_DATA[fmt], cuts, truncate)
    try:
        shape = load_shape(data, fmt.split("-")[0], max_vertices=10_000)
    except ShapeError:
        return
    assert shape.vertices.ndim == 2 and shape.vertices.shape[1] == 3
    assert shape.n_vertices <= 10_000


# ---------------------------------------------------------------------------
# issue 24, defect 3: text files are counted before anything per line is built


def _timed(data: bytes, fmt: str, **kw: Any) -> tuple[BaseException, float, int]:
    """The error, the seconds it took, and the peak traced memory (a second run: tracing
    slows numpy's small allocations down)."""
    start = time.perf_counter()
    with pytest.raises(ShapeError) as info:
        load_shape(data, fmt, **kw)
    seconds = time.perf_counter() - start
    tracemalloc.start()
    try:
        with pytest.raises(ShapeError):
            load_shape(data, fmt, **kw)
        return info.value, seconds, tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize(
    ("fmt", "line"),
    [("obj", b"v 0.125 0.25 0.5\n"), ("obj", b"  v 0.125 0.25 0.5\n"), ("xyz", b"0.1 0.2 0.3\n")],
)
def test_text_files_over_the_vertex_limit_are_refused_early(fmt: str, line: bytes) -> None:
    """1.5M lines (about 25 MB): refused in well under a second, with peak memory far
    below the file's size (it was +1.86 GB and 36 s for an 8.3M-line OBJ)."""
    data = line * 1_500_000
    err, seconds, peak = _timed(data, fmt, max_vertices=250_000)
    assert isinstance(err, TooManyVerticesError), err
    assert seconds < 1.5, seconds
    assert peak < 0.5 * len(data), peak


def test_off_with_millions_of_copies_of_a_face_is_refused_from_its_header() -> None:
    """400 vertices and 3M copies of one face: the face count in the header is over the
    limit (4 x max_vertices by default), refused before any face is read. It was accepted
    (201 after 63 s, +3.9 GB, a 176 MB cache entry)."""
    rng = np.random.default_rng(0)
    head = b"OFF\n400 3000000 0\n" + b"".join(
        b"%f %f %f\n" % tuple(r) for r in rng.random((400, 3))
    )
    data = head + b"3 0 1 2\n" * 3_000_000
    err, seconds, peak = _timed(data, "off", max_vertices=250_000)
    assert isinstance(err, TooManyFacesError) and "3000000" in str(err), err
    assert seconds < 0.5 and peak < 2**20, (seconds, peak)
    err, _, _ = _timed(data, "off", max_vertices=250_000, max_faces=10**7)
    assert isinstance(err, DegenerateShapeError) and "faces at any vertex" in str(err), err


def test_faces_that_describe_no_surface_are_refused() -> None:
    """Repeated triangles, a vertex in too many faces, too many faces per vertex."""
    from lscnn.limits import MAX_FACES_PER_VERTEX, MAX_MEAN_FACES_PER_VERTEX

    twice = _off(V, np.vstack([F, F[3:4, ::-1]]))  # the same triangle, other winding
    with pytest.raises(DegenerateShapeError, match="repeats face 3"):
        load_shape(twice)
    n = MAX_FACES_PER_VERTEX + 1  # a fan of n faces around vertex 0 (all distinct)
    fan_v = np.vstack(
        [[0.0, 0, 0], np.c_[np.cos(np.arange(n + 1)), np.sin(np.arange(n + 1)), np.zeros(n + 1)]]
    )
    fan_f = np.c_[np.zeros(n, int), np.arange(1, n + 1), np.arange(2, n + 2)]
    with pytest.raises(DegenerateShapeError, match=f"got {n} at vertex 0"):
        load_shape(_off(fan_v, fan_f))
    k = 12  # every triangle on 12 vertices: 220 faces, 55 per vertex
    tri = np.array([(a, b, c) for a in range(k) for b in range(a + 1, k) for c in range(b + 1, k)])
    assert 3 * len(tri) / k > MAX_MEAN_FACES_PER_VERTEX
    with pytest.raises(DegenerateShapeError, match="on average"):
        load_shape(_off(np.random.default_rng(0).random((k, 3)), tri))


def test_face_limit_counts_triangles_after_polygons_are_split() -> None:
    quads = b"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"
    assert load_shape(quads, max_faces=2).faces.shape == (2, 3)
    with pytest.raises(TooManyFacesError, match="expected at most 1 faces"):
        load_shape(quads, max_faces=1)
    obj = b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
    with pytest.raises(TooManyFacesError):
        load_shape(obj, "obj", max_faces=1)


def test_vectorised_readers_match_the_line_by_line_ones() -> None:
    """The numpy readers give exactly what the line-by-line ones gave (which stay for
    error messages and OBJ line continuations)."""
    from lscnn.io import _off_data_lines, _off_header, _parse_obj_slow

    rng = np.random.default_rng(5)
    v = rng.normal(size=(500, 3))
    f = rng.integers(0, 500, size=(900, 3))
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
    f = f[np.sort(np.unique(np.sort(f, axis=1), axis=0, return_index=True)[1])]  # distinct
    quads, f = np.c_[f[:50], (f[:50, 0] + 1) % 500], f[50:]
    off = (
        b"COFF\n# c\n500 %d 0\n" % (len(f) + 50)
        + b"".join(b"%r %r %r 255 0 0\n" % tuple(map(float, r)) for r in v)
        + b"".join(b"3 %d %d %d\n" % tuple(r) for r in f)
        + b"".join(b"4 %d %d %d %d 0.5 0.5 0.5\n" % tuple(r) for r in quads)
    )
    fast = load_shape(off, "off")
    slow_v, slow_f = _off_data_lines(*_off_header(off, None, None))
    np.testing.assert_array_equal(fast.vertices, slow_v)
    np.testing.assert_array_equal(fast.faces, slow_f)
    obj = (
        b"".join(b"v %r %r %r\n" % tuple(map(float, r)) for r in v[:250])
        + b"f -1 -2 -3\n"
        + b"".join(b"v %r %r %r 1.0\n" % tuple(map(float, r)) for r in v[250:])
        + b"".join(b"f %d/1 %d/2/3 %d//4\n" % tuple(r + 1) for r in f)
        + b"".join(b"  f %d %d %d %d\n" % tuple(r + 1) for r in quads)
    )
    fast = load_shape(obj, "obj")
    slow_v, slow_f = _parse_obj_slow(obj, None)
    np.testing.assert_array_equal(fast.vertices, slow_v)
    np.testing.assert_array_equal(fast.faces, slow_f)


def test_ascii_ply_reads_only_its_declared_rows() -> None:
    """numpy over the declared rows: 10M lines after them cost nothing (trimesh's reader
    made one array per line of the whole file), and the result is trimesh's."""
    header = (
        b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    )
    data = header + b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + b"0 0 0\n" * 10_000_000
    start = time.perf_counter()
    shape = load_shape(data, "ply")
    assert time.perf_counter() - start < 1.0
    assert shape.faces is not None and shape.faces.tolist() == [[0, 1, 2]]
    m = trimesh.creation.icosphere(subdivisions=2)
    m.visual.vertex_colors = np.random.default_rng(0).integers(0, 255, (len(m.vertices), 4))
    ascii_ply = m.export(file_type="ply", encoding="ascii")
    got = load_shape(ascii_ply, "ply")
    np.testing.assert_allclose(got.vertices, m.vertices, atol=1e-6)
    np.testing.assert_array_equal(got.faces, m.faces)
    mixed = (
        b"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        b"property float z\nproperty uchar red\nelement face 2\n"
        b"property list uchar int vertex_indices\nproperty uchar flags\nend_header\n"
        b"0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n4 0 1 2 3 7\n3 1 2 3 9\n"
    )
    assert load_shape(mixed, "ply").faces.tolist() == [[0, 1, 2], [0, 2, 3], [1, 2, 3]]
