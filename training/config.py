"""One training configuration dataclass, stored in every checkpoint and in
every exported model, so that export and serving never copy hyperparameters.

Named configurations (``NAMED_CONFIGS``):

``paper``
    Section 5–6 as written: K = 300 eigenpairs, M = 150 geometry vectors,
    P = Q = 16, all K = 300 WFT output frequencies, N positive and N negative
    pairs per update, 250 epochs × 100 updates, Adadelta. Far beyond 60 min on
    2 CPU cores (about 2 s per update here).
``fast``
    What fits this machine: K_out = 32 WFT output frequencies and 2048 vertex
    pairs per update (the WFT's inner products still run over all N
    vertices), 3000 updates (validation peaks after 1000–2500). LSCNN2 takes
    about 0.2 s per update on one core: about 11 minutes a run. Every
    committed number says which config made it.
``fast_mu0.98_6k``
    ``fast`` with μ = 0.98 and 6000 updates (about 14 minutes on one core), the
    best of a μ sweep from 0.8 to 0.99 at 3000 updates and of μ = 0.95 and 0.98
    at 6000 (validation scores, benchmarks/results/experiments/).
``fast_mu0.98_24k``
    The same trained for 24000 updates: 51 minutes on one core (the other core
    running a second such run). LSCNN2 validation 0.591 at update 22750 (μ =
    0.99: 0.585, Adadelta lr = 2: 0.590). The config of the shipped OSD,
    whose annealed run below did not beat it on validation (0.508 vs 0.511).
``fast_mu0.98_36k_anneal24k``
    ``fast_mu0.98_24k`` trained on to 36000 updates, the Adadelta learning
    rate falling along a half cosine from 1 at update 24000 to 0 at 36000.
    On 2 threads alone an LSCNN2 update (with validation) takes 0.071 s: 43
    minutes a run (75 minutes on one core beside another run). The config of
    the LSCNN2, LSCNN1 and NN1 shipped before
    ``fast_stretch0.15x2_mu0.98_36k_anneal24k``, each picked on validation: LSCNN2
    0.606 at update 30000 (constant lr to 36000: 0.602; annealing from
    36000 to 44000 instead: 0.602, from before the annealing), LSCNN1 0.573
    (24000 updates: 0.570), NN1 0.562 (0.558).
``fast_stretch0.15x2_mu0.98_36k_anneal24k``
    ``fast_mu0.98_36k_anneal24k`` on an augmented training split (not in
    the paper; the model is the paper's): two copies of every training shape
    stretched along three random orthogonal axes by up to 15%
    (``stretch``), 210 + 210 shapes from 70 + 70, with the sources' ground
    truth; the 280 extra spectra take 7 minutes once. LSCNN2, 46 minutes on
    2 threads: training-time validation 0.600 (0.606 without), but on the
    full protocol of all three validation splits it is ahead (FAUST val
    0.555 vs 0.540, FAUST_r val 0.531 vs 0.512, SCAPE_r val 0.424 vs 0.404),
    and runs are compared on those. LSCNN1, 58 min on 2 threads (partly
    beside other work): 0.592 (0.573 without), and ahead on all three
    splits (0.523 vs 0.500, 0.492 vs 0.472, 0.395 vs 0.366). NN1: 0.570
    (0.562 without), ahead on all three (on SCAPE_r val by 0.001). OSD
    with it lost (0.501 against 0.511) (benchmarks/results/experiments/).
    The config of the shipped NN1; the LSCNN2 and LSCNN1 trained with it
    were shipped until ``fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k``.
``fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k``
    The same with the four times wider spectral window of
    ``fast_s1600_mu0.98_24k_anneal16k``, σ = 1600 (LSCNN1's fixed window,
    LSCNN2's initial one; near the all-pass limit of the K = 300 basis).
    75 minutes on one core each, LSCNN1 and LSCNN2 side by side.
    Training-time validation LSCNN2 0.596 (σ = 400: 0.600), LSCNN1 0.581
    (0.592); on the mean acc@0.05 of the three validation splits both are
    ahead (LSCNN2 0.513 vs 0.503, LSCNN1 0.475 vs 0.470), with CMC@1 up on
    every split. The config of the shipped LSCNN2 until
    ``fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k_seed1``
    (benchmarks/results/experiments/).
``fast_stretch0.15x2_allpass_mu0.98_36k_anneal24k``
    The same with a flat (all-pass) window, σ = 100000 over eigenvalues
    below 4500: the paper's Case II, the narrowest atom of the K = 300
    basis. LSCNN1: validation mean over the three splits 0.487 against
    0.475 for σ = 1600, ahead on each; 48 minutes on 2 threads after a
    3500-update pilot. The config of the shipped LSCNN1 (seed 1 of it, 86
    minutes on one core: validation mean 0.4845, behind; not shipped).
``fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k_seed1``
    ``fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k`` with seed 1 (other
    initial weights, shape pairs, vertex subsets and training-time
    validation points); 89 minutes on one core beside the LSCNN1 seed 1.
    LSCNN2: validation mean over the three splits 0.5136 against seed 0's
    0.5126 (ahead on FAUST and FAUST_r val, behind on SCAPE_r val), so by
    the between-runs rule the config of the shipped LSCNN2.
``fast_stretch0.15x2_s1600_orient6_mu0.98_36k_anneal24k``
    ``fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k`` (seed 0) with
    ``orientation_scales`` = 6: 15 orientation channels beside the 150
    geometry vectors (not in the paper; the model is the paper's LSCNN2).
    49 minutes on 2 threads; training-time validation 0.799 at update
    32250 against 0.596 without the channels. The config of the shipped
    ``lscnn2_oriented`` (benchmarks/results/experiments/, "Orientation
    channels").
``fast_p32_mu0.98_24k_anneal16k``
    P = 32 channels (twice the WFT work: 0.12 s per update on 2 threads, 53
    minutes a run), μ = 0.98, 24000 updates, the learning rate annealed from
    update 16000. Validation 0.594 against the shipped LSCNN2's 0.606; on the
    full validation protocol the two are within half a point. Not shipped
    (benchmarks/results/experiments/).
``fast_s1600_mu0.98_24k_anneal16k``
    ``fast_mu0.98_24k`` with a four times wider spectral window, σ = 1600
    (LSCNN1's fixed window, LSCNN2's initial one), and the learning rate
    annealed from update 16000. On FAUST the σ = 400 atom puts half its
    energy within 0.055 of its centre (√area units), σ = 1600 within 0.029,
    near the K = 300 limit of 0.026 (Euclidean, benchmarks/window_extent.py):
    the window is then smaller than the r = 0.05 of the target. LSCNN1
    pilots at 6000 updates: validation 0.519 (σ = 400), 0.557 (800), 0.556
    (1600); validation CMC@1 0.043, 0.073, 0.087. At 24000 updates the
    narrower window buys CMC@1 (FAUST test: LSCNN1 0.100 against the
    shipped 0.064, LSCNN2 0.115 against 0.097) and costs robustness to
    remeshing (LSCNN2 FAUST_r test 0.511 against 0.535 for σ = 400 at
    24000 updates); on validation neither beats the
    shipped σ = 400 models (LSCNN1 0.572 vs 0.573, LSCNN2 0.584 vs 0.606),
    so neither is shipped (benchmarks/results/experiments/).
``fast_ms400-1600_mu0.98_24k_anneal16k``
    LSCNN2 with multi-scale initial windows (``window_sigma_max``): channel
    p starts as a Gaussian of σ log-spaced from 400 to 1600; otherwise
    ``fast_s1600_mu0.98_24k_anneal16k``. 28 minutes on 2 threads.
    Validation 0.593 (σ = 400 at 24000 updates: 0.591, shipped 0.606); on
    FAUST test CMC@1 0.105 against 0.097, acc@0.05 0.537 against 0.551.
    Not shipped.
``fast_pw_mu0.98_24k_anneal16k``
    LSCNN with ``pointwise`` (not in the paper): the filter bank also reads
    the vertex's own P features. LSCNN2, 28 minutes on 2 threads:
    validation 0.605 (shipped 0.606); FAUST test CMC@1 0.131 at the last
    update, above NN1's 0.121, and acc@0.05 0.557; FAUST_r 0.533, SCAPE_r
    0.379. Not shipped (benchmarks/results/experiments/).
``tiny``
    CI's smoke run: a few updates on whatever data there is.

``mirror_weight`` > 0 (a loss term not in the paper) was tried with ``--set``
on ``fast_mu0.98_24k`` and in fine-tunes of the shipped LSCNN2
(``init_from``); none beat the shipped model on validation
(benchmarks/results/experiments/), so no named config uses it.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace
from typing import Any

from lscnn.orientation import orientation_channels
from lscnn.spectrum import SpectralSettings

__all__ = ["LOSSES", "NAMED_CONFIGS", "TrainConfig", "named_config"]

LOSSES = ("siamese", "fmap_supervised", "fmap_unsupervised")


@dataclass(frozen=True)
class TrainConfig:
    """Model, loss, sampling and optimiser settings.

    Attributes
    ----------
    model : {"osd", "nn1", "lscnn1", "lscnn2"}
    spectral : SpectralSettings
        How the inputs (eigenbasis, geometry vectors) must be computed.
    q : int
        Output descriptor dimension Q.
    p : int
        Channels P after the fully connected layer (LSCNN).
    k_out : int
        WFT output frequencies used by the filter bank.
    window_m : int
        B-spline functions per learned window (LSCNN2).
    window_sigma : float
        Width of the Gaussian window ``exp(-λ²/2σ²)`` of LSCNN1 (and LSCNN2's
        initial window), in the eigenvalue units of ``spectral`` (unit area).
        The paper's σ = 1e-5 refers to its own eigenvalue scaling; on unit-area
        shapes it would make the window a delta at λ = 0 (Case I), with no
        localisation at all.
    window_sigma_max : float or None
        LSCNN2 only (not in the paper): initialise the P learned windows as
        Gaussians with σ log-spaced from ``window_sigma`` to this value, one
        scale per channel, instead of P copies of one. None = P copies.
    pointwise : bool
        LSCNN only (not in the paper): the filter bank also reads the P
        fully connected features of the vertex itself, beside its P × K_out
        WFT magnitudes, so that exact-vertex detail that the window averages
        away can reach the descriptor. False = the paper's LSCNN.
    mu, margin : float
        Loss trade-off μ and margin M of eq. 24–25. The paper gives neither;
        μ = 0.9 was chosen on the validation split (NN1, 1500 updates: val
        score 0.30 at μ = 0.2, 0.41 at 0.5, 0.50 at 0.8, 0.53 at 0.9 and 0.95);
        the margin only sets the descriptors' scale for the linear models.
    n_pairs : int or None
        Positive (and as many negative) pairs per update; None = all N.
    updates : int
        Total optimiser steps (paper: 250 epochs × 100).
    lr, rho, eps : float
        Adadelta.
    lr_anneal_start : int or None
        Update from which the learning rate falls along a half cosine, from
        ``lr`` at this update to ``lr * lr_anneal_to`` at update ``updates``;
        None keeps it constant (the paper's Adadelta).
    lr_anneal_to : float
        Final learning rate as a fraction of ``lr``.
    mirror_weight : float
        Not in the paper (0 = the paper's loss). Weight, relative to μ, of an
        extra triplet hinge on *mirror negatives* (``training.train.mirror_loss``):
        each update also takes ``n_pairs`` template points of the first shape
        and asks each to be closer, by the margin, to its match on the second
        shape than to the mirrored match (``.sym.vts``; only points more than
        ``mirror_min_dist`` from their own mirror, Euclidean, unit area), so
        that the descriptor is pushed to tell left from right.
    mirror_min_dist : float
    stretch, stretch_copies : float, int
        Not in the paper (0 = none, every earlier run). Augment the training
        split with ``stretch_copies`` copies of each shape stretched along
        three random orthogonal axes by factors in
        [1 / (1 + stretch), 1 + stretch] (``training.data.stretch_vertices``),
        with the source's ground truth: non-isometric variation of body
        shape, meant for transfer to other subjects (SCAPE_r). The copies'
        spectra are computed once and cached like the benchmark's.
    orientation_scales : int
        Not in the paper (0 = none, every run before it). With S >= 2, the
        input gains S (S - 1) / 2 orientation channels
        (:func:`lscnn.orientation.orientation_features`: ``⟨n, ∇h_i × ∇h_j⟩``
        of HKS scale pairs, which change sign under a left–right flip)
        beside the M geometry vectors. Needs triangle meshes with a
        consistent winding.
    orientation_smooth : int
        Eigenfunctions of the orientation channels' low-pass projection.
    train_collections : tuple of str
        Collections whose training split is sampled (pairs come from one
        collection, or FAUST with FAUST_r through the shared template).
    val_every, val_points : int
        Validation (FAUST subject 8) every this many updates, on this many
        fixed random points per pair.
    seed : int
    init_from : str or None
        Checkpoint whose weights start the run (a fine-tune; same model
        fields); None starts from the seed's random weights. The
        functional-map trainer loads every tensor whose name and shape match
        (so a wider filter bank starts fresh on pretrained windows).
    loss : {"siamese", "fmap_supervised", "fmap_unsupervised"}
        ``siamese``: the paper's eq. 24–25 (``training.train``). The ``fmap_*``
        losses train through the functional-map layer
        (``training.fmap_layer``, ``training.train_fmap``): supervised, the
        distance to the ground-truth map; unsupervised, bijectivity,
        orthogonality and the coupling with the soft point map.
    fmap_k : int
        Eigenpairs of the functional-map layer.
    fmap_lambda : float
        Weight of its Laplacian-commutativity (resolvent) mask.
    w_bij, w_orth, w_couple : float
        Weights of the unsupervised terms.
    coupling_tau : float
        Softmax temperature of the soft point map (unit-normalised features).
    coupling_rows : int
        Vertices of shape 2 sampled per update for the coupling term.
    augment_copies : int
        Robustness variants of every training shape
        (``training.augment``: decimation to 2K–4.5K vertices, noise, holes,
        plane cuts, each with the source's ground truth); 0 = none.
    optimizer : {"adadelta", "adam"}
    """

    model: str = "lscnn2"
    spectral: SpectralSettings = field(default_factory=SpectralSettings)
    q: int = 16
    p: int = 16
    k_out: int = 32
    window_m: int = 32
    window_sigma: float = 400.0
    window_sigma_max: float | None = None
    pointwise: bool = False
    mu: float = 0.9
    margin: float = 1.0
    n_pairs: int | None = 2048
    updates: int = 3000
    lr: float = 1.0
    rho: float = 0.95
    eps: float = 1e-6
    lr_anneal_start: int | None = None
    lr_anneal_to: float = 0.0
    mirror_weight: float = 0.0
    mirror_min_dist: float = 0.1
    stretch: float = 0.0
    stretch_copies: int = 0
    orientation_scales: int = 0
    orientation_smooth: int = 60
    train_collections: tuple[str, ...] = ("faust",)
    val_collection: str = "faust"
    val_every: int = 250
    val_points: int = 1000
    seed: int = 0
    init_from: str | None = None
    loss: str = "siamese"
    fmap_k: int = 50
    fmap_lambda: float = 1e-3
    w_bij: float = 1.0
    w_orth: float = 1.0
    w_couple: float = 1.0
    coupling_tau: float = 0.07
    coupling_rows: int = 1000
    augment_copies: int = 0
    optimizer: str = "adadelta"
    name: str = "fast"

    def __post_init__(self) -> None:
        if (
            self.stretch < 0
            or self.stretch_copies < 0
            or (self.stretch > 0) != (self.stretch_copies > 0)
        ):
            raise ValueError(
                "expected stretch > 0 with stretch_copies >= 1, or both 0, got "
                f"stretch={self.stretch}, stretch_copies={self.stretch_copies}"
            )

        if self.loss not in LOSSES:
            raise ValueError(f"expected loss in {LOSSES}, got {self.loss!r}")
        if self.optimizer not in ("adadelta", "adam"):
            raise ValueError(f"expected optimizer adadelta or adam, got {self.optimizer!r}")
        if self.loss != "siamese" and not 2 <= self.fmap_k <= self.spectral.k:
            raise ValueError(f"expected 2 <= fmap_k <= K = {self.spectral.k}, got {self.fmap_k}")
        orientation_channels(self.orientation_scales)  # raises on 1 or < 0
        if self.orientation_scales and not 1 <= self.orientation_smooth <= self.spectral.k:
            raise ValueError(
                f"expected 1 <= orientation_smooth <= K = {self.spectral.k}, "
                f"got {self.orientation_smooth}"
            )

    @property
    def m(self) -> int:
        """M, the number of geometry vectors."""
        return self.spectral.bspline_m

    @property
    def n_orientation(self) -> int:
        """Number of orientation channels (0 for the paper's input)."""
        return orientation_channels(self.orientation_scales)

    @property
    def n_inputs(self) -> int:
        """Input width: M geometry vectors, then the orientation channels."""
        return self.m + self.n_orientation

    def lr_at(self, step: int) -> float:
        """Learning rate of update ``step`` (0-based)."""
        start = self.lr_anneal_start
        if start is None or step < start or self.updates <= start:
            return self.lr
        t = min(1.0, (step - start) / (self.updates - start))
        low = self.lr * self.lr_anneal_to
        return low + 0.5 * (self.lr - low) * (1.0 + math.cos(math.pi * t))

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["spectral"] = self.spectral.to_dict()
        d["train_collections"] = list(self.train_collections)
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TrainConfig:
        kw = dict(d)
        kw["spectral"] = SpectralSettings.from_dict(kw["spectral"])
        kw["train_collections"] = tuple(kw["train_collections"])
        return cls(**kw)


def _anneal16k(name: str, **change: Any) -> TrainConfig:
    """μ = 0.98, 24000 updates, the learning rate annealed from update 16000,
    with one ``change``: the schedule every 24000-update variant shares."""
    return TrainConfig(name=name, mu=0.98, updates=24000, lr_anneal_start=16000, **change)


def _stretch36k(name: str, **change: Any) -> TrainConfig:
    """μ = 0.98, 36000 updates annealed from 24000, two copies of every training
    shape stretched by up to 15%: the schedule the stretched variants share."""
    return TrainConfig(
        name=name,
        mu=0.98,
        updates=36000,
        lr_anneal_start=24000,
        stretch=0.15,
        stretch_copies=2,
        **change,
    )


def _fmap(name: str, **change: Any) -> TrainConfig:
    """The LSCNN2 of ``lscnn2_oriented`` (σ = 1600, six orientation scales) with a
    64-channel filter bank, trained through the functional-map layer on FAUST_r and
    SCAPE_r with one robustness variant per shape, Adam, starting from the shipped
    model's input layer and windows."""
    base: dict[str, Any] = dict(
        name=name,
        q=64,
        window_sigma=1600.0,
        orientation_scales=6,
        train_collections=("faust_r", "scape_r"),
        val_collection="faust_r",
        fmap_k=50,
        optimizer="adam",
        lr=1e-3,
        updates=6000,
        val_every=250,
        augment_copies=1,
        init_from="models/checkpoints/lscnn2_oriented.pt",
    )
    base.update(change)
    return TrainConfig(**base)


NAMED_CONFIGS: dict[str, TrainConfig] = {
    "paper": TrainConfig(name="paper", k_out=300, n_pairs=None, updates=25000, val_every=1000),
    "fast": TrainConfig(name="fast"),
    "fast_mu0.98_6k": TrainConfig(name="fast_mu0.98_6k", mu=0.98, updates=6000),
    "fast_mu0.98_24k": TrainConfig(name="fast_mu0.98_24k", mu=0.98, updates=24000),
    "fast_mu0.98_36k_anneal24k": TrainConfig(
        name="fast_mu0.98_36k_anneal24k", mu=0.98, updates=36000, lr_anneal_start=24000
    ),
    "fast_stretch0.15x2_mu0.98_36k_anneal24k": _stretch36k(
        "fast_stretch0.15x2_mu0.98_36k_anneal24k"
    ),
    "fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k": _stretch36k(
        "fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k", window_sigma=1600.0
    ),
    "fast_stretch0.15x2_allpass_mu0.98_36k_anneal24k": _stretch36k(
        "fast_stretch0.15x2_allpass_mu0.98_36k_anneal24k", window_sigma=100000.0
    ),
    "fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k_seed1": _stretch36k(
        "fast_stretch0.15x2_s1600_mu0.98_36k_anneal24k_seed1", window_sigma=1600.0, seed=1
    ),
    "fast_stretch0.15x2_s1600_orient6_mu0.98_36k_anneal24k": _stretch36k(
        "fast_stretch0.15x2_s1600_orient6_mu0.98_36k_anneal24k",
        window_sigma=1600.0,
        orientation_scales=6,
    ),
    "fast_p32_mu0.98_24k_anneal16k": _anneal16k("fast_p32_mu0.98_24k_anneal16k", p=32),
    "fast_s1600_mu0.98_24k_anneal16k": _anneal16k(
        "fast_s1600_mu0.98_24k_anneal16k", window_sigma=1600.0
    ),
    "fast_ms400-1600_mu0.98_24k_anneal16k": _anneal16k(
        "fast_ms400-1600_mu0.98_24k_anneal16k", window_sigma=400.0, window_sigma_max=1600.0
    ),
    "fast_pw_mu0.98_24k_anneal16k": _anneal16k("fast_pw_mu0.98_24k_anneal16k", pointwise=True),
    "fmap_supervised": _fmap(
        "fmap_supervised", loss="fmap_supervised", updates=5000, lr_anneal_start=3000
    ),
    "fmap_unsupervised": _fmap(
        "fmap_unsupervised", loss="fmap_unsupervised", updates=1200, lr_anneal_start=800
    ),
    "fmap_supervised_faust_r": _fmap(
        "fmap_supervised_faust_r",
        loss="fmap_supervised",
        updates=7000,
        lr_anneal_start=4500,
        train_collections=("faust_r",),
    ),
    "fmap_tiny": _fmap(
        "fmap_tiny",
        loss="fmap_supervised",
        q=8,
        k_out=8,
        fmap_k=10,
        updates=4,
        val_every=2,
        init_from=None,
        augment_copies=0,
        orientation_scales=3,
        orientation_smooth=30,
    ),
    "tiny": TrainConfig(name="tiny", k_out=8, n_pairs=256, updates=6, val_every=3, val_points=100),
}


def named_config(name: str, /, **overrides: Any) -> TrainConfig:
    """A named configuration with fields overridden."""
    if name not in NAMED_CONFIGS:
        raise ValueError(f"expected a config in {sorted(NAMED_CONFIGS)}, got {name!r}")
    return replace(NAMED_CONFIGS[name], **overrides)
