"""Response bodies: JSON, ``.npy`` bytes and vertex-coloured PLY."""

from __future__ import annotations

import io
import json
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.shape import Shape

NPY = "application/x-npy"
PLY = "application/ply"
JSON = "application/json"

# cold (small distance) to hot, as in the paper's similarity figures
_STOPS = np.array(
    [
        [0.0, 0.0, 0.5],
        [0.0, 0.3, 1.0],
        [0.0, 0.9, 0.9],
        [0.5, 1.0, 0.3],
        [1.0, 0.9, 0.0],
        [0.9, 0.1, 0.0],
    ]
)


def npy_bytes(arr: NDArray[Any]) -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(arr), allow_pickle=False)
    return buf.getvalue()


def json_bytes(payload: dict[str, Any]) -> bytes:
    return json.dumps(payload, separators=(",", ":"), allow_nan=False).encode()


def colormap(values: NDArray[np.float64]) -> NDArray[np.uint8]:
    """Map values to RGB from cold (low) to hot (high), normalised to their range."""
    v = np.asarray(values, dtype=np.float64)
    lo, hi = float(v.min()), float(v.max())
    t = (v - lo) / (hi - lo) if hi > lo else np.zeros_like(v)
    x = t * (len(_STOPS) - 1)
    i = np.clip(np.floor(x).astype(int), 0, len(_STOPS) - 2)
    w = (x - i)[:, None]
    rgb = _STOPS[i] * (1 - w) + _STOPS[i + 1] * w
    return np.round(rgb * 255).astype(np.uint8)


def ply_bytes(shape: Shape, values: NDArray[np.float64]) -> bytes:
    """Binary PLY with per-vertex colours from ``values`` (and the faces, if any)."""
    rgb = colormap(values)
    n = shape.n_vertices
    faces = shape.faces if not shape.is_point_cloud else None
    header = [
        "ply",
        "format binary_little_endian 1.0",
        "comment lscnn similarity map",
        f"element vertex {n}",
        "property float x",
        "property float y",
        "property float z",
        "property uchar red",
        "property uchar green",
        "property uchar blue",
    ]
    if faces is not None:
        header += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
    header.append("end_header")
    vdt = np.dtype(
        [("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("r", "u1"), ("g", "u1"), ("b", "u1")]
    )
    vert = np.empty(n, dtype=vdt)
    xyz = shape.vertices.astype(np.float32)
    vert["x"], vert["y"], vert["z"] = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    vert["r"], vert["g"], vert["b"] = rgb[:, 0], rgb[:, 1], rgb[:, 2]
    body = vert.tobytes()
    if faces is not None:
        fdt = np.dtype([("n", "u1"), ("v", "<i4", (3,))])
        frec = np.empty(len(faces), dtype=fdt)
        frec["n"] = 3
        frec["v"] = faces.astype(np.int32)
        body += frec.tobytes()
    return ("\n".join(header) + "\n").encode() + body


_MAX_RANGES = 64


def _ranges(accept: str) -> list[tuple[str, str, float]]:
    """The media ranges of an ``Accept`` header: (type, subtype, q), in header order.
    A malformed ``q`` counts as 0 (not acceptable); at most 64 ranges are read."""
    out = []
    for item in accept.split(",")[:_MAX_RANGES]:
        media, *params = (p.strip() for p in item.split(";"))
        kind, _, sub = media.lower().partition("/")
        if not kind or not sub:
            continue
        q = 1.0
        for param in params:
            name, _, value = param.partition("=")
            if name.strip().lower() == "q":
                try:
                    q = float(value.strip())
                except ValueError:
                    q = 0.0
                q = q if 0.0 <= q <= 1.0 else 0.0
        out.append((kind, sub, q))
    return out


def negotiate(accept: str | None, offered: tuple[str, ...]) -> str:
    """The offered media type an ``Accept`` header prefers (RFC 9110, section 12.5.1).

    Each offered type takes the ``q`` of the most specific range that matches it
    (``type/subtype`` over ``type/*`` over ``*/*``); the highest ``q`` wins, then the
    range listed first, then the first offered. ``q=0`` means "not this one". With no
    header, or nothing acceptable, the first offered type (JSON) is the answer.
    """
    if accept is None or not accept.strip():
        return offered[0]
    ranges = _ranges(accept)
    best: tuple[float, int, int] | None = None
    choice = offered[0]
    for rank, media in enumerate(offered):
        kind, _, sub = media.partition("/")
        match: tuple[int, float, int] | None = None  # (specificity, q, position)
        for pos, (rk, rs, q) in enumerate(ranges):
            spec = 2 if (rk, rs) == (kind, sub) else 1 if (rk == kind and rs == "*") else 0
            if spec == 0 and (rk, rs) != ("*", "*"):
                continue
            if match is None or spec > match[0]:
                match = (spec, q, pos)
        if match is None or match[1] <= 0.0:
            continue
        key = (match[1], -match[2], -rank)
        if best is None or key > best:
            best, choice = key, media
    return choice


def wants(accept: str | None, media: str, offered: tuple[str, ...] = (JSON, NPY)) -> bool:
    """Whether ``media`` is the answer to send for this ``Accept`` header, among
    ``offered`` (``media`` is added to them if missing); see :func:`negotiate`."""
    if media not in offered:
        offered = (*offered, media)
    return negotiate(accept, offered) == media
