"""Reading shape files into a :class:`~lscnn.shape.Shape`.

:func:`load_shape` is the one entry point: it takes a path or the bytes of a
file, works out the format (:func:`sniff_format`), parses it and hands the
arrays to :func:`~lscnn.shape.validate_shape`.

Guarantees
----------
* **Vertices are never merged, reordered or removed.** The vertex array is the
  one the file lists, in file order. Polygons may be split into triangles
  (faces change, vertices never). A file without faces is a point cloud.
* **Nothing outside the given bytes is read.** Material libraries (OBJ
  ``mtllib``), texture images (PLY ``TextureFile``, glTF ``images``) and
  external glTF buffers are never opened: parsing always runs on in-memory
  bytes, with a resolver that refuses every name. Geometry kept in an external
  glTF buffer is a :class:`~lscnn.errors.ShapeFormatError`; texture and
  material references are ignored.
* **Hostile headers fail before allocation.** Declared element counts (PLY,
  OFF, binary STL, GLB chunks, glTF accessors) are compared with
  ``max_vertices`` and with what the byte length could possibly hold before any
  array of that size is made.
* **Every problem with the input is a** :class:`~lscnn.errors.ShapeError`. Any
  exception raised while parsing (by trimesh, numpy or the JSON decoder) comes
  out as a :class:`~lscnn.errors.ShapeFormatError` chained to the original.

Who parses what
---------------
* PLY, STL: trimesh's loaders (``trimesh.exchange.ply.load_ply``,
  ``trimesh.exchange.stl.load_stl``) on a :class:`io.BytesIO`, after lscnn has
  checked the header itself. PLY texture coordinates never split vertices
  (``fix_texture=False``) and materials are skipped.
* glTF / GLB: trimesh's ``trimesh.exchange.gltf.load_gltf`` decodes the
  position and index accessors; lscnn reads the container, checks the
  declared sizes, and walks the scene graph itself so that the vertex order is
  defined (see :func:`load_shape`).
* OFF, OBJ, XYZ: parsed here. trimesh's OBJ loader splits vertices that carry
  several texture coordinates or normals and drops unreferenced ones, which
  would break the vertex guarantee, and OFF needs the header checks anyway.
"""

from __future__ import annotations

import base64
import io
import json
import logging
import os
import re
import struct
import urllib.parse
import warnings
from collections.abc import Callable, Iterable, Mapping
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import trimesh.exchange.gltf
import trimesh.exchange.ply
import trimesh.exchange.stl
from numpy.typing import NDArray
from trimesh.resolvers import Resolver

from lscnn.errors import (
    EmptyShapeError,
    FaceIndexError,
    ShapeError,
    ShapeFormatError,
    TooManyFacesError,
    TooManyVerticesError,
)
from lscnn.limits import FACES_PER_MAX_VERTEX, check_face_structure
from lscnn.shape import Shape, validate_shape

__all__ = ["SUPPORTED_FORMATS", "load_shape", "sniff_format"]

logger = logging.getLogger(__name__)

SUPPORTED_FORMATS: tuple[str, ...] = ("off", "ply", "obj", "stl", "glb", "gltf", "xyz")
"""Format names accepted by :func:`load_shape` and returned by :func:`sniff_format`."""

# file extension (or ``format=`` alias) -> format name
_ALIASES: dict[str, str] = {fmt: fmt for fmt in SUPPORTED_FORMATS} | {"txt": "xyz", "pts": "xyz"}

_Vertices = NDArray[np.float64]
_Faces = NDArray[np.int64]
_Parsed = tuple[_Vertices, _Faces | None]


def _supported() -> str:
    return ", ".join(SUPPORTED_FORMATS)


# ---------------------------------------------------------------------------
# resolver: nothing outside the bytes is ever read


class _InMemoryResolver(Resolver):
    """A trimesh resolver that serves only blobs it was given, in memory.

    Every other name (a file next to the model, a URL, a material library, a
    texture) is refused with :class:`ShapeFormatError`, so no loader can reach
    the file system or the network through it.
    """

    def __init__(self, blobs: Mapping[str, bytes] | None = None) -> None:
        self._blobs: dict[str, bytes] = dict(blobs or {})

    def get(self, key: str) -> bytes:
        if key in self._blobs:
            return self._blobs[key]
        logger.debug("refused to resolve external resource %r", key)
        raise ShapeFormatError(
            f"external resources are not loaded: the file refers to {key!r}; "
            "embed everything in the file"
        )

    def write(self, name: str, data: Any) -> None:
        raise ShapeFormatError(f"lscnn never writes resources (asked to write {name!r})")

    def namespaced(self, namespace: str) -> _InMemoryResolver:
        return _InMemoryResolver()

    def keys(self) -> Iterable[str]:
        return list(self._blobs)


# ---------------------------------------------------------------------------
# small helpers


def _decode_text(data: bytes) -> str:
    text = data.decode("utf-8", errors="replace")
    return text[1:] if text.startswith("\ufeff") else text


def _fan(polygons: NDArray[Any]) -> _Faces:
    """Fan-triangulate ``(F, n)`` polygons into ``(F * (n - 2), 3)`` triangles,
    keeping the triangles of each polygon together and in polygon order."""
    poly = np.asarray(polygons, dtype=np.int64)
    if poly.ndim != 2 or poly.shape[1] < 3:
        raise ShapeFormatError(
            f"expected polygons with at least 3 vertices, got shape {poly.shape}"
        )
    n = poly.shape[1]
    if n == 3:
        return poly
    j = np.arange(1, n - 1)
    first = np.repeat(poly[:, :1], n - 2, axis=1)
    tris = np.stack([first, poly[:, j], poly[:, j + 1]], axis=2)
    return tris.reshape(-1, 3)


def _at(items: Any, index: Any, what: str) -> Any:
    """``items[index]`` for a JSON list, refusing negative or out-of-range indices."""
    if not isinstance(items, list):
        raise ShapeFormatError(f"expected a list of glTF {what}s, got {type(items).__name__}")
    i = int(index)
    if not 0 <= i < len(items):
        raise ShapeFormatError(f"glTF refers to {what} {i}, but there are {len(items)}")
    return items[i]


def _check_max(n: int, max_vertices: int | None, what: str) -> None:
    if max_vertices is not None and n > max_vertices:
        raise TooManyVerticesError(
            f"expected at most {max_vertices} vertices, but {what} declares {n}"
        )


def _floats_or_error(rows: list[list[str]], linenos: list[int], fmt: str) -> _Vertices:
    """Convert rows of 3 numeric strings; on failure name the first bad line."""
    if not rows:
        return np.zeros((0, 3), dtype=np.float64)
    try:
        return np.array(rows, dtype=np.float64).reshape(-1, 3)
    except ValueError:
        pass
    for row, lineno in zip(rows, linenos, strict=True):
        try:
            [float(x) for x in row]
        except ValueError:
            raise ShapeFormatError(
                f"{fmt} line {lineno}: expected 3 numeric coordinates, got {' '.join(row)!r}"
            ) from None
    raise ShapeFormatError(f"{fmt}: could not read the vertex coordinates")  # pragma: no cover


# ---------------------------------------------------------------------------
# format sniffing

_OFF_KEYWORD = re.compile(rb"(ST)?C?N?OFF")
_XYZ_SPLIT = re.compile(r"[\s,]+")


def _first_token(head: bytes) -> bytes | None:
    for line in head.splitlines():
        line = line.split(b"#", 1)[0].strip()
        if line:
            return line.split()[0]
    return None


def _looks_like_xyz(head: bytes) -> bool:
    try:
        text = head.decode("ascii")
    except UnicodeDecodeError:
        return False
    lines = text.splitlines()
    if len(head) == 4096 and len(lines) > 1:
        lines = lines[:-1]  # the last line may be cut off
    checked = 0
    for line in lines:
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        tokens = _XYZ_SPLIT.split(line)
        if checked == 0 and len(tokens) == 1 and tokens[0].isdigit():
            continue  # point-count line of the .pts convention
        if len(tokens) < 3:
            return False
        try:
            [float(t) for t in tokens[:3]]
        except ValueError:
            return False
        checked += 1
        if checked >= 10:
            break
    return checked > 0


