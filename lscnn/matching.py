"""Dense correspondence between two working shapes: the service's matching stage.

:func:`match` takes two shapes' eigenbases and descriptors (computed on their
working copies, :mod:`lscnn.working`) and returns ``p2p_12``, either by nearest
neighbours in descriptor space (``method="nn"``) or through a functional map
(``method="fmap"``, :func:`lscnn.fmap.fmap_correspondence` on the descriptors
plus 20 WKS bands, with the orientation term on triangle meshes and ZoomOut).

For ``fmap`` the initialisations of :data:`CANDIDATES` are fitted in order —
the model's descriptors with the WKS bands on 30 and on 20 eigenpairs, then the
WKS bands alone and the descriptors alone, then those two on 20 eigenpairs — and
the first whose refined map has a :func:`map_energy` below :data:`ACCEPT_ENERGY` is
accepted; where none of the three :data:`CONSENSUS` candidates is but their maps agree
(between triangle meshes, every two of them within a mean image distance of
:data:`CONSENSUS_GAP`), the one of lowest energy among them is; where neither holds, every
candidate has been fitted and the one of lowest energy is accepted where its energy is below
:data:`TAKE_ENERGY`. :class:`Match` names the winner.
With ``threads=2`` (the default) they are fitted two side by side in threads (NumPy, BLAS
and the k-d tree release the GIL), which halves the latency on two idle cores, and each
next two only when none fitted before is accepted; ``threads=1`` fits them in turn and
stops at the first accepted one, which saves work where cores are busy. Both return the
same map. The energy needs no ground truth: an isometric correspondence between two
shapes of equal area has an orthogonal functional map that commutes with the Laplacians,
and a map that folds or tears (a failed initialisation) has not.

The candidates' ZoomOut runs on a sample of the vertices, which is enough to rank
them; the chosen map is then refined once more by ZoomOut on every vertex, from its
functional map on :data:`POLISH_K` eigenpairs up to :data:`REFINED_K`
(:func:`lscnn.fmap.zoomout_p2p`, its searches on ``threads`` threads; on shapes of more
than :data:`POLISH_SAMPLES` vertices its iterations run on that many).

Where no candidate was accepted, the energy alone does not rank them well (a leg taken
for the other, or a region of a holed shape sent away, can keep an orthogonal,
commuting map): the :data:`FINALISTS` of lowest energy are each polished and repaired,
and the one of lowest energy times :func:`lscnn.fmap.landmark_disagreement` of its
finished map wins (:attr:`Match.disagreements`); a finalist fitted on the WKS bands alone
is not chosen where its finished map lies far from the descriptors' nearest-neighbour map
(:func:`lscnn.fmap.map_gap` above :data:`AGREEMENT` times the smallest finalist's, :func:`agreeing`,
:attr:`Match.gaps`; with ``vertices2``, and not in a part's second match). The repair: the
vertices whose biharmonic distances to farthest-point anchors disagree with their images'
(:func:`lscnn.fmap.repair_by_landmarks`) are matched again from the anchors that agree,
and the result is refined by the same all-vertex ZoomOut. That mends maps that send a
region far away (on the validation variants: noisy, coarse, partial and holed shapes);
:attr:`Match.repaired` says how much of shape 1 was matched again.

A polished map whose :func:`lscnn.fmap.spectral_slope` is below :data:`PART_SLOPE` is
taken for a source that is a part of the target (a partial scan) and polished again from
the map it was polished from, by the rectangular ZoomOut of that slope, shape 1's basis
growing ``slope`` times as fast as shape 2's; a repaired map is polished the same way
(square, then as a part's where its slope says so). :attr:`Match.slope` is the slope.
Where the winner's is below :data:`PART_SLOPE`, its initialisation is fitted again with
the candidates' ZoomOut as rectangular as the polish's (the square one spreads a part over
the whole target before the polish starts) and finished the same way; of the two finished
maps, the one of lower :func:`map_energy` times landmark disagreement is returned
(:attr:`Match.refitted`). A part's descriptors are those of a shape scaled up to unit area:
where the map returned so far has a slope below 1 (between meshes) and lands on less than
:data:`PART_SLOPE` of the target's area (:func:`lscnn.fmap.covered_share`), the pair is
matched a second time, every candidate again, with the part's WKS bands read at the
target's energies for that share (:func:`lscnn.fmap.wks_bands` with ``like``), and the
map of lower energy times landmark disagreement is returned (:attr:`Match.share`). A
polished map whose slope is above :data:`REVERSE_SLOPE` is taken
for a target that is a part of the source: the pair is matched again the other way (the
target as shape 1) and, where that map's slope is below :data:`PART_SLOPE` (a part, seen
from its side), the returned map is its inverse (:func:`lscnn.fmap.invert_p2p`; each
source vertex takes the target vertex whose image lies nearest to it) and
:attr:`Match.reversed` is set. Meshes only (the service does not reverse a pair where
either shape was a point cloud, triangulated or not): a cloud of half another's density
measures a slope above 1 against it without being a part (benchmarks/results/README.md,
"Partial targets"). The slope is 1 wherever the map keeps its diagonal in eigenfunction
indices (:func:`lscnn.fmap.index_slope`), so complete bodies of another build, whose
unit-area eigenvalues differ by up to 14%, are neither polished as parts nor matched a
second time (``python -m benchmarks.part_slopes``, results README, "Parts of another
body").

An accepted map is returned as polished: repairing it too moves a few vertices on most
clean pairs, and their second all-vertex ZoomOut costs more (cold p50 of
``benchmarks.correspond_speed`` 2.32 s against 1.78 s) than it gains (0.017 of the 26
robustness validation cells' summed error, 1.309 against 1.326).

:func:`choose_model` resolves ``model="auto"``.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from lscnn import fmap
from lscnn.registry import AUTO
from lscnn.shape import vertex_areas

__all__ = [
    "ACCEPT_ENERGY",
    "AGREEMENT",
    "AUTO",
    "AUTO_MODELS",
    "CANDIDATES",
    "CONSENSUS",
    "CONSENSUS_GAP",
    "CROP_MAX_VERTICES",
    "CROP_REACH",
    "CROP_ROUNDS",
    "CROP_STEP",
    "FINALISTS",
    "FIT_CHANNELS",
    "METHODS",
    "MIN_SHARE",
    "PART_SLOPE",
    "POLISH_K",
    "POLISH_SAMPLES",
    "REVERSE_SLOPE",
    "TAKE_ENERGY",
    "Match",
    "agreeing",
    "choose_model",
    "map_energy",
    "map_handedness",
    "match",
    "principal_channels",
]

log = logging.getLogger(__name__)

METHODS = ("nn", "fmap")

#: ``model="auto"``: the model used for (method, input), first available wins.
#: ``mesh``: both shapes are (or were triangulated into) consistently wound meshes;
#: ``cloud``: at least one is a bare point cloud. The order is the validation splits'
#: (``benchmarks/correspond_faust_r.py --split val``, results in ``benchmarks/results/val``).
AUTO_MODELS: Mapping[tuple[str, str], tuple[str, ...]] = {
    ("fmap", "mesh"): ("lscnn2_fmap", "lscnn2", "wks"),
    ("fmap", "cloud"): ("lscnn2", "wks"),
    ("nn", "mesh"): ("lscnn2_fmap", "lscnn2_oriented", "lscnn2", "hks"),
    ("nn", "cloud"): ("lscnn2", "hks"),
    ("describe", "mesh"): ("lscnn2_fmap", "lscnn2_oriented", "lscnn2", "hks"),
    ("describe", "cloud"): ("lscnn2", "hks"),
}

#: Basis size of the fitted map and of ZoomOut's last step.
FIT_K, REFINED_K = 30, 100

#: The chosen map's all-vertex ZoomOut starts from its functional map on this many
#: eigenpairs (steps of 10). On the validation splits it lowers the service's error from
#: 0.0244 to 0.0224 (FAUST_r) and from 0.0405 to 0.0390 (SCAPE_r); from 30 eigenpairs, or
#: in fewer, larger steps, it gains less
#: (``benchmarks/results/val/correspond_*_polish.json``).
POLISH_K = 50

#: Where shape 1 has more vertices than this, the all-vertex ZoomOut iterates on this many
#: of them (drawn by area, the same draw every time) and only its last search covers every
#: vertex. A polish costs one nearest-neighbour search per step over N1 × N2 pairs, so on
#: big shapes (their proxies have up to 20,000 vertices, :data:`lscnn.proxy.PROXY_VERTICES`)
#: a pair whose finalists are compared took more than a minute
#: (``python -m benchmarks.big_pair --cut 0.75``, ``big_pair_cut.json``); the validation
#: shapes (about 5,000 vertices) are polished on every vertex as before.
POLISH_SAMPLES = 8_000

#: Descriptor channels a functional map is fitted on: wider descriptors are reduced to
#: their leading principal components (:func:`principal_channels`), which bounds the
#: cost of the fit's per-channel operators.
FIT_CHANNELS = 16

#: The fmap initialisations of the service, tried in this order (see :func:`match`): the
#: descriptors with 20 WKS bands on FIT_K and on 20 eigenpairs, then the WKS bands alone
#: and the descriptors alone (the second wave, fitted side by side when neither of the
#: first two is accepted). The smaller fit lands on validation pairs where the larger one
#: takes a limb or a side wrong, with a lower map energy; on the validation splits the
#: first three give 0.0244 (FAUST_r) and 0.0405 (SCAPE_r) against 0.0278 and 0.0584
#: without the second (``benchmarks/results/val/correspond_*_candidates.json``, before the
#: polish). The fourth costs no time on two idle cores and gives, with the polish, 0.0226
#: and 0.0376 against 0.0224 and 0.0390 (``val/correspond_*_fourth.json``). The third
#: wave (the bands alone and the descriptors alone on 20 eigenpairs) runs only where none
#: of the first four is accepted, mostly on noisy, coarse, partial and triangulated-cloud
#: input: on the robustness validation variants it lowers FAUST_r noise 0.25% from 0.0398
#: to 0.0190 and SCAPE_r noise 0.5% from 0.0768 to 0.0543
#: (``python -m benchmarks.candidates``, ``val/candidates_third_wave_*.json``).
CANDIDATES = ("model+wks", "model+wks@20", "wks", "model", "wks@20", "model@20")

#: Candidates finished (polished and repaired) where none is accepted; the one of lowest
#: energy times landmark disagreement wins. On 90 pairs of nine robustness validation cells
#: (each candidate finished alone, ``python -m benchmarks.finalists``,
#: ``benchmarks/results/val/finalists_candidates.json``), the sum of the cells' mean errors
#: is 0.556 choosing the lowest energy, and 0.497, 0.462, 0.440 and 0.432 with two, three,
#: four and six finalists (an oracle: 0.382). Four take the same two rounds as three on two
#: threads.
FINALISTS = 4

#: A finalist fitted on the WKS bands alone whose finished map lies farther from the
#: descriptors' nearest-neighbour map than this many times the closest finalist's
#: (:func:`lscnn.fmap.map_gap`) is not chosen (:func:`agreeing`). The nearest-neighbour map of the
#: learned descriptors is noisy but lands on the right side of a body; a candidate fitted
#: on the WKS bands alone can turn a noisy body front to back with an orthogonal,
#: commuting map of low landmark disagreement. On six FAUST_r ``scan`` validation pairs
#: (two subjects) finished maps that land measured gaps of 0.042-0.047 √area, the WKS
#: candidates' front-to-back turns 0.124-0.165. The candidates fitted on the descriptors
#: are not judged by the map of those same descriptors: in the bare-points match of a
#: cloud of half the density, where that map is poor, the descriptors-alone candidates
#: agreed with it (gaps 0.13) and the map that lands did not (0.42). A part's
#: nearest-neighbour map is poor too (its descriptors change near the cut; maps of FAUST_r
#: parts that land measured 0.09-0.16), so a part's second match (``share`` below 1) does
#: without the veto: with it, two of 14 val_cross parts fell from 0.05 and 0.11 to 0.31
#: and 0.52.
AGREEMENT = 1.5

#: A polished map of lower :func:`lscnn.fmap.spectral_slope` is taken for a source that is
#: a part of the target and polished again by the rectangular ZoomOut of its slope. On 10
#: pairs per set of the 13 robustness validation variants, the winners of parts covering
#: 74–84% of the source's area (``partial_75``) measure 0.79–0.93 and those of complete
#: shapes 0.97–1.04 by their eigenvalues (one triangulated cloud 0.94; clouds subsampled to
#: half 1.04–1.30), and complete pairs of two FAUST_r subjects 0.87–1.14, which the slope
#: now reads as 1 where their index slope is 1 (see the module docstring);
#: polishing the parts so lowers their mean error from 0.1315 to 0.1051 (FAUST_r) and from
#: 0.0811 to 0.0572 (SCAPE_r), nearly what the true share of the area gives (0.1034, 0.0556),
#: and leaves the other 24 cells as they were (``python -m benchmarks.repair --against
#: complete``, ``val/partial_<set>.json``). Fitting the winner again with the part's ZoomOut
#: (:attr:`Match.refitted`) takes them to 0.0861 and 0.0552 (``val/partial_refit_<set>.json``).
PART_SLOPE = 0.95
#: A polished map of higher slope may be onto a target that is a part of the source: the
#: pair is matched again the other way (``match(reverse=True)``), and reversed only where
#: that map's slope is below :data:`PART_SLOPE`. Complete meshes of the robustness
#: validation variants measured up to 1.036 by their eigenvalues alone (a second match,
#: never reversed), complete pairs of two FAUST_r subjects up to 1.14 (a second match, and
#: reversed on 15 of 56); with the index gate 103 of 104 complete validation pairs measure 1
#: (the other, decimated, 1.075: a second match, not reversed);
#: targets cut to 75% of their vertices 1.03-1.27.
REVERSE_SLOPE = 1.02
#: The least share of the area a part is matched at (:func:`match`'s second match), and
#: the least share of the target's area a part is matched onto
#: (:meth:`lscnn.api.Pipeline.on_region`).
MIN_SHARE = 0.3

#: A part's map is matched again onto the region of the target it lands on
#: (:meth:`lscnn.api.Pipeline.on_region`): the target's vertices within this many times
#: the square root of its area of an image point (:func:`lscnn.fmap.image_region`), in
#: at most CROP_ROUNDS rounds, each from the last round's map. On the 14 FAUST_r
#: validation parts of two bodies (``partial_75``, in-process, no handedness rule) one
#: round gives 0.1161 at 0.03 and 0.1218 at 0.045 (0.1727 at 0.02, the regions too small),
#: two rounds 0.0872 and 0.1058, against 0.1249 first; cut along the part's true extent
#: (an oracle) the region gives 0.042. Over HTTP with three rounds and the rules on
#: handedness and CROP_STEP: FAUST_r 0.1238 → 0.1152, SCAPE_r (10 pairs) 0.0513 → 0.0411,
#: the other mesh cells unchanged (``benchmarks/results/README.md``, "Parts: matched again
#: onto the region they land on").
CROP_REACH = 0.03
CROP_ROUNDS = 3
#: Targets (the shapes their spectra are computed on) of more vertices are not cropped: a
#: round costs a spectrum and a match of the piece, and on the 20,000-vertex proxies of
#: ``python -m benchmarks.big_pair --cut 0.75`` three rounds took the request past its
#: 120 s timeout (without them: 78.0 s cold, 73.3 s warm, the same as at ``c31f8b5``).
CROP_MAX_VERTICES = 12_000
#: A round's map that lies farther than this from the last map (:func:`lscnn.fmap.map_gap`,
#: the median distance of a vertex's two images over √area) is not kept: on the 14 FAUST_r
#: val_cross parts the rounds that refine a map moved it by 0.004–0.024, the ones that
#: turned it into another map by 0.113–0.141 (two pairs, 0.506 → 0.281 → 0.576 and
#: 0.195 → 0.367).
CROP_STEP = 0.05

#: Basis size at which :func:`map_energy` compares candidate maps.
ENERGY_K = 50
#: A candidate whose refined map has a lower energy than this is accepted without fitting
#: the candidates after its wave. Where none has, every candidate has been fitted, and the
#: one of lowest energy is accepted where it is below TAKE_ENERGY (else the finalists are
#: compared). On people, maps that land right have 0.02-0.07 and maps that land a side or
#: a limb wrong 0.11-0.23; on the synthetic creatures (``benchmarks/creatures.py``) a map
#: with the learned descriptors lands a limb wrong at 0.04-0.055 where the WKS bands alone
#: land at 0.015-0.035. Accepting the first below 0.06 instead, on 6 validation pairs of
#: each of the 26 robustness cells and the 18 creature pairs of five variants, sums the
#: cells' mean errors to 1.5513 (people) and 0.1495 (creatures) against 1.5318 and 0.1217
#: (``python -m benchmarks.acceptance``, ``benchmarks/results/val/acceptance_*.json``).
ACCEPT_ENERGY = 0.03
TAKE_ENERGY = 0.06
#: Where no CONSENSUS candidate (the descriptors with the WKS bands on FIT_K and on 20
#: eigenpairs, and the WKS bands alone) is accepted by its energy, the one of lowest energy
#: among them is accepted, and no later candidate fitted, where every two of their refined
#: maps lie less than this apart (:func:`lscnn.fmap.map_gap`, the mean distance of a
#: vertex's two images over √area of shape 2; between triangle meshes only, :mod:`lscnn.api`
#: passes None for point clouds). Fits from two sets of descriptors and two basis sizes that
#: reach one map have found it: between people of two builds no candidate's energy is below
#: ACCEPT_ENERGY (0.04-0.10, a cost of the non-isometry, not of a failed map), so every
#: candidate was fitted and four finalists finished, for nearly the same error. Each pair of
#: them fails where the third does not: the two fits of the learned descriptors agree on the
#: creatures' wrong limbs (clean creatures 0.0161 → 0.0206 with those two alone at 0.0075),
#: the 30-eigenpair fits on a subdivided SCAPE_r target that the 20-eigenpair fit gets
#: right (0.019 → 0.084). The threshold: on the validation pairs with the learned and the WKS
#: fits (``python -m benchmarks.consensus``, ``benchmarks/results/val/consensus_*.json``)
#: 0.0075 moved no cell's mean error by more than 0.0009 (the 14 people cells' sum by
#: -0.0002), 0.01 lost a clean SCAPE_r pair (gap 0.0095, 0.022 → 0.053) and 0.015 FAUST_r
#: scans (0.113 → 0.127) and noisy and coarse creatures (0.021 → 0.024, 0.023 → 0.028).
#: With all three it is conservative: over HTTP every validation mesh cell stayed within
#: 0.0002, and it accepts 1 of the 14 clean FAUST_r val_cross pairs (9 at 0.0125, at the
#: same mean error; ``val/consensus_people_three.json``).
CONSENSUS_GAP = 0.0075
CONSENSUS = ("model+wks", "model+wks@20", "wks")


def choose_model(models: Mapping[str, bool], task: str, *, meshes: bool) -> str:
    """The model ``model="auto"`` stands for.

    Parameters
    ----------
    models : mapping
        Registered model name -> whether it serves point clouds
        (:meth:`lscnn.registry.ModelRegistry.point_cloud_support`).
    task : str
        ``"nn"``, ``"fmap"`` or ``"describe"``.
    meshes : bool
        Every shape involved is a triangle mesh (after its working copy).

    Returns
    -------
    str
    """
    kind = "mesh" if meshes else "cloud"
    for name in AUTO_MODELS[(task, kind)]:
        if name in models and (meshes or models[name]):
            return name
    return "hks"


@dataclass(frozen=True)
class Match:
    """A correspondence and how it was found.

    Attributes
    ----------
    p2p_12 : (N1,) int64
        ``p2p_12[i]`` is the vertex of shape 2 matched to vertex ``i`` of shape 1.
    init : str
        ``"descriptors"`` (nearest neighbours), or the winning fmap initialisation,
        one of :data:`CANDIDATES`.
    energies : dict
        :func:`map_energy` of every fmap candidate fitted (their maps as ranked, before
        the chosen one's all-vertex ZoomOut).
    repaired : float
        Share of shape 1's area matched again by the landmark repair (0 where it did
        not run or changed nothing).
    disagreements : dict
        :func:`lscnn.fmap.landmark_disagreement` of each finalist's finished map, where
        no candidate was accepted and the finalists were compared (else empty).
    gaps : dict
        :func:`lscnn.fmap.map_gap` of each finalist's finished map to the descriptors'
        nearest-neighbour map, where the finalists were compared with ``vertices2`` given,
        other than in a part's match (else empty); those fitted on the WKS bands alone
        above :data:`AGREEMENT` times the smallest were not chosen.
    slope : float
        :func:`lscnn.fmap.spectral_slope` of the winner's last square polish: 1 between
        complete shapes (the map keeps its diagonal); below :data:`PART_SLOPE`, shape 1 was
        matched as a part of shape 2, by the rectangular ZoomOut of that slope. 1 where it
        was not measured (no polish, or ``parts=False``).
    refitted : bool
        The source was matched as a part, and the winner fitted again with the ZoomOut of
        a part (see :func:`match`) gave the map returned.
    reversed : bool
        Shape 2 was matched as a part of shape 1: the map was found from shape 2 to shape
        1 and inverted (see :func:`match`); ``init``, ``energies``, ``repaired``,
        ``disagreements``, ``gaps`` and ``refitted`` are that match's (``repaired`` a share of
        shape 2's area) and ``slope`` is the inverse of its slope.
    share : float
        Share of shape 2's area the WKS bands of shape 1, a part, were read at, where the
        part's second match gave the map returned (see :func:`match`); 1: its own bands.
    consensus : float
        The largest :func:`lscnn.fmap.map_gap` (mean) between the refined maps of two
        :data:`CONSENSUS` candidates, where it was measured (else NaN); below
        :data:`CONSENSUS_GAP`, the lowest of their energies won.
    """

    p2p_12: NDArray[np.int64]
    init: str
    energies: dict[str, float] = field(default_factory=dict)
    repaired: float = 0.0
    disagreements: dict[str, float] = field(default_factory=dict)
    slope: float = 1.0
    refitted: bool = False
    reversed: bool = False
    share: float = 1.0
    gaps: dict[str, float] = field(default_factory=dict)
    consensus: float = float("nan")


def _candidate(name: str, columns: Mapping[str, slice], available: int) -> tuple[slice, int]:
    """The columns and fit basis size of a candidate ``"<columns>"`` or ``"<columns>@<k>"``."""
    head, sep, size = name.partition("@")
    k = FIT_K
    if sep:
        k = int(size) if size.isdigit() else 0
    if head not in columns or k < 2:
        raise ValueError(
            f"expected candidates among {tuple(columns)}, each optionally followed by @<k> "
            f"with k >= 2 (the fit's basis size), got {name!r}"
        )
    return columns[head], min(k, available)


def principal_channels(
    desc1: NDArray, mass1: NDArray, desc2: NDArray, mass2: NDArray, channels: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Both shapes' descriptors projected on the same ``channels`` principal directions.

    The directions are those of the area-weighted, centred descriptors of both
    shapes together, so corresponding points keep corresponding values; with
    ``Q <= channels`` the descriptors are returned as they are (float64).

    Parameters
    ----------
    desc1 : (N1, Q) float
    mass1 : (N1,) float
    desc2 : (N2, Q) float
    mass2 : (N2,) float
    channels : int

    Returns
    -------
    (N1, min(Q, channels)), (N2, min(Q, channels)) float64
    """
    d1, d2 = np.asarray(desc1, np.float64), np.asarray(desc2, np.float64)
    if d1.shape[1] <= channels:
        return d1, d2
    w1 = np.asarray(mass1, np.float64) / np.sum(mass1)
    w2 = np.asarray(mass2, np.float64) / np.sum(mass2)
    mean = 0.5 * (w1 @ d1 + w2 @ d2)
    x = np.vstack(
        [(d1 - mean) * np.sqrt(0.5 * w1)[:, None], (d2 - mean) * np.sqrt(0.5 * w2)[:, None]]
    )
    _, _, vt = np.linalg.svd(x, full_matrices=False)
    basis = vt[:channels].T
    return (d1 - mean) @ basis, (d2 - mean) @ basis


