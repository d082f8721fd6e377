"""The working copy: the clean shape that spectra and descriptors are computed on.

Real scans come with defects that a Laplace–Beltrami eigenbasis does not
survive: floating fragments and detached parts (each adds its own zero
eigenvalue and its own eigenfunctions), unreferenced vertices, faces wound
the wrong way (the orientation term of the functional map reads the winding),
and no faces at all (point clouds). :func:`working_copy` builds, from a user's shape,
a new shape on which the spectral pipeline is well posed, and the vertex maps
between the two, so that every result can be returned indexed by the user's
own vertices. The user's arrays are never modified.

Steps, each applied only where the input needs it and listed in
:attr:`WorkingCopy.steps`:

``welded``
    Vertices at exactly the same position are one vertex (a triangle soup such
    as every STL file, or a mesh split along its texture seams, becomes the
    surface it describes); faces left with fewer than three distinct corners,
    or listing the same corners as another face, are dropped.
``triangulated``
    A point cloud is triangulated by ball pivoting over PCA normals
    (``pymeshlab``); the triangulation's vertices are the cloud's points. When
    no triangulation covers at least :data:`MIN_SURFACE_SHARE` of the points
    in one piece, the cloud stays a point cloud (no step).
``bridged``
    A separate part of at least :data:`BRIDGE_MIN_SHARE` of the area (a limb
    that a scan's gap cut off) whose boundary loop faces one of the main part's
    across a gap of at most :data:`BRIDGE_MAX_GAP` loop radii, with a radius
    within :data:`BRIDGE_MAX_RADIUS_RATIO` of it, is joined to it by a strip
    of faces between the two loops (:func:`bridge_parts`); no vertex is added.
``largest_component``
    Only the connected component of largest area is kept; vertices of the
    other components and unreferenced vertices read their values from the
    nearest kept vertex (Euclidean).
``winding_repaired``
    Faces are re-wound consistently by a breadth-first walk over the edges
    shared by two faces, and each patch so joined winds outward (positive
    signed volume about the centroid).
``holes_filled``
    Boundary loops of at most :data:`MAX_HOLE_EDGES` edges (holes in a scan)
    are closed by a fan of faces around a new vertex at the loop's centroid;
    longer loops (the border of a partial scan) are kept. A triangulated point
    cloud's loops are all kept: the gaps ball pivoting leaves are mostly where
    two parts of the surface come close (an arm along the body, the legs), and a
    fan across such a gap glues the parts together.

Conventions: ``to_work : (N,)`` gives for each of the user's N vertices the
working vertex its values come from; ``to_user : (Nw,)`` gives for each
working vertex the user's vertex it is (working vertices are always a subset
of the user's vertices, at the same positions).
"""

from __future__ import annotations

import io
import logging
import subprocess
import sys
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray
from scipy.sparse.csgraph import breadth_first_order, connected_components
from scipy.spatial import cKDTree

from lscnn.errors import DegenerateShapeError
from lscnn.limits import check_face_structure
from lscnn.shape import Shape, component_labels, face_areas

__all__ = [
    "BRIDGE_MAX_GAP",
    "BRIDGE_MAX_RADIUS_RATIO",
    "BRIDGE_MIN_SHARE",
    "MAX_HOLE_EDGES",
    "MIN_SURFACE_SHARE",
    "TRIANGULATION_TIMEOUT_S",
    "WorkingCopy",
    "as_is",
    "boundary_loops",
    "bridge_parts",
    "consistent_winding",
    "fill_holes",
    "largest_component",
    "region_submesh",
    "triangulate_point_cloud",
    "weld_coincident",
    "working_copy",
]

log = logging.getLogger(__name__)

#: Boundary loops of at most this many edges are closed on the working copy (holes
#: in a scan); longer ones (the border of a partial scan) are kept.
MAX_HOLE_EDGES = 100

#: A separate part is bridged only when its area is at least this share of the shape's
#: (smaller pieces are fragments: the largest-component step drops them).
BRIDGE_MIN_SHARE = 0.005
#: Largest mean distance between a part's loop and the main part's loop it is bridged
#: to, in loop radii (a loop's radius: the mean distance of its vertices from their
#: centroid, which a jagged border does not inflate; the mean of the two).
BRIDGE_MAX_GAP = 2.0
#: Largest ratio of the two loops' radii.
BRIDGE_MAX_RADIUS_RATIO = 1.6
#: At most this many parts (the largest) are considered for bridging, with at most
#: this many boundary loops (the largest) of the main part and of the parts, and at most
#: this many pairs of loops (the closest by their centres) aligned per part joined.
BRIDGE_MAX_PARTS, BRIDGE_MAX_LOOPS, BRIDGE_MAX_PAIRS = 32, 256, 64

