"""One training configuration dataclass, stored in every checkpoint and in
every exported model, so that export and serving never copy hyperparameters.

Named configurations (``NAMED_CONFIGS``). Each shipped model's is named after it and is
exactly the config stored in its checkpoint and ONNX file (a test checks), so
``--config lscnn2`` retrains ``lscnn2``; the figures behind each choice are in
``benchmarks/results/experiments/README.md``, "Named training configurations":

``paper``
    Sections 5–6 as written: K = 300 eigenpairs, M = 150 geometry vectors,
    P = Q = 16, all K = 300 WFT output frequencies, N positive and N negative
    pairs per update, 250 epochs × 100 updates, Adadelta.
``fast``
    K_out = 32 WFT output frequencies and 2048 vertex pairs per update (the
    WFT's inner products still run over all N vertices), 3000 updates.
``long``
    ``fast`` with μ = 0.98 and 24000 updates.
``osd``
    ``long`` for the OSD on FAUST + FAUST_r.
``nn1``
    NN1 on FAUST + FAUST_r: μ = 0.98, 36000 updates, the Adadelta learning rate
    falling along a half cosine from 1 at update 24000 to 0 at 36000, and two
    copies of every training shape stretched along three random orthogonal axes
    by up to 15% (``stretch``, not in the paper).
``lscnn1``
    The same for LSCNN1, with a flat (all-pass) window, σ = 100000 over
    eigenvalues below 4500 (the paper's Case II).
``lscnn2``
    The same for LSCNN2, with σ = 1600 (its initial window) and seed 1.
``lscnn2_oriented``
    ``lscnn2`` with seed 0 and ``orientation_scales`` = 6: 15 orientation
    channels beside the 150 geometry vectors (not in the paper).
``lscnn2_fmap``, ``lscnn2_fmap_unsupervised``, ``lscnn2_fmap_faust_r``
    ``lscnn2_oriented``'s LSCNN2 with a 64-channel filter bank, trained through
    the functional-map layer (``lscnn.training.train_fmap``) from that model's
    weights: supervised on FAUST_r + SCAPE_r (shipped), unsupervised, and
    supervised on FAUST_r alone (the transfer measurement).
``tiny``, ``fmap_tiny``
    Smoke runs for the tests: a few updates on whatever data there is.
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
    mu, margin : float
        Loss trade-off μ and margin M of eq. 24–25 (the paper gives neither;
        the default μ = 0.9 is the best of a validation sweep); the margin only
        sets the descriptors' scale for the linear models.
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
    stretch, stretch_copies : float, int
        Not in the paper (0 = none). Augment the training
        split with ``stretch_copies`` copies of each shape stretched along
        three random orthogonal axes by factors in
        [1 / (1 + stretch), 1 + stretch] (``lscnn.training.data.stretch_vertices``),
        with the source's ground truth: non-isometric variation of body
        shape, meant for transfer to other subjects (SCAPE_r). The copies'
        spectra are computed once and cached like the benchmark's.
    orientation_scales : int
        Not in the paper (0 = none). With S >= 2, the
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
        ``siamese``: the paper's eq. 24–25 (``lscnn.training.train``). The ``fmap_*``
        losses train through the functional-map layer
        (``lscnn.training.fmap_layer``, ``lscnn.training.train_fmap``): supervised, the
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
        (``lscnn.training.augment``: decimation to 2K–4.5K vertices, noise, holes,
        plane cuts, each with the source's ground truth); 0 = none.
    augment_noise : float
        Probability that a variant gets Gaussian vertex noise.
    augment_noise_max : float
        Largest noise σ of a variant, in percent of √area (drawn from 0.1 to it).
    augment_cut : float
        Probability that a variant is cut by a random plane.
    augment_cut_min : float
        Smallest share of its vertices a cut variant keeps (drawn from it to 0.95).
    optimizer : {"adadelta", "adam"}
    """

    model: str = "lscnn2"
    spectral: SpectralSettings = field(default_factory=SpectralSettings)
    q: int = 16
    p: int = 16
    k_out: int = 32
    window_m: int = 32
    window_sigma: float = 400.0
    mu: float = 0.9
    margin: float = 1.0
    n_pairs: int | None = 2048
    updates: int = 3000
    lr: float = 1.0
    rho: float = 0.95
    eps: float = 1e-6
    lr_anneal_start: int | None = None
    lr_anneal_to: float = 0.0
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
    augment_noise: float = 0.5
    augment_noise_max: float = 0.5
    augment_cut: float = 0.3
    augment_cut_min: float = 0.8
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
        if not 0.0 <= self.augment_noise <= 1.0 or self.augment_noise_max < 0.1:
            raise ValueError(
                "expected 0 <= augment_noise <= 1 and augment_noise_max >= 0.1, got "
                f"augment_noise={self.augment_noise}, augment_noise_max={self.augment_noise_max}"
            )
        if not 0.0 <= self.augment_cut <= 1.0 or not 0.3 <= self.augment_cut_min <= 0.95:
            raise ValueError(
                "expected 0 <= augment_cut <= 1 and 0.3 <= augment_cut_min <= 0.95, got "
                f"augment_cut={self.augment_cut}, augment_cut_min={self.augment_cut_min}"
            )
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
        """The config of ``to_dict``."""
        kw = dict(d)
        kw["spectral"] = SpectralSettings.from_dict(kw["spectral"])
        kw["train_collections"] = tuple(kw["train_collections"])
        return cls(**kw)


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
        init_from="lscnn/models/checkpoints/lscnn2_oriented.pt",
    )
    base.update(change)
    return TrainConfig(**base)


_BOTH = ("faust", "faust_r")  # the training collections of the siamese shipped models

NAMED_CONFIGS: dict[str, TrainConfig] = {
    "paper": TrainConfig(name="paper", k_out=300, n_pairs=None, updates=25000, val_every=1000),
    "fast": TrainConfig(name="fast"),
    "long": TrainConfig(name="long", mu=0.98, updates=24000),
    "osd": TrainConfig(name="osd", model="osd", mu=0.98, updates=24000, train_collections=_BOTH),
    "nn1": _stretch36k("nn1", model="nn1", train_collections=_BOTH),
    "lscnn1": _stretch36k("lscnn1", model="lscnn1", window_sigma=100000.0, train_collections=_BOTH),
    "lscnn2": _stretch36k("lscnn2", window_sigma=1600.0, seed=1, train_collections=_BOTH),
    "lscnn2_oriented": _stretch36k(
        "lscnn2_oriented", window_sigma=1600.0, orientation_scales=6, train_collections=_BOTH
    ),
    "lscnn2_fmap": _fmap(
        "lscnn2_fmap",
        loss="fmap_supervised",
        updates=3000,
        lr_anneal_start=2000,
        augment_cut=0.6,
        augment_cut_min=0.6,
    ),
    "lscnn2_fmap_unsupervised": _fmap(
        "lscnn2_fmap_unsupervised", loss="fmap_unsupervised", updates=1200, lr_anneal_start=800
    ),
    "lscnn2_fmap_faust_r": _fmap(
        "lscnn2_fmap_faust_r",
        loss="fmap_supervised",
        updates=3000,
        lr_anneal_start=2000,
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
