"""The service's error type, the error body and the exception handlers that map every
known failure to a status and a machine-readable code.

Every error response is ``{"error": code, "detail": message}``. This module imports
nothing from the routes or the app, so routes, the viewer and the app factory all
import it and not each other.
"""

from __future__ import annotations

from collections.abc import Callable

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match
from starlette.types import Scope

from lscnn import errors
from lscnn.registry import UnknownModelError
from lscnn.service.pool import ComputeTimeout, Overloaded, WorkerLost
from lscnn.service.settings import Settings


class ApiError(Exception):
    """An error with its HTTP status and machine-readable code."""

    def __init__(self, status: int, code: str, detail: str, headers: dict[str, str] | None = None):
        super().__init__(detail)
        self.status, self.code, self.detail, self.headers = status, code, detail, headers


SHAPE_ERRORS: dict[type[Exception], tuple[int, str]] = {
    errors.TooManyVerticesError: (413, "too_many_vertices"),
    errors.TooManyFacesError: (413, "too_many_faces"),
    errors.TooFewVerticesError: (422, "too_few_vertices"),
    errors.EmptyShapeError: (422, "empty_shape"),
    errors.NonFiniteCoordinatesError: (422, "non_finite_coordinates"),
    errors.FaceIndexError: (422, "face_index_out_of_range"),
    errors.DegenerateShapeError: (422, "degenerate_shape"),
    errors.EigensolverError: (422, "eigensolver_failed"),
    errors.ShapeFormatError: (422, "bad_format"),
    errors.OrientationError: (422, "unoriented_shape"),
}
"""Status and code of each ``lscnn.errors.ShapeError`` subclass (others: 422 ``bad_shape``)."""

HTTP_CODES = {
    400: "bad_request",
    404: "not_found",
    405: "method_not_allowed",
    408: "body_timeout",
    413: "upload_too_large",
}
"""Codes of Starlette's own HTTP errors (others: ``http_error``)."""


def error_body(code: str, detail: str) -> dict[str, str]:
    """The JSON body of every error response."""
    return {"error": code, "detail": detail}


def allowed_methods(app: FastAPI, scope: Scope) -> list[str]:
    """Every method some route serves at this path (Starlette's 405 names only one route's).

    Empty when the path is served by something that takes any method (a mount),
    whose own ``Allow`` header then stands.
    """
    allowed = []
    for method in ("GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"):
        probe = {**scope, "method": method}
        if any(route.matches(probe)[0] is Match.FULL for route in app.router.routes):
            allowed.append(method)
    return [] if scope.get("method") in allowed else allowed


def install(app: FastAPI, settings: Callable[[], Settings]) -> None:
    """Register the handlers on ``app``; ``settings()`` gives the ``Retry-After`` of 503s."""

    @app.exception_handler(ApiError)
    async def api_error(_: Request, exc: ApiError) -> JSONResponse:
        return JSONResponse(error_body(exc.code, exc.detail), exc.status, headers=exc.headers)

    @app.exception_handler(errors.ShapeError)
    async def shape_error(_: Request, exc: errors.ShapeError) -> JSONResponse:
        status, code = next(
            (v for k, v in SHAPE_ERRORS.items() if isinstance(exc, k)), (422, "bad_shape")
        )
        return JSONResponse(error_body(code, str(exc)), status)

    @app.exception_handler(UnknownModelError)
    async def unknown_model(_: Request, exc: UnknownModelError) -> JSONResponse:
        return JSONResponse(error_body("unknown_model", str(exc)), 422)

    @app.exception_handler(Overloaded)
    async def overloaded(_: Request, exc: Overloaded) -> JSONResponse:
        return JSONResponse(
            error_body("overloaded", f"all workers busy and queue full ({exc})"),
            503,
            headers={"Retry-After": str(settings().retry_after_s)},
        )

    @app.exception_handler(ComputeTimeout)
    async def timeout(_: Request, exc: ComputeTimeout) -> JSONResponse:
        return JSONResponse(error_body("timeout", str(exc)), 503, headers={"Retry-After": "5"})

    @app.exception_handler(WorkerLost)
    async def worker_lost(_: Request, exc: WorkerLost) -> JSONResponse:
        return JSONResponse(
            error_body("worker_lost", str(exc)),
            503,
            headers={"Retry-After": str(settings().retry_after_s)},
        )

    @app.exception_handler(StarletteHTTPException)  # also FastAPI's subclass
    async def http_error(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        code = HTTP_CODES.get(exc.status_code, "http_error")
        headers = dict(exc.headers or {})
        detail = str(exc.detail)
        allowed = allowed_methods(app, request.scope) if exc.status_code == 405 else []
        if allowed:
            headers["Allow"] = ", ".join(allowed)
            detail = f"expected method {' or '.join(allowed)}, got {request.method}"
        elif exc.status_code == 404 and detail == "Not Found":
            detail = f"expected a path of the API (see /docs), got {request.url.path!r}"
        return JSONResponse(error_body(code, detail), exc.status_code, headers=headers)

    @app.exception_handler(RequestValidationError)
    async def invalid(_: Request, exc: RequestValidationError) -> JSONResponse:
        parts = [
            f"{'.'.join(str(x) for x in e.get('loc', ()))}: {e.get('msg')}" for e in exc.errors()
        ]
        return JSONResponse(error_body("invalid_request", "; ".join(parts)), 422)