# pymeshlab (native MeshLab) runs in a child process of its own: it is not thread-safe and
# was seen to corrupt the heap of the process that calls it (an abort later, in unrelated
# code). Arrays travel as .npy bytes over the pipes; nothing is unpickled.
_BALL_PIVOTING = """
import io, sys
import numpy as np
import pymeshlab
pts = np.load(io.BytesIO(sys.stdin.buffer.read()), allow_pickle=False)
ms = pymeshlab.MeshSet()
ms.add_mesh(pymeshlab.Mesh(pts))
ms.compute_normal_for_point_clouds(k=10)
for radius in (1.0, 2.0, 3.0):  # % of the bounding-box diagonal; each pass fills gaps
    ms.generate_surface_reconstruction_ball_pivoting(ballradius=pymeshlab.PercentageValue(radius))
mesh = ms.current_mesh()
if mesh.vertex_number() != pts.shape[0]:
    sys.exit(f"ball pivoting changed the point count: {mesh.vertex_number()}")
out = io.BytesIO()
np.save(out, np.asarray(mesh.face_matrix(), dtype=np.int64).reshape(-1, 3))
sys.stdout.buffer.write(out.getvalue())
"""
#: Seconds a triangulation may take before its process is killed.
TRIANGULATION_TIMEOUT_S = 60.0
#: A triangulation whose largest piece holds fewer than this share of a cloud's points is
#: no surface through the cloud (scattered or very unevenly sampled points): the cloud is
#: then used as is, as a point cloud.
MIN_SURFACE_SHARE = 0.5


@dataclass(frozen=True)
class WorkingCopy:
    """A user's shape, the working shape derived from it, and the maps between them.

    Attributes
    ----------
    shape : Shape
        The working shape, ``Nw`` vertices.
    to_work : (N,) int64
        For each user vertex, the working vertex it takes its values from.
    to_user : (Nw,) int64
        For each working vertex, the user vertex it was made from.
    steps : tuple of str
        What was done (see the module docstring); empty when the user's shape is used as is.
    """

    shape: Shape
    to_work: NDArray[np.int64]
    to_user: NDArray[np.int64]
    steps: tuple[str, ...]

    @property
    def identity(self) -> bool:
        """True when the working shape is the user's shape itself."""
        return not self.steps

    def values_to_user(self, values: NDArray) -> NDArray:
        """Per-working-vertex values ``(Nw, ...)`` -> per-user-vertex values ``(N, ...)``."""
        return values if self.identity else values[self.to_work]

    def map_to_user(self, p2p: NDArray[np.int64]) -> NDArray[np.int64]:
        """A map whose values are working vertices -> the same map in user vertex ids."""
        return p2p if self.identity else self.to_user[p2p]


def as_is(shape: Shape) -> WorkingCopy:
    """The working copy that is ``shape`` itself (no steps): what a point cloud is
    matched as where it is not triangulated."""
    ids = np.arange(shape.n_vertices, dtype=np.int64)
    return WorkingCopy(shape, ids, ids, ())


# --------------------------------------------------------------------------- steps


