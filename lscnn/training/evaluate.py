"""Evaluation CLI: CMC, ROC, Princeton curves, mean geodesic error, symmetric flips.

    python -m lscnn.training.evaluate --test faust --tag faust-trained \
        --methods hks wks gps osd=runs/faust/osd/best.pt lscnn2=runs/faust/lscnn2/best.pt

Protocol: all unordered pairs of the test split (190 for 20 shapes), source =
the first shape of the pair. 1000 fixed random template points (seed 0) are
matched by nearest neighbour in descriptor space against every target vertex.
Errors are heat-method geodesic distances (potpourri3d) on the unit-area
target, i.e. r / sqrt(area). A *flip* is a match more than 0.05 from the ground
truth but within 0.05 of the mirrored ground truth (``.sym.vts``). HKS, WKS
and GPS use the first ``--k-classic`` (default 100) eigenpairs and Q = 16.
Writes ``<out>/<tag>__<test>.json``.
"""

from __future__ import annotations

import argparse
import json
import logging
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.descriptors import gps, hks, wks
from lscnn.metrics import (
    PRINCETON_RADII,
    cmc_curve,
    match_ranks,
    nearest_neighbors,
    princeton_curve,
    roc_curve,
)
from lscnn.training.data import CACHE_DIR, RESULTS_DIR, Item, load_items, model_inputs, split
from lscnn.training.geodesics import GEO_CACHE, geodesics_from

log = logging.getLogger(__name__)

RESULTS = RESULTS_DIR / "eval"
Describe = Callable[[Item], NDArray[np.float32]]


def spectral(fn: Callable[..., NDArray[np.float64]], k: int) -> Describe:
    """A descriptor ``fn(evals, evecs)`` of the first ``k`` eigenpairs."""

    def describe(item: Item) -> NDArray[np.float32]:
        s = item.spectrum
        return fn(s.evals[:k], s.evecs[:, :k]).astype(np.float32)

    return describe


def classic(name: str, k: int) -> Describe:
    table: dict[str, Callable[..., NDArray[np.float64]]] = {"hks": hks, "wks": wks, "gps": gps}
    return spectral(table[name], k)


def learned(checkpoint: Path) -> tuple[Describe, dict[str, Any]]:
    import torch

    from lscnn.training.config import TrainConfig
    from lscnn.training.models import build_model
    from lscnn.training.train import Tensors

    ck = torch.load(checkpoint, weights_only=False)
    cfg = TrainConfig.from_dict(ck["config"])
    model = build_model(cfg)
    model.load_state_dict(ck["state_dict"])
    model.eval()

    def describe(item: Item) -> NDArray[np.float32]:
        inputs = model_inputs(item, cfg.orientation_scales, cfg.orientation_smooth)
        with torch.no_grad():
            return model(*Tensors.of(inputs).args()).numpy()

    info = {
        "checkpoint": str(checkpoint),
        "config": cfg.name,
        "model": cfg.model,
        "train_collections": list(cfg.train_collections),
        "step": ck["step"],
    }
    return describe, info


def onnx_model(path: Path) -> tuple[Describe, dict[str, Any]]:
    """Descriptors from an exported ONNX file (the serving path, no torch)."""
    from lscnn.registry import OnnxDescriptor

    model = OnnxDescriptor(path)

    def describe(item: Item) -> NDArray[np.float32]:
        s = item.spectrum
        inputs = model_inputs(item, model.orientation_scales, model.orientation_smooth)
        return model.run(inputs.geovec, s.evecs, s.evals, s.mass)

    return describe, {"onnx": str(path), "model": model.kind, "name": model.name}


