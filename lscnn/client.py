"""A Python client of the lscnn web service (standard library only: ``urllib``).

    from lscnn.client import Client
    api = Client("http://127.0.0.1:8000", api_key=None, timeout=120)
    desc = api.describe("scan.ply")                  # (N, Q) float32, fetched as .npy
    found = api.correspond("a.ply", "b.ply")         # found.p2p_12: (N1,) int64
    stored = api.put_shape(trimesh_mesh)             # upload once, refer to it by id
    api.similarity(stored, [0, 10])                  # (2, N) float32

Shapes are given as the library takes them (:func:`lscnn.api.as_shape`): a path (sent as
the file's own bytes), a :class:`lscnn.Shape`, a ``trimesh`` object, ``(vertices, faces)``
or an ``(N, 3)`` array (sent as an exact OFF: 17 significant digits, so the server's
content-hash id is the same as for the arrays), or a :class:`StoredShape` from
:meth:`Client.put_shape` (sent by id).

Every error is a :class:`LscnnHTTPError` carrying the server's ``error`` code
(``bad_format``, ``too_many_vertices``, ``shape_not_found``, ``overloaded``, ...). A 503
(overloaded, timed out, worker lost) is retried up to ``retries`` times after the
``Retry-After`` seconds it names, each wait at most ``max_retry_wait`` seconds.

``httpx`` is not a runtime dependency of lscnn, so this uses ``urllib.request``.
"""

from __future__ import annotations

import io
import json
import logging
import os
import time
import urllib.error
import urllib.parse
import urllib.request
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.api import ShapeLike, as_shape
from lscnn.shape import Shape

__all__ = ["Client", "LscnnHTTPError", "RemoteCorrespondence", "StoredShape"]

log = logging.getLogger(__name__)

NPY = "application/x-npy"


class LscnnHTTPError(Exception):
    """A request the server refused or could not answer.

    Attributes
    ----------
    status : int
        HTTP status (0 when no answer came: connection refused, timeout).
    error : str
        The server's machine-readable code (``"unreachable"`` without an answer).
    detail : str
        What the server said was expected and found.
    """

    def __init__(self, status: int, error: str, detail: str):
        super().__init__(f"{status} {error}: {detail}")
        self.status, self.error, self.detail = status, error, detail


@dataclass(frozen=True)
class StoredShape:
    """A shape held by the server (``POST /shapes``): pass it instead of a file."""

    shape_id: str
    n_vertices: int
    n_faces: int
    is_point_cloud: bool


@dataclass(frozen=True)
class RemoteCorrespondence:
    """What ``POST /correspond`` answers.

    Attributes
    ----------
    p2p_12 : (N1,) int64
        Target vertex matched to each source vertex.
    distance : (N1,) float32
        Descriptor distance of each matched pair.
    model, method, init : str
    source_id, target_id : str
        The server's ids of the two shapes (reuse them with :class:`StoredShape`).
    source_steps, target_steps : tuple of str
        Working-copy steps.
    repaired : float
        Share of the source's area the landmark repair matched again.
    slope : float
        Spectral slope of the map: 1 between complete shapes, below
        :data:`lscnn.matching.PART_SLOPE` where the source was matched as a part of the
        target, above its inverse where the target was (``reversed``).
    reversed : bool
        The target was matched as a part of the source (the map found target -> source and
        inverted).
    share : float
        Below 1: the source was matched as a part covering this share of the target's
        area (:attr:`lscnn.api.Correspondence.share`).
    """

    p2p_12: NDArray[np.int64]
    distance: NDArray[np.float32]
    model: str
    method: str
    init: str
    source_id: str
    target_id: str
    source_steps: tuple[str, ...]
    target_steps: tuple[str, ...]
    repaired: float = 0.0
    slope: float = 1.0
    reversed: bool = False
    share: float = 1.0


def _off_bytes(shape: Shape) -> bytes:
    faces = shape.faces if shape.faces is not None else np.zeros((0, 3), np.int64)
    out = io.StringIO()
    out.write(f"OFF\n{shape.n_vertices} {len(faces)} 0\n")
    np.savetxt(out, shape.vertices, fmt="%.17g")
    if len(faces):
        np.savetxt(out, np.hstack([np.full((len(faces), 1), 3), faces]), fmt="%d")
    return out.getvalue().encode()


