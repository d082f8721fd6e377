"""The browser viewer: the page at ``/``, its built assets and the geometry it draws.

The page (``lscnn/service/static/``, built from ``web/`` by ``npm ci && npm run build``)
uploads shapes with ``POST /shapes`` and then fetches ``GET /shapes/{id}/geometry``,
so it always draws the server's own vertex order: the indices it sends to
``/similarity`` and reads from ``/correspond`` are the server's.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fastapi import APIRouter, Request
from fastapi.responses import FileResponse, Response
from pydantic import BaseModel, Field
from starlette.concurrency import run_in_threadpool

from lscnn.service.encoding import JSON, json_bytes
from lscnn.service.errors import ApiError
from lscnn.service.schemas import ErrorBody

STATIC = Path(__file__).resolve().parent / "static"

#: Media types of the files the build writes (anything else is not served).
MEDIA_TYPES = {
    ".html": "text/html; charset=utf-8",
    ".js": "text/javascript; charset=utf-8",
    ".css": "text/css; charset=utf-8",
    ".png": "image/png",
    ".svg": "image/svg+xml",
    ".txt": "text/plain; charset=utf-8",
    ".map": "application/json",
}

router = APIRouter()


class GeometryOut(BaseModel):
    shape_id: str
    n_vertices: int
    n_faces: int
    is_point_cloud: bool
    vertices: list[list[float]] = Field(description="[N, 3] coordinates, in the server's order")
    faces: list[list[int]] = Field(description="[F, 3] 0-based vertex indices; [] for a cloud")


def _geometry_body(shape_id: str, request: Request) -> bytes | None:
    shape = request.app.state.store.get(shape_id)
    if shape is None:
        return None
    faces = [] if shape.faces is None or shape.is_point_cloud else shape.faces.tolist()
    return json_bytes(
        {
            "shape_id": shape_id,
            "n_vertices": shape.n_vertices,
            "n_faces": len(faces),
            "is_point_cloud": shape.is_point_cloud,
            "vertices": shape.vertices.tolist(),
            "faces": faces,
        }
    )


@router.get(
    "/shapes/{shape_id}/geometry",
    response_model=GeometryOut,
    responses={404: {"model": ErrorBody, "description": "unknown shape id"}},
    summary="Vertices and faces of a stored shape, exactly as the server indexes them",
)
async def geometry(shape_id: str, request: Request) -> Response:
    body = await run_in_threadpool(_geometry_body, shape_id, request)
    if body is None:
        raise ApiError(404, "shape_not_found", f"no stored shape with id {shape_id!r}")
    return Response(body, media_type=JSON)


def _static(name: str) -> Response:
    path = STATIC / name
    media = MEDIA_TYPES.get(path.suffix)
    # one flat folder of built files: no sub-paths, no dot-files, no other types
    if "/" in name or "\\" in name or name.startswith(".") or media is None or not path.is_file():
        raise ApiError(404, "not_found", f"no static file {name!r}")
    return FileResponse(path, media_type=media, headers={"Cache-Control": "no-cache"})


@router.api_route("/", methods=["GET", "HEAD"], include_in_schema=False)
async def index() -> Response:
    if not (STATIC / "index.html").is_file():  # pragma: no cover - a checkout without a build
        return Response(
            "viewer not built: run `npm ci && npm run build` in web/ (see web/README.md)",
            503,
            media_type="text/plain",
        )
    return _static("index.html")


@router.api_route("/static/{name}", methods=["GET", "HEAD"], include_in_schema=False)
async def static(name: str) -> Any:
    return _static(name)
