"""Command-line entry point.

    lscnn describe SHAPE [--method auto|lscnn2_fmap|lscnn2|...|hks|wks|gps|geovec]
        -o out.npy|out.txt
    lscnn correspond SOURCE TARGET -o map.txt|map.vts|map.npy [--model auto] [--method fmap|nn]
        [--fmap C_21.npy] [--ply transfer.ply]
    lscnn batch describe INPUTS... -o DIR [--model auto] [--jobs N]
    lscnn batch correspond (--pairs pairs.txt | --template T INPUTS...) -o DIR [--jobs N]
        [--engine dask | --scheduler tcp://HOST:8786]
    lscnn serve [--host 127.0.0.1] [--port 8000]

Learned models come from the registry (the package's ``lscnn/models/*.onnx``), which also fixes
the spectral settings their inputs need; no torch is involved. Exit status:
0 success, 1 a batch item failed (see DIR/report.json), 2 a bad input or flag.
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from threadpoolctl import threadpool_limits

from lscnn import __version__, api
from lscnn.api import Pipeline, as_shape, default_registry
from lscnn.atomic import atomic_write
from lscnn.batch import (
    Engine,
    Report,
    expand_inputs,
    make_engine,
    map_bytes,
    npy_bytes,
    read_pairs,
    run_correspond,
    run_describe,
)
from lscnn.errors import ShapeError
from lscnn.io import SUPPORTED_FORMATS, load_shape
from lscnn.registry import AUTO, ModelRegistry, SpectralDescriptor, UnknownModelError
from lscnn.shape import Shape
from lscnn.spectrum import SpectralSettings, SpectralShape

log = logging.getLogger("lscnn")


class UsageError(ValueError):
    """A flag or path the command cannot use (exit status 2)."""


def _settings_from_flags(args: argparse.Namespace, base: SpectralSettings) -> SpectralSettings:
    changes = {
        key: getattr(args, key)
        for key in ("k", "operator", "normalization")
        if getattr(args, key) is not None
    }
    return replace(base, **changes)


def _suffix(path: str, allowed: tuple[str, ...], flag: str) -> str:
    ext = Path(path).suffix.lower().lstrip(".")
    if ext not in allowed:
        raise UsageError(
            f"{flag}: expected a file name ending in {', '.join('.' + a for a in allowed)}, "
            f"got {path!r}"
        )
    return ext


#: Flags that set the spectrum or the size of a classic descriptor (hks, wks, gps, geovec).
SPECTRAL_FLAGS = ("k", "q", "operator", "normalization")


def _describe(args: argparse.Namespace) -> int:
    ext = _suffix(args.output, ("npy", "txt"), "-o")
    flags = [f"--{name}" for name in SPECTRAL_FLAGS if getattr(args, name) is not None]
    if args.method == AUTO and flags:
        raise UsageError(
            f"{', '.join(flags)}: expected --method hks, wks, gps or geovec with them, got auto"
        )
    if args.method != "geovec" and not flags:
        # a registered model as the service runs it: working copy, proxy, spectrum, model
        shape = load_shape(args.shape, args.format, max_vertices=args.max_vertices)
        desc = api.describe(shape, model=args.method, model_dir=args.model_dir)
        _write_descriptors(args.output, ext, desc)
        log.info(
            "%s: %d vertices, model %s -> %s",
            args.shape,
            shape.n_vertices,
            args.method,
            args.output,
        )
        return 0
    registry = ModelRegistry.discover(args.model_dir)
    if args.method == "geovec":
        settings = _settings_from_flags(args, SpectralSettings())
        model = None
    else:
        model = registry.get(args.method)
        if isinstance(model, SpectralDescriptor):
            settings = _settings_from_flags(args, model.settings)
            model = SpectralDescriptor(model.name, settings, dim=args.q or model.dim)
        else:
            settings = model.settings
            asked = _settings_from_flags(args, settings)
            if asked != settings:
                raise ShapeError(
                    f"model {model.name} needs its inputs computed with "
                    f"{settings.spectrum_dict()}, got {asked.spectrum_dict()}"
                )
    shape = load_shape(args.shape, args.format, k=settings.k, max_vertices=args.max_vertices)
    sshape = SpectralShape(shape, settings)
    desc = sshape.geometry_vectors if model is None else model.describe(sshape)
    _write_descriptors(args.output, ext, desc)
    log.info(
        "%s: %d vertices, operator %s, %s descriptors of dim %d -> %s",
        args.shape,
        shape.n_vertices,
        sshape.spectrum.operator,
        args.method,
        desc.shape[1],
        args.output,
    )
    return 0


def _write_descriptors(path: str, ext: str, desc: NDArray) -> None:
    desc = np.ascontiguousarray(desc, dtype=np.float32)
    if ext == "npy":
        np.save(path, desc, allow_pickle=False)
    else:  # one row per vertex, Q columns; float32 round-trips through 9 digits
        np.savetxt(path, desc, fmt="%.9g")


def position_colors(vertices: NDArray[np.float64]) -> NDArray[np.uint8]:
    """RGB by position in the bounding box, ``0.12 + 0.83 t`` per axis (the viewer's
    ``positionColors``), as ``(N, 3)`` bytes."""
    v = np.asarray(vertices, dtype=np.float64)
    lo, hi = v.min(axis=0), v.max(axis=0)
    span = hi - lo
    t = np.where(span > 0, (v - lo) / np.where(span > 0, span, 1.0), 0.5)
    return np.round((0.12 + 0.83 * t) * 255).astype(np.uint8)


def _correspond(args: argparse.Namespace) -> int:
    fmt = _suffix(args.output, ("txt", "vts", "npy"), "-o")
    if args.fmap is not None:
        _suffix(args.fmap, ("npy",), "--fmap")
    if args.ply is not None:
        _suffix(args.ply, ("ply",), "--ply")
    pipe = Pipeline(default_registry(args.model_dir))
    s1 = as_shape(args.source, max_vertices=args.max_vertices, what="source")
    s2 = as_shape(args.target, max_vertices=args.max_vertices, what="target")
    k1, k2 = pipe.key(s1), pipe.key(s2)
    found = pipe.correspond((k1, s1), (k2, s2), args.model, args.method)
    atomic_write(Path(args.output), map_bytes(found.p2p_12, fmt))
    if args.fmap is not None:
        atomic_write(Path(args.fmap), npy_bytes(found.C_21))
    if args.ply is not None:
        # as the viewer does: the map target -> source names a source vertex for every
        # target vertex, which takes the colour of that source vertex's position
        back = pipe.correspond((k2, s2), (k1, s1), found.model, args.method)
        _write_transfer_ply(Path(args.ply), s2, position_colors(s1.vertices)[back.p2p_12])
    log.info(
        "%s -> %s: %s (%s, init %s, repaired %.3f, slope %.3f%s%s), %d source vertices -> %s; %s",
        args.source,
        args.target,
        found.method,
        found.model,
        found.init,
        found.repaired,
        found.slope,
        ", the target matched as a part" * found.reversed,
        f", matched as a part of share {found.share:.3f}" * (found.share < 1.0),
        len(found.p2p_12),
        args.output,
        {k: round(v, 3) for k, v in found.seconds.items()},
    )
    return 0


def _write_transfer_ply(path: Path, shape: Shape, rgb: NDArray[np.uint8]) -> None:
    import trimesh

    rgba = np.hstack([rgb, np.full((len(rgb), 1), 255, np.uint8)])
    geom: trimesh.Trimesh | trimesh.PointCloud
    if shape.is_point_cloud:
        geom = trimesh.PointCloud(shape.vertices, colors=rgba)
    else:
        geom = trimesh.Trimesh(shape.vertices, shape.faces, vertex_colors=rgba, process=False)
    data = geom.export(file_type="ply")  # binary PLY: bytes
    assert isinstance(data, bytes)
    atomic_write(path, data)


def _engine(args: argparse.Namespace) -> Engine:
    return make_engine(args.jobs, args.engine, args.scheduler, args.memory_limit)


def _batch_done(report: Report) -> int:
    sys.stderr.write(report.summary() + "\n")
    return 1 if report.failed else 0


def _batch_describe(args: argparse.Namespace) -> int:
    eng = _engine(args)
    try:
        report = run_describe(
            args.inputs,
            args.output,
            model=args.model,
            model_dir=args.model_dir,
            engine=eng,
            max_vertices=args.max_vertices,
        )
    finally:
        eng.close()
    return _batch_done(report)


def _batch_correspond(args: argparse.Namespace) -> int:
    if (args.pairs is None) == (args.template is None):
        raise UsageError("expected exactly one of --pairs or --template")
    if args.pairs is not None:
        if args.inputs:
            raise UsageError(f"--pairs takes no INPUTS, got {len(args.inputs)}")
        pairs = read_pairs(args.pairs)
    else:
        if not args.inputs:
            raise UsageError("--template needs INPUTS (files or folders) to match to it")
        tpl = Path(args.template)
        if not tpl.is_file():
            raise FileNotFoundError(f"template {args.template!r} is not a file")
        pairs = [(p, tpl) for p in expand_inputs(args.inputs) if p.resolve() != tpl.resolve()]
    eng = _engine(args)
    try:
        report = run_correspond(
            pairs,
            args.output,
            model=args.model,
            method=args.method,
            fmt=args.format,
            model_dir=args.model_dir,
            engine=eng,
            max_vertices=args.max_vertices,
        )
    finally:
        eng.close()
    return _batch_done(report)


def _add_model_dir(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--model-dir", default=None, help="folder of .onnx models (default: the shipped models)"
    )


def _add_engine_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("-o", "--output", required=True, help="output folder (created)")
    p.add_argument("--model", default=AUTO, help="a registered model, or auto (default)")
    _add_model_dir(p)
    p.add_argument("--max-vertices", type=int, default=250_000)
    p.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    p.add_argument("--engine", choices=("local", "dask"), default="local")
    p.add_argument(
        "--scheduler",
        default=None,
        help="dask scheduler address, e.g. tcp://HOST:8786 (implies --engine dask; without "
        "it --engine dask starts a LocalCluster of --jobs workers, at least 2)",
    )
    p.add_argument(
        "--memory-limit",
        default="4GiB",
        help="memory per worker of the LocalCluster (default 4GiB); on a cluster, give "
        "--memory-limit to `dask worker`",
    )


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="lscnn", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress")
    parser.add_argument("--version", action="version", version=f"lscnn {__version__}")
    parser.add_argument(
        "--blas-threads",
        type=int,
        default=1,
        metavar="N",
        help="BLAS threads of this process (default 1: the sparse solves gain nothing from "
        "more, and threads contend with each other; 0 keeps the library's default); "
        "`serve` uses LSCNN_BLAS_THREADS instead",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    d = sub.add_parser("describe", help="compute dense descriptors of one shape")
    d.add_argument("shape", help="mesh or point cloud file")
    d.add_argument(
        "--method",
        default=AUTO,
        help="auto (default: the model the service picks for the input), a registered model "
        "(lscnn2_fmap, lscnn2, lscnn2_oriented, lscnn1, nn1, osd, hks, wks, gps) or geovec; "
        "without spectrum flags a model runs as in the service (working copy, proxy)",
    )
    d.add_argument(
        "-o",
        "--output",
        required=True,
        help="output file, float32 (N, Q): .npy, or .txt (one row per vertex)",
    )
    d.add_argument("--format", choices=SUPPORTED_FORMATS, default=None, help="override sniffing")
    d.add_argument("--k", type=int, default=None, help="eigenpairs K (default: the model's, 300)")
    d.add_argument("--q", type=int, default=None, help="Q for hks/wks/gps (default 16)")
    d.add_argument("--operator", choices=("auto", "cotangent", "robust", "graph"), default=None)
    d.add_argument("--normalization", choices=("area", "diameter", "none"), default=None)
    _add_model_dir(d)
    d.add_argument("--max-vertices", type=int, default=None)
    d.set_defaults(func=_describe)

    c = sub.add_parser(
        "correspond",
        help="dense map source -> target (what POST /correspond returns)",
        description="Dense correspondence: for every source vertex, its target vertex.",
    )
    c.add_argument("source", help="mesh or point cloud file")
    c.add_argument("target", help="mesh or point cloud file")
    c.add_argument(
        "-o",
        "--output",
        required=True,
        help=".txt (one 0-based target index per source vertex), .vts (1-based) or .npy",
    )
    c.add_argument("--model", default=AUTO, help="a registered model, or auto (default)")
    c.add_argument("--method", choices=("fmap", "nn"), default="fmap")
    c.add_argument("--fmap", default=None, help="also write the functional map C_21 (.npy)")
    c.add_argument(
        "--ply",
        default=None,
        help="also write the target coloured by the source's coordinates through the map "
        "(.ply; computes the map target -> source, as the viewer does)",
    )
    _add_model_dir(c)
    c.add_argument("--max-vertices", type=int, default=None)
    c.set_defaults(func=_correspond)

    b = sub.add_parser("batch", help="describe or correspond many shapes (resumable)")
    bsub = b.add_subparsers(dest="batch_command", required=True)
    bd = bsub.add_parser("describe", help="descriptors of every input to DIR/<name>.npy")
    bd.add_argument("inputs", nargs="+", help="files or folders")
    _add_engine_flags(bd)
    bd.set_defaults(func=_batch_describe)
    bc = bsub.add_parser("correspond", help="maps of pairs to DIR/<source>__<target>.<format>")
    bc.add_argument("inputs", nargs="*", help="with --template: files or folders")
    bc.add_argument("--pairs", default=None, help="file of 'SOURCE TARGET' lines")
    bc.add_argument("--template", default=None, help="map every input to this shape")
    bc.add_argument("--method", choices=("fmap", "nn"), default="fmap")
    bc.add_argument("--format", choices=("txt", "vts", "npy"), default="txt")
    _add_engine_flags(bc)
    bc.set_defaults(func=_batch_correspond)

    sv = sub.add_parser("serve", help="start the web service (uvicorn)")
    sv.add_argument("--host", default="127.0.0.1", help="default 127.0.0.1 (local only)")
    sv.add_argument("--port", type=int, default=8000)
    sv.add_argument("--log-level", default="info")
    sv.set_defaults(func=_serve)
    return parser


def _serve(args: argparse.Namespace) -> int:
    try:
        import uvicorn

        import lscnn.service.app  # noqa: F401  (the web stack, imported before serving)
    except ImportError as exc:
        sys.stderr.write(
            f"lscnn: error: serve needs the web stack ({exc.name} is missing): "
            "pip install 'lscnn[serve]'\n"
        )
        return 2

    uvicorn.run(
        "lscnn.service.app:create_app",
        factory=True,
        host=args.host,
        port=args.port,
        log_level=args.log_level,
    )
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    if args.blas_threads < 0:
        parser.error(f"--blas-threads: expected N >= 0, got {args.blas_threads}")
    limit = args.blas_threads > 0 and args.func is not _serve
    try:
        with threadpool_limits(limits=args.blas_threads if limit else None, user_api="blas"):
            return int(args.func(args))
    except (ShapeError, UnknownModelError, FileNotFoundError, ValueError) as exc:
        sys.stderr.write(f"lscnn: error: {exc}\n")
        return 2


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