def _is_binary_stl(data: bytes) -> bool:
    if len(data) < 84:
        return False
    (n,) = struct.unpack_from("<I", data, 80)
    return 84 + 50 * n == len(data)


def _is_ascii_stl(data: bytes) -> bool:
    head = data[:1024].lower()
    return head.lstrip().startswith(b"solid") and b"facet" in head


def sniff_format(data: bytes, name: str | None = None) -> str:
    """Work out the format of a shape file.

    Parameters
    ----------
    data : bytes
        The file's content.
    name : str, optional
        The file name (or path). Its extension wins when it is a supported
        one, case-insensitively; ``.txt`` and ``.pts`` mean ``"xyz"``.

    Returns
    -------
    format : str
        One of :data:`SUPPORTED_FORMATS`.

    Raises
    ------
    EmptyShapeError
        If ``data`` is empty and ``name`` gives no supported extension.
    ShapeFormatError
        If the content matches none of the supported formats.

    Notes
    -----
    Without a usable extension the content is checked, in this order: the
    ``glTF`` magic (GLB); a ``ply`` first line; an ``OFF``/``COFF``/``NOFF``
    first token; a JSON object with an ``"asset"`` key (glTF); a binary STL
    (80-byte header, triangle count ``n``, length ``84 + 50 n``); ``solid``
    and ``facet`` in the first KiB (ASCII STL); a line starting with ``v``
    (OBJ); lines of three or more numbers (XYZ).
    """
    if name is not None:
        ext = os.path.splitext(str(name))[1].lower().lstrip(".")
        if ext in _ALIASES:
            return _ALIASES[ext]
    if not data:
        raise EmptyShapeError("expected a shape file, got 0 bytes")
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    head = data[:4096]
    if head[:4] == b"glTF":
        return "glb"
    if re.match(rb"ply[ \t]*\r?\n", head):
        return "ply"
    first = _first_token(head)
    if first is not None and _OFF_KEYWORD.fullmatch(first):
        return "off"
    if head.lstrip()[:1] == b"{" and b'"asset"' in data:
        try:
            tree = json.loads(data)
        except (ValueError, RecursionError):
            tree = None
        if isinstance(tree, dict) and "asset" in tree:
            return "gltf"
    if _is_binary_stl(data) or _is_ascii_stl(data):
        return "stl"
    if any(line.startswith((b"v ", b"v\t")) for line in data[:65536].splitlines()):
        return "obj"
    if _looks_like_xyz(head):
        return "xyz"
    raise ShapeFormatError(
        f"could not recognise the file format; supported formats are {_supported()} "
        "(pass format= or a file name with one of these extensions)"
    )


# ---------------------------------------------------------------------------
# XYZ


# vectorised readers: numpy over the byte buffer, counts checked before arrays

# bytes that separate tokens (space, \t, \n, \v, \f, \r)
_WS = np.zeros(256, dtype=bool)
_WS[[9, 10, 11, 12, 13, 32]] = True
_COMMENT = re.compile(rb"#[^\n]*")
_BLANK_LINES = re.compile(rb"(?:[ \t\r\f\v]*(?:#[^\n]*)?\n)*")


def _strip_comments(data: bytes) -> bytes:
    """``data`` with every ``#`` comment removed (newlines kept, so line numbers stay)."""
    return _COMMENT.sub(b"", data) if b"#" in data else data


def _tokens_per_line(text: bytes) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The number of whitespace-separated tokens on every line of ``text`` and the offset
    one past each line's last byte (its newline or the end of ``text``).

    Vectorised over the bytes: memory is a few bytes per byte of ``text`` and 8 bytes
    per token and per line, whatever the content.
    """
    buf = np.frombuffer(text, dtype=np.uint8)
    newlines = np.flatnonzero(buf == 10)
    tok = ~_WS[buf]
    starts = np.flatnonzero(tok[1:] & ~tok[:-1]) + 1
    if tok.size and tok[0]:
        starts = np.concatenate([np.zeros(1, dtype=starts.dtype), starts])
    del tok
    counts = np.bincount(np.searchsorted(newlines, starts), minlength=newlines.size + 1)
    return counts, np.append(newlines, buf.size)


def _numbers(text: bytes, dtype: type) -> NDArray[Any] | None:
    """Every whitespace-separated number in ``text``, parsed by numpy in C; None when
    a token is not a number of that type."""
    if not text.strip():
        return np.zeros(0, dtype=dtype)  # np.fromstring reads blank text as [-1]
    try:
        return np.fromstring(text, dtype=dtype, sep=" ")  # text mode: not deprecated
    except ValueError:
        return None


def _first_columns(values: NDArray[Any], counts: NDArray[np.int64], m: int) -> NDArray[Any]:
    """The first ``m`` values of every row, for rows of ``counts`` values laid end to end."""
    if np.all(counts == m):
        return values.reshape(-1, m)
    offsets = np.cumsum(counts) - counts
    return values[offsets[:, None] + np.arange(m)]


def _line_number(data: bytes, offset: int) -> int:
    return data.count(b"\n", 0, offset) + 1


def _check_faces(n: int, max_faces: int | None, what: str) -> None:
    if max_faces is not None and n > max_faces:
        raise TooManyFacesError(f"expected at most {max_faces} faces, but {what} declares {n}")


def _fan_ragged(
    values: NDArray[Any], first: NDArray[np.int64], sizes: NDArray[np.int64], cast: bool = True
) -> NDArray[Any]:
    """Fan-triangulate polygons whose ``sizes[i]`` indices start at ``values[first[i]]``,
    keeping each polygon's triangles together and in polygon order."""
    if np.all(sizes == 3):
        out = values[first[:, None] + np.arange(3)]
        return out.astype(np.int64) if cast else out
    n_tri = sizes - 2
    total = int(n_tri.sum())
    poly = np.repeat(np.arange(sizes.size), n_tri)
    j = np.arange(total) - np.repeat(np.cumsum(n_tri) - n_tri, n_tri) + 1
    base = first[poly]
    out = np.stack([values[base], values[base + j], values[base + j + 1]], axis=1)
    return out.astype(np.int64) if cast else out


# ---------------------------------------------------------------------------
# XYZ


def _parse_xyz(data: bytes, max_vertices: int | None, max_faces: int | None) -> _Parsed:
    """numpy's C ``loadtxt``, stopped after ``max_vertices + 1`` rows: a file with more
    points is refused after reading that many, whatever its size."""
    raw = data[3:] if data.startswith(b"\xef\xbb\xbf") else data
    body = raw
    # a leading line holding only an integer is the point count of .pts files
    first = _BLANK_LINES.match(body).end()  # type: ignore[union-attr]
    skip = body.count(b"\n", 0, first)
    content = body[first : body.find(b"\n", first) % (len(body) + 1)].split(b"#", 1)[0].strip()
    if not content:
        raise EmptyShapeError("expected at least one point, the XYZ file has no data lines")
    if content.isdigit():
        logger.debug("xyz: skipping point-count line %d", skip + 1)
        skip += 1
    if b"," in body:
        body = body.replace(b",", b" ")
    limit = None if max_vertices is None else max_vertices + 1
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # blank lines do not count as rows
            vertices = np.loadtxt(
                io.BytesIO(body),
                comments="#",
                usecols=(0, 1, 2),
                ndmin=2,
                dtype=np.float64,
                skiprows=skip,
                max_rows=limit,
            )
    except ValueError:
        _xyz_bad_line(raw, skip)
        raise ShapeFormatError("XYZ: could not read the point coordinates") from None
    _check_max(vertices.shape[0], max_vertices, "the XYZ file")
    if vertices.shape[0] == 0:
        raise EmptyShapeError("expected at least one point, the XYZ file has no data lines")
    return vertices.reshape(-1, 3), None


def _xyz_bad_line(data: bytes, skip: int) -> None:
    """Raise for the first XYZ line that is not 3 or more numbers (scanned lazily)."""
    for lineno, match in enumerate(re.finditer(rb"[^\n]*\n|[^\n]+\Z", data), start=1):
        if lineno <= skip:
            continue
        line = match.group().decode("utf-8", errors="replace").split("#", 1)[0].strip()
        if not line:
            continue
        tokens = _XYZ_SPLIT.split(line)
        if len(tokens) < 3:
            raise ShapeFormatError(
                f"XYZ line {lineno}: expected at least 3 numbers, got {len(tokens)} ({line!r})"
            )
        try:
            [float(t) for t in tokens[:3]]
        except ValueError:
            raise ShapeFormatError(
                f"XYZ line {lineno}: expected numeric coordinates, got {line!r}"
            ) from None


