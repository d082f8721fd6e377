"""The functional-map layer against facts, and a smoke run of the trainer through it."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from conftest import bumpy  # noqa: E402
from test_training import _synthetic_items  # noqa: E402

from lscnn.spectrum import SpectralSettings, SpectralShape  # noqa: E402
from lscnn.training.config import TrainConfig, named_config  # noqa: E402
from lscnn.training.fmap_layer import (  # noqa: E402
    bijectivity_loss,
    coupling_loss,
    fmap_layer,
    gt_fmap,
    orthogonality_loss,
    resolvent_mask,
)
from lscnn.training.train_fmap import train_fmap  # noqa: E402

T = torch.float64


def _orthogonal(k: int, seed: int) -> np.ndarray:
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(k, k)))
    return q


def test_layer_recovers_a_map_that_its_descriptors_determine():
    """λ = ε = 0 and Q ≥ k descriptors with A_2 = C A_1: the layer returns C."""
    k, q = 12, 40
    c = _orthogonal(k, 0)
    a1 = np.random.default_rng(1).normal(size=(k, q))
    ev = torch.linspace(0, 5, k, dtype=T)
    got = fmap_layer(torch.tensor(a1), torch.tensor(c @ a1), ev, ev, lam=0.0, eps=0.0)
    np.testing.assert_allclose(got.numpy(), c, atol=1e-8)


def test_mask_vanishes_on_equal_eigenvalues_and_pulls_toward_commuting_maps():
    ev1 = torch.tensor([0.0, 1.0, 2.0, 7.0], dtype=T)
    mask = resolvent_mask(ev1, ev1)
    assert torch.all(torch.diagonal(mask) == 0) and torch.all(mask + torch.eye(4, dtype=T) > 0)
    # few descriptors (Q < k): the mask decides; a large λ gives a diagonal map
    a1 = torch.tensor(np.random.default_rng(2).normal(size=(4, 2)))
    c = fmap_layer(a1, a1, ev1, ev1, lam=1e3)
    off = c - torch.diag(torch.diagonal(c))
    assert off.abs().max() < 1e-2 * torch.diagonal(c).abs().max()


def test_layer_is_invariant_to_the_descriptors_scale():
    k, q = 8, 5
    rng = np.random.default_rng(3)
    a1, a2 = torch.tensor(rng.normal(size=(k, q))), torch.tensor(rng.normal(size=(k, q)))
    ev = torch.linspace(0, 3, k, dtype=T)
    c = fmap_layer(a1, a2, ev, ev, 0.1)
    torch.testing.assert_close(fmap_layer(1e3 * a1, 1e3 * a2, ev, ev, 0.1), c)


def test_gt_fmap_of_a_reordered_mesh_is_the_identity():
    """Shape 2 is shape 1 with its vertices permuted: same eigenvectors, permuted rows."""
    s = SpectralShape(bumpy(3), SpectralSettings(k=30))
    perm = np.random.default_rng(4).permutation(s.shape.n_vertices)
    evecs2 = s.evecs[perm]  # vertex i of shape 2 is vertex perm[i] of shape 1
    v2 = np.arange(len(perm))
    c_12 = gt_fmap(s.evecs, evecs2, perm, v2, 20)
    np.testing.assert_allclose(c_12, np.eye(20), atol=1e-5)
    with pytest.raises(ValueError, match="at least k"):
        gt_fmap(s.evecs, evecs2, perm[:10], v2[:10], 20)


def test_unsupervised_terms_vanish_on_a_true_map():
    """An orthogonal C with its inverse, and features equal on both shapes of one
    mesh with a sharp softmax: bijectivity, orthogonality and coupling ~ 0."""
    s = SpectralShape(bumpy(2), SpectralSettings(k=20))
    evecs = torch.tensor(s.evecs, dtype=T)
    c = torch.tensor(_orthogonal(10, 5))
    assert bijectivity_loss(c, c.T) < 1e-20 and orthogonality_loss(c) < 1e-20
    feats = torch.eye(s.shape.n_vertices, dtype=T)  # one-hot: the soft map is the identity
    eye = torch.eye(10, dtype=T)
    mass = torch.tensor(s.mass, dtype=T)
    assert coupling_loss(eye, feats, feats, evecs, evecs, mass, tau=0.01) < 1e-12
    assert coupling_loss(c, feats, feats, evecs, evecs, mass, tau=0.01) > 1.0


@pytest.mark.parametrize("loss", ["fmap_supervised", "fmap_unsupervised"])
def test_smoke_fmap_training_runs_resumes_and_checkpoints(tmp_path, loss):
    cfg = replace(named_config("fmap_tiny"), loss=loss, spectral=SpectralSettings(k=40))
    items = _synthetic_items(4, 40)
    data = ({"faust": items[:3]}, {"faust": items[2:]})
    full = train_fmap(cfg, tmp_path / "full", items=data, progress=False)
    assert full["steps"] == cfg.updates and np.isfinite(full["best_val_err"])
    ck = torch.load(tmp_path / "full" / "last.pt", weights_only=False)
    assert TrainConfig.from_dict(ck["config"]) == cfg and (tmp_path / "full" / "best.pt").exists()
    rows = [json.loads(x) for x in (tmp_path / "full" / "train_log.jsonl").open()]
    assert [r["step"] for r in rows] == [2, 4] and all(np.isfinite(r["loss"]) for r in rows)
    with pytest.raises(ValueError, match="another config"):
        train_fmap(replace(cfg, fmap_k=12), tmp_path / "x", items=data, progress=False,
                   resume=tmp_path / "full" / "last.pt")  # fmt: skip


def test_supervised_training_lowers_the_validation_error(tmp_path):
    """Real learning on synthetic shapes: 40 updates halve nothing by chance."""
    cfg = replace(named_config("fmap_tiny"), spectral=SpectralSettings(k=40), updates=40,
                  val_every=20, lr=1e-2)  # fmt: skip
    items = _synthetic_items(5, 40)
    data = ({"faust": items[:4]}, {"faust": items[3:]})
    hist = train_fmap(cfg, tmp_path / "r", items=data, progress=False)["history"]
    first = train_fmap(replace(cfg, updates=1, val_every=1, name="one"), tmp_path / "one",
                       items=data, progress=False)["history"][0]  # fmt: skip
    assert hist[-1]["val_err"] < first["val_err"]


def test_configs_refuse_unknown_losses():
    with pytest.raises(ValueError, match="expected loss"):
        named_config("fmap_tiny", loss="triplet")
    with pytest.raises(ValueError, match="fmap_k"):
        named_config("fmap_tiny", fmap_k=1000)
    with pytest.raises(ValueError, match="augment_noise"):
        named_config("fmap_tiny", augment_noise=1.5)
    with pytest.raises(ValueError, match="augment_noise_max"):
        named_config("fmap_tiny", augment_noise_max=0.05)
    with pytest.raises(ValueError, match="augment_cut_min"):
        named_config("fmap_tiny", augment_cut_min=0.99)


def test_cut_variants_keep_the_share_of_vertices_asked_for():
    """``p_cut`` and ``cut_min`` reach the plane cut: the share of the sphere's vertices
    a variant keeps (its ground truth is -1 on the rest) lies in [cut_min, 0.95] up to
    the decimation's granularity, and without cuts every vertex is kept."""
    import types
    from pathlib import Path

    import trimesh

    from lscnn.shape import Shape
    from lscnn.training.augment import variant
    from lscnn.training.data import ShapeRef

    sphere = trimesh.creation.icosphere(subdivisions=5)  # 10242 vertices
    item = types.SimpleNamespace(
        ref=ShapeRef("test", "sphere", Path("sphere.off")),
        shape=Shape(np.asarray(sphere.vertices), np.asarray(sphere.faces)),
    )

    def kept(copy, **kw):
        return float(np.mean(variant(item, copy, 0, p_noise=0.0, **kw)[1] >= 0))

    deep = [kept(c, p_cut=1.0, cut_min=0.6) for c in range(4)]
    shallow = [kept(c, p_cut=1.0, cut_min=0.9) for c in range(4)]
    assert all(0.57 <= s <= 0.97 for s in deep), deep
    assert min(deep) < 0.8, deep  # below the default range (0.8-0.95)
    assert all(0.87 <= s <= 0.97 for s in shallow), shallow
    assert kept(0, p_cut=0.0) == 1.0


def test_gt_fmap_stays_bounded_when_shape_1_is_partial():
    """Half of shape 1 cut away: shape 2's functions on the missing half have no
    correspondence; the cut singular values keep the map's entries O(1)."""
    s = SpectralShape(bumpy(3), SpectralSettings(k=40))
    keep = np.flatnonzero(s.shape.vertices[:, 0] > 0)
    c_12 = gt_fmap(s.evecs, s.evecs, keep, keep, 30)
    assert np.abs(c_12).max() < 1.5
    full = gt_fmap(
        s.evecs, s.evecs, np.arange(s.shape.n_vertices), np.arange(s.shape.n_vertices), 30
    )
    np.testing.assert_allclose(full, np.eye(30), atol=1e-5)