def map_energy(
    p2p_12: NDArray[np.int64],
    evals1: NDArray,
    evecs1: NDArray,
    mass1: NDArray,
    evals2: NDArray,
    evecs2: NDArray,
    k: int = ENERGY_K,
) -> float:
    """How far the functional map of a point map is from an area-preserving isometry's.

    ``C_21 = Φ1⁺ Π_12 Φ2`` (``k × k``, from the point map, see
    :func:`lscnn.fmap.fmap_from_p2p`) is scored by
    ``||C_21ᵀ C_21 - I||² / k + ||C_21 Λ2 - Λ1 C_21||² / ||Λ1||²``: zero for an
    isometry between unit-area shapes, large for a map that folds or tears.

    Parameters
    ----------
    p2p_12 : (N1,) int
    evals1 : (K1,) float
    evecs1 : (N1, K1) float
    mass1 : (N1,) float
    evals2 : (K2,) float
    evecs2 : (N2, K2) float
    k : int

    Returns
    -------
    float
    """
    k = min(k, np.shape(evecs1)[1], np.shape(evecs2)[1])
    phi1 = np.asarray(evecs1, dtype=np.float64)[:, :k]
    phi2 = np.asarray(evecs2, dtype=np.float64)[:, :k]
    m1 = np.asarray(mass1, dtype=np.float64)
    c = phi1.T @ (m1[:, None] * phi2[p2p_12])  # C_21 by A1-projection of pulled-back Φ2
    orth = float(np.sum((c.T @ c - np.eye(k)) ** 2)) / k
    l1 = np.asarray(evals1, dtype=np.float64)[:k]
    l2 = np.asarray(evals2, dtype=np.float64)[:k]
    comm = float(np.sum((c * l2[None, :] - l1[:, None] * c) ** 2)) / float(np.sum(l1**2))
    return orth + comm


