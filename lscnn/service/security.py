"""Optional API-key authentication, optional CORS, and their OpenAPI description.

Both are off by default. With ``LSCNN_API_KEY`` set, every request must carry
the key in the ``X-API-Key`` header (compared in constant time with
:func:`hmac.compare_digest`), except the probes ``/healthz`` and ``/readyz``
and the viewer page ``/`` with its ``/static/`` assets; anything else gets
401 ``{"error": "unauthorized", ...}`` before its body is read. With
``LSCNN_CORS_ORIGINS`` set (a JSON list), Starlette's CORS middleware answers
for exactly those origins; otherwise no CORS header is ever sent.
"""

from __future__ import annotations

import hmac
from collections.abc import Callable, Iterable
from typing import Any

from fastapi import FastAPI
from fastapi.responses import JSONResponse
from starlette.datastructures import Headers
from starlette.middleware.cors import CORSMiddleware
from starlette.responses import Response
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from lscnn.service.settings import Settings

API_KEY_HEADER = "X-API-Key"
SCHEME = "ApiKeyHeader"

#: Paths answered without a key: liveness/readiness probes and the viewer page.
PUBLIC_PATHS: frozenset[str] = frozenset({"/healthz", "/readyz", "/"})
PUBLIC_PREFIXES: tuple[str, ...] = ("/static/",)


def is_public(path: str) -> bool:
    """Whether ``path`` is served without the API key."""
    return path in PUBLIC_PATHS or path.startswith(PUBLIC_PREFIXES)


class ApiKeyMiddleware:
    """Refuse (401) every non-public HTTP request whose ``X-API-Key`` is not ``key``.

    The comparison is :func:`hmac.compare_digest` on bytes, so its time does
    not depend on how many leading characters of a guess are right. The body
    of a refused request is never read.
    """

    def __init__(self, app: ASGIApp, key: str):
        self.app = app
        self._key = key.encode()
        self._header = API_KEY_HEADER.lower().encode()

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or is_public(scope.get("path", "")):
            await self.app(scope, receive, send)
            return
        given = b""
        for name, value in scope.get("headers", []):
            if name == self._header:
                given = value
                break
        if hmac.compare_digest(given, self._key):
            await self.app(scope, receive, send)
            return
        detail = f"expected a valid {API_KEY_HEADER} header, got " + (
            "a wrong key" if given else "none"
        )
        response = JSONResponse(
            {"error": "unauthorized", "detail": detail},
            401,
            headers={"WWW-Authenticate": f'ApiKey header="{API_KEY_HEADER}"'},
        )
        await response(scope, _no_receive, send)


async def _no_receive() -> Message:  # pragma: no cover - a JSONResponse never reads
    return {"type": "http.disconnect"}


class JsonCORSMiddleware(CORSMiddleware):
    """Starlette's CORS middleware, but a refused preflight gets the service's JSON error
    body (400 ``cors_refused``, naming what was refused) instead of plain text."""

    def preflight_response(self, request_headers: Headers) -> Response:
        response = super().preflight_response(request_headers)
        if response.status_code != 400:
            return response
        refused = bytes(response.body).decode().removeprefix("Disallowed CORS ")
        asked = {
            "origin": request_headers.get("origin", ""),
            "method": request_headers.get("access-control-request-method", ""),
            "headers": request_headers.get("access-control-request-headers", ""),
        }
        got = "; ".join(f"{k} {asked[k]!r}" for k in asked if k in refused)
        allowed = (
            f"origins {sorted(self.allow_origins)}, methods {sorted(self.allow_methods)}, "
            f"headers {sorted(self.allow_headers)}"
        )
        headers = {
            k: v
            for k, v in response.headers.items()
            if k.lower() not in ("content-length", "content-type")
        }
        return JSONResponse(
            {"error": "cors_refused", "detail": f"expected {allowed}, got {got or refused}"},
            400,
            headers=headers,
        )


def install(app: FastAPI, settings: Settings) -> None:
    """Add the API-key and CORS middleware that ``settings`` ask for (none by default).

    Call after every other ``add_middleware``: the middleware added last runs
    first, so CORS preflights are answered before the key is checked (browsers
    send no custom header on a preflight), and a refused request never reaches
    the body-size limit or the routes.
    """
    if settings.api_key is not None:
        app.add_middleware(ApiKeyMiddleware, key=settings.api_key.get_secret_value())
    if settings.cors_origins:
        app.add_middleware(
            JsonCORSMiddleware,
            allow_origins=list(settings.cors_origins),
            allow_methods=["GET", "POST", "DELETE"],
            allow_headers=[API_KEY_HEADER, "Content-Type", "Accept"],
        )
    document(app)


def _with_security(schema: dict[str, Any], public: Callable[[str], bool]) -> dict[str, Any]:
    components = schema.setdefault("components", {})
    components.setdefault("securitySchemes", {})[SCHEME] = {
        "type": "apiKey",
        "in": "header",
        "name": API_KEY_HEADER,
        "description": (
            "Required only when the server sets LSCNN_API_KEY (off by default); "
            "/healthz, /readyz and the viewer page never need it."
        ),
    }

    def error() -> dict[str, Any]:  # a fresh dict each time: no YAML anchors in openapi.yaml
        return {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorBody"}}}

    for path, item in schema.get("paths", {}).items():
        for op in _operations(item):
            if "requestBody" in op:  # from lscnn.service.app.BodyLimit
                op.setdefault("responses", {}).setdefault(
                    "408", {"description": "the request body stalled", "content": error()}
                )
        if public(path):
            continue
        for op in _operations(item):
            op["security"] = [{SCHEME: []}]
            responses = op.setdefault("responses", {})
            responses.setdefault(
                "401",
                {
                    "description": "missing or wrong X-API-Key (only when a key is configured)",
                    "content": error(),
                },
            )
    return schema


def _operations(item: dict[str, Any]) -> Iterable[dict[str, Any]]:
    methods = ("get", "put", "post", "delete", "options", "head", "patch", "trace")
    return [item[m] for m in methods if m in item]


def document(app: FastAPI) -> None:
    """Describe the API key in ``app.openapi()`` (the scheme and a 401 per protected
    operation), and the 408 of a stalled request body on operations that take one."""
    original = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            app.openapi_schema = _with_security(original(), is_public)
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