# ---------------------------------------------------------------------------
# OFF


_OFF_HEAD = re.compile(rb"\s*(\S+)[ \t\r\f\v]*([^\n]*)")
_NEXT_LINE = re.compile(rb"\s*([^\n]*)")


def _off_header(
    data: bytes, max_vertices: int | None, max_faces: int | None
) -> tuple[bytes, int, int, int]:
    """Parse and check an OFF header: the text after the counts (comments removed; its
    line ``i`` is line ``count_line + i`` of the file), ``count_line``, and the declared
    vertex and face counts (checked against the limits)."""
    raw = data[3:] if data.startswith(b"\xef\xbb\xbf") else data
    text = _strip_comments(raw)
    head = _OFF_HEAD.match(text)
    if head is None:
        raise EmptyShapeError("expected an OFF file, got no content")
    keyword = head.group(1)
    if not _OFF_KEYWORD.fullmatch(keyword):
        raise ShapeFormatError(
            f"OFF line {_line_number(text, head.start(1))}: expected OFF, COFF or NOFF, got "
            f"{keyword.decode('utf-8', errors='replace')!r}"
        )
    counts_text, counts_at, pos = head.group(2), head.start(2), head.end()
    if counts_text.split()[:1] and counts_text.split()[0].upper() == b"BINARY":
        raise ShapeFormatError("binary OFF files are not supported; use ASCII OFF")
    if not counts_text.split():
        nxt = _NEXT_LINE.match(text, pos)
        if nxt is None or not nxt.group(1).strip():
            raise ShapeFormatError("OFF file ends before its vertex and face counts")
        counts_text, counts_at, pos = nxt.group(1), nxt.start(1), nxt.end()
    count_line = _line_number(text, counts_at)
    tokens = counts_text.split()
    try:
        n_vertices, n_faces = int(tokens[0]), int(tokens[1])
    except (ValueError, IndexError):
        shown = counts_text.decode("utf-8", errors="replace").strip()
        raise ShapeFormatError(
            f"OFF line {count_line}: expected vertex and face counts, got {shown!r}"
        ) from None
    if n_vertices < 0 or n_faces < 0:
        raise ShapeFormatError(f"OFF line {count_line}: negative counts {n_vertices} {n_faces}")
    _check_max(n_vertices, max_vertices, "the OFF header")
    _check_faces(n_faces, max_faces, "the OFF header")
    return text[pos:], count_line, n_vertices, n_faces


def _parse_off(data: bytes, max_vertices: int | None, max_faces: int | None) -> _Parsed:
    """Counts from the header checked first; then every number read by numpy at once."""
    body, count_line, n_vertices, n_faces = _off_header(data, max_vertices, max_faces)
    declared = f"OFF header declares {n_vertices} vertices and {n_faces} faces"
    n_lines = body.count(b"\n") + 1
    if n_vertices + n_faces > n_lines:
        raise ShapeFormatError(
            f"{declared}, but the file has only {n_lines} lines after its counts "
            f"({len(data)} bytes)"
        )
    per_line, ends = _tokens_per_line(body)
    rows = np.flatnonzero(per_line)
    if n_vertices + n_faces > rows.size:
        raise ShapeFormatError(
            f"{declared}, but the file has only {rows.size} data lines ({len(data)} bytes)"
        )
    if n_vertices == 0:
        raise EmptyShapeError("expected at least one vertex, the OFF header declares 0")

    def line(i: int) -> tuple[int, str]:  # file line number and content of data row i
        r = int(rows[i])
        start = int(ends[r - 1]) + 1 if r > 0 else 0
        content = body[start : int(ends[r])].decode("utf-8", errors="replace").strip()
        return count_line + r, content

    vc = per_line[rows[:n_vertices]]
    short = np.flatnonzero(vc < 3)
    if short.size:
        lineno, content = line(int(short[0]))
        raise ShapeFormatError(f"OFF line {lineno}: expected 3 vertex coordinates, got {content!r}")
    v_end = int(ends[rows[n_vertices - 1]])
    f_end = int(ends[rows[n_vertices + n_faces - 1]]) if n_faces else v_end
    # a bad token somewhere: the line-by-line reader names it (on the declared lines only)
    slow = partial(_off_data_lines, body[:f_end], count_line, n_vertices, n_faces)
    values = _numbers(body[:v_end], np.float64)
    if values is None or values.size != int(vc.sum()):
        return slow()
    vertices = _first_columns(values, vc, 3)
    if n_faces == 0:
        return vertices, None
    fc = per_line[rows[n_vertices : n_vertices + n_faces]]
    fvalues = _numbers(body[v_end:f_end], np.float64)
    if fvalues is None or fvalues.size != int(fc.sum()):
        return slow()
    first = np.cumsum(fc) - fc
    sizes = fvalues[first]
    bad = np.flatnonzero((sizes != np.round(sizes)) | (sizes < 3) | (sizes > fc - 1))
    if bad.size:
        lineno, content = line(n_vertices + int(bad[0]))
        raise ShapeFormatError(
            f"OFF line {lineno}: expected a face 'n i1 ... in' with n >= 3, got {content!r}"
        )
    n = sizes.astype(np.int64)
    _check_faces(int((n - 2).sum()), max_faces, "the OFF file (polygons split into triangles)")
    tri = _fan_ragged(fvalues, first + 1, n, cast=False)
    if not np.all(tri == np.round(tri)) or np.abs(tri).max() > 2.0**62:
        return slow()
    return vertices, tri.astype(np.int64)


def _off_data_lines(body: bytes, count_line: int, n_vertices: int, n_faces: int) -> _Parsed:
    """The line-by-line reader of the data lines after a checked OFF header (``body``
    and ``count_line`` as :func:`_off_header` gives them; the declared lines are known
    to be there): only to name the first bad line."""
    lines = [
        (count_line + i, content)
        for i, raw in enumerate(_decode_text(body).split("\n"))
        if (content := raw.strip())
    ]
    vertex_lines = lines[:n_vertices]
    rows: list[list[str]] = []
    for lineno, content in vertex_lines:
        tokens = content.split()
        if len(tokens) < 3:
            raise ShapeFormatError(
                f"OFF line {lineno}: expected 3 vertex coordinates, got {content!r}"
            )
        rows.append(tokens[:3])
    vertices = _floats_or_error(rows, [ln for ln, _ in vertex_lines], "OFF")
    if n_faces == 0:
        return vertices, None
    return vertices, _off_faces(lines[n_vertices : n_vertices + n_faces])


def _off_faces(face_lines: list[tuple[int, str]]) -> _Faces:
    split = [content.split() for _, content in face_lines]
    # fast path: every face has the same vertex count and token count
    if len({len(t) for t in split}) == 1 and len({t[0] for t in split}) == 1:
        try:
            n = int(split[0][0])
            if 3 <= n <= len(split[0]) - 1:
                return _fan(np.array([t[1 : n + 1] for t in split], dtype=np.int64))
        except ValueError:
            pass
    triangles: list[int] = []
    for (lineno, content), tokens in zip(face_lines, split, strict=True):
        try:
            n = int(tokens[0])
            if n < 3 or len(tokens) < n + 1:
                raise ValueError
            idx = [int(t) for t in tokens[1 : n + 1]]
        except ValueError:
            raise ShapeFormatError(
                f"OFF line {lineno}: expected a face 'n i1 ... in' with n >= 3, got {content!r}"
            ) from None
        for j in range(1, n - 1):
            triangles.extend((idx[0], idx[j], idx[j + 1]))
    return np.array(triangles, dtype=np.int64).reshape(-1, 3)


# ---------------------------------------------------------------------------
# OBJ


_OBJ_STATEMENTS = frozenset(
    "v vt vn vp f l p o g s mg mtllib usemtl maplib usemap cstype deg bmat step curv curv2 "
    "surf parm trim hole scrv sp end con bevel c_interp d_interp lod shadow_obj trace_obj "
    "ctech stech call csh".split()
)


