"""Cheap structural checks that bound the work one shape can cause.

A few hundred bytes of faces can make the operator and the eigensolver take
minutes: a million copies of one triangle, a million triangles on three
vertices, or thousands of disjoint triangles (each one a connected component,
hence a zero eigenvalue, which the solvers can only find slowly). These checks
run in linear time (one sort for the duplicates) before any of that work, and
raise :class:`~lscnn.errors.DegenerateShapeError` saying what they found.

* :func:`check_face_structure` (run by :func:`lscnn.io.load_shape`): no triangle
  listed twice, at most :data:`MAX_FACES_PER_VERTEX` faces at any vertex and
  :data:`MAX_MEAN_FACES_PER_VERTEX` on average over the vertices faces use (a
  closed triangle mesh has 6 on average; a fan pole of a cylinder cap with 1000
  segments has 1000).
* :func:`check_components`: fewer connected components than the K eigenpairs
  asked for (with K or more every eigenvalue is zero and no spectral descriptor
  exists). The service runs it before every new spectrum; the library's
  :func:`lscnn.spectrum.compute_spectrum` does not, so it still computes the
  all-zero spectrum of such a shape when asked.
"""

from __future__ import annotations

from concurrent.futures import Executor

import numpy as np
from numpy.typing import NDArray

from lscnn.errors import DegenerateShapeError
from lscnn.shape import Shape, component_labels
from lscnn.spectrum import SpectralSettings, Spectrum, compute_validated

__all__ = [
    "FACES_PER_MAX_VERTEX",
    "MAX_FACES_PER_VERTEX",
    "MAX_MEAN_FACES_PER_VERTEX",
    "check_components",
    "check_face_structure",
    "compute_checked",
    "count_components",
]

#: Default face limit of :func:`lscnn.io.load_shape`, per allowed vertex.
FACES_PER_MAX_VERTEX = 4
#: Most faces one vertex may belong to.
MAX_FACES_PER_VERTEX = 4096
#: Most faces per used vertex on average (counting each face at its 3 corners).
MAX_MEAN_FACES_PER_VERTEX = 32


def check_face_structure(n_vertices: int, faces: NDArray[np.int64]) -> None:
    """Refuse face arrays that describe no surface and only cost time.

    Parameters
    ----------
    n_vertices : int
        N; every index of ``faces`` is in ``[0, N)`` (checked before).
    faces : (F, 3) int

    Raises
    ------
    DegenerateShapeError
        A vertex in more than :data:`MAX_FACES_PER_VERTEX` faces, more than
        :data:`MAX_MEAN_FACES_PER_VERTEX` faces per used vertex on average, or a
        triangle (the same three vertices in any order) listed more than once.
    """
    f = np.asarray(faces, dtype=np.int64)
    if f.shape[0] == 0:
        return
    per_vertex = np.bincount(f.ravel(), minlength=n_vertices)
    worst = int(per_vertex.argmax())
    if per_vertex[worst] > MAX_FACES_PER_VERTEX:
        raise DegenerateShapeError(
            f"expected at most {MAX_FACES_PER_VERTEX} faces at any vertex, got "
            f"{int(per_vertex[worst])} at vertex {worst}"
        )
    used = int(np.count_nonzero(per_vertex))
    mean = 3.0 * f.shape[0] / used
    if mean > MAX_MEAN_FACES_PER_VERTEX:
        raise DegenerateShapeError(
            f"expected at most {MAX_MEAN_FACES_PER_VERTEX} faces per vertex on average, got "
            f"{mean:.1f} ({f.shape[0]} faces on {used} vertices)"
        )
    s = np.sort(f, axis=1)
    if n_vertices < 2**21:  # one int64 key per triangle
        key = (s[:, 0] * n_vertices + s[:, 1]) * n_vertices + s[:, 2]
    else:  # pragma: no cover - beyond the service's vertex limit
        key = np.unique(s, axis=0, return_inverse=True)[1].ravel()
    order = np.argsort(key, kind="stable")
    same = np.flatnonzero(key[order][1:] == key[order][:-1])
    if same.size:
        first, again = int(order[same[0]]), int(order[same[0] + 1])
        raise DegenerateShapeError(
            f"expected every triangle once, got {same.size} repeated faces (face {again} "
            f"repeats face {first}, vertices {f[first].tolist()})"
        )


def count_components(n_vertices: int, faces: NDArray[np.int64]) -> int:
    """Connected components of the vertices that faces use (isolated vertices, which
    carry no surface and add no eigenvalue, are not counted)."""
    f = np.asarray(faces, dtype=np.int64)
    if f.shape[0] == 0:
        return 0
    return int(np.unique(component_labels(n_vertices, f)[f[:, 0]]).size)


def check_components(shape: Shape, k: int) -> None:
    """Refuse a mesh with at least ``k`` connected components before its spectrum.

    Each component adds one zero eigenvalue, so with ``k`` or more the first ``k``
    eigenvalues are all zero: no descriptor can be computed, and finding that out
    takes the eigensolver minutes (a triangle soup of 5000 faces: over 12 minutes).
    Point clouds pass (their operator connects neighbours).

    Raises
    ------
    DegenerateShapeError
    """
    if shape.is_point_cloud or shape.faces is None:
        return
    n = count_components(shape.n_vertices, shape.faces)
    if n >= k:
        raise DegenerateShapeError(
            f"expected fewer connected components than K = {k} eigenpairs (each adds a zero "
            f"eigenvalue), got {n}; faces that share no vertices (a triangle soup, as in STL "
            "files) need their corners merged first"
        )


def compute_checked(
    shape: Shape,
    settings: SpectralSettings,
    key: str,
    *,
    executor: Executor | None = None,
) -> Spectrum:
    """:func:`~lscnn.spectrum.compute_validated` after :func:`check_components` (what
    the service runs for every new spectrum; a module-level function, so that a worker
    process can run it)."""
    check_components(shape, settings.k)
    return compute_validated(shape, settings, key, executor=executor)
