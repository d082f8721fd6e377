"""Discrete Laplace–Beltrami operators.

Every operator here is returned as a pair ``(W, mass)`` for the generalised
eigenproblem ``W Φ = A Φ Λ`` with ``A = diag(mass)`` (paper eq. 18):

* ``W`` is the symmetric positive semi-definite *stiffness* matrix, rows sum
  to zero (the paper writes the same matrix with the opposite sign);
* ``mass`` holds the lumped area element of each vertex, positive on every
  vertex that belongs to a surface.

Operators
---------
``cotangent``
    The classical cotangent formula with barycentric lumped mass, for
    edge-manifold triangle meshes without zero-area faces.
``robust``
    The tufted intrinsic Delaunay Laplacian of Sharp & Crane (2020) from
    ``robust-laplacian``: non-manifold meshes, zero-area faces, and point
    clouds (which get a local triangulation of ``n_neighbors`` points).
``graph``
    A k-NN graph Laplacian for point clouds with Gaussian weights
    (Belkin–Niyogi scaling, so its spectrum approximates the LBO one; the
    paper's Figure 5 uses a graph Laplacian).
``auto``
    ``cotangent`` for clean manifold meshes, ``robust`` otherwise.

Isolated vertices (a mesh vertex no face uses) carry no surface: they get
zero mass and an all-zero row in ``W``, and :func:`lscnn.eigen.eigenbasis`
gives them all-zero eigenvector rows, hence zero descriptors.
"""

from __future__ import annotations

import logging
from typing import Literal

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from lscnn.shape import Shape, face_areas, vertex_areas

__all__ = [
    "NormalizationName",
    "OperatorName",
    "cotangent_laplacian",
    "geodesic_diameter",
    "graph_laplacian",
    "is_clean_manifold",
    "laplacian",
    "normalization_factor",
    "referenced_vertices",
    "robust_laplacian",
]

log = logging.getLogger(__name__)

OperatorName = Literal["auto", "cotangent", "robust", "graph"]
NormalizationName = Literal["area", "diameter", "none"]

Operator = tuple[sp.csr_matrix, NDArray[np.float64]]


def referenced_vertices(n_vertices: int, faces: NDArray[np.int64]) -> NDArray[np.bool_]:
    """Mask of the vertices that at least one face uses.

    Returns
    -------
    used : (N,) bool
    """
    used = np.zeros(n_vertices, dtype=bool)
    used[faces.ravel()] = True
    return used