def agreeing(gaps: Mapping[str, float], agreement: float) -> list[str]:
    """The finalists :func:`match` may choose: every one but those fitted on the WKS bands
    alone (``"wks"``, ``"wks@<k>"``) whose gap to the nearest-neighbour map
    (:func:`lscnn.fmap.map_gap`) is above ``agreement`` times the smallest finalist's.

    Parameters
    ----------
    gaps : mapping
        Finalist name (one of :data:`CANDIDATES`' form) -> its gap, in the finalists' order.
    agreement : float

    Returns
    -------
    list of str
        In the order of ``gaps``; never empty (the finalist of the smallest gap stays).
    """
    far = agreement * min(gaps.values())
    return [n for n, gap in gaps.items() if gap <= far or n.partition("@")[0] != "wks"]


def map_handedness(p2p_12: NDArray[np.int64], vertices1: NDArray, vertices2: NDArray) -> float:
    """Whether a point map keeps handedness: the sign of the orthogonal transform that best
    aligns shape 1's vertices with their images.

    The orthogonal Procrustes solution ``R = U Vᵀ`` of the centred points ``X`` of shape 1
    and ``Y = vertices2[p2p_12]`` (``Xᵀ Y = U S Vᵀ``) is a rotation (+1) or a reflection
    (-1). A map between two poses of a body keeps left on the left: +1; its mirror image
    (left for right), which the energy of the eigenbases cannot tell from it, gives -1.
    Invariant to rigid motion and scale of either shape.

    Parameters
    ----------
    p2p_12 : (N1,) int
    vertices1 : (N1, 3) float
    vertices2 : (N2, 3) float

    Returns
    -------
    float
        ``+1.0``, ``-1.0``, or ``0.0`` where the images or the points span no volume
        (the sign is then arbitrary).
    """
    x = np.asarray(vertices1, dtype=np.float64)
    y = np.asarray(vertices2, dtype=np.float64)[np.asarray(p2p_12, dtype=np.int64)]
    h = (x - x.mean(axis=0)).T @ (y - y.mean(axis=0))
    u, sv, vt = np.linalg.svd(h)
    if sv[2] <= 1e-9 * sv[0] or sv[0] == 0.0:  # the third axis, hence the sign, is arbitrary
        return 0.0
    return float(np.sign(np.linalg.det(u @ vt)))


