"""Learned models leave out the eigenbands they never saw in training (spectral_support)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from conftest import bumpy

from lscnn.registry import ModelRegistry
from lscnn.shape import Shape
from lscnn.spectrum import SpectralShape


@pytest.fixture(scope="module")
def lscnn2():
    reg = ModelRegistry.discover()
    if "lscnn2" not in reg.names():
        pytest.skip("the shipped lscnn2.onnx is not in the model folder")
    return reg.get("lscnn2")


def test_shipped_models_carry_their_support(lscnn2):
    lo, hi = lscnn2.settings.bspline_interval
    assert lo < lscnn2.spectral_support < hi
    assert lscnn2.info()["metadata"]["spectral_support"] == lscnn2.spectral_support


def test_refining_the_mesh_keeps_the_descriptors(lscnn2):
    # the same surface at 4x the vertices reaches eigenvalues above the support with K = 300
    s = bumpy(4)
    v2, f2 = trimesh.remesh.subdivide(s.vertices, s.faces)
    fine = SpectralShape(Shape(v2, f2), lscnn2.settings)
    coarse = SpectralShape(s, lscnn2.settings)
    assert fine.evals.max() > lscnn2.spectral_support > coarse.evals.max()
    a = lscnn2.describe(coarse)
    b = lscnn2.describe(fine)[: s.n_vertices]  # subdivision keeps the vertices first
    assert np.linalg.norm(a - b) / np.linalg.norm(a) < 0.2
    # without the support the unseen bands are divided by a zero training spread
    lscnn2.spectral_support = float(lscnn2.settings.bspline_interval[1])
    try:
        blown = lscnn2.describe(fine)[: s.n_vertices]
    finally:
        lscnn2.spectral_support = float(lscnn2.metadata["spectral_support"])
    assert np.linalg.norm(a - blown) / np.linalg.norm(a) > 10