def _obj_index(token: str, n_so_far: int, lineno: int) -> int:
    head = token.split("/", 1)[0]
    try:
        i = int(head)
    except ValueError:
        raise ShapeFormatError(
            f"OBJ line {lineno}: expected a vertex index, got {token!r}"
        ) from None
    if i > 0:
        return i - 1
    if i < 0:
        return n_so_far + i  # relative index; may stay negative -> FaceIndexError later
    raise ShapeFormatError(f"OBJ line {lineno}: vertex index 0 is invalid (indices start at 1)")


_OBJ_V = re.compile(rb"(?m)^[ \t]*v(?:[ \t]+([^\n]*)|[ \t\r]*$)")
_OBJ_F = re.compile(rb"(?m)^[ \t]*f(?:[ \t]+([^\n]*)|[ \t\r]*$)")
_OBJ_VF = re.compile(rb"(?m)^[ \t]*([vf])(?:[ \t]|[\r]*$)")
_OBJ_SLASHES = re.compile(rb"/[^ \t\r\n]*")
_OBJ_INDENTS = [b""] + [b" " * i for i in range(1, 9)] + [b"\t" * i for i in range(1, 4)]
_OBJ_COUNT = {k: re.compile(rb"\n[ \t]*" + k + rb"[ \t]()") for k in (b"v", b"f")}


def _obj_lineno(text: bytes, pattern: re.Pattern[bytes], i: int) -> int:
    """File line number of the ``i``-th match of ``pattern`` (error messages only)."""
    for j, match in enumerate(pattern.finditer(text)):
        if j == i:
            return _line_number(text, match.start())
    return 0  # pragma: no cover


def _obj_first_unknown(text: bytes) -> tuple[int, str] | None:
    """The first line that is no OBJ statement, scanned lazily (error messages only)."""
    for lineno, match in enumerate(re.finditer(rb"[^\n]*\n|[^\n]+\Z", text), start=1):
        tokens = match.group().split()
        if tokens and tokens[0].decode("utf-8", errors="replace") not in _OBJ_STATEMENTS:
            return lineno, match.group().decode("utf-8", errors="replace").strip()[:40]
    return None


def _parse_obj(data: bytes, max_vertices: int | None, max_faces: int | None) -> _Parsed:
    """Counts of ``v`` and ``f`` lines checked first (by ``bytes.count`` and regular
    expressions, in C); then all coordinates and indices read by numpy at once."""
    raw = data[3:] if data.startswith(b"\xef\xbb\xbf") else data
    # the counts of v and f lines, before any object per line exists: an upper bound
    # from bytes.count, and where that is over the limit the exact count (a regular
    # expression whose matches are all the same empty bytes object: 8 bytes each)
    for kind, limit, check in ((b"v", max_vertices, _check_max), (b"f", max_faces, _check_faces)):
        if limit is None or raw.count(kind + b" ") + raw.count(kind + b"\t") <= limit:
            continue
        at_least = int(raw.startswith(kind))
        for pad in _OBJ_INDENTS:  # statements indented uniformly, counted in C
            at_least += raw.count(b"\n" + pad + kind + b" ") + raw.count(b"\n" + pad + kind + b"\t")
            if at_least > limit:
                check(at_least, limit, f"the OBJ file (at least: its '{kind.decode()}' lines)")
        n = len(_OBJ_COUNT[kind].findall(b"\n" + raw))
        check(n, limit, f"the OBJ file (its '{kind.decode()}' lines)")
    text = _strip_comments(raw)
    if b"\\\n" in text or b"\\\r\n" in text:  # line continuations: the line-by-line reader
        return _parse_obj_slow(raw, max_vertices)
    v_rows = _OBJ_V.findall(text)
    _check_max(len(v_rows), max_vertices, "the OBJ file")
    f_rows = _OBJ_F.findall(text)
    _check_faces(len(f_rows), max_faces, "the OBJ file")
    if not v_rows:
        unknown = _obj_first_unknown(text)
        if unknown is not None:
            raise ShapeFormatError(
                f"expected OBJ vertex ('v') lines, found none; line {unknown[0]} is not an OBJ "
                f"statement: {unknown[1]!r}"
            )
        return np.zeros((0, 3), dtype=np.float64), None
    vblob = b"\n".join(v_rows)
    vc, _ = _tokens_per_line(vblob)
    short = np.flatnonzero(vc < 3)
    if short.size:
        i = int(short[0])
        shown = ("v " + v_rows[i].decode("utf-8", errors="replace")).strip()
        raise ShapeFormatError(
            f"OBJ line {_obj_lineno(text, _OBJ_V, i)}: expected 3 vertex coordinates, got {shown!r}"
        )
    values = _numbers(vblob, np.float64)
    if values is not None and values.size == int(vc.sum()):
        vertices = _first_columns(values, vc, 3)
    else:  # one row at a time, to name the bad one (at most max_vertices rows)
        rows = [r.decode("utf-8", errors="replace").split()[:3] for r in v_rows]
        linenos = [m.start() for m in _OBJ_V.finditer(text)]
        vertices = _floats_or_error(
            rows, [_line_number(text, p) for p in linenos] if linenos else [], "OBJ"
        )
    del vblob
    if not f_rows:
        return vertices, None
    fblob = _OBJ_SLASHES.sub(b"", b"\n".join(f_rows))  # v/vt/vn -> v
    fc, _ = _tokens_per_line(fblob)
    short = np.flatnonzero(fc < 3)
    if short.size:
        i = int(short[0])
        raise ShapeFormatError(
            f"OBJ line {_obj_lineno(text, _OBJ_F, i)}: a face needs at least 3 vertices, got "
            f"{int(fc[i])}"
        )
    index = _numbers(fblob, np.int64)
    if index is None or index.size != int(fc.sum()):
        for i, row in enumerate(f_rows):
            for token in _OBJ_SLASHES.sub(b"", row).split():
                try:
                    int(token)
                except ValueError:
                    raise ShapeFormatError(
                        f"OBJ line {_obj_lineno(text, _OBJ_F, i)}: expected a vertex index, got "
                        f"{token.decode('utf-8', errors='replace')!r}"
                    ) from None
        raise ShapeFormatError("OBJ: could not read the face indices")  # pragma: no cover
    zero = np.flatnonzero(index == 0)
    if zero.size:
        row = int(np.searchsorted(np.cumsum(fc), zero[0], side="right"))
        raise ShapeFormatError(
            f"OBJ line {_obj_lineno(text, _OBJ_F, row)}: vertex index 0 is invalid (indices "
            "start at 1)"
        )
    if np.any(index < 0):  # relative to the vertices listed so far
        kinds = np.frombuffer(b"".join(_OBJ_VF.findall(text)), dtype=np.uint8)
        v_before = np.cumsum(kinds == ord("v"))[kinds == ord("f")]
        so_far = np.repeat(v_before, fc)
        index = np.where(index > 0, index - 1, so_far + index)
    else:
        index = index - 1
    first = np.cumsum(fc) - fc
    _check_faces(int((fc - 2).sum()), max_faces, "the OBJ file (polygons split into triangles)")
    return vertices, _fan_ragged(index, first, fc)


