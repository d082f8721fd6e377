"""Application factory, lifespan, middleware and error mapping.

uvicorn --factory service.app:create_app      # or: lscnn serve
"""

from __future__ import annotations

import logging
import time
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from starlette.types import ASGIApp, Message, Receive, Scope, Send

import lscnn
from lscnn import errors
from lscnn.registry import ModelRegistry, UnknownModelError
from service.metrics import Metrics
from service.pool import ComputePool, ComputeTimeout, Overloaded
from service.settings import Settings, get_settings
from service.store import ShapeStore

log = logging.getLogger("lscnn.service")


class ApiError(Exception):
    """An error with its HTTP status and machine-readable code."""

    def __init__(self, status: int, code: str, detail: str, headers: dict[str, str] | None = None):
        super().__init__(detail)
        self.status, self.code, self.detail, self.headers = status, code, detail, headers


_SHAPE_ERRORS: dict[type[Exception], tuple[int, str]] = {
    errors.TooManyVerticesError: (413, "too_many_vertices"),
    errors.TooFewVerticesError: (422, "too_few_vertices"),
    errors.EmptyShapeError: (422, "empty_shape"),
    errors.NonFiniteCoordinatesError: (422, "non_finite_coordinates"),
    errors.FaceIndexError: (422, "face_index_out_of_range"),
    errors.DegenerateShapeError: (422, "degenerate_shape"),
    errors.EigensolverError: (422, "eigensolver_failed"),
    errors.ShapeFormatError: (422, "bad_format"),
}


def _body(code: str, detail: str) -> dict[str, str]:
    return {"error": code, "detail": detail}


class BodyLimit:
    """Refuse request bodies over ``limit`` bytes while they stream in (413)."""

    def __init__(self, app: ASGIApp, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        for name, value in scope.get("headers", []):
            if name == b"content-length" and value.isdigit() and int(value) > self.limit:
                await self._refuse(send, int(value))
                return
        seen = 0

        async def limited() -> Message:
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.limit:
                    raise HTTPException(
                        413, detail=f"expected a body of at most {self.limit} bytes, got more"
                    )
            return message

        await self.app(scope, limited, send)

    async def _refuse(self, send: Send, size: int) -> None:
        resp = JSONResponse(
            _body("upload_too_large", f"expected at most {self.limit} bytes, got {size}"), 413
        )
        await resp({"type": "http"}, _no_receive, send)


async def _no_receive() -> Message:  # pragma: no cover - never awaited for a plain response
    return {"type": "http.disconnect"}


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the app; ``settings`` (or the ``get_settings`` dependency) configures it."""

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        st: Settings = app.dependency_overrides.get(get_settings, get_settings)()
        registry = ModelRegistry.discover(st.model_dir, threads=st.onnx_threads)
        if st.default_model is not None:
            registry.get(st.default_model)
            registry.default = st.default_model
        app.state.registry = registry
        app.state.store = ShapeStore(st.cache_entries, st.cache_dir, st.cache_disk_entries)
        app.state.pool = ComputePool(st.workers, st.queue_size, st.request_timeout_s)
        log.info("models: %s (default %s)", registry.names(), registry.default)
        yield
        app.state.pool.shutdown()

    app = FastAPI(
        title="lscnn",
        version=lscnn.__version__,
        summary="Learned intrinsic shape descriptors and correspondence (LSCNN, SGP 2015)",
        lifespan=lifespan,
    )
    if settings is not None:
        app.dependency_overrides[get_settings] = lambda: settings
    app.state.metrics = Metrics()
    limit = (settings or get_settings()).max_upload_bytes
    app.add_middleware(BodyLimit, limit=limit)

    @app.middleware("http")
    async def timing(request: Request, call_next: Callable[[Request], Awaitable[Response]]) -> Any:
        t0 = time.perf_counter()
        response = await call_next(request)
        route = request.scope.get("route")
        path = getattr(route, "path", "unmatched")
        app.state.metrics.count_request(
            request.method, path, response.status_code, time.perf_counter() - t0
        )
        return response

    @app.exception_handler(ApiError)
    async def api_error(_: Request, exc: ApiError) -> JSONResponse:
        return JSONResponse(_body(exc.code, exc.detail), exc.status, headers=exc.headers)

    @app.exception_handler(errors.ShapeError)
    async def shape_error(_: Request, exc: errors.ShapeError) -> JSONResponse:
        status, code = next(
            (v for k, v in _SHAPE_ERRORS.items() if isinstance(exc, k)), (422, "bad_shape")
        )
        return JSONResponse(_body(code, str(exc)), status)

    @app.exception_handler(UnknownModelError)
    async def unknown_model(_: Request, exc: UnknownModelError) -> JSONResponse:
        return JSONResponse(_body("unknown_model", str(exc)), 422)

    @app.exception_handler(Overloaded)
    async def overloaded(_: Request, exc: Overloaded) -> JSONResponse:
        st = app.dependency_overrides.get(get_settings, get_settings)()
        return JSONResponse(
            _body("overloaded", f"all workers busy and queue full ({exc})"),
            503,
            headers={"Retry-After": str(st.retry_after_s)},
        )

    @app.exception_handler(ComputeTimeout)
    async def timeout(_: Request, exc: ComputeTimeout) -> JSONResponse:
        return JSONResponse(_body("timeout", str(exc)), 503, headers={"Retry-After": "5"})

    @app.exception_handler(HTTPException)
    async def http_error(_: Request, exc: HTTPException) -> JSONResponse:
        code = {404: "not_found", 405: "method_not_allowed", 413: "upload_too_large"}.get(
            exc.status_code, "http_error"
        )
        return JSONResponse(_body(code, str(exc.detail)), exc.status_code, headers=exc.headers)

    @app.exception_handler(RequestValidationError)
    async def invalid(_: Request, exc: RequestValidationError) -> JSONResponse:
        parts = [
            f"{'.'.join(str(x) for x in e.get('loc', ()))}: {e.get('msg')}" for e in exc.errors()
        ]
        return JSONResponse(_body("invalid_request", "; ".join(parts)), 422)

    from service.routes import router

    app.include_router(router)
    return app