def weld_coincident(vertices: NDArray[np.float64]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """One vertex per distinct position.

    Positions are compared exactly (``-0.0`` equals ``0.0``): the corners a
    triangle soup repeats are bit-identical copies, and a tolerance would merge
    vertices a fine mesh keeps apart.

    Parameters
    ----------
    vertices : (N, 3) float

    Returns
    -------
    rep : (N,) int64
        For each vertex, the welded vertex it is.
    first : (Nw,) int64
        For each welded vertex, the lowest id among the vertices it stands for;
        increasing, so that without coincident vertices ``rep`` and ``first`` are
        the identity.
    """
    v = np.asarray(vertices, dtype=np.float64) + 0.0  # -0.0 + 0.0 is 0.0
    n = v.shape[0]
    # equal rows are neighbours in lexicographic order; the stable sort keeps each run's
    # vertices in increasing id, so a run's first entry is its lowest id
    order = np.lexsort(v.T[::-1])
    sv = v[order]
    starts = np.r_[True, np.any(sv[1:] != sv[:-1], axis=1)]
    if starts.all():
        ids = np.arange(n, dtype=np.int64)
        return ids, ids.copy()
    run = np.cumsum(starts) - 1  # run of each sorted vertex
    first_of_run = order[starts]
    rank = np.empty(first_of_run.size, dtype=np.int64)
    rank[np.argsort(first_of_run)] = np.arange(first_of_run.size)
    rep = np.empty(n, dtype=np.int64)
    rep[order] = rank[run]
    return rep, np.sort(first_of_run).astype(np.int64)


def _welded_faces(rep: NDArray[np.int64], faces: NDArray[np.int64]) -> NDArray[np.int64]:
    """``faces`` on the welded vertices, without collapsed or repeated triangles."""
    f = rep[faces]
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])]
    _, once = np.unique(np.sort(f, axis=1), axis=0, return_index=True)
    return f[np.sort(once)]


def triangulate_point_cloud(points: NDArray[np.float64]) -> NDArray[np.int64]:
    """Faces over the given points by ball pivoting (``pymeshlab``, in a child process),
    vertices unchanged.

    Three passes with ball radii of 1%, 2% and 3% of the bounding-box diagonal
    over PCA normals (10 neighbours); each pass fills gaps the smaller ball left.

    Parameters
    ----------
    points : (N, 3) float

    Returns
    -------
    faces : (F, 3) int64
        Indices into ``points``; some points may be left out.
    """
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(points, dtype=np.float64))
    try:
        done = subprocess.run(
            [sys.executable, "-c", _BALL_PIVOTING],
            input=buf.getvalue(),
            capture_output=True,
            timeout=TRIANGULATION_TIMEOUT_S,
            check=False,
        )
    except subprocess.TimeoutExpired as exc:
        raise RuntimeError(
            f"expected the triangulation within {TRIANGULATION_TIMEOUT_S:g} s, it took longer"
        ) from exc
    if done.returncode != 0:
        tail = done.stderr.decode(errors="replace").strip().splitlines()[-1:]
        raise RuntimeError(f"the triangulation process failed ({done.returncode}): {tail}")
    return np.load(io.BytesIO(done.stdout), allow_pickle=False)


def _component_areas(
    vertices: NDArray[np.float64], faces: NDArray[np.int64]
) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.float64]]:
    """Component label of every vertex ``(N,)`` and of every face ``(F,)``, and the area
    of every component ``(C,)`` (0 for unreferenced vertices)."""
    label = component_labels(vertices.shape[0], faces)
    face_label = label[faces[:, 0]]
    area = np.bincount(face_label, weights=face_areas(vertices, faces), minlength=label.max() + 1)
    return label, face_label, area.astype(np.float64)


def largest_component(
    vertices: NDArray[np.float64], faces: NDArray[np.int64]
) -> tuple[NDArray[np.int64], int]:
    """The vertices of the connected component of largest area.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int

    Returns
    -------
    keep : (Nk,) int64
        Sorted vertex ids of that component.
    n_components : int
        Components that have faces (unreferenced vertices are not counted).
    """
    label, face_label, area = _component_areas(vertices, faces)
    used = np.unique(face_label)
    best = int(used[np.argmax(area[used])])
    return np.flatnonzero(label == best).astype(np.int64), int(used.size)


