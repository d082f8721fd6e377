"""lscnn: localized spectral CNN descriptors for meshes and point clouds.

The core (this package) is pure numpy/scipy: shapes in, Laplace–Beltrami
operator, eigenbasis, HKS/WKS/GPS, geometry vectors and the windowed Fourier
transform out. :func:`describe` and :func:`correspond` are the service's
pipeline (working copy, proxy, spectrum, descriptors, matching) in one call.
"""

from typing import TYPE_CHECKING, Any

from lscnn.descriptors import geometry_vectors, gps, hks, wks
from lscnn.eigen import eigenbasis
from lscnn.errors import (
    DegenerateShapeError,
    EigensolverError,
    EmptyShapeError,
    FaceIndexError,
    ModelLoadError,
    NonFiniteCoordinatesError,
    OrientationError,
    ShapeError,
    ShapeFormatError,
    TooFewVerticesError,
    TooManyFacesError,
    TooManyVerticesError,
    UnknownModelError,
)
from lscnn.laplacian import laplacian
from lscnn.shape import Shape, validate_shape
from lscnn.spectrum import (
    SpectralSettings,
    SpectralShape,
    Spectrum,
    SpectrumCache,
    compute_spectrum,
)
from lscnn.wft import wft

__version__ = "0.1.0"

if TYPE_CHECKING:
    from lscnn.api import Correspondence, correspond, describe
    from lscnn.client import LscnnHTTPError


def __getattr__(name: str) -> Any:
    """``lscnn.describe``, ``lscnn.correspond`` and ``lscnn.Correspondence`` from
    :mod:`lscnn.api`, imported on first use (it loads the file readers and the registry,
    which ``import lscnn`` alone does not need), and the client's ``LscnnHTTPError``."""
    if name in ("Correspondence", "correspond", "describe"):
        from lscnn import api

        return getattr(api, name)
    if name == "LscnnHTTPError":
        from lscnn.client import LscnnHTTPError

        return LscnnHTTPError
    raise AttributeError(f"module 'lscnn' has no attribute {name!r}")


__all__ = [
    "Correspondence",
    "DegenerateShapeError",
    "EigensolverError",
    "EmptyShapeError",
    "FaceIndexError",
    "LscnnHTTPError",
    "ModelLoadError",
    "NonFiniteCoordinatesError",
    "OrientationError",
    "Shape",
    "ShapeError",
    "ShapeFormatError",
    "SpectralSettings",
    "SpectralShape",
    "Spectrum",
    "SpectrumCache",
    "TooFewVerticesError",
    "TooManyFacesError",
    "TooManyVerticesError",
    "UnknownModelError",
    "compute_spectrum",
    "correspond",
    "describe",
    "eigenbasis",
    "geometry_vectors",
    "gps",
    "hks",
    "laplacian",
    "validate_shape",
    "wft",
    "wks",
]
