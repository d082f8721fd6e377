"""Precompute-once object and the spectrum cache."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import bumpy

from lscnn.errors import TooFewVerticesError
from lscnn.shape import Shape
from lscnn.spectrum import (
    SpectralSettings,
    SpectralShape,
    SpectrumCache,
    compute_spectrum,
    content_hash,
)

ST = SpectralSettings(k=20)


def test_content_hash_depends_on_arrays_and_settings_only():
    s = bumpy(2)
    same = Shape(s.vertices.copy(), s.faces.copy())
    assert content_hash(s, ST) == content_hash(same, ST)
    moved = Shape(s.vertices + 1e-9, s.faces)
    assert content_hash(moved, ST) != content_hash(s, ST)
    assert content_hash(s, SpectralSettings(k=21)) != content_hash(s, ST)
    assert content_hash(s, SpectralSettings(k=20, operator="robust")) != content_hash(s, ST)
    # the geometry-vector basis does not change the eigenbasis
    assert content_hash(s, SpectralSettings(k=20, bspline_m=20)) == content_hash(s, ST)
    assert content_hash(Shape(s.vertices, None), ST) != content_hash(s, ST)


def test_spectral_shape_computes_once_through_the_cache(tmp_path):
    cache = SpectrumCache(max_entries=2, directory=tmp_path)
    s = bumpy(2)
    first = SpectralShape(s, ST, cache)
    _ = first.hks(), first.wks(), first.gps(), first.geometry_vectors
    assert (cache.misses, cache.hits) == (1, 0)
    again = SpectralShape(Shape(s.vertices.copy(), s.faces.copy()), ST, cache)
    np.testing.assert_array_equal(again.hks(), first.hks())
    assert (cache.misses, cache.hits) == (1, 1)
    assert again.spectrum is first.spectrum
    # a fresh cache on the same directory loads the disk entry, bit for bit
    disk = SpectrumCache(directory=tmp_path)
    reloaded = SpectralShape(s, ST, disk)
    np.testing.assert_array_equal(reloaded.evecs, first.evecs)
    assert reloaded.spectrum.operator == first.spectrum.operator
    assert (disk.misses, disk.hits) == (0, 1)
    assert list(tmp_path.glob(".tmp-*")) == []


def test_lru_eviction():
    cache = SpectrumCache(max_entries=2)
    keys = []
    for seed in range(3):
        sh = SpectralShape(bumpy(1, seed), SpectralSettings(k=8), cache)
        _ = sh.spectrum
        keys.append(sh.key)
    assert len(cache) == 2
    assert cache.get(keys[0]) is None and cache.get(keys[2]) is not None


@pytest.mark.parametrize("damage", ["truncate", "garbage", "wrong-key"])
def test_corrupted_disk_entry_is_discarded_and_recomputed(tmp_path, damage):
    s = bumpy(2)
    _ = SpectralShape(s, ST, SpectrumCache(directory=tmp_path)).spectrum
    (entry,) = tmp_path.glob("*.npz")
    if damage == "truncate":
        entry.write_bytes(entry.read_bytes()[:200])
    elif damage == "garbage":
        entry.write_bytes(b"\x00" * 1000)
    else:
        other = bumpy(2, seed=9)
        _ = SpectralShape(other, ST, SpectrumCache(directory=tmp_path)).spectrum
        victim = next(p for p in tmp_path.glob("*.npz") if p != entry)
        entry.write_bytes(victim.read_bytes())
    cache = SpectrumCache(directory=tmp_path)
    sh = SpectralShape(s, ST, cache)
    ref = compute_spectrum(s.vertices, s.faces, ST)
    np.testing.assert_array_equal(sh.evecs, ref.evecs)
    assert cache.misses == 1
    # the recomputed entry was written back and now loads
    assert SpectrumCache(directory=tmp_path).get(sh.key) is not None


def test_spectral_shape_validates_k():
    with pytest.raises(TooFewVerticesError):
        SpectralShape(bumpy(1), SpectralSettings(k=300))


def test_settings_roundtrip():
    st = SpectralSettings(k=12, operator="graph", normalization="diameter", bspline_m=40)
    assert SpectralSettings.from_dict(st.to_dict()) == st


@pytest.mark.parametrize("scale", [1e-45, 1e45])
def test_extreme_but_accepted_scales_give_finite_descriptors(scale):
    s = bumpy(2)
    sh = SpectralShape(Shape(s.vertices * scale, s.faces), ST)
    ref = SpectralShape(s, ST)
    for a, b in ((sh.hks(), ref.hks()), (sh.wks(), ref.wks())):
        assert np.all(np.isfinite(a))
        np.testing.assert_allclose(a, b, rtol=1e-3, atol=1e-6 * np.abs(b).max())


@pytest.mark.parametrize("scale,error", [(1e-55, "at least"), (1e55, "<=")])
def test_out_of_range_scales_are_refused(scale, error):
    from lscnn.errors import ShapeError

    s = bumpy(1)
    with pytest.raises(ShapeError, match=error):
        SpectralShape(Shape(s.vertices * scale, s.faces), ST)


def test_compute_validated_takes_the_eigensolver_the_caller_names():
    """The reference (ARPACK) path of ``lscnn.training.data --eigensolver arpack`` gives the same
    spectrum as the default solver, and a bad name is refused."""
    from lscnn.shape import validate_shape
    from lscnn.spectrum import compute_validated, content_hash

    st = SpectralSettings(k=30)
    sh = bumpy(3)
    shape = validate_shape(sh.vertices, sh.faces, k=st.k)
    key = content_hash(shape, st)
    auto = compute_validated(shape, st, key)
    ref = compute_validated(shape, st, key, method="arpack")
    np.testing.assert_allclose(ref.evals, auto.evals, rtol=1e-5, atol=1e-4)
    with pytest.raises(ValueError, match="expected method in"):
        compute_validated(shape, st, key, method="lapack")