class Client:
    """Client of one lscnn server.

    Parameters
    ----------
    url : str
        Base URL, e.g. ``http://127.0.0.1:8000``.
    api_key : str, optional
        Sent as ``X-API-Key``.
    timeout : float
        Seconds per request (a cold correspondence of two 5000-vertex shapes takes a few).
    retries : int
        503 answers retried at most this many times.
    max_retry_wait : float
        Longest wait before a retry, whatever ``Retry-After`` says.
    """

    def __init__(
        self,
        url: str,
        api_key: str | None = None,
        timeout: float = 300.0,
        retries: int = 3,
        max_retry_wait: float = 30.0,
    ):
        if not url.startswith(("http://", "https://")):
            raise ValueError(f"expected an http:// or https:// URL, got {url!r}")
        if retries < 0:
            raise ValueError(f"expected retries >= 0, got {retries}")
        self.url = url.rstrip("/")
        self.api_key, self.timeout = api_key, float(timeout)
        self.retries, self.max_retry_wait = int(retries), float(max_retry_wait)

    # -- transport ----------------------------------------------------------
    def _request(
        self,
        method: str,
        path: str,
        fields: list[tuple[str, Any]] | None = None,
        accept: str = "application/json",
    ) -> tuple[int, bytes]:
        headers = {"Accept": accept}
        if self.api_key is not None:
            headers["X-API-Key"] = self.api_key
        body = None
        if fields is not None:
            body, ctype = _multipart(fields)
            headers["Content-Type"] = ctype
        for attempt in range(self.retries + 1):
            req = urllib.request.Request(self.url + path, body, headers, method=method)
            try:
                with urllib.request.urlopen(req, timeout=self.timeout) as resp:
                    return int(resp.status), resp.read()
            except urllib.error.HTTPError as exc:
                data = exc.read()
                if exc.code == 503 and attempt < self.retries:
                    wait = _retry_after(exc.headers.get("Retry-After"), self.max_retry_wait)
                    log.info("%s %s: 503, retry %d in %.1f s", method, path, attempt + 1, wait)
                    time.sleep(wait)
                    continue
                raise _error(exc.code, data) from None
            except (urllib.error.URLError, TimeoutError, ConnectionError) as exc:
                reason = getattr(exc, "reason", exc)
                raise LscnnHTTPError(0, "unreachable", f"{self.url}: {reason}") from exc
        raise AssertionError("unreachable")  # the loop returns or raises

    def _json(self, method: str, path: str, fields: list[tuple[str, Any]] | None = None) -> Any:
        return json.loads(self._request(method, path, fields)[1])

    def _npy(self, path: str, fields: list[tuple[str, Any]]) -> NDArray[Any]:
        _, data = self._request("POST", path, fields, accept=NPY)
        return np.load(io.BytesIO(data), allow_pickle=False)

    @staticmethod
    def _shape_fields(shape: ShapeLike, file_field: str, id_field: str) -> list[tuple[str, Any]]:
        if isinstance(shape, StoredShape):
            return [(id_field, shape.shape_id)]
        if isinstance(shape, str | os.PathLike):
            p = Path(shape)
            return [(file_field, (p.name, p.read_bytes()))]
        return [(file_field, ("shape.off", _off_bytes(as_shape(shape, what=file_field))))]

    @staticmethod
    def _model(model: str | None) -> list[tuple[str, Any]]:
        return [] if model is None else [("model", model)]

    # -- endpoints ----------------------------------------------------------
    def describe(self, shape: ShapeLike, model: str | None = None) -> NDArray[np.float32]:
        """Descriptors ``(N, Q)`` float32, one row per vertex sent (``POST /descriptors``,
        as ``.npy``). ``model=None``: the server's default (``auto``)."""
        return self._npy(
            "/descriptors", self._shape_fields(shape, "file", "shape_id") + self._model(model)
        )

    def similarity(
        self, shape: ShapeLike, vertex: int | list[int], model: str | None = None
    ) -> NDArray[np.float32]:
        """Descriptor distance from each of ``vertex`` to every vertex, ``(V, N)`` float32."""
        vs = [vertex] if isinstance(vertex, int) else list(vertex)
        fields = self._shape_fields(shape, "file", "shape_id") + self._model(model)
        return self._npy("/similarity", fields + [("vertex", str(int(v))) for v in vs])

    def correspond(
        self,
        source: ShapeLike,
        target: ShapeLike,
        model: str | None = None,
        method: str = "fmap",
    ) -> RemoteCorrespondence:
        """Dense map source -> target (``POST /correspond``)."""
        fields = self._shape_fields(source, "source", "source_id")
        fields += self._shape_fields(target, "target", "target_id")
        body = self._json("POST", "/correspond", [*fields, *self._model(model), ("method", method)])
        return RemoteCorrespondence(
            p2p_12=np.asarray(body["map"], dtype=np.int64),
            distance=np.asarray(body["distance"], dtype=np.float32),
            model=body["model"],
            method=body["method"],
            init=body["init"],
            source_id=body["source_id"],
            target_id=body["target_id"],
            source_steps=tuple(body["source_working_copy"]),
            target_steps=tuple(body["target_working_copy"]),
            repaired=float(body.get("repaired", 0.0)),
            slope=float(body.get("slope", 1.0)),
            reversed=bool(body.get("reversed", False)),
            share=float(body.get("share", 1.0)),
        )

    def put_shape(self, shape: ShapeLike) -> StoredShape:
        """Upload a shape once (``POST /shapes``); its id is the hash of its arrays."""
        if isinstance(shape, StoredShape):
            return shape
        return StoredShape(**self._json("POST", "/shapes", self._shape_fields(shape, "file", "")))

    def get_shape(self, shape_id: str | StoredShape) -> StoredShape:
        """What the server holds under ``shape_id``; ``shape_not_found`` if nothing."""
        sid = shape_id.shape_id if isinstance(shape_id, StoredShape) else shape_id
        return StoredShape(**self._json("GET", f"/shapes/{urllib.parse.quote(sid, safe='')}"))

    def delete_shape(self, shape_id: str | StoredShape) -> None:
        """Forget a shape and everything derived from it."""
        sid = shape_id.shape_id if isinstance(shape_id, StoredShape) else shape_id
        self._request("DELETE", f"/shapes/{urllib.parse.quote(sid, safe='')}")

    def models(self) -> dict[str, Any]:
        """``GET /models``: ``{"default": ..., "models": [{"name", "dim", ...}, ...]}``."""
        out: dict[str, Any] = self._json("GET", "/models")
        return out


