"""Torch vs onnxruntime parity for every model kind, and the registry's refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")
onnx = pytest.importorskip("onnx")

from lscnn.descriptors import geometry_vectors  # noqa: E402
from lscnn.export.export import export  # noqa: E402
from lscnn.export.ship import MODELS, card, fmap_card  # noqa: E402
from lscnn.registry import (  # noqa: E402
    ModelRegistry,
    OnnxDescriptor,
    default_model_dir,
)
from lscnn.spectrum import SpectralSettings, SpectralShape  # noqa: E402
from lscnn.training.config import named_config  # noqa: E402
from lscnn.training.models import build_model  # noqa: E402

KINDS = ("osd", "nn1", "lscnn1", "lscnn2")


def _checkpoint(tmp_path, kind: str, seed: int = 0):
    cfg = named_config("fast", model=kind, seed=seed)
    torch.manual_seed(seed)
    model = build_model(cfg)
    rng = np.random.default_rng(seed)
    model.set_input_stats(rng.uniform(0.5, 2, cfg.m), rng.uniform(0.5, 2, cfg.m))
    if kind == "lscnn2":  # move the windows away from their symmetric start
        with torch.no_grad():
            model.window_coef.add_(0.1 * torch.randn_like(model.window_coef))
    path = tmp_path / f"{kind}.pt"
    torch.save({"config": cfg.to_dict(), "state_dict": model.state_dict(), "step": 0}, path)
    return cfg, model, path


def _inputs(n: int, cfg, seed: int = 0):
    """Inputs at the scale of a unit-area shape: A-orthonormal-sized evecs
    (entries O(1), mass 1/N), eigenvalues spread up to 3400, and geometry
    vectors computed from them by the core."""
    rng = np.random.default_rng(seed)
    k = cfg.spectral.k
    evecs = rng.normal(size=(n, k)).astype(np.float32)
    evecs[:, 0] = 1.0
    evals = np.sort(rng.uniform(0, 3400, k)).astype(np.float32)
    evals[0] = 0.0
    mass = np.full(n, 1.0 / n, np.float32)
    geo = geometry_vectors(evals, evecs, m=cfg.m, interval=cfg.spectral.bspline_interval)
    return geo.astype(np.float32), evecs, evals, mass


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("onnx")
    out = {}
    for kind in KINDS:
        cfg, model, ck = _checkpoint(tmp, kind)
        path = export(ck, tmp / "models" / f"{kind}.onnx", kind)
        out[kind] = (cfg, model, path)
    return out


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("n", [500, 6890, 20000])
def test_torch_onnx_parity(exported, kind, n):
    """Largest |torch - onnxruntime| below 1e-4 of the descriptors' largest
    magnitude (measured: see benchmarks/results/onnx_stage.json)."""
    cfg, model, path = exported[kind]
    geo, evecs, evals, mass = _inputs(n, cfg, seed=n)
    with torch.no_grad():
        ref = model(*(torch.from_numpy(a) for a in (geo, evecs, evals, mass))).numpy()
    got = OnnxDescriptor(path).run(geo, evecs, evals, mass)
    assert got.shape == (n, cfg.q)
    scale = np.abs(ref).max()
    assert scale > 0
    assert np.abs(got - ref).max() < 1e-4 * scale, (np.abs(got - ref).max(), scale)


def test_metadata_is_complete_and_describe_works_on_a_real_shape(exported):
    from conftest import bumpy

    cfg, model, path = exported["lscnn2"]
    m = OnnxDescriptor(path)
    assert (m.name, m.kind, m.dim) == ("lscnn2", "lscnn2", 16)
    assert m.settings == cfg.spectral
    for key in ("config", "training_data", "validation", "weights_sha256", "lscnn_version"):
        assert key in m.metadata
    assert named_config("fast", model="lscnn2").to_dict() == m.metadata["config"]
    shape = SpectralShape(bumpy(4), SpectralSettings())  # K = 300 needs N > 300
    got = m.describe(shape)
    with torch.no_grad():
        ref = model(
            *(
                torch.from_numpy(np.ascontiguousarray(a))
                for a in (shape.geometry_vectors, shape.evecs, shape.evals, shape.mass)
            )
        ).numpy()
    np.testing.assert_allclose(got, ref, atol=1e-4 * np.abs(ref).max())


def test_registry_refuses_broken_and_mismatched_files(exported, tmp_path, caplog):
    folder = tmp_path / "models"
    folder.mkdir()
    good = exported["nn1"][2]
    (folder / "nn1.onnx").write_bytes(good.read_bytes())
    (folder / "garbage.onnx").write_bytes(b"not an onnx file")
    proto = onnx.load(str(good))
    for p in proto.metadata_props:
        if p.key == "lscnn.spectral":
            d = json.loads(p.value)
            d["bspline_m"] = 99  # inconsistent with the graph's geovec input
            p.value = json.dumps(d)
        if p.key == "lscnn.name":
            p.value = "mismatched"
    onnx.save(proto, str(folder / "mismatched.onnx"))
    proto = onnx.load(str(good))
    del proto.metadata_props[:]
    onnx.save(proto, str(folder / "nometa.onnx"))
    with caplog.at_level("WARNING"):
        reg = ModelRegistry.discover(folder)
    assert set(reg.names()) == {"hks", "wks", "gps", "nn1"}
    assert set(reg.refused) == {"garbage.onnx", "mismatched.onnx", "nometa.onnx"}
    for name in reg.refused:
        assert name in caplog.text
    assert reg.default == "auto"
    assert reg.fallback == "nn1"
    assert reg.get().name == "nn1"
    with pytest.raises(ValueError, match="or a model in"):
        reg.get("nope")


def test_model_cards_match_the_shipped_models():
    """models/README.md is what lscnn.export.ship writes from the shipped ONNX files'
    metadata, and each LSCNN card names the window its config trained with."""
    readme = (default_model_dir() / "README.md").read_text()
    for name in MODELS:
        m = OnnxDescriptor(default_model_dir() / f"{name}.onnx")
        text = card(name, "faust_faust_r", m)
        assert text in readme, f"models/README.md is stale for {name}: rerun lscnn.export.ship"
        sigma = m.metadata["config"]["window_sigma"]
        if m.kind == "lscnn1":
            assert f"fixed Gaussian window \u03c3 = {sigma:g}" in text
        elif m.kind == "lscnn2":
            assert f"starting as Gaussians of \u03c3 = {sigma:g}" in text
        else:
            assert "\u03c3 =" not in text.split("* Terms")[0]


def test_fmap_model_cards_match_the_shipped_models():
    """Every shipped model trained through the functional-map layer has the card
    ``lscnn.export.ship --fmap-run`` writes from its metadata."""
    readme = (default_model_dir() / "README.md").read_text()
    for path in sorted((default_model_dir()).glob("*.onnx")):
        m = OnnxDescriptor(path)
        if m.metadata["config"].get("loss", "siamese") != "siamese":
            assert fmap_card(m.name, m) in readme, f"models/README.md is stale for {m.name}"


def test_a_model_with_orientation_channels_exports_and_describes(tmp_path):
    """The orientation channels travel in the config: the registry widens the
    geovec input to M + C and computes them itself; point clouds are refused."""
    from conftest import bumpy

    from lscnn.errors import OrientationError
    from lscnn.shape import Shape

    cfg = named_config("fast", model="lscnn2", orientation_scales=4, orientation_smooth=40)
    assert (cfg.m, cfg.n_orientation, cfg.n_inputs) == (150, 6, 156)
    torch.manual_seed(3)
    model = build_model(cfg)
    rng = np.random.default_rng(3)
    model.set_input_stats(rng.uniform(0.5, 2, cfg.n_inputs), rng.uniform(0.5, 2, cfg.n_inputs))
    ck = tmp_path / "oriented.pt"
    torch.save({"config": cfg.to_dict(), "state_dict": model.state_dict(), "step": 0}, ck)
    m = OnnxDescriptor(export(ck, tmp_path / "oriented.onnx", "oriented"))
    assert (m.orientation_scales, m.orientation_smooth, m.n_inputs) == (4, 40, 156)
    assert m.info()["orientation_channels"] == 6
    shape = SpectralShape(bumpy(4), SpectralSettings())
    got = m.describe(shape)
    inputs = np.concatenate([shape.geometry_vectors, shape.orientation_features(4, 40)], axis=1)
    with torch.no_grad():
        ref = model(
            *(
                torch.from_numpy(np.ascontiguousarray(a))
                for a in (inputs, shape.evecs, shape.evals, shape.mass)
            )
        ).numpy()
    np.testing.assert_allclose(got, ref, atol=1e-4 * np.abs(ref).max())
    # the channels matter: the mirror image gets other descriptors
    s = bumpy(4)
    assert s.faces is not None
    mirror = SpectralShape(Shape(s.vertices * [-1, 1, 1], s.faces[:, ::-1].copy()), shape.settings)
    assert np.abs(m.describe(mirror) - got).max() > 1e-2 * np.abs(got).max()
    cloud = SpectralShape(Shape(s.vertices, None), shape.settings)
    with pytest.raises(OrientationError, match="point cloud"):
        m.describe(cloud)


def test_training_inputs_beyond_the_spectral_support_are_what_the_registry_serves(tmp_path):
    """A model whose upper geometry-vector channels saw no training spread: the
    registry leaves those eigenpairs out, and ``lscnn.training.train_fmap.restrict_support``
    gives the torch model the same inputs, so training sees what serving computes."""
    from conftest import bumpy

    from lscnn.training.data import Item, ShapeRef
    from lscnn.training.train_fmap import restrict_support

    cfg = named_config("fast", model="lscnn2", spectral=SpectralSettings(k=120))
    torch.manual_seed(5)
    model = build_model(cfg)
    std = np.ones(cfg.m)
    std[40:] = 1e-7  # unseen from channel 40 up: support = knot 40 of [0, 4500]
    model.set_input_stats(np.zeros(cfg.m), std)
    ck = tmp_path / "m.pt"
    torch.save({"config": cfg.to_dict(), "state_dict": model.state_dict(), "step": 0}, ck)
    m = OnnxDescriptor(export(ck, tmp_path / "m.onnx", "m"))
    shape = SpectralShape(bumpy(5), cfg.spectral)
    assert 0 < (shape.evals >= m.spectral_support).sum() < cfg.spectral.k  # some left out
    sh = shape.shape
    ref_ = ShapeRef("faust", "x", tmp_path)
    item = Item(ref_, sh, shape.spectrum, shape.geometry_vectors, np.arange(sh.n_vertices))
    seen = restrict_support(item, m.spectral_support, cfg)
    with torch.no_grad():
        ref = model(
            *(
                torch.from_numpy(np.ascontiguousarray(a))
                for a in (seen.geovec, seen.spectrum.evecs, seen.spectrum.evals, seen.spectrum.mass)
            )
        )
    got = m.describe(shape)
    np.testing.assert_allclose(got, ref.numpy(), atol=1e-4 * np.abs(got).max())
    assert restrict_support(item, 1e9, cfg) is item


def test_every_shipped_model_re_exports_bit_for_bit(tmp_path):
    """Each shipped ONNX file is what ``export`` writes from its shipped checkpoint (with
    the evaluation numbers it carries): the files are a build of the checkpoints."""
    shipped = sorted(default_model_dir().glob("*.onnx"))
    with_checkpoint = [p for p in shipped if (p.parent / "checkpoints" / f"{p.stem}.pt").exists()]
    assert len(with_checkpoint) >= 6
    for path in with_checkpoint:
        evaluation = OnnxDescriptor(path).metadata.get("evaluation", {})
        ck = path.parent / "checkpoints" / f"{path.stem}.pt"
        again = export(ck, tmp_path / path.name, path.stem, evaluation)
        assert again.read_bytes() == path.read_bytes(), f"{path.name} is not a build of {ck.name}"
