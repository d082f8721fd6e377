"""Errors raised by the core library.

Every problem with a user's input is a :class:`ShapeError`, a ``ValueError``
subclass, whose message says what was expected and what was found; a model name
the registry does not have is an :class:`UnknownModelError`, a model file that
cannot serve a :class:`ModelLoadError`. The service maps each to a 4xx response
(or refuses to start on a bad model file); nothing here is ever an ``assert``.
"""

from __future__ import annotations

__all__ = [
    "DegenerateShapeError",
    "EigensolverError",
    "EmptyShapeError",
    "FaceIndexError",
    "ModelLoadError",
    "NonFiniteCoordinatesError",
    "OrientationError",
    "ShapeError",
    "ShapeFormatError",
    "TooFewVerticesError",
    "TooManyFacesError",
    "TooManyVerticesError",
    "UnknownModelError",
]


class ShapeError(ValueError):
    """Base class of every input problem found by :mod:`lscnn`."""


class ShapeFormatError(ShapeError):
    """The bytes are not a readable file of the stated or sniffed format."""


class EmptyShapeError(ShapeError):
    """The input holds no vertices."""


class NonFiniteCoordinatesError(ShapeError):
    """A vertex coordinate is NaN or infinite."""


class FaceIndexError(ShapeError):
    """A face refers to a vertex index outside ``[0, N)``."""


class DegenerateShapeError(ShapeError):
    """The shape spans no surface: zero total area, or points that are all
    equal or collinear; or its spectrum has too few non-zero eigenvalues for a
    descriptor (more connected components than eigenpairs, as in a triangle soup)."""


class TooFewVerticesError(ShapeError):
    """Fewer vertices than the ``K + 1`` that K eigenpairs need."""


class TooManyVerticesError(ShapeError):
    """More vertices than the configured maximum."""


class TooManyFacesError(ShapeError):
    """More faces than the configured maximum (declared or, after splitting polygons,
    actual)."""


class EigensolverError(ShapeError):
    """The eigenproblem could not be solved, even after shifted retries and a
    dense fallback. In practice this means a degenerate operator."""


class OrientationError(ShapeError):
    """A model with orientation channels got a shape without a defined outward
    side: a point cloud (no faces) or faces that do not wind consistently."""


class ModelLoadError(ValueError):
    """An ONNX file that cannot serve: unreadable, missing or inconsistent metadata."""


class UnknownModelError(ValueError):
    """A client named a model the registry does not have."""
