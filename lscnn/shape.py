"""The shape container and its boundary validation.

A :class:`Shape` is what every loader returns: vertices and, for a mesh,
triangle faces, exactly as the file lists them (no merging, reordering or
removal). :func:`validate_shape` is the one place where input arrays are
checked; it raises the :mod:`lscnn.errors` subclasses, never ``assert``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from lscnn.errors import (
    DegenerateShapeError,
    EmptyShapeError,
    FaceIndexError,
    NonFiniteCoordinatesError,
    ShapeFormatError,
    TooFewVerticesError,
    TooManyVerticesError,
)

__all__ = [
    "MAX_COORDINATE",
    "MIN_EXTENT",
    "Shape",
    "component_labels",
    "face_areas",
    "validate_shape",
    "vertex_areas",
]

#: Largest accepted coordinate magnitude: squared areas (4th powers) stay finite.
MAX_COORDINATE = 1e50
#: Smallest accepted extent (largest bounding-box side) of a non-point shape.
MIN_EXTENT = 1e-50


@dataclass(frozen=True, eq=False)
class Shape:
    """A triangle mesh or a point cloud.

    Attributes
    ----------
    vertices : (N, 3) float64
        Vertex (or point) coordinates, in the order of the source file.
    faces : (F, 3) int64 or None
        Triangle vertex indices, or ``None`` for a point cloud.
    """

    vertices: NDArray[np.float64]
    faces: NDArray[np.int64] | None = None

    @property
    def n_vertices(self) -> int:
        return int(self.vertices.shape[0])

    @property
    def is_point_cloud(self) -> bool:
        return self.faces is None or self.faces.shape[0] == 0


def face_areas(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> NDArray[np.float64]:
    """Area of every triangle.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int

    Returns
    -------
    areas : (F,) float64
    """
    v = np.asarray(vertices, dtype=np.float64)
    e1 = v[faces[:, 1]] - v[faces[:, 0]]
    e2 = v[faces[:, 2]] - v[faces[:, 0]]
    return 0.5 * np.linalg.norm(np.cross(e1, e2), axis=1)


def vertex_areas(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> NDArray[np.float64]:
    """Barycentric lumped area of every vertex: a third of each triangle's area to each of
    its corners (their sum is the mesh's area; 0 for a vertex in no face).

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int

    Returns
    -------
    areas : (N,) float64
    """
    areas = face_areas(vertices, faces)
    n = int(np.shape(vertices)[0])
    return np.bincount(np.ravel(faces), weights=np.repeat(areas / 3.0, 3), minlength=n).astype(
        np.float64
    )


def component_labels(n_vertices: int, faces: NDArray[np.int64]) -> NDArray[np.int64]:
    """Connected-component label of every vertex, joined by the faces' edges.

    Parameters
    ----------
    n_vertices : int
    faces : (F, 3) int

    Returns
    -------
    labels : (N,) int64
        Vertices no face uses are components of their own.
    """
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    f = np.asarray(faces, dtype=np.int64)
    rows = np.concatenate([f[:, 0], f[:, 1]])
    cols = np.concatenate([f[:, 1], f[:, 2]])
    graph = sp.coo_matrix(
        (np.ones(rows.size, dtype=np.int8), (rows, cols)), shape=(n_vertices, n_vertices)
    ).tocsr()
    return np.asarray(connected_components(graph, directed=False)[1], dtype=np.int64)


def validate_shape(
    vertices: ArrayLike,
    faces: ArrayLike | None = None,
    *,
    k: int | None = None,
    max_vertices: int | None = None,
) -> Shape:
    """Check arrays at the boundary and wrap them in a :class:`Shape`.

    Nothing is changed: the arrays are only converted to float64 / int64.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int or None
        ``None`` or an empty array means a point cloud.
    k : int, optional
        Number of eigenpairs the caller will ask for; needs ``N >= k + 1``.
    max_vertices : int, optional
        Largest accepted N.

    Raises
    ------
    EmptyShapeError, ShapeFormatError, NonFiniteCoordinatesError,
    FaceIndexError, DegenerateShapeError, TooFewVerticesError,
    TooManyVerticesError
    """
    v = np.asarray(vertices)
    if v.size == 0:
        raise EmptyShapeError("expected at least one vertex, got an empty vertex array")
    if v.ndim != 2 or v.shape[1] != 3:
        raise ShapeFormatError(f"expected vertices of shape (N, 3), got {v.shape}")
    if not np.issubdtype(v.dtype, np.number):
        raise ShapeFormatError(f"expected numeric vertex coordinates, got dtype {v.dtype}")
    v = v.astype(np.float64, copy=False)
    n = v.shape[0]
    if max_vertices is not None and n > max_vertices:
        raise TooManyVerticesError(f"expected at most {max_vertices} vertices, got {n}")
    bad = ~np.isfinite(v).all(axis=1)
    if bad.any():
        first = int(np.flatnonzero(bad)[0])
        raise NonFiniteCoordinatesError(
            f"expected finite coordinates, got NaN/inf in {int(bad.sum())} vertices "
            f"(first: vertex {first})"
        )
    biggest = float(np.abs(v).max())
    if biggest > MAX_COORDINATE:
        raise NonFiniteCoordinatesError(
            f"expected coordinates with |x| <= {MAX_COORDINATE:g} (squared areas must stay "
            f"finite in float64), got |x| up to {biggest:.3g}"
        )
    extent = float(np.ptp(v, axis=0).max())
    if 0.0 < extent < MIN_EXTENT:
        raise DegenerateShapeError(
            f"expected a shape at least {MIN_EXTENT:g} across (smaller areas underflow in "
            f"float64), got extent {extent:.3g}"
        )

    f: NDArray[np.int64] | None = None
    if faces is not None:
        fa = np.asarray(faces)
        if fa.size == 0:
            fa = np.zeros((0, 3), dtype=np.int64)
        if fa.ndim != 2 or fa.shape[1] != 3:
            raise ShapeFormatError(f"expected triangle faces of shape (F, 3), got {fa.shape}")
        if not np.issubdtype(fa.dtype, np.integer):
            if not np.issubdtype(fa.dtype, np.floating) or not np.all(fa == np.round(fa)):
                raise ShapeFormatError(f"expected integer face indices, got dtype {fa.dtype}")
        fa = fa.astype(np.int64, copy=False)
        if fa.shape[0] > 0:
            lo, hi = int(fa.min()), int(fa.max())
            if lo < 0 or hi >= n:
                raise FaceIndexError(
                    f"expected face indices in [0, {n}), got indices in [{lo}, {hi}]"
                )
            f = fa

    if k is not None and n < k + 1:
        raise TooFewVerticesError(
            f"expected at least K + 1 = {k + 1} vertices for K = {k} eigenpairs, got {n}"
        )

    if f is not None:
        area = float(face_areas(v, f).sum())
        if extent == 0.0 or not area > 1e-12 * extent**2:
            raise DegenerateShapeError(
                f"expected a mesh with positive surface area, got total area {area:.3g}"
            )
    else:
        centred = v - v.mean(axis=0)
        sv = np.linalg.svd(centred, compute_uv=False) if n > 1 else np.zeros(3)
        if sv[0] == 0.0:
            raise DegenerateShapeError(f"expected distinct points, got all {n} points equal")
        if n < 3 or sv[1] <= 1e-9 * sv[0]:
            raise DegenerateShapeError(
                "expected a point cloud that spans a surface, got collinear points"
            )
    return Shape(vertices=v, faces=f)
