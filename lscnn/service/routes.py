"""Thin routes: parse the request, run the core in the compute pool, encode."""

from __future__ import annotations

import asyncio
import time
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Depends, File, Form, Header, Request, UploadFile
from fastapi.responses import JSONResponse, PlainTextResponse, Response
from numpy.typing import NDArray

from lscnn.api import Pipeline
from lscnn.errors import ShapeError
from lscnn.io import SUPPORTED_FORMATS, load_shape, sniff_format
from lscnn.matching import AUTO_MODELS, choose_model
from lscnn.registry import AUTO, Descriptor
from lscnn.service.deps import MetricsDep, PoolDep, RegistryDep, SettingsDep, StoreDep
from lscnn.service.encoding import JSON, NPY, PLY, json_bytes, npy_bytes, ply_bytes, wants
from lscnn.service.errors import ApiError
from lscnn.service.metrics import Metrics
from lscnn.service.schemas import (
    CorrespondOut,
    DescriptorsOut,
    ErrorBody,
    Health,
    ModelOut,
    ModelsOut,
    ShapeOut,
    SimilarityOut,
)
from lscnn.service.store import ShapeStore, valid_id
from lscnn.shape import Shape

router = APIRouter()

ERRORS: dict[int | str, dict[str, Any]] = {
    400: {"model": ErrorBody, "description": "missing or conflicting inputs"},
    404: {"model": ErrorBody, "description": "unknown shape id"},
    413: {"model": ErrorBody, "description": "upload or vertex count over the limit"},
    422: {"model": ErrorBody, "description": "bad file, degenerate shape, unknown model, ..."},
    503: {"model": ErrorBody, "description": "overloaded or timed out; see Retry-After"},
}


class Core:
    """What a route needs, gathered by dependencies; the maths is :class:`lscnn.api.Pipeline`
    over the service's :class:`~lscnn.service.store.ShapeStore`."""

    def __init__(
        self,
        settings: SettingsDep,
        registry: RegistryDep,
        store: StoreDep,
        pool: PoolDep,
        metrics: MetricsDep,
    ):
        self.settings, self.registry, self.store = settings, registry, store
        self.pool, self.metrics = pool, metrics
        self.pipeline = Pipeline(
            registry,
            store,
            proxy_above=settings.proxy_above,
            proxy_vertices=settings.proxy_vertices,
            match_threads=settings.match_threads,
            on_stage=lambda name, s: metrics.observe("lscnn_stage_seconds", name, s),
        )

    def stage(self, name: str, t0: float) -> float:
        t1 = time.perf_counter()
        self.metrics.observe("lscnn_stage_seconds", name, t1 - t0)
        return t1

    # -- work run inside the pool ----------------------------------------
    def parse(self, data: bytes, fmt: str | None, name: str | None) -> tuple[str, Shape]:
        t0 = time.perf_counter()
        kind = fmt or sniff_format(data, name)
        shape = load_shape(data, kind, max_vertices=self.settings.max_vertices)
        key = self.store.put(shape)
        self.stage("parse", t0)
        return key, shape

    def describe(self, key: str, shape: Shape, model: Descriptor) -> NDArray[np.float32]:
        """Descriptors ``(N, Q)`` of a stored shape, one row per vertex the user sent."""
        hit = self.store.descriptors(key, model.name) is not None
        self.metrics.inc(f"lscnn_descriptor_cache_{'hits' if hit else 'misses'}_total")
        return self.pipeline.describe(key, shape, model)

    async def shape(
        self, file: UploadFile | None, shape_id: str | None, fmt: str | None, what: str = "file"
    ) -> tuple[str, Shape]:
        if (file is None) == (shape_id is None):
            raise ApiError(
                400,
                "missing_input",
                f"expected exactly one of {what} or its id, got "
                + ("both" if file is not None else "neither"),
            )
        if fmt is not None and fmt not in SUPPORTED_FORMATS:
            raise ApiError(
                422, "bad_format", f"expected format in {SUPPORTED_FORMATS}, got {fmt!r}"
            )
        if shape_id is not None:
            shape = self.store.get(shape_id)
            if shape is None:
                raise ApiError(404, "shape_not_found", f"no stored shape with id {shape_id!r}")
            return shape_id, shape
        assert file is not None
        data = await file.read()
        try:
            return await self.pool.run(self.parse, data, fmt, file.filename)
        except ShapeError as exc:
            if what == "file":
                raise
            # two uploads (/correspond): say which one is at fault
            raise type(exc)(f"{what}: {exc}") from exc


CoreDep = Annotated[Core, Depends()]


def _respond(accept: str | None, payload: dict[str, Any], arr: NDArray[Any]) -> Response:
    if wants(accept, NPY):
        return Response(npy_bytes(arr), media_type=NPY)
    return Response(json_bytes(payload), media_type=JSON)


