"""Dense correspondence from descriptors through a functional map.

A functional map (Ovsjanikov et al. 2012) is a small matrix that transports
functions between two shapes written in their Laplace–Beltrami eigenbases.
:func:`fit_functional_map` fits one to descriptors: descriptor preservation,
Laplacian commutativity, commutativity with the descriptors' multiplication
operators (Nogneng & Ovsjanikov 2017), for triangle meshes the
orientation-preserving term of Ren, Poulenard, Wonka & Ovsjanikov
(SIGGRAPH Asia 2018), and a soft orthogonality penalty ``||CᵀC - I||²``.
:func:`zoomout` (Melzi et al. 2019) refines it while growing the basis (from a
point map: :func:`zoomout_p2p`) and
:func:`p2p_from_fmap` turns it into a vertex-to-vertex map;
:func:`fmap_correspondence` runs the whole pipeline.

The orthogonality penalty and the orthogonal ZoomOut assume that both
shapes have the same total area (an area-preserving map then has an
orthogonal functional map), as with the unit-area spectra of
:class:`~lscnn.spectrum.SpectralShape`. They keep the least-squares fit and
ZoomOut from shrinking the map where the descriptors say little. Where shape 2 is
a part of shape 1, its unit-area spectrum is that of a shape scaled up, and the map
has a slanted diagonal (:func:`spectral_slope`); ZoomOut with ``slope < 1`` follows it.

Conventions
-----------
Shape ``s`` (1 or 2) has eigenvalues ``evals_s : (K_s,)``, ``A``-orthonormal
eigenvectors ``evecs_s : (N_s, K_s)`` (``Φ_sᵀ A_s Φ_s = I``) and lumped
masses ``mass_s : (N_s,)`` (``A_s = diag(mass_s)``), e.g. from
:class:`lscnn.spectrum.SpectralShape`. Only the first ``k`` eigenpairs are used.

``C_12 : (k, k)``
    Transports spectral coefficients from shape 1 to shape 2: the function
    ``Φ1 a`` on shape 1 corresponds to ``Φ2 (C_12 a)`` on shape 2 (the
    convention of Ovsjanikov et al. and pyFM).
``p2p_21 : (N_2,) int``
    ``p2p_21[j]`` is the vertex of shape 1 matched to vertex ``j`` of shape 2.

A point map transports functions the *other* way, by pull-back: ``p2p_21``
sends ``f`` on shape 1 to ``f[p2p_21]`` on shape 2. So ``C_12`` and
``p2p_21`` describe the same correspondence: :func:`fmap_from_p2p` turns
``p2p_21`` into ``C_12 = Φ2⁺ Π_21 Φ1`` and :func:`p2p_from_fmap` turns
``C_12`` back into ``p2p_21``. To get ``p2p_12`` fit ``C_21`` (swap the
shapes' roles), which is what :func:`fmap_correspondence` does.

Orientation
-----------
The orientation operator of a function ``f`` is ``g ↦ ⟨n × ∇f, ∇g⟩``, with
``n`` the unit face normal given by the face winding (right-hand rule). A
correspondence between consistently oriented meshes (e.g. both with
outward-pointing normals) that preserves orientation commutes with it; a
mirror map (orientation-reversing, like a left–right flip of a human body)
anti-commutes with it. The term needs triangle meshes: for point clouds it
is skipped. Reflecting a mesh without reversing its face winding also flips
its normals, so the map between a mesh and such a copy counts as
orientation-preserving; reverse the winding (``faces[:, ::-1]``) to keep
normals outward.

Everything is computed in float64.

Modules
-------
One module per stage; the names below are re-exported here, so import them
from :mod:`lscnn.fmap`.

:mod:`lscnn.fmap.operators`
    Descriptor normalisation and coefficients, multiplication and orientation
    operators, WKS bands.
:mod:`lscnn.fmap.fit`
    The energy and its solver: :func:`fit_functional_map`,
    :func:`functional_map_energy`.
:mod:`lscnn.fmap.pointmap`
    Point maps and functional maps, one into the other, :func:`nn_correspondence`,
    :func:`invert_p2p` and :func:`map_gap` (how far two point maps lie apart).
:mod:`lscnn.fmap.refine`
    :func:`zoomout`, :func:`zoomout_p2p` (square, or rectangular onto a part).
:mod:`lscnn.fmap.partial`
    :func:`spectral_slope` (in eigenvalues) and :func:`index_slope` (in eigenfunction
    indices): how much of one shape another covers, from their map;
    :func:`covered_share`, the share of the area a map lands on, and :func:`image_region`,
    the vertices it lands near.
:mod:`lscnn.fmap.repair`
    :func:`repair_by_landmarks`: regions of a point map that disagree with the rest
    about biharmonic distances, matched again from the rest;
    :func:`landmark_disagreement`, the same disagreement as one number per map.
:mod:`lscnn.fmap.pipeline`
    :func:`fmap_correspondence` and :class:`SpectralBasis`.
"""

from lscnn.fmap.fit import fit_functional_map, functional_map_energy
from lscnn.fmap.operators import (
    descriptor_coefficients,
    multiplication_operators,
    normalize_descriptors,
    orientation_operators,
    wks_bands,
)
from lscnn.fmap.partial import covered_share, image_region, index_slope, spectral_slope
from lscnn.fmap.pipeline import SpectralBasis, fmap_correspondence
from lscnn.fmap.pointmap import (
    fmap_from_p2p,
    invert_p2p,
    map_gap,
    nn_correspondence,
    p2p_from_fmap,
)
from lscnn.fmap.refine import zoomout, zoomout_p2p
from lscnn.fmap.repair import (
    biharmonic_embedding,
    farthest_points,
    landmark_disagreement,
    repair_by_landmarks,
)

__all__ = [
    "SpectralBasis",
    "biharmonic_embedding",
    "covered_share",
    "descriptor_coefficients",
    "farthest_points",
    "fit_functional_map",
    "fmap_correspondence",
    "fmap_from_p2p",
    "functional_map_energy",
    "image_region",
    "index_slope",
    "invert_p2p",
    "landmark_disagreement",
    "map_gap",
    "multiplication_operators",
    "nn_correspondence",
    "normalize_descriptors",
    "orientation_operators",
    "p2p_from_fmap",
    "repair_by_landmarks",
    "spectral_slope",
    "wks_bands",
    "zoomout",
    "zoomout_p2p",
]