def match(
    spec1: fmap.SpectralBasis,
    desc1: NDArray,
    spec2: fmap.SpectralBasis,
    desc2: NDArray,
    *,
    method: str = "fmap",
    vertices1: NDArray | None = None,
    faces1: NDArray | None = None,
    vertices2: NDArray | None = None,
    faces2: NDArray | None = None,
    candidates: tuple[str, ...] = CANDIDATES,
    accept: float = ACCEPT_ENERGY,
    take: float = TAKE_ENERGY,
    refine: bool = True,
    polish: bool = True,
    repair: bool = True,
    finalists: int = FINALISTS,
    agreement: float | None = AGREEMENT,
    parts: bool = True,
    reverse: bool = True,
    channels: int | None = FIT_CHANNELS,
    threads: int = 2,
    share: float | None = None,
    consensus: float | None = CONSENSUS_GAP,
) -> Match:
    """Vertex map from shape 1 to shape 2.

    Parameters
    ----------
    spec1, spec2 : SpectralBasis
        ``evals (K,)``, ``evecs (N, K)``, ``mass (N,)`` of each (working) shape.
    desc1 : (N1, Q) float
    desc2 : (N2, Q) float
    method : {"nn", "fmap"}
    vertices1, faces1, vertices2, faces2 : arrays, optional
        Triangle meshes for the orientation term (skipped when either has no faces).
    candidates : tuple of str
        fmap initialisations to try, in order: ``"model+wks"`` (the descriptors and
        20 WKS bands), ``"model"`` (the descriptors alone) and ``"wks"`` (the WKS
        bands alone), each fitted on :data:`FIT_K` eigenpairs or, written
        ``"<name>@<k>"``, on ``k`` (then refined by ZoomOut to ``REFINED_K`` as well).
    accept : float
        Stop at the first candidate whose map energy is below this.
    take : float
        Where none is below ``accept`` (every candidate fitted), the one of lowest energy
        is accepted where its energy is below this (``accept=take=0``: the finalists are
        always compared).
    refine : bool
        ZoomOut after the fit (False: the point map of the fitted map itself).
    polish : bool
        With ``refine``, ZoomOut on every vertex for the chosen map, and where no
        candidate is accepted the comparison of :data:`FINALISTS` finished maps (see the
        module docstring); False returns the chosen candidate's map as ranked (the first
        accepted, else the lowest energy).
    repair : bool
        With ``polish``, the landmark repair of the finalists' maps where no candidate is
        accepted (:func:`lscnn.fmap.repair_by_landmarks`, then the all-vertex ZoomOut
        again).
    finalists : int
        With ``polish``, candidates finished and compared where none is accepted
        (1: the lowest energy wins).
    agreement : float or None
        With ``vertices2``, finalists fitted on the WKS bands alone whose
        :func:`lscnn.fmap.map_gap` to the nearest-neighbour map of ``desc1`` on ``desc2``
        exceeds this many times the smallest finalist's are not chosen (:func:`agreeing`),
        except in a part's match (``share`` below 1), where the cut spoils that map; None:
        every finalist may be.
    parts : bool
        With ``polish``, a polished map of spectral slope below :data:`PART_SLOPE`
        polished again as the map of a part (see the module docstring); False: every map
        as between complete shapes.
    reverse : bool
        With ``parts``, a polished map of slope above :data:`REVERSE_SLOPE` (shape 2 looks like
        a part of shape 1) matched again from shape 2 to shape 1, and that map inverted where
        its slope is below :data:`PART_SLOPE`; triangle meshes only (both ``faces`` given;
        :mod:`lscnn.api` passes False where either is a triangulated point cloud: a cloud
        of half another's density measures a slope of 1.04–1.30 against it).
    channels : int or None
        Descriptor channels the fit uses (:func:`principal_channels`); None: all.
    threads : int
        Candidates fitted at once: ``1`` fits them in order and stops at the first
        accepted one; ``t > 1`` fits them in waves of ``t`` side by side, stops after
        the first wave that holds an accepted one and keeps the same winner (the
        energies of every candidate fitted are reported).
    share : float, optional
        Below 1: shape 1 is a part covering this share of shape 2's area, its WKS bands
        read at shape 2's energies (:func:`lscnn.fmap.wks_bands` with ``like``). 1: its
        own bands. Either way no second match as a part is made. None: its own bands,
        and with ``parts`` (and ``vertices2`` given) a polished map of slope below 1 is
        taken for a part's and, where that map covers less than :data:`PART_SLOPE` of
        shape 2's area (:func:`lscnn.fmap.covered_share`), the pair is matched a second
        time with that share (at least :data:`MIN_SHARE`); the second map is returned
        where its energy times landmark disagreement is lower. The match
        the other way (``reverse``) reads its own bands: on the validation targets cut to
        75% (``partial_target_75``) a second match there lost more pairs than it won.
        :mod:`lscnn.api` passes 1 where either shape is a point cloud or a triangulated one.
    consensus : float or None
        With ``vertices2`` and ``faces2``, where no :data:`CONSENSUS` candidate is accepted
        by its energy, the one of lowest energy among them is accepted where every two of
        their refined maps lie less than this apart (:func:`lscnn.fmap.map_gap`, mean;
        :data:`CONSENSUS_GAP`), and no later candidate is fitted; None: never.

    Returns
    -------
    Match
    """
    if method not in METHODS:
        raise ValueError(f"expected method in {METHODS}, got {method!r}")
    if method == "nn":
        return Match(fmap.nn_correspondence(desc1, desc2), "descriptors")
    if threads < 1 or finalists < 1:
        raise ValueError(f"expected threads >= 1 and finalists >= 1, got {threads}, {finalists}")
    if agreement is not None and not agreement >= 1.0:
        raise ValueError(f"expected agreement >= 1 or None, got {agreement!r}")
    if share is not None and not 0.0 < share <= 1.0:
        raise ValueError(f"expected 0 < share <= 1 or None, got {share!r}")
    if share is None or share == 1.0:
        bands1 = fmap.wks_bands(spec1.evals, spec1.evecs)
    else:
        bands1 = fmap.wks_bands(spec1.evals, spec1.evecs, like=spec2.evals, share=share)
    bands2 = fmap.wks_bands(spec2.evals, spec2.evecs)
    d1, d2 = np.asarray(desc1, np.float64), np.asarray(desc2, np.float64)
    if channels is not None:
        d1, d2 = principal_channels(d1, spec1.mass, d2, spec2.mass, channels)
    # every candidate fits a run of the columns [descriptors | bands]
    q, width = d1.shape[1], d1.shape[1] + bands1.shape[1]
    columns = {"model+wks": slice(0, width), "model": slice(0, q), "wks": slice(q, width)}
    available = min(np.shape(spec1.evecs)[1], np.shape(spec2.evecs)[1])
    fits = {name: _candidate(name, columns, available) for name in candidates}
    if not fits:
        raise ValueError(f"expected at least one candidate among {tuple(columns)}, got none")
    full1, full2 = np.hstack([d1, bands1]), np.hstack([d2, bands2])
    # the orientation operators are linear and per channel, and those of a sub-basis are
    # their leading blocks: every candidate's are a block of the operators of the columns
    # any candidate uses on the largest basis any fits, computed once per shape
    ops: dict[str, tuple[NDArray[np.float64], NDArray[np.float64]]] = {}
    if (
        vertices1 is not None
        and faces1 is not None
        and vertices2 is not None
        and faces2 is not None
    ):
        lo = min(cols.start for cols, _ in fits.values())
        hi = max(cols.stop for cols, _ in fits.values())
        k_ops = max(k for _, k in fits.values())
        jobs = [
            (vertices1, faces1, spec1.evecs, full1[:, lo:hi], k_ops),
            (vertices2, faces2, spec2.evecs, full2[:, lo:hi], k_ops),
        ]
        with ThreadPoolExecutor(min(threads, 2), "lscnn-fmap") as ex:
            o1, o2 = ex.map(lambda job: fmap.orientation_operators(*job), jobs)
        for name, (cols, k) in fits.items():
            rows = slice(cols.start - lo, cols.stop - lo)
            ops[name] = (o1[rows, :k, :k], o2[rows, :k, :k])

    def energy(p2p: NDArray[np.int64]) -> float:
        return map_energy(p2p, spec1.evals, spec1.evecs, spec1.mass, spec2.evals, spec2.evecs)

    def refined(name: str, slope: float = 1.0) -> tuple[NDArray[np.int64], float]:
        cols, k = fits[name]
        p2p = fmap.fmap_correspondence(
            spec1, full1[:, cols], spec2, full2[:, cols],
            vertices1=vertices1, faces1=faces1, vertices2=vertices2, faces2=faces2,
            k_init=k, k_final=max(k, REFINED_K) if refine else k, slope=slope,
            orient_ops=ops.get(name),
        )  # fmt: skip
        return p2p, energy(p2p)

    # waves of ``threads`` candidates in order, until a wave holds an accepted one: the
    # winner is the first accepted in order (else the lowest energy), as when fitted in turn
    order = list(fits)
    done: dict[str, tuple[NDArray[np.int64], float]] = {}
    twins = [n for n in CONSENSUS if n in fits]
    if consensus is None or vertices2 is None or faces2 is None or len(twins) < 2:
        twins = []
    # the CONSENSUS candidates are compared once, in the wave that holds the last of them in
    # order, where no candidate before it is accepted (as when fitted in turn)
    last = max((order.index(n) for n in twins), default=-1)
    agreed = False  # they were fitted, none accepted, and their maps agree
    gap = float("nan")
    with ThreadPoolExecutor(max(1, min(threads, len(order))), "lscnn-fmap") as ex:
        for start in range(0, len(order), threads):
            wave = order[start : start + threads]
            done.update(zip(wave, ex.map(refined, wave), strict=True))
            hit = next((order.index(n) for n in wave if done[n][1] < accept), len(order))
            if last in range(start, start + len(wave)) and hit > last:
                # twins is empty unless all three are given
                assert vertices2 is not None and faces2 is not None and consensus is not None
                areas2 = vertex_areas(np.asarray(vertices2, np.float64), np.asarray(faces2))
                gap = max(
                    fmap.map_gap(done[a][0], done[b][0], vertices2, areas2, statistic="mean")
                    for i, a in enumerate(twins)
                    for b in twins[i + 1 :]
                )
                log.info("consensus: %s lie at most %.4f apart", ", ".join(twins), gap)
                if gap < consensus:
                    agreed = True
                    break
            if hit < len(order):
                break
    energies = {name: e for name, (_, e) in done.items()}
    accepted = [name for name in energies if energies[name] < accept]
    if agreed:
        accepted = [min(twins, key=energies.__getitem__)]
    lowest = min(energies, key=energies.__getitem__)
    if not accepted and energies[lowest] < take:
        accepted = [lowest]
    best = accepted[0] if accepted else lowest
    if not (refine and polish):
        log.info("fmap candidates %s: %s wins", energies, best)
        return Match(done[best][0], best, energies, consensus=gap)
    k_end = min(REFINED_K, available)

    samples = POLISH_SAMPLES if np.shape(spec1.evecs)[0] > POLISH_SAMPLES else None

    def disagreement(p2p: NDArray[np.int64]) -> float:
        return fmap.landmark_disagreement(
            p2p, spec1.evals, spec1.evecs, spec2.evals, spec2.evecs, k=k_end
        )

    def polished(p2p: NDArray[np.int64], workers: int, slope: float) -> NDArray[np.int64]:
        return fmap.zoomout_p2p(
            p2p, spec2.evecs, spec1.evecs, spec1.mass, min(POLISH_K, k_end), k_end,
            step=10, n_samples=samples, orthogonal=True, slope=slope, workers=workers,
        )  # fmt: skip

    def settled(p2p: NDArray[np.int64], workers: int) -> tuple[NDArray[np.int64], float]:
        """``p2p`` polished, and polished again from ``p2p`` as a part's where the square
        polish's slope says so; that slope (1 with ``parts=False``)."""
        square = polished(p2p, workers, 1.0)
        if not parts:
            return square, 1.0
        c_21 = fmap.fmap_from_p2p(square, spec2.evecs, spec1.evecs, spec1.mass, k_end)
        slope = fmap.spectral_slope(c_21, spec2.evals, spec1.evals)
        return (polished(p2p, workers, slope) if slope < PART_SLOPE else square), slope

    def finished(start: NDArray[np.int64], workers: int) -> tuple[NDArray[np.int64], float, float]:
        """A candidate's map settled and, where none was accepted, repaired and settled
        again; the share repaired; the slope of the last polish."""
        p2p, slope = settled(start, workers)
        if not repair or accepted:
            return p2p, 0.0, slope
        fixed, again = fmap.repair_by_landmarks(
            p2p, spec1.evals, spec1.evecs, spec2.evals, spec2.evecs, k=k_end, workers=workers
        )
        if not again.any():
            return p2p, 0.0, slope
        mass1 = np.asarray(spec1.mass, dtype=np.float64)
        p2p, slope = settled(fixed, workers)
        return p2p, float(mass1[again].sum() / mass1.sum()), slope

    chosen = [best] if accepted else sorted(energies, key=energies.__getitem__)[:finalists]
    disagreements: dict[str, float] = {}
    gaps: dict[str, float] = {}
    if len(chosen) == 1:
        results = {best: finished(done[best][0], threads)}
    else:  # the finalists side by side, each on one thread of the searches
        with ThreadPoolExecutor(max(1, min(threads, len(chosen))), "lscnn-fmap") as ex:
            runs = ex.map(lambda name: finished(done[name][0], 1), chosen)
            results = dict(zip(chosen, runs, strict=True))
        disagreements = {name: disagreement(p2p) for name, (p2p, _, _) in results.items()}
        eligible = chosen
        if agreement is not None and vertices2 is not None and (share is None or share == 1.0):
            nn_12 = fmap.nn_correspondence(desc1, desc2)
            gaps = {
                name: fmap.map_gap(p2p, nn_12, vertices2, spec2.mass)
                for name, (p2p, _, _) in results.items()
            }
            eligible = agreeing(gaps, agreement)
        best = min(eligible, key=lambda name: energies[name] * disagreements[name])
    p2p_12, repaired, slope = results[best]
    refitted = False

    def rematch(swapped: bool, part_share: float) -> Match:
        """This match once more, shape 2 to shape 1 where ``swapped``, never reversed,
        with ``share=part_share``."""
        one = (spec1, desc1, vertices1, faces1)
        two = (spec2, desc2, vertices2, faces2)
        (s1, e1, v1, f1), (s2, e2, v2, f2) = (two, one) if swapped else (one, two)
        return match(
            s1, e1, s2, e2, method=method, vertices1=v1, faces1=f1, vertices2=v2, faces2=f2,
            candidates=candidates, accept=accept, take=take, refine=refine, polish=polish,
            repair=repair, finalists=finalists, agreement=agreement, parts=parts, reverse=False,
            channels=channels, threads=threads, share=part_share, consensus=consensus,
        )  # fmt: skip

    score = None  # energy times landmark disagreement of p2p_12, where it was computed
    if slope < PART_SLOPE:  # the winner fitted again with the ZoomOut of a part
        again = finished(refined(best, slope)[0], threads)
        mine = disagreements[best] if disagreements else disagreement(p2p_12)
        score, theirs = energy(p2p_12) * mine, energy(again[0]) * disagreement(again[0])
        if theirs < score:
            (p2p_12, repaired, slope), refitted, score = again, True, theirs
    log.info(
        "fmap candidates %s, finalists' disagreements %s, gaps %s: %s wins (%.1f%% repaired, "
        "slope %.3f%s)", energies, disagreements, gaps, best, 100 * repaired, slope,
        ", fitted again" * refitted,
    )  # fmt: skip
    found = Match(
        p2p_12, best, energies, repaired, disagreements, slope, refitted,
        share=1.0 if share is None else share, gaps=gaps, consensus=gap,
    )  # fmt: skip
    covered = 1.0
    if parts and share is None and slope < 1.0 and vertices2 is not None:
        covered = max(MIN_SHARE, fmap.covered_share(p2p_12, vertices2, spec2.mass))
    if covered < PART_SLOPE:
        part = rematch(swapped=False, part_share=covered)
        if score is None:
            mine = disagreements[best] if disagreements else disagreement(p2p_12)
            score = energy(p2p_12) * mine
        ours, theirs = score, energy(part.p2p_12) * disagreement(part.p2p_12)
        log.info(
            "slope %.3f: matched again as a part of share %.3f (energy x disagreement "
            "%.4f, against %.4f)", slope, covered, theirs, ours,
        )  # fmt: skip
        if theirs < ours:
            found = part
    if not (parts and reverse) or found.slope <= REVERSE_SLOPE:
        return found
    if vertices1 is None or vertices2 is None or faces1 is None or faces2 is None:
        return found
    back = rematch(swapped=True, part_share=1.0)
    log.info("slope %.3f: matched the other way, slope %.3f", slope, back.slope)
    if back.slope >= PART_SLOPE:
        return found
    return Match(
        fmap.invert_p2p(back.p2p_12, vertices1), back.init, back.energies, back.repaired,
        back.disagreements, 1.0 / back.slope, back.refitted, reversed=True, gaps=back.gaps,
        consensus=back.consensus,
    )  # fmt: skip