NPY_CONTENT = {"content": {JSON: {}, NPY: {"schema": {"type": "string", "format": "binary"}}}}

FileField = Annotated[UploadFile | None, File(description="mesh or point cloud file")]
IdField = Annotated[str | None, Form(description="id from POST /shapes instead of a file")]
FormatField = Annotated[
    str | None, Form(description=f"one of {SUPPORTED_FORMATS}; sniffed if absent")
]
ModelField = Annotated[
    str | None,
    Form(description="registered model, or auto (the default): the best one for the input"),
]
AcceptHeader = Annotated[str | None, Header()]


@router.post(
    "/descriptors",
    response_model=DescriptorsOut,
    responses={**ERRORS, 200: NPY_CONTENT},
    summary="Dense descriptors of one shape ([N, Q]; JSON or .npy)",
)
async def descriptors(
    core: CoreDep,
    file: FileField = None,
    shape_id: IdField = None,
    model: ModelField = None,
    format: FormatField = None,
    accept: AcceptHeader = None,
) -> Response:
    if model is not None and model != AUTO:
        core.registry.get(model)  # an unknown name is refused before the upload is parsed
    key, shape = await core.shape(file, shape_id, format)

    def work() -> Response:
        m = core.pipeline.model(model, "describe", (key, shape))
        desc = core.describe(key, shape, m)
        payload = {
            "model": m.name,
            "shape_id": key,
            "n_vertices": shape.n_vertices,
            "computed_on": core.pipeline.computed_on(key, shape),
            "working_copy": list(core.pipeline.work(key, shape)[1].steps),
            "dim": int(desc.shape[1]),
            "descriptors": desc.tolist() if not wants(accept, NPY) else [],
        }
        return _respond(accept, payload, desc)

    return await core.pool.run(work)


@router.post(
    "/similarity",
    response_model=SimilarityOut,
    responses={**ERRORS, 200: {"content": {**NPY_CONTENT["content"], PLY: {}}}},
    summary="Descriptor distance from given vertices to every vertex (JSON, .npy or PLY)",
)
async def similarity(
    core: CoreDep,
    vertex: Annotated[list[int], Form(description="one or more vertex indices")],
    file: FileField = None,
    shape_id: IdField = None,
    model: ModelField = None,
    format: FormatField = None,
    accept: AcceptHeader = None,
) -> Response:
    if model is not None and model != AUTO:
        core.registry.get(model)  # an unknown name is refused before the upload is parsed
    key, shape = await core.shape(file, shape_id, format)
    n = shape.n_vertices
    bad = [v for v in vertex if not 0 <= v < n]
    if bad:
        raise ApiError(
            422, "vertex_out_of_range", f"expected vertex indices in [0, {n}), got {bad[:10]}"
        )
    limit = core.settings.max_similarity_values
    if len(vertex) * n > limit:  # the answer is len(vertex) x N values: bound it first
        raise ApiError(
            422,
            "too_many_values",
            f"expected at most {limit} distances (vertex values x N, LSCNN_MAX_SIMILARITY_"
            f"VALUES), got {len(vertex)} x {n} = {len(vertex) * n}; at most "
            f"{max(1, limit // n)} vertex values for this shape",
        )

    def work() -> Response:
        m = core.pipeline.model(model, "describe", (key, shape))
        desc = core.describe(key, shape, m)
        t0 = time.perf_counter()
        d64 = desc.astype(np.float64)
        dist = np.empty((len(vertex), n), dtype=np.float32)
        for j, v in enumerate(vertex):  # one row at a time: memory N x Q, not V x N x Q
            dist[j] = np.linalg.norm(d64 - d64[v], axis=1)
        core.stage("match", t0)
        if wants(accept, PLY, (JSON, NPY, PLY)):
            return Response(ply_bytes(shape, dist[0].astype(np.float64)), media_type=PLY)
        payload = {
            "model": m.name,
            "shape_id": key,
            "n_vertices": n,
            "vertex": list(vertex),
            "distance": dist.tolist() if not wants(accept, NPY) else [],
        }
        return _respond(accept, payload, dist)

    return await core.pool.run(work)