def _retry_after(value: str | None, cap: float) -> float:
    try:
        wait = float(value) if value is not None else 1.0
    except ValueError:  # an HTTP date, or garbage: wait a second
        wait = 1.0
    return min(max(wait, 0.0), cap)


def _error(status: int, data: bytes) -> LscnnHTTPError:
    try:
        body = json.loads(data)
        return LscnnHTTPError(status, str(body["error"]), str(body.get("detail", "")))
    except (ValueError, KeyError, TypeError):
        text = data[:200].decode("utf-8", "replace")
        return LscnnHTTPError(status, "http_error", text)


def _multipart(fields: list[tuple[str, Any]]) -> tuple[bytes, str]:
    """``multipart/form-data`` body: ``(name, str)`` fields and ``(name, (filename, bytes))``
    files."""
    boundary = uuid.uuid4().hex
    out = io.BytesIO()
    for name, value in fields:
        out.write(f"--{boundary}\r\n".encode())
        if isinstance(value, tuple):
            filename, data = value
            filename = str(filename).replace('"', "%22").replace("\r", "").replace("\n", "")
            out.write(
                f'Content-Disposition: form-data; name="{name}"; filename="{filename}"\r\n'
                "Content-Type: application/octet-stream\r\n\r\n".encode()
            )
            out.write(data)
        else:
            out.write(f'Content-Disposition: form-data; name="{name}"\r\n\r\n{value}'.encode())
        out.write(b"\r\n")
    out.write(f"--{boundary}--\r\n".encode())
    return out.getvalue(), f"multipart/form-data; boundary={boundary}"