def _parse_obj_slow(data: bytes, max_vertices: int | None) -> _Parsed:
    """The line-by-line OBJ reader: for line continuations, and to name the first bad
    line (only ever given input whose counts were checked)."""
    text = _decode_text(data)
    rows: list[list[str]] = []
    row_lines: list[int] = []
    triangles: list[int] = []
    unknown: tuple[int, str] | None = None
    pending = ""
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = pending + raw.split("#", 1)[0]
        if line.endswith("\\"):
            pending = line[:-1] + " "
            continue
        pending = ""
        tokens = line.split()
        if not tokens:
            continue
        key = tokens[0]
        if key == "v":
            if len(tokens) < 4:
                raise ShapeFormatError(
                    f"OBJ line {lineno}: expected 3 vertex coordinates, got {line.strip()!r}"
                )
            rows.append(tokens[1:4])
            row_lines.append(lineno)
        elif key == "f":
            idx = [_obj_index(t, len(rows), lineno) for t in tokens[1:]]
            if len(idx) < 3:
                raise ShapeFormatError(
                    f"OBJ line {lineno}: a face needs at least 3 vertices, got {len(idx)}"
                )
            for j in range(1, len(idx) - 1):
                triangles.extend((idx[0], idx[j], idx[j + 1]))
        elif key == "mtllib":
            logger.debug("obj: ignoring material library %r", line.strip()[6:].strip())
        elif unknown is None and key not in _OBJ_STATEMENTS:
            unknown = (lineno, line.strip()[:40])
        # vt, vn, usemtl, o, g, s, l, p, ... carry no geometry we use
    if not rows and unknown is not None:
        raise ShapeFormatError(
            f"expected OBJ vertex ('v') lines, found none; line {unknown[0]} is not an OBJ "
            f"statement: {unknown[1]!r}"
        )
    _check_max(len(rows), max_vertices, "the OBJ file")
    vertices = _floats_or_error(rows, row_lines, "OBJ")
    faces = np.array(triangles, dtype=np.int64).reshape(-1, 3) if triangles else None
    return vertices, faces


# ---------------------------------------------------------------------------
# PLY

_PLY_SIZES = {
    "char": 1, "int8": 1, "uchar": 1, "uint8": 1,
    "short": 2, "int16": 2, "ushort": 2, "uint16": 2,
    "int": 4, "int32": 4, "uint": 4, "uint32": 4,
    "float": 4, "float32": 4, "double": 8, "float64": 8,
}  # fmt: skip


def _ply_header(data: bytes) -> tuple[str, dict[str, int], int, int]:
    """Parse a PLY header.

    Returns the encoding, ``{element: count}``, the least number of bytes the
    binary body can take, and the offset of the body.
    """
    if not re.match(rb"ply[ \t]*\r?\n", data):
        raise ShapeFormatError("expected a PLY file starting with a 'ply' line")
    end = re.search(rb"\nend_header[ \t]*(?:\r?\n|\Z)", data)
    if end is None:
        raise ShapeFormatError("PLY header is not terminated by an 'end_header' line")
    end_offset = end.end()
    lines = data[: end.start()].decode("ascii", errors="replace").splitlines()
    encoding = ""
    counts: dict[str, int] = {}
    min_row: dict[str, int] = {}
    current: str | None = None
    for lineno, line in enumerate(lines[1:], start=2):
        tokens = line.split()
        if not tokens or tokens[0] in ("comment", "obj_info"):
            continue
        if tokens[0] == "format":
            if len(tokens) < 2 or tokens[1] not in (
                "ascii",
                "binary_little_endian",
                "binary_big_endian",
            ):
                raise ShapeFormatError(f"PLY line {lineno}: unknown format {line.strip()!r}")
            encoding = tokens[1]
        elif tokens[0] == "element":
            try:
                name, count = tokens[1], int(tokens[2])
            except (IndexError, ValueError):
                raise ShapeFormatError(
                    f"PLY line {lineno}: expected 'element <name> <count>', got {line.strip()!r}"
                ) from None
            if count < 0 or name in counts:
                raise ShapeFormatError(f"PLY line {lineno}: bad element {line.strip()!r}")
            counts[name] = count
            min_row[name] = 0
            current = name
        elif tokens[0] == "property":
            if current is None:
                raise ShapeFormatError(f"PLY line {lineno}: property before any element")
            if len(tokens) == 5 and tokens[1] == "list":
                types = [tokens[2], tokens[3]]
                size_type = tokens[2]
            elif len(tokens) == 3:
                types = [tokens[1]]
                size_type = tokens[1]
            else:
                raise ShapeFormatError(f"PLY line {lineno}: bad property {line.strip()!r}")
            if any(t not in _PLY_SIZES for t in types):
                raise ShapeFormatError(f"PLY line {lineno}: unknown type in {line.strip()!r}")
            min_row[current] += _PLY_SIZES[size_type]
    if not encoding:
        raise ShapeFormatError("PLY header has no 'format' line")
    min_bytes = sum(counts[e] * min_row[e] for e in counts)
    return encoding, counts, min_bytes, end_offset


def _nth_newline(data: bytes, start: int, n: int) -> int:
    """Offset of the ``n``-th newline at or after ``start`` (``len(data)`` if fewer),
    found by counting in 1 MiB chunks: no memory beyond one chunk's positions."""
    pos, left, chunk = start, n, 1 << 20
    while left > 0 and pos < len(data):
        stop = min(len(data), pos + chunk)
        found = data.count(b"\n", pos, stop)
        if found < left:
            left, pos = left - found, stop
            continue
        at = np.flatnonzero(np.frombuffer(data, np.uint8, count=stop - pos, offset=pos) == 10)
        return pos + int(at[left - 1])
    return len(data)


def _ply_layout(data: bytes, body_offset: int) -> list[tuple[str, list[tuple[str, bool]]]]:
    """Elements of a PLY header in order, each with its properties (name, is a list)."""
    layout: list[tuple[str, list[tuple[str, bool]]]] = []
    for line in data[:body_offset].decode("ascii", errors="replace").splitlines()[1:]:
        tokens = line.split()
        if tokens[:1] == ["element"] and len(tokens) >= 2:
            layout.append((tokens[1], []))
        elif tokens[:1] == ["property"] and layout:
            layout[-1][1].append((tokens[-1], tokens[1:2] == ["list"]))
    return layout


def _ply_ascii(
    data: bytes, body_offset: int, n_vertices: int, n_faces: int, max_faces: int | None
) -> tuple[_Parsed | None, int]:
    """ASCII PLY with a ``vertex`` element of scalars (x, y, z among them) and an optional
    ``face`` element led by its index list, read by numpy; ``(None, end)`` for any other
    layout, with ``end`` the offset one past the declared rows."""
    need = n_vertices + n_faces
    end = _nth_newline(data, body_offset, need) + 1  # rows after the declared ones: ignored
    body = data[body_offset:end]
    per_line, ends = _tokens_per_line(body)
    rows = np.flatnonzero(per_line)
    layout = _ply_layout(data, body_offset)
    names = [name for name, _ in layout]
    if names not in (["vertex"], ["vertex", "face"]) or rows.size < need:
        return None, end
    vprops = [name for name, is_list in layout[0][1] if not is_list]
    if len(vprops) != len(layout[0][1]) or not {"x", "y", "z"} <= set(vprops):
        return None, end
    vc = per_line[rows[:n_vertices]]
    v_end = int(ends[rows[n_vertices - 1]])
    values = _numbers(body[:v_end], np.float64)
    if not np.all(vc == len(vprops)) or values is None or values.size != int(vc.sum()):
        return None, end
    table = values.reshape(n_vertices, len(vprops))
    vertices = table[:, [vprops.index("x"), vprops.index("y"), vprops.index("z")]]
    if n_faces == 0:
        return (vertices, None), end
    fprops = layout[1][1]
    if not fprops or not fprops[0][1] or any(is_list for _, is_list in fprops[1:]):
        return None, end
    fc = per_line[rows[n_vertices:need]]
    fvalues = _numbers(body[v_end : int(ends[rows[need - 1]])], np.float64)
    if fvalues is None or fvalues.size != int(fc.sum()):
        return None, end
    first = np.cumsum(fc) - fc
    sizes = fvalues[first]
    if np.any(sizes != np.round(sizes)) or np.any(sizes < 3):
        return None, end
    n = sizes.astype(np.int64)
    if np.any(fc != n + len(fprops)):  # the list, then one token per other property
        return None, end
    _check_faces(int((n - 2).sum()), max_faces, "the PLY file (polygons split into triangles)")
    tri = _fan_ragged(fvalues, first + 1, n, cast=False)
    if not np.all(tri == np.round(tri)) or np.abs(tri).max() > 2.0**62:
        return None, end
    return (vertices, tri.astype(np.int64)), end


