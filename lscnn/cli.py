"""Command-line entry point: ``lscnn describe SHAPE --method hks -o out.npy``."""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Sequence

import numpy as np

from lscnn.errors import ShapeError
from lscnn.io import SUPPORTED_FORMATS, load_shape
from lscnn.spectrum import SpectralSettings, SpectralShape

log = logging.getLogger("lscnn")

METHODS = ("hks", "wks", "gps", "geovec")


def _describe(args: argparse.Namespace) -> int:
    settings = SpectralSettings(k=args.k, operator=args.operator, normalization=args.normalization)
    shape = load_shape(args.shape, args.format, k=settings.k, max_vertices=args.max_vertices)
    sshape = SpectralShape(shape, settings)
    if args.method == "hks":
        desc = sshape.hks(q=args.q)
    elif args.method == "wks":
        desc = sshape.wks(q=args.q)
    elif args.method == "gps":
        desc = sshape.gps(q=args.q)
    else:
        desc = sshape.geometry_vectors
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
    d.add_argument("--method", choices=METHODS, default="hks")
    d.add_argument("-o", "--output", required=True, help="output .npy file, float32 (N, Q)")
    d.add_argument("--format", choices=SUPPORTED_FORMATS, default=None, help="override sniffing")
    d.add_argument("--k", type=int, default=300, help="eigenpairs K (default 300)")
    d.add_argument("--q", type=int, default=16, help="descriptor dimension Q (default 16)")
    d.add_argument("--operator", choices=("auto", "cotangent", "robust", "graph"), default="auto")
    d.add_argument("--normalization", choices=("area", "diameter", "none"), default="area")
    d.add_argument("--max-vertices", type=int, default=None)
    d.set_defaults(func=_describe)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    try:
        return int(args.func(args))
    except (ShapeError, FileNotFoundError) as exc:
        sys.stderr.write(f"lscnn: error: {exc}\n")
        return 2


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