def is_clean_manifold(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> bool:
    """Whether the cotangent Laplacian is well defined on this mesh.

    True when every edge has one or two incident faces and no face has
    (relative) zero area. Isolated vertices are allowed: they are handled by
    zero mass.
    """
    if faces.shape[0] == 0:
        return False
    edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    keys = edges[:, 0].astype(np.int64) * (int(edges.max()) + 1) + edges[:, 1]
    _, counts = np.unique(keys, return_counts=True)
    if counts.max() > 2:
        return False
    areas = face_areas(vertices, faces)
    scale = float(np.ptp(vertices[faces.ravel()], axis=0).max()) ** 2
    return bool(areas.min() > 1e-12 * scale)


def cotangent_laplacian(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> Operator:
    """Cotangent stiffness matrix and barycentric lumped mass (eq. 18).

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int

    Returns
    -------
    W : (N, N) csr_matrix, float64
        ``w_ij = -(cot α_ij + cot β_ij) / 2`` off the diagonal, rows sum to 0.
    mass : (N,) float64
        One third of the area of the faces around each vertex.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    n = v.shape[0]
    w_rows, w_cols, w_vals = [], [], []
    for a in range(3):
        i, j, k = f[:, a], f[:, (a + 1) % 3], f[:, (a + 2) % 3]
        # angle at vertex i, opposite to edge (j, k)
        u, w = v[j] - v[i], v[k] - v[i]
        cross = np.linalg.norm(np.cross(u, w), axis=1)
        cot = np.einsum("ij,ij->i", u, w) / cross
        w_rows += [j, k]
        w_cols += [k, j]
        w_vals += [-0.5 * cot, -0.5 * cot]
    rows = np.concatenate(w_rows)
    cols = np.concatenate(w_cols)
    vals = np.concatenate(w_vals)
    off = sp.coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr()
    diag = -np.asarray(off.sum(axis=1)).ravel()
    stiffness = (off + sp.diags(diag)).tocsr()
    return stiffness, vertex_areas(v, f)


def robust_laplacian(
    vertices: NDArray[np.float64],
    faces: NDArray[np.int64] | None,
    *,
    n_neighbors: int = 30,
    mollify_factor: float = 1e-5,
) -> Operator:
    """The tufted intrinsic Laplacian of ``robust-laplacian`` (Sharp & Crane 2020).

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int or None
        ``None`` builds the point-cloud variant from ``n_neighbors`` neighbours.

    Returns
    -------
    W : (N, N) csr_matrix, float64
    mass : (N,) float64
        Isolated mesh vertices get mass exactly 0 (robust-laplacian would give
        them a mollified sliver of area and a spurious zero eigenvalue each).
    """
    import robust_laplacian as rl

    v = np.ascontiguousarray(vertices, dtype=np.float64)
    if faces is None:
        k = int(min(n_neighbors, v.shape[0] - 1))
        stiffness, m = rl.point_cloud_laplacian(v, mollify_factor=mollify_factor, n_neighbors=k)
        return sp.csr_matrix(stiffness), np.asarray(m.diagonal(), dtype=np.float64)
    f = np.ascontiguousarray(faces, dtype=np.int64)
    used = referenced_vertices(v.shape[0], f)
    stiffness, m = rl.mesh_laplacian(v, f, mollify_factor=mollify_factor)
    w = sp.csr_matrix(stiffness)
    mass = np.asarray(m.diagonal(), dtype=np.float64).copy()
    if not used.all():
        keep = sp.diags(used.astype(np.float64))
        w = (keep @ w @ keep).tocsr()
        w.eliminate_zeros()
        mass[~used] = 0.0
    return w, mass


def graph_laplacian(points: NDArray[np.float64], *, n_neighbors: int = 30) -> Operator:
    """k-NN graph Laplacian with Gaussian weights, scaled to approximate the LBO.

    Each point gets an area estimate ``a_i = π r_i² / k`` from the distance
    ``r_i`` to its k-th neighbour. Points ``i, j`` that are among each other's
    k nearest neighbours (symmetrised) are joined with weight
    ``a_i a_j exp(-d_ij² / 4t) / (4π t²)`` with ``√(4t) = h / 2.5`` and ``h``
    the mean k-th-neighbour distance (Belkin & Niyogi 2008), so ``A⁻¹W`` tends
    to the Laplace–Beltrami operator as the sampling gets denser. The kernel
    width keeps about 99% of the Gaussian's second moment inside the k-NN ball;
    with k = 30 the low spectrum (l <= 3) of 3000 points on the unit sphere is 8-13% below
    l(l+1) (see ``tests/core/test_laplacian.py``).

    Parameters
    ----------
    points : (N, 3) float

    Returns
    -------
    W : (N, N) csr_matrix, float64
    mass : (N,) float64
        The area estimates ``a_i``.
    """
    p = np.asarray(points, dtype=np.float64)
    n = p.shape[0]
    k = int(min(n_neighbors, n - 1))
    dist, idx = cKDTree(p).query(p, k=k + 1)
    dist, idx = dist[:, 1:], idx[:, 1:]
    r_k = np.maximum(dist[:, -1], 1e-12 * max(float(np.ptp(p, axis=0).max()), 1e-300))
    area = np.pi * r_k**2 / k
    t = (float(np.mean(r_k)) / 2.5) ** 2 / 4.0
    rows = np.repeat(np.arange(n), k)
    cols = idx.ravel()
    d2 = dist.ravel() ** 2
    kern = np.exp(-d2 / (4.0 * t)) / (4.0 * np.pi * t**2)
    vals = area[rows] * area[cols] * kern
    adj = sp.coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr()
    adj = adj.maximum(adj.T).tocsr()
    deg = np.asarray(adj.sum(axis=1)).ravel()
    stiffness = (sp.diags(deg) - adj).tocsr()
    return stiffness, area


def laplacian(
    shape: Shape,
    operator: OperatorName = "auto",
    *,
    n_neighbors: int | None = None,
) -> tuple[sp.csr_matrix, NDArray[np.float64], str]:
    """Build the operator named by ``operator`` for a mesh or point cloud.

    Returns
    -------
    W : (N, N) csr_matrix, float64
    mass : (N,) float64
    used : str
        The operator actually built (``auto`` resolved).
    """
    v, f = shape.vertices, shape.faces
    if shape.is_point_cloud:
        f = None
    checked = False
    if operator == "auto":
        checked = f is not None and is_clean_manifold(v, f)
        operator = "cotangent" if checked else "robust"
    if operator == "cotangent":
        if f is None:
            raise ValueError(
                "expected a triangle mesh for the cotangent operator, got a point cloud"
            )
        if not checked and not is_clean_manifold(v, f):
            raise ValueError(
                "expected an edge-manifold mesh without zero-area faces for the cotangent "
                "operator; use operator='robust' (or 'auto') for this mesh"
            )
        w, m = cotangent_laplacian(v, f)  # isolated vertices get mass 0 by construction
    elif operator == "robust":
        w, m = robust_laplacian(v, f, n_neighbors=n_neighbors or 30)
    elif operator == "graph":
        w, m = graph_laplacian(v, n_neighbors=n_neighbors or 30)
    else:
        raise ValueError(
            f"expected operator in ('auto', 'cotangent', 'robust', 'graph'), got {operator!r}"
        )
    return w, m, operator


def _edge_graph(shape: Shape, n_neighbors: int = 10) -> sp.csr_matrix:
    v = shape.vertices
    n = v.shape[0]
    if shape.is_point_cloud or shape.faces is None:
        k = int(min(n_neighbors, n - 1))
        dist, idx = cKDTree(v).query(v, k=k + 1)
        rows = np.repeat(np.arange(n), k)
        g = sp.coo_matrix((dist[:, 1:].ravel(), (rows, idx[:, 1:].ravel())), shape=(n, n))
    else:
        e = shape.faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
        length = np.linalg.norm(v[e[:, 0]] - v[e[:, 1]], axis=1)
        g = sp.coo_matrix((length, (e[:, 0], e[:, 1])), shape=(n, n))
    g = g.tocsr()
    return g.maximum(g.T).tocsr()


def geodesic_diameter(shape: Shape, *, sweeps: int = 3) -> float:
    """Estimate the geodesic diameter by repeated farthest-point sweeps.

    Distances are shortest paths along mesh edges (k-NN graph for point
    clouds), which overestimate geodesics by a few percent on typical meshes;
    the double sweep gives a lower bound of that graph's diameter that is
    exact on most real shapes. Unreachable pairs (other components) are
    ignored.
    """
    graph = _edge_graph(shape)
    start = 0
    if shape.faces is not None and not shape.is_point_cloud:
        start = int(shape.faces[0, 0])
    best = 0.0
    for _ in range(sweeps):
        d = dijkstra(graph, directed=False, indices=start)
        d[~np.isfinite(d)] = -1.0
        far = int(np.argmax(d))
        if d[far] <= best:
            break
        best, start = float(d[far]), far
    return best


def normalization_factor(
    shape: Shape, mass: NDArray[np.float64], normalization: NormalizationName
) -> float:
    """Factor ``c`` that rescales the shape to the requested normalisation.

    Scaling all coordinates by ``s`` leaves ``W`` unchanged (cotangents,
    tufted cotangents and the scaled graph weights are scale-free) and scales
    ``mass`` by ``s²``, eigenvalues by ``1/s²`` and A-orthonormal
    eigenvectors by ``1/s``. So a normalisation is exactly ``mass *= c`` with
    ``c = s²``:

    * ``area``: ``s² = 1 / Σ mass`` (unit total area, the default);
    * ``diameter``: ``s² = 1 / diam²`` (unit geodesic diameter, as in the
      paper; see :func:`geodesic_diameter`);
    * ``none``: ``c = 1``.
    """
    if normalization == "none":
        return 1.0
    if normalization == "area":
        total = float(mass.sum())
        return 1.0 / total
    if normalization == "diameter":
        diam = geodesic_diameter(shape)
        return 1.0 / diam**2
    raise ValueError(
        f"expected normalization in ('area', 'diameter', 'none'), got {normalization!r}"
    )
