"""Training side: torch twins of the core's maths, the loss, and a smoke run
with checkpoint/resume on synthetic shapes (no benchmark data needed)."""

from __future__ import annotations

import itertools
import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from conftest import bumpy, needs_data  # noqa: E402

from lscnn.bspline import bspline_basis  # noqa: E402
from lscnn.spectrum import SpectralSettings, SpectralShape  # noqa: E402
from lscnn.training.config import NAMED_CONFIGS, TrainConfig, named_config  # noqa: E402
from lscnn.training.data import Item, ShapeRef  # noqa: E402
from lscnn.training.models import BSplineBasis, build_model, wft_torch  # noqa: E402
from lscnn.training.train import siamese_loss, train  # noqa: E402
from lscnn.wft import wft  # noqa: E402


def test_torch_wft_matches_numpy_wft():
    """float64: agreement to 1e-10 relative; float32 (as trained): 1e-4."""
    s = SpectralShape(bumpy(3), SpectralSettings(k=60))
    rng = np.random.default_rng(0)
    f = rng.normal(size=(s.shape.n_vertices, 5))
    windows = rng.uniform(size=(5, 60))
    pts = rng.choice(s.shape.n_vertices, 50, replace=False)
    ref = wft(f, s.evecs, s.mass, windows, k_out=12, points=pts)
    for dtype, tol in ((torch.float64, 1e-10), (torch.float32, 1e-4)):
        got = wft_torch(
            torch.tensor(f, dtype=dtype),
            torch.tensor(s.evecs, dtype=dtype),
            torch.tensor(s.mass, dtype=dtype),
            torch.tensor(windows, dtype=dtype),
            12,
            torch.tensor(pts),
        ).numpy()
        assert np.abs(got - ref).max() < tol * np.abs(ref).max(), dtype


def test_torch_bspline_matches_scipy():
    """Knots are float32 constants in the graph: agreement to 5e-6 (measured
    1.2e-6 with float64 inputs, 4.9e-6 with float32 inputs)."""
    x = np.concatenate([np.linspace(-10, 4600, 3001), [0.0, 4500.0]])
    ref = bspline_basis(x, 32, (0.0, 4500.0))
    basis = BSplineBasis(32, (0.0, 4500.0))
    got = basis(torch.tensor(x, dtype=torch.float64)).numpy()
    np.testing.assert_allclose(got, ref, atol=5e-6)
    got32 = basis(torch.tensor(x, dtype=torch.float32)).numpy()
    np.testing.assert_allclose(got32, ref, atol=1e-5)
    assert np.all(got[(x < 0) | (x > 4500)] == 0)


def test_siamese_loss_is_eq_24_25():
    f = torch.tensor([[0.0, 0.0], [1.0, 0.0]])
    pos = torch.tensor([[0.0, 1.0], [1.0, 0.0]])  # squared distances 1, 0
    neg = torch.tensor([[0.5, 0.0], [1.0, 3.0]])  # squared distances 0.25, 9
    loss, lp, ln = siamese_loss(f, pos, neg, mu=0.25, margin=1.0)
    assert float(lp) == pytest.approx(0.5)
    assert float(ln) == pytest.approx((0.75 + 0.0) / 2)
    assert float(loss) == pytest.approx(0.75 * 0.5 + 0.25 * 0.375)


def test_lscnn2_initial_windows_are_lscnn1_gaussian():
    cfg = named_config("fast", model="lscnn2")
    m2, m1 = build_model(cfg), build_model(replace(cfg, model="lscnn1"))
    ev = torch.linspace(0, 4400, 300)
    g2, g1 = m2.windows(ev).detach(), m1.windows(ev)
    assert torch.abs(g2 - g1).max() < 0.02


SHIPPED = sorted(
    (Path(__file__).resolve().parents[2] / "lscnn" / "models" / "checkpoints").glob("*.pt")
)


