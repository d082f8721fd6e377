"""Application factory, lifespan, middleware and error mapping.

uvicorn --factory service.app:create_app      # or: lscnn serve
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI, HTTPException, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match
from starlette.types import ASGIApp, Message, Receive, Scope, Send

import lscnn
from lscnn import errors
from lscnn.registry import ModelRegistry, UnknownModelError
from service.metrics import UNMATCHED, Metrics
from service.pool import ComputePool, ComputeTimeout, Overloaded, WorkerLost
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


def _body(code: str, detail: str) -> dict[str, str]:
    return {"error": code, "detail": detail}


class BodyLimit:
    """Refuse request bodies over ``limit`` bytes while they stream in (413), and bodies
    that stall for more than ``timeout_s`` seconds between two chunks (408).

    The stall timeout is per chunk, like nginx's ``client_body_timeout``: an upload
    that keeps moving may take as long as it needs, one that stops is dropped.
    """

    def __init__(self, app: ASGIApp, limit: int, timeout_s: float | None = None):
        self.app, self.limit, self.timeout_s = app, limit, timeout_s

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        for name, value in scope.get("headers", []):
            if name == b"content-length" and value.isdigit() and int(value) > self.limit:
                await self._refuse(send, int(value))
                return
        seen = 0
        done = False

        async def limited() -> Message:
            nonlocal seen, done
            if done or self.timeout_s is None:
                message = await receive()
            else:
                try:
                    message = await asyncio.wait_for(receive(), self.timeout_s)
                except TimeoutError:
                    raise HTTPException(
                        408,
                        detail=f"expected the next part of the request body within "
                        f"{self.timeout_s:g} s, got nothing after {seen} bytes",
                    ) from None
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.limit:
                    raise HTTPException(
                        413, detail=f"expected a body of at most {self.limit} bytes, got more"
                    )
                done = not message.get("more_body", False)
            else:
                done = True
            return message

        await self.app(scope, limited, send)

    async def _refuse(self, send: Send, size: int) -> None:
        resp = JSONResponse(
            _body("upload_too_large", f"expected at most {self.limit} bytes, got {size}"), 413
        )
        await resp({"type": "http"}, _no_receive, send)


_HTTP_CODES = {
    400: "bad_request",
    404: "not_found",
    405: "method_not_allowed",
    408: "body_timeout",
    413: "upload_too_large",
}


def _allowed_methods(app: FastAPI, scope: Scope) -> list[str]:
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
        app.state.store = ShapeStore(
            st.cache_entries, st.cache_dir, st.cache_disk_entries, max_bytes=st.cache_max_bytes
        )
        workers = None
        if st.spectrum_processes > 0:
            from service.workers import SpectrumWorkers

            workers = SpectrumWorkers(
                st.spectrum_processes, st.blas_threads, timeout_s=st.request_timeout_s
            )
            app.state.store.compute = workers.compute
        app.state.workers = workers
        app.state.pool = ComputePool(
            st.workers, st.queue_size, st.request_timeout_s, adaptive_blas=st.adaptive_blas
        )
        blas = None
        if st.blas_threads is not None and not st.adaptive_blas:
            from threadpoolctl import threadpool_limits

            blas = threadpool_limits(limits=st.blas_threads)
        log.info("models: %s (default %s)", registry.names(), registry.default)
        yield
        app.state.pool.shutdown()
        if workers is not None:
            workers.shutdown()
        if blas is not None:
            blas.restore_original_limits()

    app = FastAPI(
        title="lscnn",
        version=lscnn.__version__,
        summary="Learned intrinsic shape descriptors and correspondence (LSCNN, SGP 2015)",
        lifespan=lifespan,
    )
    if settings is not None:
        app.dependency_overrides[get_settings] = lambda: settings
    app.state.metrics = Metrics()
    st = settings or get_settings()
    app.add_middleware(BodyLimit, limit=st.max_upload_bytes, timeout_s=st.body_timeout_s)

    @app.middleware("http")
    async def timing(request: Request, call_next: Callable[[Request], Awaitable[Response]]) -> Any:
        t0 = time.perf_counter()
        response = await call_next(request)
        route = request.scope.get("route")  # a route of this app, or none: bounded labels
        path = getattr(route, "path", None)
        path = path if isinstance(path, str) else UNMATCHED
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

    @app.exception_handler(WorkerLost)
    async def worker_lost(_: Request, exc: WorkerLost) -> JSONResponse:
        st = app.dependency_overrides.get(get_settings, get_settings)()
        return JSONResponse(
            _body("worker_lost", str(exc)), 503, headers={"Retry-After": str(st.retry_after_s)}
        )

    @app.exception_handler(StarletteHTTPException)  # also FastAPI's subclass
    async def http_error(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        code = _HTTP_CODES.get(exc.status_code, "http_error")
        headers = dict(exc.headers or {})
        detail = str(exc.detail)
        allowed = _allowed_methods(app, request.scope) if exc.status_code == 405 else []
        if allowed:
            headers["Allow"] = ", ".join(allowed)
            detail = f"expected method {' or '.join(allowed)}, got {request.method}"
        elif exc.status_code == 404 and detail == "Not Found":
            detail = f"expected a path of the API (see /docs), got {request.url.path!r}"
        return JSONResponse(_body(code, detail), exc.status_code, headers=headers)

    @app.exception_handler(RequestValidationError)
    async def invalid(_: Request, exc: RequestValidationError) -> JSONResponse:
        parts = [
            f"{'.'.join(str(x) for x in e.get('loc', ()))}: {e.get('msg')}" for e in exc.errors()
        ]
        return JSONResponse(_body("invalid_request", "; ".join(parts)), 422)

    from service import security
    from service.routes import router

    security.install(app, st)
    app.include_router(router)
    from service.viewer import router as viewer_router

    app.include_router(viewer_router)
    return app
