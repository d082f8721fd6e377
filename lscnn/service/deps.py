"""Route dependencies: the app's shared objects as ``Annotated`` aliases.

A route asks for ``registry: RegistryDep`` instead of repeating
``Annotated[ModelRegistry, Depends(get_registry)]``; tests replace any of them
with ``app.dependency_overrides[get_...]``.
"""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Request

from lscnn.registry import ModelRegistry
from lscnn.service.metrics import Metrics
from lscnn.service.pool import ComputePool
from lscnn.service.settings import Settings, get_settings
from lscnn.service.store import ShapeStore

__all__ = [
    "MetricsDep",
    "PoolDep",
    "RegistryDep",
    "SettingsDep",
    "StoreDep",
    "get_metrics",
    "get_pool",
    "get_registry",
    "get_store",
]


def get_registry(request: Request) -> ModelRegistry:
    return request.app.state.registry


def get_store(request: Request) -> ShapeStore:
    return request.app.state.store


def get_pool(request: Request) -> ComputePool:
    return request.app.state.pool


def get_metrics(request: Request) -> Metrics:
    return request.app.state.metrics


SettingsDep = Annotated[Settings, Depends(get_settings)]
RegistryDep = Annotated[ModelRegistry, Depends(get_registry)]
StoreDep = Annotated[ShapeStore, Depends(get_store)]
PoolDep = Annotated[ComputePool, Depends(get_pool)]
MetricsDep = Annotated[Metrics, Depends(get_metrics)]