@pytest.mark.parametrize("checkpoint", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_every_shipped_checkpoint_loads_into_its_config_and_model(checkpoint):
    """The stored config is exactly the named config of the model's own name (in the
    checkpoint and in the ONNX file), and the weights fit the model."""
    from lscnn.registry import OnnxDescriptor

    ck = torch.load(checkpoint, map_location="cpu", weights_only=False)
    cfg = TrainConfig.from_dict(ck["config"])
    assert cfg.name == checkpoint.stem
    assert cfg.to_dict() == NAMED_CONFIGS[cfg.name].to_dict()
    exported = OnnxDescriptor(checkpoint.parents[1] / f"{checkpoint.stem}.onnx")
    assert TrainConfig.from_dict(exported.metadata["config"]) == NAMED_CONFIGS[cfg.name]
    build_model(cfg).load_state_dict(ck["state_dict"], strict=True)


def test_lscnn2_single_sigma_init_is_the_one_window_fit_tiled():
    """Bit for bit the initial windows of the shipped LSCNN2 runs: one least-squares fit
    of the Gaussian, the same in every channel."""
    cfg = named_config("fast", model="lscnn2")
    grid = np.linspace(*cfg.spectral.bspline_interval, 2000)
    beta = bspline_basis(grid, cfg.window_m, cfg.spectral.bspline_interval)
    coef = np.linalg.lstsq(beta, np.exp(-(grid**2) / (2 * cfg.window_sigma**2)), rcond=None)[0]
    want = torch.tensor(np.tile(coef, (cfg.p, 1)), dtype=torch.float32)
    assert torch.equal(build_model(cfg).window_coef.data, want)


def test_named_configs_roundtrip():
    for cfg in NAMED_CONFIGS.values():
        assert TrainConfig.from_dict(cfg.to_dict()) == cfg


def _deformed_items(
    base, n: int, k: int, seed: int, collection: str, t2v_sym: np.ndarray | None = None
) -> list[Item]:
    """``n`` smooth random deformations of ``base``, sharing its mesh, so vertex i
    corresponds to vertex i."""
    from lscnn.shape import Shape

    items = []
    for i in range(n):
        rng = np.random.default_rng(seed + i)
        v = base.vertices * (1.0 + 0.05 * np.sin(base.vertices @ rng.normal(size=(3, 1))))
        sh = SpectralShape(Shape(v, base.faces), SpectralSettings(k=k))
        ref = ShapeRef(collection, f"tr_reg_{i:03d}", Path("synthetic"))
        idx = np.arange(base.n_vertices)
        items.append(Item(ref, sh.shape, sh.spectrum, sh.geometry_vectors, idx, t2v_sym))
    return items


def _synthetic_items(n: int, k: int) -> list[Item]:
    """Bumpy spheres in different random 'poses' sharing one mesh."""
    return _deformed_items(bumpy(3, seed=0), n, k, 100, "faust")


def test_smoke_training_improves_and_resumes_identically(tmp_path):
    cfg = named_config(
        "tiny", model="lscnn2", spectral=SpectralSettings(k=40), updates=6, val_every=3
    )
    items = _synthetic_items(4, 40)
    data = (items[:3], items[3:] + items[:1])
    full = train(cfg, tmp_path / "full", items=data, progress=False)
    assert full["steps"] == 6 and len(full["history"]) == 2
    ck = torch.load(tmp_path / "full" / "last.pt", weights_only=False)
    assert TrainConfig.from_dict(ck["config"]) == cfg and ck["step"] == 6
    assert (tmp_path / "full" / "best.pt").exists()
    # stop at 3, extend to 6 in a new directory: the same weights as the straight run
    half = replace(cfg, updates=3, name="tiny_half")
    train(half, tmp_path / "half", items=data, progress=False)
    extended = train(
        cfg, tmp_path / "ext", items=data, progress=False, resume=tmp_path / "half" / "last.pt"
    )
    resumed = torch.load(tmp_path / "ext" / "last.pt", weights_only=False)
    for key, value in ck["state_dict"].items():
        torch.testing.assert_close(resumed["state_dict"][key], value, rtol=0, atol=1e-6)
    assert TrainConfig.from_dict(resumed["config"]) == cfg
    assert [h["step"] for h in extended["history"]] == [3, 6]
    log_steps = [json.loads(x)["step"] for x in (tmp_path / "ext" / "train_log.jsonl").open()]
    assert log_steps == [3, 6] and (tmp_path / "ext" / "best.pt").exists()
    refused = [
        (replace(cfg, mu=0.5), "half", "another config"),
        (replace(cfg, mu=0.5), "full", "another config"),
        (replace(cfg, updates=2), "full", "beyond updates"),
    ]
    for bad, run, message in refused:
        ck_path = tmp_path / run / "last.pt"
        with pytest.raises(ValueError, match=message):
            train(bad, tmp_path / "x", items=data, progress=False, resume=ck_path)


def test_lr_annealing_extends_a_run_exactly_and_only_forward(tmp_path):
    cfg = named_config(
        "tiny", model="lscnn2", spectral=SpectralSettings(k=40), updates=6, val_every=3
    )
    annealed = replace(cfg, lr_anneal_start=3, lr_anneal_to=0.1, name="tiny_anneal")
    lrs = [annealed.lr_at(s) for s in range(8)]
    assert lrs[:4] == [cfg.lr] * 4 and lrs[6] == pytest.approx(0.1 * cfg.lr) == lrs[7]
    assert lrs[4] == pytest.approx(cfg.lr * (0.1 + 0.9 * 0.5 * (1 + np.cos(np.pi / 3))))
    assert all(a > b for a, b in itertools.pairwise(lrs[3:7]))
    assert [cfg.lr_at(s) for s in range(8)] == [cfg.lr] * 8
    items = _synthetic_items(4, 40)
    data = (items[:3], items[3:] + items[:1])
    straight = train(annealed, tmp_path / "straight", items=data, progress=False)
    train(replace(cfg, updates=3), tmp_path / "half", items=data, progress=False)
    ext = train(
        annealed, tmp_path / "ext", items=data, progress=False, resume=tmp_path / "half/last.pt"
    )
    a = torch.load(tmp_path / "straight" / "last.pt", weights_only=False)["state_dict"]
    b = torch.load(tmp_path / "ext" / "last.pt", weights_only=False)["state_dict"]
    for key, value in a.items():
        torch.testing.assert_close(b[key], value, rtol=0, atol=1e-6)
    assert (
        ext["history"][-1]["val_acc_r005_euclid"] == straight["history"][-1]["val_acc_r005_euclid"]
    )
    # the annealed run differs from the constant one, and no earlier update may change
    const = torch.load(tmp_path / "half" / "last.pt", weights_only=False)
    assert const["step"] == 3
    train(cfg, tmp_path / "const", items=data, progress=False, resume=tmp_path / "half/last.pt")
    c = torch.load(tmp_path / "const" / "last.pt", weights_only=False)["state_dict"]
    assert any(not torch.equal(c[k], a[k]) for k in a)
    early = replace(annealed, lr_anneal_start=1)  # changes update 2
    with pytest.raises(ValueError, match="learning rate of the 3 updates"):
        train(early, tmp_path / "x", items=data, progress=False, resume=tmp_path / "half/last.pt")


def test_smoke_training_on_benchmark_data(tmp_path):
    """CI's smoke run on real FAUST/FAUST_r shapes (a few of each split, K = 40, so a clean
    clone needs no long preprocessing); skips without ../shared/data."""
    needs_data("FAUST", "off", "tr_reg_000.off")
    from lscnn.training.data import load_items, split

    cfg = named_config(
        "tiny",
        model="lscnn2",
        spectral=SpectralSettings(k=40),
        updates=4,
        val_every=2,
        train_collections=("faust", "faust_r"),
    )
    cache = tmp_path / "cache"
    train_items = load_items(
        split("faust", "train")[:2] + split("faust_r", "train")[:2], cfg.spectral, cache
    )
    val_items = load_items(split("faust", "val")[:2], cfg.spectral, cache)
    summary = train(cfg, tmp_path / "run", items=(train_items, val_items), progress=False)
    assert summary["steps"] == 4
    assert 0.0 <= summary["best_val_acc_r005_euclid"] <= 1.0


def test_cli_overrides_are_typed_and_checked():
    from lscnn.training.train import main, make_parser, parse_overrides

    got = parse_overrides(["k_out=64", "n_pairs=none", "mu=0.95", "name=fast_mu0.95"])
    assert got == {"k_out": 64, "n_pairs": None, "mu": 0.95, "name": "fast_mu0.95"}
    cfg = named_config("fast", **got)
    assert (cfg.k_out, cfg.n_pairs, cfg.mu, cfg.name) == (64, None, 0.95, "fast_mu0.95")
    for bad in ("k_out", "nope=1", "spectral=x", "k_out=abc"):
        with pytest.raises(ValueError):
            parse_overrides([bad])
    with pytest.raises(SystemExit):  # the CLI reports it as a usage error
        main(["--config", "tiny", "--out", "x", "--set", "nope=1"])
    with pytest.raises(SystemExit):  # so is a config the dataclass refuses
        main(["--config", "tiny", "--out", "x", "--set", "stretch=0.1"])
    args = make_parser().parse_args(["--set", "stretch=0.1", "--set", "stretch_copies=2", "mu=1"])
    assert args.set == ["stretch=0.1", "stretch_copies=2", "mu=1"]


def test_cli_resume_may_only_extend(tmp_path):
    from lscnn.training.train import main

    ck = tmp_path / "last.pt"
    torch.save({"config": named_config("tiny").to_dict()}, ck)
    for extra in (["--set", "mu=0.5"], ["--set", "updates=9", "k_out=4"], ["--seed", "3"]):
        with pytest.raises(SystemExit):
            main(["--resume", str(ck), *extra])


def test_results_table_names_each_rows_config():
    from lscnn.training.plots import table

    row = {"acc_r005": 0.4, "acc_r0025": 0.2, "mean_geodesic_error": 0.25, "cmc1": 0.05}
    row |= {"cmc10": 0.3, "eer": 0.03, "flip_share": 0.2}
    rep = {
        "test": "faust",
        "tag": "faust_faust_r-trained",
        "methods": {"hks": {"k": 100, "q": 16}, "lscnn2": {"config": "fast_mu0.98_6k"}},
        "results": {"hks": row, "lscnn2": row},
    }
    lines = table([rep]).splitlines()
    assert lines[0].split("|")[4].strip() == "config"
    assert "| - | faust | hks | K = 100 | 0.400 |" in lines[2]
    assert "| faust_faust_r | faust | lscnn2 | fast_mu0.98_6k | 0.400 |" in lines[3]
    assert lines[3].rstrip().endswith("| 0.600 |")  # mirror allowed = acc + flips


def _mirrored_items(n: int, k: int) -> list[Item]:
    """Deformed copies of a mirror-symmetric mesh, with its reflection as ``t2v_sym``."""
    from conftest import mirror_symmetric, reflection_permutation

    base = mirror_symmetric(3)
    return _deformed_items(base, n, k, 200, "faust_r", reflection_permutation(base))


def test_init_from_starts_from_the_checkpoints_weights(tmp_path):
    cfg = named_config(
        "tiny", model="lscnn2", spectral=SpectralSettings(k=40), updates=3, val_every=3
    )
    items = _synthetic_items(3, 40)
    data = (items[:2], items[1:])
    train(cfg, tmp_path / "a", items=data, progress=False)
    src = torch.load(tmp_path / "a" / "last.pt", weights_only=False)["state_dict"]
    frozen = replace(cfg, lr=0.0, init_from=str(tmp_path / "a" / "last.pt"))
    train(frozen, tmp_path / "b", items=data, progress=False)
    ck = torch.load(tmp_path / "b" / "last.pt", weights_only=False)
    assert TrainConfig.from_dict(ck["config"]).init_from == str(tmp_path / "a" / "last.pt")
    for key, value in src.items():
        torch.testing.assert_close(ck["state_dict"][key], value, rtol=0, atol=0)
    fresh = train(replace(cfg, lr=0.0), tmp_path / "c", items=data, progress=False)
    assert fresh["steps"] == 3
    c = torch.load(tmp_path / "c" / "last.pt", weights_only=False)["state_dict"]
    assert any(not torch.equal(c[k], src[k]) for k in src)
    with pytest.raises(ValueError, match="expected the same"):
        train(replace(frozen, p=8), tmp_path / "d", items=data, progress=False)


def test_stretch_is_a_bounded_anisotropic_scaling_about_the_centroid():
    from lscnn.training.data import stretch_vertices

    v = np.random.default_rng(1).normal(size=(200, 3))
    for seed in range(20):
        w = stretch_vertices(v, 0.2, np.random.default_rng(seed))
        assert np.allclose(w.mean(axis=0), v.mean(axis=0))
        lin, *_ = np.linalg.lstsq(v - v.mean(axis=0), w - w.mean(axis=0), rcond=None)
        sv = np.linalg.svd(lin, compute_uv=False)
        assert np.all(sv <= 1.2 + 1e-9) and np.all(sv >= 1 / 1.2 - 1e-9)
        assert np.allclose(lin, lin.T)  # a pure stretch: no rotation
        assert sv.max() / sv.min() > 1.001
    assert np.array_equal(
        stretch_vertices(v, 0.2, np.random.default_rng(3)),
        stretch_vertices(v, 0.2, np.random.default_rng(3)),
    )
    with pytest.raises(ValueError, match="stretch amount > 0"):
        stretch_vertices(v, 0.0, np.random.default_rng(0))


@pytest.mark.parametrize("stretch, copies", [(0.1, 0), (0.0, 2), (-0.1, 1), (0.1, -1)])
def test_stretch_config_is_validated(stretch, copies):
    with pytest.raises(ValueError, match="stretch > 0 with stretch_copies >= 1"):
        TrainConfig(stretch=stretch, stretch_copies=copies)


def test_stretched_copies_keep_the_ground_truth_and_are_cached(tmp_path):
    from lscnn.training.data import stretched_items

    items = _synthetic_items(2, 20)
    settings = SpectralSettings(k=20)
    cache = tmp_path / "cache"
    copies = stretched_items(items, 2, 0.15, settings, cache_dir=cache, progress=False)
    assert [c.ref.name for c in copies] == [
        "tr_reg_000~s0", "tr_reg_000~s1", "tr_reg_001~s0", "tr_reg_001~s1"
    ]  # fmt: skip
    for c, src in zip(copies, [it for it in items for _ in range(2)], strict=True):
        assert np.array_equal(c.t2v, src.t2v) and np.array_equal(c.shape.faces, src.shape.faces)
        assert np.abs(c.shape.vertices - src.shape.vertices).max() > 1e-3
        assert not np.array_equal(c.spectrum.evals, src.spectrum.evals)
    files = sorted(cache.rglob("*"))
    again = stretched_items(items, 2, 0.15, settings, cache_dir=cache, progress=False)
    assert sorted(cache.rglob("*")) == files
    for a, b in zip(copies, again, strict=True):
        assert np.array_equal(a.spectrum.evecs, b.spectrum.evecs)


def test_training_with_stretched_copies_samples_them(tmp_path):
    cfg = named_config(
        "tiny",
        model="nn1",
        spectral=SpectralSettings(k=20),
        updates=4,
        val_every=2,
        stretch=0.15,
        stretch_copies=1,
    )
    items = _synthetic_items(4, 20)
    train(cfg, tmp_path / "run", items=(items[:2], items[2:]), progress=False, cache_dir=tmp_path)
    ck = torch.load(tmp_path / "run" / "last.pt", weights_only=False)
    assert ck["train_shapes"] == [
        "faust/tr_reg_000", "faust/tr_reg_001", "faust/tr_reg_000~s0", "faust/tr_reg_001~s0"
    ]  # fmt: skip
    assert TrainConfig.from_dict(ck["config"]) == cfg
