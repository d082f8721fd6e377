"""One settings object, read from ``LSCNN_*`` environment variables."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from pydantic import Field, SecretStr, field_validator, model_validator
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
    max_similarity_values: int = Field(
        2_000_000,
        ge=1,
        description="distances per /similarity answer (vertex values x N): 8 per vertex at "
        "250000 vertices, 400 at 5000 (a JSON answer of about 24 MB)",
    )
    cache_max_bytes: int = Field(
        2 * 1024**3,
        ge=1,
        description="disk budget of the cache folder (shapes and spectra together); least "
        "recently used entries are removed first",
    )
    request_timeout_s: float = Field(120.0, gt=0, description="compute time limit per request")
    workers: int = Field(2, ge=1, description="concurrent compute jobs")
    queue_size: int = Field(8, ge=0, description="jobs waiting beyond workers before 503")
    onnx_threads: int | None = Field(None, ge=1, description="onnxruntime intra-op threads")
    blas_threads: int | None = Field(
        1,
        ge=1,
        description="BLAS threads per process (None: the library's default); 1 keeps "
        "concurrent jobs and onnxruntime from oversubscribing the cores",
    )
    match_threads: int = Field(
        2,
        ge=1,
        description="threads the functional-map candidates of one /correspond are fitted in "
        "(2: two at a time, lower latency on idle cores; 1: in turn, stopping at the first "
        "accepted one, less work per request under load); the map is the same",
    )
    retry_after_s: int = Field(2, ge=1, description="Retry-After on 503")
    spectrum_processes: int = Field(
        2,
        ge=0,
        description="worker processes for new spectra (0: in the request's thread); sparse "
        "solves do not scale in threads, so only processes compute two spectra at once, "
        "and a lone spectrum hands its eigensolver's slices to them",
    )
    proxy_above: int = Field(
        30_000,
        ge=200,
        description="shapes with more vertices get their spectrum on a simplified proxy",
    )
    proxy_vertices: int = Field(20_000, ge=100, description="vertices of that proxy")
    body_timeout_s: float = Field(
        30.0, gt=0, description="408 when a request body stalls this long between two chunks"
    )
    api_key: SecretStr | None = Field(
        None, description="when set, the X-API-Key every request but the probes must carry"
    )
    cors_origins: list[str] = Field(
        default_factory=list,
        description='origins allowed by CORS, a JSON list such as ["https://a.example"] '
        "(empty: no CORS headers)",
    )

    @model_validator(mode="after")
    def _proxy_smaller(self) -> Settings:
        if self.proxy_vertices >= self.proxy_above:
            raise ValueError(
                f"expected proxy_vertices below proxy_above ({self.proxy_above}), "
                f"got {self.proxy_vertices}"
            )
        return self

    @field_validator("api_key")
    @classmethod
    def _key_not_blank(cls, v: SecretStr | None) -> SecretStr | None:
        if v is not None and not v.get_secret_value().strip():
            raise ValueError("expected a non-blank API key (unset LSCNN_API_KEY to turn it off)")
        return v


@lru_cache
def get_settings() -> Settings:
    """The process-wide settings (tests override this dependency)."""
    return Settings()