@router.post(
    "/correspond",
    response_model=CorrespondOut,
    responses={**ERRORS, 200: NPY_CONTENT},
    summary="Dense correspondence source -> target (nearest neighbour or functional map)",
)
async def correspond(
    core: CoreDep,
    source: FileField = None,
    target: FileField = None,
    source_id: IdField = None,
    target_id: IdField = None,
    model: ModelField = None,
    method: Annotated[str, Form(description="nn or fmap")] = "fmap",
    source_format: FormatField = None,
    target_format: FormatField = None,
    accept: AcceptHeader = None,
) -> Response:
    if method not in ("nn", "fmap"):
        raise ApiError(422, "bad_method", f"expected method 'nn' or 'fmap', got {method!r}")
    if model is not None and model != AUTO:
        core.registry.get(model)
    # both parsed at once; a bad source is reported before a bad target
    got = await asyncio.gather(
        core.shape(source, source_id, source_format, "source"),
        core.shape(target, target_id, target_format, "target"),
        return_exceptions=True,
    )
    for res in got:
        if isinstance(res, BaseException):
            raise res
    (k1, s1), (k2, s2) = got  # type: ignore[misc]

    def work() -> Response:
        found = core.pipeline.correspond((k1, s1), (k2, s2), model, method)
        payload = {
            "model": found.model,
            "method": method,
            "init": found.init,
            "repaired": round(found.repaired, 4),
            "slope": round(found.slope, 4),
            "reversed": found.reversed,
            "share": round(found.share, 4),
            "cropped": round(found.cropped, 4),
            "source_id": k1,
            "target_id": k2,
            "n_source": s1.n_vertices,
            "n_target": s2.n_vertices,
            "source_computed_on": found.source_computed_on,
            "target_computed_on": found.target_computed_on,
            "source_working_copy": list(found.source_steps),
            "target_working_copy": list(found.target_steps),
            "map": found.p2p_12.tolist() if not wants(accept, NPY) else [],
            "distance": found.distance.tolist() if not wants(accept, NPY) else [],
        }
        return _respond(accept, payload, found.p2p_12.astype(np.int64))

    return await core.pool.run(work)


def _shape_out(key: str, shape: Shape) -> ShapeOut:
    return ShapeOut(
        shape_id=key,
        n_vertices=shape.n_vertices,
        n_faces=0 if shape.faces is None else int(shape.faces.shape[0]),
        is_point_cloud=shape.is_point_cloud,
    )


@router.post(
    "/shapes",
    response_model=ShapeOut,
    status_code=201,
    responses=ERRORS,
    summary="Store an upload; returns its content-hash id",
)
async def put_shape(
    core: CoreDep,
    file: Annotated[UploadFile, File(description="mesh or point cloud file")],
    format: FormatField = None,
) -> ShapeOut:
    key, shape = await core.shape(file, None, format)
    return _shape_out(key, shape)


@router.get("/shapes/{shape_id}", response_model=ShapeOut, responses=ERRORS)
async def get_shape(core: CoreDep, shape_id: str) -> ShapeOut:
    shape = core.store.get(shape_id)
    if shape is None:
        raise ApiError(404, "shape_not_found", f"no stored shape with id {shape_id!r}")
    return _shape_out(shape_id, shape)


@router.delete("/shapes/{shape_id}", status_code=204, responses=ERRORS)
async def delete_shape(core: CoreDep, shape_id: str) -> Response:
    if not valid_id(shape_id):  # checked first: nothing else is looked up or touched
        raise ApiError(
            404,
            "shape_not_found",
            f"expected a shape id of 32 hex digits, got {shape_id[:64]!r}",
        )
    if not core.store.delete(shape_id):
        raise ApiError(404, "shape_not_found", f"no stored shape with id {shape_id!r}")
    return Response(status_code=204)


@router.get("/models", response_model=ModelsOut)
async def models(registry: RegistryDep) -> ModelsOut:
    support = registry.point_cloud_support()
    picks: dict[str, list[str]] = {}
    for task, kind in AUTO_MODELS:
        name = choose_model(support, task, meshes=kind == "mesh")
        picks.setdefault(name, []).append(f"{task}/{kind}")
    out = []
    for name in registry.names():
        info = registry.get(name).info()
        out.append(ModelOut(**info, auto_for=picks.get(name, []), default=name == registry.default))
    return ModelsOut(default=registry.default, models=out)


@router.get("/healthz", response_model=Health)
async def healthz() -> Health:
    return Health(status="ok")


@router.get("/readyz", response_model=Health, responses={503: {"model": Health}})
async def readyz(request: Request) -> Any:
    registry = getattr(request.app.state, "registry", None)
    if registry is None:
        return JSONResponse({"status": "starting", "models": []}, 503)
    return Health(status="ready", models=registry.names())


@router.get("/metrics", response_class=PlainTextResponse)
async def metrics(request: Request) -> PlainTextResponse:
    m: Metrics = request.app.state.metrics
    store: ShapeStore = request.app.state.store
    extra = (
        "# TYPE lscnn_spectrum_cache_hits_total counter\n"
        f"lscnn_spectrum_cache_hits_total {store.hits}\n"
        "# TYPE lscnn_spectrum_cache_misses_total counter\n"
        f"lscnn_spectrum_cache_misses_total {store.misses}\n"
    )
    return PlainTextResponse(m.render() + extra, media_type="text/plain; version=0.0.4")