def _renumbered(
    faces: NDArray[np.int64], keep: NDArray[np.int64], n_vertices: int
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The vertex ids of a mesh of ``n_vertices`` once only the sorted ids ``keep`` remain
    (``(n_vertices,)``, -1 for a vertex dropped), and the faces whose corners all remain,
    in those ids."""
    remap = np.full(n_vertices, -1, dtype=np.int64)
    remap[keep] = np.arange(keep.size)
    kept = remap[faces]
    return remap, kept[np.all(kept >= 0, axis=1)]


def region_submesh(shape: Shape, keep: NDArray[np.bool_]) -> tuple[Shape, NDArray[np.int64]]:
    """The largest connected piece of the faces of a mesh whose corners are all in a region.

    Parameters
    ----------
    shape : Shape
        A triangle mesh; never modified.
    keep : (N,) bool
        The region's vertices.

    Returns
    -------
    piece : Shape
        Its vertices in ``shape``'s order, its faces renumbered.
    ids : (Np,) int64
        ``ids[i]`` is the vertex of ``shape`` that vertex ``i`` of the piece is.

    Raises
    ------
    ValueError
        For a point cloud, a ``keep`` of another shape, or a region holding no face.
    """
    if shape.is_point_cloud or shape.faces is None:
        raise ValueError("expected a triangle mesh, got a point cloud")
    inside = np.asarray(keep)
    if inside.shape != (shape.n_vertices,) or inside.dtype != np.bool_:
        raise ValueError(
            f"expected keep of shape ({shape.n_vertices},) bool, got {inside.shape} {inside.dtype}"
        )
    faces = shape.faces[inside[shape.faces].all(axis=1)]
    if faces.shape[0] == 0:
        raise ValueError(
            f"expected a region holding a face, got {int(inside.sum())} vertices and none"
        )
    ids, _ = largest_component(shape.vertices, faces)
    _, piece = _renumbered(faces, ids, shape.n_vertices)
    return Shape(np.ascontiguousarray(shape.vertices[ids]), np.ascontiguousarray(piece)), ids


def consistent_winding(
    faces: NDArray[np.int64], vertices: NDArray[np.float64] | None = None
) -> NDArray[np.int64]:
    """Faces re-wound so that faces sharing an edge traverse it in opposite directions.

    Each connected patch (faces joined by edges that exactly two faces share)
    keeps the winding of its first face, or with ``vertices`` winds outward
    (positive signed volume about the centroid of all vertices); non-manifold
    edges do not propagate a winding. A non-orientable patch (a Möbius strip)
    keeps the winding the walk gives it.

    Parameters
    ----------
    faces : (F, 3) int
    vertices : (N, 3) float, optional

    Returns
    -------
    faces : (F, 3) int64
        The same faces, some reversed.
    """
    f = np.asarray(faces, dtype=np.int64)
    nf = f.shape[0]
    if nf == 0:
        return f.copy()
    a = f.ravel()
    b = f[:, [1, 2, 0]].ravel()
    owner = np.repeat(np.arange(nf), 3)
    n = int(f.max()) + 1
    key = np.minimum(a, b) * n + np.maximum(a, b)
    order = np.argsort(key, kind="stable")
    ks = key[order]
    run_start = np.r_[True, ks[1:] != ks[:-1]]
    run_len = np.bincount(np.cumsum(run_start) - 1)
    # an edge shared by exactly two faces: a run of two half-edges in sorted order
    first = np.flatnonzero(run_start)[run_len == 2]
    h1, h2 = order[first], order[first + 1]
    f1, f2 = owner[h1], owner[h2]
    # the same direction along the shared edge means the two faces disagree
    disagree = a[h1] == a[h2]
    # one breadth-first walk from a virtual face joined to the first face of every patch
    _, patch = connected_components(
        sp.coo_matrix((np.ones(f1.size), (f1, f2)), shape=(nf, nf)), directed=False
    )
    roots = np.unique(patch, return_index=True)[1]
    src = np.r_[f1, f2, np.full(roots.size, nf)]
    dst = np.r_[f2, f1, roots]
    adj = sp.coo_matrix((np.ones(src.size), (src, dst)), shape=(nf + 1, nf + 1)).tocsr()
    pair_key = src * (nf + 1) + dst
    pair_dis = np.r_[disagree, disagree, np.zeros(roots.size, dtype=bool)]
    by_key = np.argsort(pair_key)
    pair_key, pair_dis = pair_key[by_key], pair_dis[by_key]
    nodes, pred = breadth_first_order(adj, nf, directed=True, return_predecessors=True)
    tree = nodes[1:]
    dis = pair_dis[np.searchsorted(pair_key, pred[tree] * (nf + 1) + tree)].tolist()
    # breadth-first order: a face's predecessor is decided before it
    fl = [False] * (nf + 1)
    pr = pred.tolist()
    for node, d in zip(tree.tolist(), dis, strict=True):
        fl[node] = fl[pr[node]] ^ d
    flip = np.asarray(fl[:nf], dtype=bool)
    out = f.copy()
    out[flip] = out[flip][:, ::-1]
    if vertices is not None:
        p = vertices[out] - vertices.mean(axis=0)
        vol = np.einsum("fi,fi->f", p[:, 0], np.cross(p[:, 1], p[:, 2]))
        inward = np.bincount(patch, weights=vol) < 0
        back = inward[patch]
        out[back] = out[back][:, ::-1]
    return out


def boundary_loops(faces: NDArray[np.int64]) -> list[NDArray[np.int64]]:
    """The closed boundary loops of a consistently wound mesh, each in the winding direction.

    A boundary half-edge ``a -> b`` belongs to exactly one face. The half-edges
    are followed from vertex to vertex; where two loops touch at a vertex (two
    holes sharing a corner) the closed walk through it is split there into
    simple loops, so each loop visits every vertex once. Walks that do not close
    (boundaries through non-manifold edges) are dropped.

    Parameters
    ----------
    faces : (F, 3) int

    Returns
    -------
    list of (L,) int64
        Vertex ids of each loop, ``loop[i] -> loop[i + 1]`` a boundary half-edge.
    """
    a = faces.ravel()
    b = faces[:, [1, 2, 0]].ravel()
    n = int(faces.max()) + 1
    key = np.minimum(a, b) * n + np.maximum(a, b)
    _, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    single = counts[inverse] == 1
    ba, bb = a[single], b[single]
    by_tail = np.argsort(ba, kind="stable")
    first_out = np.searchsorted(ba[by_tail], np.arange(n + 1))
    nxt_free = first_out[:-1].tolist()  # per vertex: its next outgoing half-edge not yet walked
    end_out = first_out[1:].tolist()
    tails, heads, out_ids = ba.tolist(), bb.tolist(), by_tail.tolist()
    used = [False] * len(tails)
    loops: list[NDArray[np.int64]] = []
    for h0 in range(len(tails)):
        if used[h0]:
            continue
        walk: list[int] = []
        h: int | None = h0
        v = -1
        while h is not None and not used[h]:
            used[h] = True
            walk.append(tails[h])
            v = heads[h]
            h = None
            while nxt_free[v] < end_out[v]:
                cand = out_ids[nxt_free[v]]
                nxt_free[v] += 1
                if not used[cand]:
                    h = cand
                    break
        if v != tails[h0]:  # the walk ended away from its start: an open chain
            continue
        # split the closed walk into simple loops at the vertices it visits twice
        stack: list[int] = []
        at: dict[int, int] = {}
        for u in [*walk, walk[0]]:
            i = at.get(u)
            if i is None:
                at[u] = len(stack)
                stack.append(u)
                continue
            cycle = stack[i:]
            for w in cycle[1:]:
                del at[w]
            del stack[i + 1 :]
            if len(cycle) >= 3:
                loops.append(np.asarray(cycle, dtype=np.int64))
    return loops


def _zipper(
    a: NDArray[np.int64], b: NDArray[np.int64], vertices: NDArray[np.float64]
) -> NDArray[np.int64]:
    """A strip of ``len(a) + len(b)`` faces between two closed loops, both walked
    forward from their first vertex; each step takes the shorter new diagonal."""
    na, nb = a.size, b.size
    tri = []
    i = j = 0
    while i < na or j < nb:
        ai, ai1 = a[i % na], a[(i + 1) % na]
        bj, bj1 = b[j % nb], b[(j + 1) % nb]
        step_a = j == nb or (
            i < na
            and np.sum((vertices[ai1] - vertices[bj]) ** 2)
            <= np.sum((vertices[ai] - vertices[bj1]) ** 2)
        )
        if step_a:
            tri.append((ai, ai1, bj))
            i += 1
        else:
            tri.append((ai, bj1, bj))
            j += 1
    return np.asarray(tri, dtype=np.int64)


def _aligned(
    a: NDArray[np.int64], b: NDArray[np.int64], vertices: NDArray[np.float64]
) -> tuple[NDArray[np.int64], float]:
    """Loop ``b`` started at its vertex nearest ``a[0]`` and walked in the direction
    that follows ``a``, and the mean distance between the loops so paired."""
    pa, pb = vertices[a], vertices[b]
    s = int(np.argmin(np.sum((pb - pa[0]) ** 2, axis=1)))
    k = np.rint(np.arange(a.size) * (b.size / a.size)).astype(np.int64)
    best: tuple[NDArray[np.int64], float] | None = None
    for d in (1, -1):
        seq = b[(s + d * np.arange(b.size)) % b.size]
        gap = float(np.mean(np.linalg.norm(pa - vertices[seq[k % b.size]], axis=1)))
        if best is None or gap < best[1]:
            best = (seq, gap)
    assert best is not None
    return best


def bridge_parts(
    vertices: NDArray[np.float64], faces: NDArray[np.int64]
) -> tuple[NDArray[np.int64], int]:
    """Join separate parts to the main part across the gaps between their boundaries.

    The main part is the component of largest area. A part of at least
    :data:`BRIDGE_MIN_SHARE` of the total area is joined to the growing main part
    (closest pair of loops first) when one of its boundary loops and a free loop of
    the main part have radii within :data:`BRIDGE_MAX_RADIUS_RATIO` and a
    mean distance, paired point by point, of at most :data:`BRIDGE_MAX_GAP` times
    their mean radius; the two loops are then closed off by a strip of faces. Each
    loop is used once. The strips are wound like the main part (a part wound the other
    way is re-wound by :func:`consistent_winding` afterwards).

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int

    Returns
    -------
    faces : (F + added, 3) int64
        The input faces, then the strips.
    bridged : int
        Parts joined.
    """
    label, face_label, area = _component_areas(vertices, faces)
    main = int(np.argmax(area))
    parts = np.flatnonzero(area >= BRIDGE_MIN_SHARE * area.sum())
    parts = parts[parts != main]
    if parts.size == 0 or not area.sum() > 0:
        return faces, 0
    parts = parts[np.argsort(-area[parts], kind="stable")][:BRIDGE_MAX_PARTS]
    sel = np.isin(face_label, np.r_[main, parts])
    loops = boundary_loops(consistent_winding(faces[sel], vertices))
    if not loops:
        return faces, 0
    owner = np.array([label[lp[0]] for lp in loops])
    centre = np.stack([vertices[lp].mean(axis=0) for lp in loops])
    size = np.array(
        [
            np.linalg.norm(vertices[lp] - c, axis=1).mean()
            for lp, c in zip(loops, centre, strict=True)
        ]
    )
    # the largest loops of each side (a gap's loops are large; bounded work)
    order = np.argsort(-size, kind="stable")
    on_main = owner[order] == main
    pick = np.r_[order[on_main][:BRIDGE_MAX_LOOPS], order[~on_main][:BRIDGE_MAX_LOOPS]]
    loops = [loops[i] for i in pick]
    owner, centre, size = owner[pick], centre[pick], size[pick]
    joined, used = {main}, np.zeros(len(loops), dtype=bool)
    strips: list[NDArray[np.int64]] = []
    while True:
        best: tuple[float, int, int, NDArray[np.int64]] | None = None
        inside = np.isin(owner, list(joined))
        ii, jj = np.flatnonzero(inside & ~used), np.flatnonzero(~inside & ~used)
        ratio = size[ii][:, None] / np.maximum(size[jj][None, :], 1e-300)
        radius = 0.5 * (size[ii][:, None] + size[jj][None, :])
        apart = np.linalg.norm(centre[ii][:, None] - centre[jj][None, :], axis=2)
        near = (
            (ratio >= 1 / BRIDGE_MAX_RADIUS_RATIO)
            & (ratio <= BRIDGE_MAX_RADIUS_RATIO)
            & (apart <= (BRIDGE_MAX_GAP + 1) * radius)
        )
        rows, cols = np.nonzero(near)
        closest = np.argsort(apart[rows, cols] / radius[rows, cols], kind="stable")
        for r, c in zip(
            rows[closest][:BRIDGE_MAX_PAIRS], cols[closest][:BRIDGE_MAX_PAIRS], strict=True
        ):
            i, j = int(ii[r]), int(jj[c])
            seq, gap = _aligned(loops[i], loops[j], vertices)
            if gap <= BRIDGE_MAX_GAP * radius[r, c] and (
                best is None or gap / radius[r, c] < best[0]
            ):
                best = (float(gap / radius[r, c]), i, j, seq)
        if best is None:
            break
        _, i, j, seq = best
        # the main part's faces walk its loop forward: the strip walks it backward
        strips.append(_zipper(loops[i], seq, vertices)[:, ::-1])
        used[i] = used[j] = True
        joined.add(int(owner[j]))
    if not strips:
        return faces, 0
    return np.vstack([faces, *strips]).astype(np.int64), len(strips)


def fill_holes(
    vertices: NDArray[np.float64], faces: NDArray[np.int64], max_edges: int = MAX_HOLE_EDGES
) -> tuple[NDArray[np.float64], NDArray[np.int64], int]:
    """Close every boundary loop of at most ``max_edges`` edges by a fan around its centroid.

    Parameters
    ----------
    vertices : (N, 3) float
    faces : (F, 3) int
        Consistently wound.
    max_edges : int

    Returns
    -------
    vertices : (N + H, 3) float64
        The input vertices, then one centroid per closed hole.
    faces : (F + added, 3) int64
        The input faces, then the fans, wound like their neighbours.
    holes : int
        H, the loops closed.
    """
    loops = [lp for lp in boundary_loops(faces) if len(lp) <= max_edges]
    if not loops:
        return vertices, faces, 0
    centres = np.stack([vertices[lp].mean(axis=0) for lp in loops])
    fans = []
    for h, lp in enumerate(loops):
        c = vertices.shape[0] + h
        # the boundary half-edge a -> b is the neighbour face's; the fan walks b -> a
        fans.append(np.stack([np.roll(lp, -1), lp, np.full(lp.size, c)], axis=1))
    return np.vstack([vertices, centres]), np.vstack([faces, *fans]), len(loops)


# --------------------------------------------------------------------------- the copy


def working_copy(shape: Shape) -> WorkingCopy:
    """The shape the spectral pipeline runs on, and the vertex maps back to ``shape``.

    Parameters
    ----------
    shape : Shape
        The user's shape (a validated mesh or point cloud); never modified.

    Returns
    -------
    WorkingCopy
    """
    rep, first = weld_coincident(shape.vertices)
    welded = first.size < shape.n_vertices
    v = np.asarray(shape.vertices, dtype=np.float64)
    if welded:
        v = v[first]
    steps: list[str] = ["welded"] if welded else []
    if shape.is_point_cloud:
        try:
            faces = triangulate_point_cloud(v)
        except RuntimeError as exc:
            log.warning("point cloud used as is: %s", exc)
            return as_is(shape)
        if faces.shape[0] == 0:
            log.info("ball pivoting found no faces: the point cloud is used as is")
            return as_is(shape)
        steps.append("triangulated")
    else:
        assert shape.faces is not None
        faces = shape.faces
        if welded:
            faces = _welded_faces(rep, faces)
            if faces.shape[0] == 0:
                raise DegenerateShapeError(
                    "expected faces with three distinct corners once coincident vertices are "
                    f"merged, got none ({shape.n_vertices} vertices at {first.size} positions)"
                )
            check_face_structure(v.shape[0], faces)
    faces, bridged = bridge_parts(v, faces)
    if bridged:
        steps.append("bridged")
    keep, n_comp = largest_component(v, faces)
    if shape.is_point_cloud and keep.size < MIN_SURFACE_SHARE * v.shape[0]:
        log.info(
            "ball pivoting's largest piece holds %d of %d points: the point cloud is used as is",
            keep.size,
            v.shape[0],
        )
        return as_is(shape)
    if n_comp > 1 or keep.size < v.shape[0]:
        steps.append("largest_component")
    remap, fk = _renumbered(faces, keep, v.shape[0])
    vk = v[keep]
    fixed = consistent_winding(fk, vk)
    if not np.array_equal(fixed, fk):
        steps.append("winding_repaired")
    vf, fixed, holes = (vk, fixed, 0) if shape.is_point_cloud else fill_holes(vk, fixed)
    if holes:
        steps.append("holes_filled")
    if not steps:
        return as_is(shape)
    to_work = remap.copy()
    lost = to_work < 0
    if lost.any():
        to_work[lost] = cKDTree(vk).query(v[lost])[1]
    to_user = keep
    if holes:  # a hole's centre stands for the user vertex nearest it
        to_user = np.concatenate([keep, keep[cKDTree(vk).query(vf[vk.shape[0] :])[1]]])
    # welded ids -> the user's: every copy of a position reads its welded vertex, and a
    # welded vertex stands for the first copy
    to_work, to_user = to_work[rep], first[to_user]
    work = Shape(np.ascontiguousarray(vf), np.ascontiguousarray(fixed))
    log.info("working copy: %s (%d of %d vertices)", ", ".join(steps), keep.size, v.shape[0])
    return WorkingCopy(work, to_work.astype(np.int64), to_user.astype(np.int64), tuple(steps))
