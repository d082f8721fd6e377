"""One settings object, read from ``LSCNN_*`` environment variables."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from lscnn.registry import default_model_dir


class Settings(BaseSettings):
    """Service configuration; every field is ``LSCNN_<NAME>`` in the environment."""

    model_config = SettingsConfigDict(env_prefix="LSCNN_", protected_namespaces=())

    model_dir: Path = Field(default_factory=default_model_dir, description="folder of *.onnx")
    default_model: str | None = Field(None, description="model used when a request names none")
    cache_dir: Path | None = Field(
        default_factory=lambda: Path.home() / ".cache" / "lscnn",
        description="disk cache of uploaded shapes and their spectra (None: memory only)",
    )
    cache_entries: int = Field(64, ge=1, description="shapes kept in memory (LRU)")
    cache_disk_entries: int = Field(2000, ge=1, description="shapes kept on disk (LRU)")
    max_upload_bytes: int = Field(64 * 1024 * 1024, ge=1, description="enforced while reading")
    max_vertices: int = Field(250_000, ge=1)
    request_timeout_s: float = Field(120.0, gt=0, description="compute time limit per request")
    workers: int = Field(2, ge=1, description="concurrent compute jobs")
    queue_size: int = Field(8, ge=0, description="jobs waiting beyond workers before 503")
    onnx_threads: int | None = Field(None, ge=1, description="onnxruntime intra-op threads")
    retry_after_s: int = Field(2, ge=1, description="Retry-After on 503")


@lru_cache
def get_settings() -> Settings:
    """The process-wide settings (tests override this dependency)."""
    return Settings()
