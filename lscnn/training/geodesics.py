"""Geodesic distances for evaluation: the heat method (Crane et al. 2013) of
potpourri3d on the unit-area mesh, so distances are already in units of
sqrt(area). Cached on disk by shape key and source set."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from lscnn.training.data import Item

GEO_CACHE = Path(".cache/geodesics")


def geodesics_from(
    item: Item, sources: NDArray[np.int64], cache_dir: Path = GEO_CACHE
) -> NDArray[np.float32]:
    """Distances from each source vertex to every vertex.

    Returns
    -------
    dist : (S, N) float32
        In units of sqrt(area) of the shape.
    """
    import potpourri3d as pp3d

    src = np.asarray(sources, dtype=np.int64)
    key = hashlib.sha256(item.spectrum.key.encode() + src.tobytes()).hexdigest()[:32]
    path = cache_dir / f"{item.ref.collection}_{item.ref.name}_{key}.npy"
    if path.exists():
        return np.load(path, allow_pickle=False)
    assert item.shape.faces is not None
    solver = pp3d.MeshHeatMethodDistanceSolver(item.scaled_vertices, item.shape.faces)
    uniq, inverse = np.unique(src, return_inverse=True)
    rows = np.stack([solver.compute_distance(int(v)) for v in uniq]).astype(np.float32)
    dist = rows[inverse]
    cache_dir.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.npy")
    np.save(tmp, dist)
    tmp.replace(path)
    return dist