def _parse_ply(data: bytes, max_vertices: int | None, max_faces: int | None) -> _Parsed:
    encoding, counts, min_bytes, body_offset = _ply_header(data)
    n_vertices = counts.get("vertex", 0)
    n_faces = counts.get("face", 0)
    _check_max(n_vertices, max_vertices, "the PLY header")
    _check_faces(n_faces, max_faces, "the PLY header")
    body = len(data) - body_offset
    declared = f"PLY header declares {n_vertices} vertices and {n_faces} faces"
    if encoding == "ascii":
        n_lines = data.count(b"\n", body_offset) + (0 if data.endswith(b"\n") else 1)
        rows = sum(counts.values())
        if rows > n_lines:
            raise ShapeFormatError(
                f"{declared} ({rows} rows in all), but the file has only {n_lines} lines "
                f"({body} bytes) after the header"
            )
    elif min_bytes > body:
        raise ShapeFormatError(
            f"{declared}, which need at least {min_bytes} bytes, but the file has only "
            f"{body} bytes after the header"
        )
    if n_vertices == 0:
        raise EmptyShapeError("expected at least one vertex, the PLY header declares 0")
    if encoding == "ascii":
        # numpy over the declared rows; trimesh (one array per line) only for other layouts,
        # and then only on the declared rows, never on whatever follows them
        fast, end = _ply_ascii(data, body_offset, n_vertices, n_faces, max_faces)
        if fast is not None:
            return fast
        data = data[:end]

    kwargs = trimesh.exchange.ply.load_ply(
        io.BytesIO(data),
        resolver=_InMemoryResolver(),
        fix_texture=False,
        skip_materials=True,
    )
    if "vertices" not in kwargs:
        raise ShapeFormatError("PLY file has no readable vertex data")
    vertices = np.asarray(kwargs["vertices"], dtype=np.float64)
    if vertices.shape != (n_vertices, 3):
        raise ShapeFormatError(
            f"{declared}, but {vertices.shape[0]} vertices with x, y, z could be read"
        )
    raw_faces = kwargs.get("faces")
    if n_faces == 0:
        return vertices, None
    if raw_faces is None:
        raise ShapeFormatError(
            f"{declared}, but the face element has no 'vertex_indices' list that could be read"
        )
    faces = np.asarray(raw_faces)
    if faces.ndim == 2 and faces.shape[1] > 3:
        if faces.shape[0] != n_faces:
            raise ShapeFormatError(f"{declared}, but {faces.shape[0]} faces could be read")
        faces = _fan(faces)
    elif faces.ndim == 2 and faces.shape[1] == 3 and faces.shape[0] < n_faces:
        raise ShapeFormatError(f"{declared}, but {faces.shape[0]} faces could be read")
    return vertices, faces


# ---------------------------------------------------------------------------
# STL


