"""Command-line entry point.

    lscnn describe SHAPE --method lscnn2|lscnn2_oriented|lscnn1|nn1|osd|hks|wks|gps|geovec
        -o out.npy
    lscnn serve [--host 127.0.0.1] [--port 8000]

Learned models come from the registry (``models/*.onnx``), which also fixes
the spectral settings their inputs need; no torch is involved.
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from lscnn.errors import ShapeError
from lscnn.io import SUPPORTED_FORMATS, load_shape
from lscnn.registry import ModelRegistry, SpectralDescriptor, UnknownModelError
from lscnn.spectrum import SpectralSettings, SpectralShape

log = logging.getLogger("lscnn")


def _settings_from_flags(args: argparse.Namespace, base: SpectralSettings) -> SpectralSettings:
    changes = {
        key: getattr(args, key)
        for key in ("k", "operator", "normalization")
        if getattr(args, key) is not None
    }
    return replace(base, **changes)


def _describe(args: argparse.Namespace) -> int:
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
    np.save(args.output, np.ascontiguousarray(desc, dtype=np.float32), allow_pickle=False)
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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="lscnn", description=__doc__)
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress")
    sub = parser.add_subparsers(dest="command", required=True)
    d = sub.add_parser("describe", help="compute dense descriptors of one shape")
    d.add_argument("shape", help="mesh or point cloud file")
    d.add_argument(
        "--method",
        default="hks",
        help="a registered model (lscnn2, lscnn2_oriented, lscnn1, nn1, osd, hks, wks, gps) "
        "or geovec",
    )
    d.add_argument("-o", "--output", required=True, help="output .npy file, float32 (N, Q)")
    d.add_argument("--format", choices=SUPPORTED_FORMATS, default=None, help="override sniffing")
    d.add_argument("--k", type=int, default=None, help="eigenpairs K (default: the model's, 300)")
    d.add_argument("--q", type=int, default=None, help="Q for hks/wks/gps (default 16)")
    d.add_argument("--operator", choices=("auto", "cotangent", "robust", "graph"), default=None)
    d.add_argument("--normalization", choices=("area", "diameter", "none"), default=None)
    d.add_argument("--model-dir", default=None, help="folder of .onnx models (default models/)")
    d.add_argument("--max-vertices", type=int, default=None)
    d.set_defaults(func=_describe)
    sv = sub.add_parser("serve", help="start the web service (uvicorn)")
    sv.add_argument("--host", default="127.0.0.1", help="default 127.0.0.1 (local only)")
    sv.add_argument("--port", type=int, default=8000)
    sv.add_argument("--log-level", default="info")
    sv.set_defaults(func=_serve)
    return parser


def _serve(args: argparse.Namespace) -> int:
    import uvicorn

    uvicorn.run(
        "service.app:create_app",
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
    try:
        return int(args.func(args))
    except (ShapeError, UnknownModelError, FileNotFoundError) as exc:
        sys.stderr.write(f"lscnn: error: {exc}\n")
        return 2


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