def parse_methods(specs: list[str], k_classic: int) -> tuple[dict[str, Describe], dict[str, Any]]:
    """``["hks", "lscnn2=run/best.pt", "x=model.onnx"]`` -> descriptors and their info."""
    methods: dict[str, Describe] = {}
    info: dict[str, Any] = {}
    for spec in specs:
        if "=" in spec:
            name, path = spec.split("=", 1)
            loader = onnx_model if path.endswith(".onnx") else learned
            methods[name], info[name] = loader(Path(path))
        else:
            methods[spec] = classic(spec, k_classic)
            info[spec] = {"k": k_classic, "q": 16}
    return methods, info


def match_errors(
    q: NDArray[np.float32],
    target: NDArray[np.float32],
    geo: NDArray[np.float32],
    geo_sym: NDArray[np.float32],
) -> tuple[NDArray[np.int64], NDArray[np.float32], NDArray[np.float32]]:
    """Nearest-neighbour matches of ``q`` (S, Q) among ``target`` (N, Q) descriptors and their
    geodesic errors (S,) against the ground truth and its mirror (rows of ``geo``, ``geo_sym``)."""
    p2p, _ = nearest_neighbors(q, target)
    rows = np.arange(len(q))
    return p2p, geo[rows, p2p], geo_sym[rows, p2p]


def protocol_pairs(n_items: int) -> list[tuple[int, int]]:
    """The protocol's pairs: every (i, j) with i < j, the template points of
    item i matched into item j, in the order the results list them."""
    return [(i, j) for i in range(n_items) for j in range(i + 1, n_items)]


def protocol_geodesics(
    items: list[Item],
    rng: np.random.Generator,
    n_points: int = 1000,
    progress: bool = True,
    geo_cache: Path = GEO_CACHE,
) -> tuple[NDArray[np.int64], list[NDArray[np.float32]], list[NDArray[np.float32]]]:
    """The protocol's template points and their geodesics on every item.

    Returns
    -------
    pts : (S,) int
        Sorted template points, drawn from ``rng``.
    geo, geo_sym : list of (S, N_i) float32
        Distances on item i from the ground-truth vertex of each point, and
        from its mirrored ground truth, in units of sqrt(area).
    """
    from tqdm import tqdm

    t_size = items[0].t2v.shape[0]
    pts = np.sort(rng.choice(t_size, size=n_points, replace=False))
    geo, geo_sym = [], []
    for it in tqdm(items, desc="geodesics", disable=not progress):
        if it.t2v_sym is None:
            raise ValueError(f"{it.ref.name}: expected a mirrored ground truth, got none")
        geo.append(geodesics_from(it, it.t2v[pts], geo_cache))
        geo_sym.append(geodesics_from(it, it.t2v_sym[pts], geo_cache))
    return pts, geo, geo_sym


