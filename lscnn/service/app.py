"""Application factory, lifespan and middleware (error mapping: ``lscnn.service.errors``).

uvicorn --factory lscnn.service.app:create_app      # or: lscnn serve
"""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI, HTTPException, Request
from fastapi.responses import JSONResponse, Response
from fastapi_offline import FastAPIOffline
from starlette.types import ASGIApp, Message, Receive, Scope, Send

import lscnn
from lscnn.registry import ModelRegistry
from lscnn.service import security
from lscnn.service.errors import error_body
from lscnn.service.errors import install as install_error_handlers
from lscnn.service.metrics import UNMATCHED, Metrics
from lscnn.service.pool import ComputePool
from lscnn.service.routes import router as api_router
from lscnn.service.settings import Settings, get_settings
from lscnn.service.store import ShapeStore
from lscnn.service.viewer import router as viewer_router

log = logging.getLogger("lscnn.service")

DOCS_ASSETS = "/static/docs"  # Swagger UI and ReDoc files of /docs and /redoc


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
            error_body("upload_too_large", f"expected at most {self.limit} bytes, got {size}"), 413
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
        app.state.store = ShapeStore(
            st.cache_entries, st.cache_dir, st.cache_disk_entries, max_bytes=st.cache_max_bytes
        )
        workers = None
        if st.spectrum_processes > 0:
            from lscnn.service.workers import SpectrumWorkers

            workers = SpectrumWorkers(
                st.spectrum_processes, st.blas_threads, timeout_s=st.request_timeout_s
            )
            app.state.store.compute = workers.compute
        app.state.workers = workers
        app.state.pool = ComputePool(st.workers, st.queue_size, st.request_timeout_s)
        blas = None
        if st.blas_threads is not None:
            from threadpoolctl import threadpool_limits

            blas = threadpool_limits(limits=st.blas_threads)
        log.info("models: %s (default %s)", registry.names(), registry.default)
        yield
        app.state.pool.shutdown()
        if workers is not None:
            workers.shutdown()
        if blas is not None:
            blas.restore_original_limits()

    # /docs and /redoc with their Swagger UI and ReDoc assets served by the app itself
    # (public, like the viewer's, under /static/), so the docs work without network
    app = FastAPIOffline(
        static_url=DOCS_ASSETS,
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

    install_error_handlers(app, lambda: app.dependency_overrides.get(get_settings, get_settings)())

    security.install(app, st)
    app.include_router(api_router)
    app.include_router(viewer_router)
    return app
