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


def wants(accept: str | None, media: str) -> bool:
    return accept is not None and media in accept