def evaluate(
    items: list[Item],
    methods: dict[str, Describe],
    n_points: int = 1000,
    seed: int = 0,
    progress: bool = True,
    geo_cache: Path = GEO_CACHE,
) -> dict[str, dict[str, Any]]:
    """Run the protocol on all pairs of ``items`` for every method."""
    from tqdm import tqdm

    rng = np.random.default_rng(seed)
    pts, geo, geo_sym = protocol_geodesics(items, rng, n_points, progress, geo_cache)
    pairs = protocol_pairs(len(items))
    out: dict[str, dict[str, Any]] = {}
    for name, describe in methods.items():
        t0 = time.perf_counter()
        desc = [describe(it) for it in items]
        t_desc = time.perf_counter() - t0
        errs, flips, ranks, pos_d, neg_d = [], [], [], [], []
        hits_r005, hits_cmc1 = [], []
        for i, j in tqdm(pairs, desc=name, disable=not progress):
            src = items[i].t2v[pts]
            gt = items[j].t2v[pts]
            q = desc[i][src]
            _, e, es = match_errors(q, desc[j], geo[j], geo_sym[j])
            errs.append(e)
            flips.append((e > 0.05) & (es <= 0.05))
            ranks.append(match_ranks(q, desc[j], gt))
            hits_r005.append(int(np.sum(e <= 0.05)))
            hits_cmc1.append(int(np.sum(ranks[-1] == 0)))
            pos_d.append(np.linalg.norm(q - desc[j][gt], axis=1))
            rnd = rng.integers(0, items[j].n_vertices, size=n_points)
            neg_d.append(np.linalg.norm(q - desc[j][rnd], axis=1))
        e_all = np.concatenate(errs)
        fpr, tpr, eer = roc_curve(np.concatenate(pos_d), np.concatenate(neg_d))
        cmc = cmc_curve(np.concatenate(ranks), 100)
        princeton = princeton_curve(e_all)
        out[name] = {
            "pairs": len(pairs),
            "points_per_pair": n_points,
            "acc_r005": float(np.mean(e_all <= 0.05)),
            "acc_r0025": float(np.mean(e_all <= 0.025)),
            "mean_geodesic_error": float(e_all.mean()),
            "flip_share": float(np.mean(np.concatenate(flips))),
            "cmc1": float(cmc[0]),
            "cmc10": float(cmc[9]),
            "eer": eer,
            "cmc": cmc.tolist(),
            "roc_fpr": fpr.tolist(),
            "roc_tpr": tpr.tolist(),
            "princeton_r": PRINCETON_RADII.tolist(),
            "princeton": princeton.tolist(),
            "descriptor_seconds": t_desc,
            # hits per pair (same order as ``pairs`` of the report), for the
            # shape bootstrap of ``lscnn.training.compare``
            "per_pair": {"acc_r005": hits_r005, "cmc1": hits_cmc1},
        }
        log.info(
            "%s: acc@0.05 %.3f, mean err %.3f, cmc@1 %.3f, flips %.3f",
            name,
            out[name]["acc_r005"],
            out[name]["mean_geodesic_error"],
            out[name]["cmc1"],
            out[name]["flip_share"],
        )
    return out


def add_protocol_arguments(parser: argparse.ArgumentParser) -> None:
    """The options every protocol CLI shares (this one and ``lscnn.training.symmetry``)."""
    parser.add_argument("--test", required=True, choices=("faust", "faust_r", "scape_r"))
    parser.add_argument(
        "--methods",
        nargs="+",
        required=True,
        help="hks wks gps, or NAME=CHECKPOINT.pt or NAME=MODEL.onnx for learned models",
    )
    parser.add_argument("--k-classic", type=int, default=100)
    parser.add_argument("--points", type=int, default=1000)
    parser.add_argument("--cache", type=Path, default=CACHE_DIR)
    parser.add_argument("--out", type=Path, default=RESULTS)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter
    )
    add_protocol_arguments(parser)
    parser.add_argument("--tag", required=True, help="e.g. faust-trained")
    parser.add_argument(
        "--split",
        default="test",
        choices=("test", "val"),
        help="val: the validation split (FAUST subject 8), for model selection; "
        "the file name gets a _val suffix",
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s")
    from lscnn.spectrum import SpectralSettings

    methods, info = parse_methods(args.methods, args.k_classic)
    items = load_items(split(args.test, args.split), SpectralSettings(), args.cache)
    res = evaluate(items, methods, n_points=args.points)
    report = {
        "test": args.test,
        "split": args.split,
        "tag": args.tag,
        "command": "python -m lscnn.training.evaluate "
        + " ".join(argv or __import__("sys").argv[1:]),
        "protocol": "NN matching of 1000 fixed template points over all test pairs; "
        "heat-method geodesics (potpourri3d) on unit-area targets (r / sqrt(area))",
        "methods": info,
        "shapes": [it.ref.name for it in items],
        "pairs": [list(ij) for ij in protocol_pairs(len(items))],
        "results": res,
    }
    args.out.mkdir(parents=True, exist_ok=True)
    suffix = "" if args.split == "test" else f"_{args.split}"
    path = args.out / f"{args.tag}__{args.test}{suffix}.json"
    path.write_text(json.dumps(report, indent=1))
    log.info("wrote %s", path)


if __name__ == "__main__":
    main()