def _parse_stl(data: bytes, max_vertices: int | None, max_faces: int | None) -> _Parsed:
    if _is_binary_stl(data):
        (n,) = struct.unpack_from("<I", data, 80)
        _check_max(3 * n, max_vertices, f"the binary STL header ({n} triangles)")
        if n == 0:
            raise EmptyShapeError("expected at least one triangle, the binary STL declares 0")
    elif not (
        _is_ascii_stl(data)
        or (data.lstrip()[:5].lower() == b"solid" and b"endsolid" in data[-1024:].lower())
    ):
        if len(data) < 84:
            raise ShapeFormatError(
                f"expected a binary STL of at least 84 bytes or an ASCII STL, got {len(data)} bytes"
            )
        (n,) = struct.unpack_from("<I", data, 80)
        raise ShapeFormatError(
            f"binary STL header declares {n} triangles, which need {84 + 50 * n} bytes, "
            f"but the file has {len(data)} bytes"
        )
    else:  # ASCII: trimesh splits the whole text into tokens, so count the corners first
        corners = data.count(b"vertex")
        _check_max(corners, max_vertices, f"the ASCII STL ({corners} 'vertex' lines)")
        _check_faces(data.count(b"facet") // 2, max_faces, "the ASCII STL")
    kwargs = trimesh.exchange.stl.load_stl(io.BytesIO(data))
    parts = list(kwargs["geometry"].values()) if "geometry" in kwargs else [kwargs]
    vertex_parts: list[_Vertices] = []
    face_parts: list[_Faces] = []
    offset = 0
    for part in parts:
        v = np.asarray(part["vertices"], dtype=np.float64).reshape(-1, 3)
        f = np.asarray(part["faces"], dtype=np.int64).reshape(-1, 3)
        vertex_parts.append(v)
        face_parts.append(f + offset)
        offset += v.shape[0]
    if offset == 0:
        if b"vertex" in data.lower():
            raise ShapeFormatError("ASCII STL is truncated or malformed: no complete solid")
        raise EmptyShapeError("expected at least one triangle, the STL file has none")
    return np.concatenate(vertex_parts), np.concatenate(face_parts)


# ---------------------------------------------------------------------------
# glTF / GLB

_GLB_JSON = 0x4E4F534A
_GLB_BIN = 0x004E4942
_GL_POINTS, _GL_TRIANGLES, _GL_STRIP, _GL_FAN = 0, 4, 5, 6
_GL_LINES = (1, 2, 3)
_COMPONENT_BYTES = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
_COMPONENT_MAX = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
_TYPE_COMPONENTS = {
    "SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16,
}  # fmt: skip
_COMPRESSION_EXTENSIONS = {"KHR_draco_mesh_compression", "EXT_meshopt_compression"}
# node instancing can repeat a mesh without adding bytes; past this many vertices
# per byte of file a scene is refused as a decompression bomb
_GLTF_VERTICES_PER_BYTE = 16


def _json_tree(data: bytes) -> dict[str, Any]:
    tree = json.loads(data)
    if not isinstance(tree, dict) or not isinstance(tree.get("asset"), dict):
        raise ShapeFormatError("expected a glTF JSON object with an 'asset' entry")
    version = str(tree["asset"].get("version", ""))
    if version.split(".", 1)[0] != "2":
        raise ShapeFormatError(f"expected glTF 2.0, got version {version!r}")
    return tree


def _parse_glb(data: bytes, max_vertices: int | None, max_faces: int | None) -> _Parsed:
    if len(data) < 20:
        raise ShapeFormatError(f"expected a GLB file of at least 20 bytes, got {len(data)}")
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF":
        raise ShapeFormatError("expected a GLB file starting with 'glTF'")
    if version != 2:
        raise ShapeFormatError(f"expected GLB version 2, got {version}")
    if length > len(data):
        raise ShapeFormatError(
            f"GLB header declares {length} bytes, but the file has only {len(data)} bytes"
        )
    chunks: list[tuple[int, bytes]] = []
    offset = 12
    while offset + 8 <= length:
        chunk_length, chunk_type = struct.unpack_from("<II", data, offset)
        offset += 8
        if offset + chunk_length > length:
            raise ShapeFormatError(
                f"GLB chunk declares {chunk_length} bytes, but only {length - offset} remain"
            )
        chunks.append((chunk_type, data[offset : offset + chunk_length]))
        offset += chunk_length
    if not chunks or chunks[0][0] != _GLB_JSON:
        raise ShapeFormatError("expected a GLB file whose first chunk is JSON")
    binary = next((chunk for kind, chunk in chunks[1:] if kind == _GLB_BIN), None)
    return _gltf_geometry(_json_tree(chunks[0][1]), binary, len(data), max_vertices, max_faces)


def _parse_gltf(data: bytes, max_vertices: int | None, max_faces: int | None) -> _Parsed:
    return _gltf_geometry(_json_tree(data), None, len(data), max_vertices, max_faces)


def _node_matrix(node: Mapping[str, Any]) -> NDArray[np.float64]:
    if "matrix" in node:
        return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T
    matrix = np.eye(4)
    if "scale" in node:
        matrix = np.diag([*np.array(node["scale"], dtype=np.float64).reshape(3), 1.0])
    if "rotation" in node:
        x, y, z, w = np.array(node["rotation"], dtype=np.float64).reshape(4)
        norm = np.sqrt(x * x + y * y + z * z + w * w)
        if not norm > 0:
            raise ShapeFormatError("glTF node rotation is not a unit quaternion")
        x, y, z, w = x / norm, y / norm, z / norm, w / norm
        rot = np.eye(4)
        rot[:3, :3] = [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
        matrix = rot @ matrix
    if "translation" in node:
        trans = np.eye(4)
        trans[:3, 3] = np.array(node["translation"], dtype=np.float64).reshape(3)
        matrix = trans @ matrix
    return matrix


def _gltf_instances(tree: Mapping[str, Any]) -> list[tuple[int, NDArray[np.float64]]]:
    """(mesh index, world matrix) of every mesh instance, in scene-graph order."""
    scenes = tree.get("scenes") or []
    if not scenes:
        logger.debug("gltf: no scenes, using every mesh untransformed")
        return [(i, np.eye(4)) for i in range(len(tree.get("meshes") or []))]
    scene = _at(scenes, tree.get("scene", 0), "scene")
    nodes = tree.get("nodes") or []
    instances: list[tuple[int, NDArray[np.float64]]] = []
    seen: set[int] = set()
    stack = [(int(i), np.eye(4)) for i in reversed(scene.get("nodes") or [])]
    while stack:
        index, parent = stack.pop()
        if index in seen:
            raise ShapeFormatError(f"glTF node {index} is reached twice; nodes must form a tree")
        seen.add(index)
        node = _at(nodes, index, "node")
        world = parent @ _node_matrix(node)
        if "mesh" in node:
            _at(tree.get("meshes") or [], node["mesh"], "mesh")
            instances.append((int(node["mesh"]), world))
        stack.extend((int(c), world) for c in reversed(node.get("children") or []))
    return instances


def _decode_buffer(index: int, buffer: Mapping[str, Any], binary: bytes | None) -> bytes:
    uri = buffer.get("uri")
    if uri is None:
        if binary is None or index != 0:
            raise ShapeFormatError(f"glTF buffer {index} has no uri and there is no GLB BIN chunk")
        return binary
    if not isinstance(uri, str) or not uri.startswith("data:"):
        raise ShapeFormatError(
            f"glTF geometry is stored in an external buffer ({uri!r}); external resources "
            "are not loaded (use GLB or an embedded data: URI)"
        )
    meta, _, payload = uri.partition(",")
    if meta.endswith(";base64"):
        return base64.b64decode(payload)
    return urllib.parse.unquote_to_bytes(payload)


def _gltf_geometry(
    tree: dict[str, Any],
    binary: bytes | None,
    n_bytes: int,
    max_vertices: int | None,
    max_faces: int | None = None,
) -> _Parsed:
    required = set(tree.get("extensionsRequired") or [])
    if required & _COMPRESSION_EXTENSIONS:
        raise ShapeFormatError(
            f"compressed glTF geometry ({', '.join(sorted(required & _COMPRESSION_EXTENSIONS))})"
            " is not supported"
        )
    meshes = tree.get("meshes") or []
    accessors = tree.get("accessors") or []
    views = tree.get("bufferViews") or []
    buffers = tree.get("buffers") or []

    # (mesh, primitive) -> new single-primitive mesh for trimesh to decode
    prims: dict[tuple[int, int], dict[str, Any]] = {}
    vertex_counts: dict[int, int] = {}
    face_counts: dict[int, int] = {}
    for m, mesh in enumerate(meshes):
        vertex_counts[m] = 0
        for p, prim in enumerate(mesh.get("primitives") or []):
            attributes = prim.get("attributes") or {}
            mode = int(prim.get("mode", _GL_TRIANGLES))
            if "POSITION" not in attributes or mode in _GL_LINES:
                logger.debug("gltf: ignoring mesh %d primitive %d (mode %d)", m, p, mode)
                continue
            if mode == _GL_FAN:
                raise ShapeFormatError("glTF TRIANGLE_FAN primitives are not supported")
            if mode not in (_GL_POINTS, _GL_TRIANGLES, _GL_STRIP):
                raise ShapeFormatError(f"glTF primitive mode {mode} is not valid")
            if set(prim.get("extensions") or {}) & _COMPRESSION_EXTENSIONS:
                raise ShapeFormatError("compressed glTF geometry is not supported")
            new: dict[str, Any] = {"attributes": {"POSITION": int(attributes["POSITION"])}}
            new["mode"] = mode
            if "indices" in prim and mode != _GL_POINTS:
                new["indices"] = int(prim["indices"])
            prims[(m, p)] = new
            n_pos = int(_at(accessors, new["attributes"]["POSITION"], "accessor")["count"])
            vertex_counts[m] += n_pos
            if mode != _GL_POINTS:  # triangles: index count / 3 (list) or - 2 (strip)
                n_idx = (
                    int(_at(accessors, new["indices"], "accessor")["count"])
                    if ("indices" in new)
                    else n_pos
                )
                face_counts[m] = face_counts.get(m, 0) + max(
                    0, n_idx // 3 if mode == _GL_TRIANGLES else n_idx - 2
                )

    instances = _gltf_instances(tree)
    total = sum(vertex_counts.get(m, 0) for m, _ in instances)
    _check_max(total, max_vertices, "the glTF scene")
    _check_faces(sum(face_counts.get(m, 0) for m, _ in instances), max_faces, "the glTF scene")
    if total > _GLTF_VERTICES_PER_BYTE * n_bytes:
        raise ShapeFormatError(
            f"the glTF scene declares {total} vertices (meshes instanced by its nodes), more "
            f"than {_GLTF_VERTICES_PER_BYTE} per byte of its {n_bytes} bytes"
        )
    if total == 0:
        raise EmptyShapeError("expected at least one vertex, the glTF scene has no mesh geometry")

    # the accessors, views and buffers the geometry needs, checked before decoding
    used_accessors = {i for prim in prims.values() for i in _prim_accessors(prim)}
    used_views: set[int] = set()
    for i in sorted(used_accessors):
        accessor = _at(accessors, i, "accessor")
        if "sparse" in accessor:
            raise ShapeFormatError(
                f"glTF accessor {i} is sparse; sparse accessors are not supported"
            )
        if "bufferView" in accessor:
            used_views.add(int(accessor["bufferView"]))
    used_buffers = {int(_at(views, v, "bufferView")["buffer"]) for v in used_views}
    for b in used_buffers:
        _at(buffers, b, "buffer")
    # external buffers are refused here; embedded ones are at most as big as the file
    blobs = {
        f"lscnn-buffer-{b}": _decode_buffer(b, buffers[b], binary) if b in used_buffers else b""
        for b in range(len(buffers))
    }
    for i in sorted(used_accessors):
        accessor = accessors[i]
        count = int(accessor["count"])
        size = count * _COMPONENT_BYTES[int(accessor["componentType"])]
        size *= _TYPE_COMPONENTS[str(accessor["type"])]
        if "bufferView" in accessor:
            buffer = int(views[int(accessor["bufferView"])]["buffer"])
            available = len(blobs[f"lscnn-buffer-{buffer}"])
            where = f"its buffer {buffer} holds only"
        else:
            available, where = n_bytes, "the file has only"
        if count < 0 or size > available:
            raise ShapeFormatError(
                f"glTF accessor {i} declares {count} elements ({size} bytes), but {where} "
                f"{available} bytes"
            )
    rewritten = {
        "asset": {"version": "2.0"},
        "accessors": [
            a if i in used_accessors else {"componentType": 5126, "type": "SCALAR", "count": 0}
            for i, a in enumerate(accessors)
        ],
        "bufferViews": [
            v if i in used_views else {"buffer": 0, "byteOffset": 0, "byteLength": 0}
            for i, v in enumerate(views)
        ],
        "buffers": [{"uri": name, "byteLength": len(blob)} for name, blob in blobs.items()],
        "meshes": [
            {"name": f"lscnn_{m}_{p}", "primitives": [new]} for (m, p), new in prims.items()
        ],
    }
    loaded = trimesh.exchange.gltf.load_gltf(
        file_obj=io.BytesIO(json.dumps(rewritten).encode()),
        resolver=_InMemoryResolver(blobs),
        skip_materials=True,
        merge_primitives=False,
        process=False,
    )
    geometry = loaded["geometry"]

    vertex_parts: list[_Vertices] = []
    face_parts: list[_Faces] = []
    offset = 0
    by_mesh: dict[int, list[tuple[int, dict[str, Any]]]] = {}
    for (m, p), new in prims.items():
        by_mesh.setdefault(m, []).append((p, new))
    for m, world in instances:
        for p, new in by_mesh.get(m, []):
            decoded = geometry[f"lscnn_{m}_{p}"]
            v = np.asarray(decoded["vertices"], dtype=np.float64).reshape(-1, 3)
            position = accessors[new["attributes"]["POSITION"]]
            component = int(position["componentType"])
            if position.get("normalized") and component in _COMPONENT_MAX:
                v = np.maximum(v / _COMPONENT_MAX[component], -1.0)
            if not np.array_equal(world, np.eye(4)):
                v = v @ world[:3, :3].T + world[:3, 3]
            if new["mode"] != _GL_POINTS:
                f = np.asarray(decoded["faces"], dtype=np.int64).reshape(-1, 3)
                if f.size and (f.min() < 0 or f.max() >= v.shape[0]):
                    raise FaceIndexError(
                        f"expected glTF mesh {m} primitive {p} indices in [0, {v.shape[0]}), "
                        f"got indices in [{int(f.min())}, {int(f.max())}]"
                    )
                face_parts.append(f + offset)
            vertex_parts.append(v)
            offset += v.shape[0]
    vertices = np.concatenate(vertex_parts)
    faces = np.concatenate(face_parts) if face_parts else None
    if faces is not None and faces.shape[0] == 0:
        faces = None
    return vertices, faces


def _prim_accessors(prim: Mapping[str, Any]) -> list[int]:
    out = [int(prim["attributes"]["POSITION"])]
    if "indices" in prim:
        out.append(int(prim["indices"]))
    return out


# ---------------------------------------------------------------------------
# entry point

_PARSERS: dict[str, Callable[[bytes, int | None, int | None], _Parsed]] = {
    "off": _parse_off,
    "ply": _parse_ply,
    "obj": _parse_obj,
    "stl": _parse_stl,
    "glb": _parse_glb,
    "gltf": _parse_gltf,
    "xyz": _parse_xyz,
}


def load_shape(
    source: str | os.PathLike[str] | bytes | bytearray | memoryview,
    format: str | None = None,
    *,
    k: int | None = None,
    max_vertices: int | None = None,
    max_faces: int | None = None,
) -> Shape:
    """Load a mesh or point cloud from a file path or from a file's bytes.

    Parameters
    ----------
    source : str, os.PathLike or bytes
        A path to read (a ``str`` is always a path, never content), or the
        content itself (``bytes``, ``bytearray`` or ``memoryview``).
    format : str, optional
        One of :data:`SUPPORTED_FORMATS` (case-insensitive; ``"txt"`` and
        ``"pts"`` mean ``"xyz"``). By default :func:`sniff_format` decides,
        from the path's extension if it has a supported one, else from the
        content.
    k : int, optional
        Number of eigenpairs the caller will ask for; the shape needs at least
        ``k + 1`` vertices.
    max_vertices : int, optional
        Largest accepted vertex count. Files whose header declares more are
        rejected before their data is read; text files (OBJ, XYZ) whose lines
        add up to more are rejected before any array is built.
    max_faces : int, optional
        Largest accepted triangle count (after polygons are split), checked the
        same way. Default: ``FACES_PER_MAX_VERTEX * max_vertices`` (4 x) when
        ``max_vertices`` is given, else no limit.

    Returns
    -------
    shape : Shape
        Vertices in file order (see Notes) and triangle faces, or
        ``faces=None`` for a point cloud.

    Raises
    ------
    FileNotFoundError, OSError
        If ``source`` is a path that cannot be read: a programming or
        deployment error, not a problem with the input.
    EmptyShapeError
        If the file is empty or holds no vertices.
    ShapeFormatError
        If the format is unknown or the content cannot be parsed: a truncated
        or garbage file, a header whose counts cannot fit in the file, geometry
        in an external glTF buffer, or an unsupported variant (binary OFF,
        sparse or compressed glTF accessors, TRIANGLE_FAN primitives, binary
        PLY with faces of different sizes).
    NonFiniteCoordinatesError, FaceIndexError, DegenerateShapeError, TooFewVerticesError
        From :func:`~lscnn.shape.validate_shape`.
    TooManyVerticesError
        If there are (or the header declares) more than ``max_vertices``
        vertices.
    TooManyFacesError
        If there are (or the header declares) more than ``max_faces`` faces.
    DegenerateShapeError
        Also for faces that no surface has (:func:`lscnn.limits.check_face_structure`):
        a triangle listed twice, a vertex in more than
        :data:`~lscnn.limits.MAX_FACES_PER_VERTEX` faces, or more than
        :data:`~lscnn.limits.MAX_MEAN_FACES_PER_VERTEX` faces per used vertex on
        average. These make the operator and eigensolver slow without describing a
        surface.

    Notes
    -----
    Vertex order and count, per format:

    * OFF, PLY, OBJ, XYZ: the vertices (points) exactly as listed, including
      duplicates and vertices no face uses. Only the first three numbers of a
      row are coordinates: colours, normals, an OBJ ``w`` and other columns are
      ignored. OBJ texture coordinates, normals, groups and materials are
      ignored; negative (relative) OBJ indices are resolved.
    * STL: the file lists three vertices per triangle, so a mesh with ``F``
      triangles has ``3 F`` vertices in file order and ``faces`` is
      ``[[0, 1, 2], [3, 4, 5], ...]``. Shared corners are *not* merged here: the
      shape is what the file says (the service's working copy welds
      coincident corners, :func:`lscnn.working.weld_coincident`, and answers
      per corner sent).
    * glTF / GLB: the mesh instances of the default scene (``scene``, else
      scene 0) are concatenated with their world transforms applied, in
      depth-first pre-order: scene roots in listed order, each node before its
      children, children in listed order. For each instance the mesh's
      primitives follow in listed order and each primitive's vertices in
      ``POSITION`` accessor order; a mesh used by several nodes appears once
      per node (a scene whose instances add up to more than 16 vertices per
      byte of the file is refused as a decompression bomb). Without
      ``scenes``, every mesh is taken once, untransformed, in index order.
      ``POINTS`` primitives add vertices without faces, line primitives are
      ignored, and so are materials, textures, normals, colours, skins, morph
      targets and animations.
    * XYZ: ``#`` starts a comment; values are separated by whitespace and/or
      commas; a first data line holding a single integer (the point count of
      ``.pts`` files) is skipped.

    Polygons with more than three vertices are fan-triangulated. A file with
    no faces (or zero faces) gives a point cloud.
    """
    if isinstance(source, bytes | bytearray | memoryview):
        data = bytes(source)
        name: str | None = None
    elif isinstance(source, str | os.PathLike):
        path = Path(source)
        data = path.read_bytes()
        name = path.name
    else:
        raise TypeError(f"expected a path or bytes, got {type(source).__name__}")
    if not data:
        raise EmptyShapeError("expected a shape file, got 0 bytes")

    faces_limit = max_faces
    if faces_limit is None and max_vertices is not None:
        faces_limit = FACES_PER_MAX_VERTEX * max_vertices
    if format is None:
        fmt = sniff_format(data, name)
    else:
        fmt = _ALIASES.get(str(format).lower().lstrip("."), "")
        if not fmt:
            raise ShapeFormatError(f"expected a format among {_supported()}, got {format!r}")
    try:
        vertices, faces = _PARSERS[fmt](data, max_vertices, faces_limit)
    except ShapeError:
        raise
    except Exception as exc:
        logger.debug("failed to parse %s data", fmt, exc_info=True)
        detail = str(exc)
        if len(detail) > 200:
            detail = detail[:200] + "..."
        raise ShapeFormatError(
            f"could not read the data as {fmt.upper()}: {type(exc).__name__}: {detail}"
        ) from exc
    if faces is not None:
        _check_faces(len(faces), faces_limit, f"the {fmt.upper()} file")
    try:
        shape = validate_shape(vertices, faces, k=k, max_vertices=max_vertices)
    except ArithmeticError as exc:
        # e.g. coordinates near 1e200, whose squared extent overflows a float
        raise ShapeFormatError(
            f"could not validate the {fmt.upper()} coordinates: {type(exc).__name__}: {exc}"
        ) from exc
    if shape.faces is not None:
        check_face_structure(shape.n_vertices, shape.faces)
    logger.debug(
        "loaded %s: %d vertices, %s",
        fmt,
        shape.n_vertices,
        "point cloud" if shape.faces is None else f"{shape.faces.shape[0]} faces",
    )
    return shape
