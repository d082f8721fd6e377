"""``/correspond`` quality on FAUST_r (or SCAPE_r) test pairs: ``nn`` against ``fmap``.

Runs the code path of the route on clean meshes (registry model -> descriptors ->
``lscnn.matching.match``, whose fmap tries the initialisations of
``lscnn.matching.CANDIDATES`` in order and keeps the first accepted map, else the one of
lowest energy)
on all 190 pairs of the 20 FAUST_r (``--test scape_r``: SCAPE_r) test shapes, 1000
fixed template points per pair, heat-method geodesic errors on the unit-area target (units of
sqrt(area)), and the share of left/right flips (error > 0.05 but within 0.05
of the mirrored ground truth). Writes ``benchmarks/results/correspond_<test>.json``.
The models come from the registry of the shipped models (``--model-dir`` picks another folder).

    python benchmarks/correspond_faust_r.py [--models lscnn2 wks] [--pairs 190] [--test scape_r]
        [--split val] [--fits service model wks] [--no-refine]

``--fits`` names the fmap initialisations: ``service`` (what ``/correspond`` does, the
default), or one fixed candidate of :func:`lscnn.matching.match` (``model+wks``, ``model``,
``wks``, each optionally ``@<k>`` for its fit's basis size, or several joined by commas,
tried in that order as the service tries its own); each is reported as
``<model>/fmap[<fit>]`` (``service``: ``<model>/fmap``).
``--fits oracle`` is the refinement's ceiling: ZoomOut (as the service runs it) from the
ground-truth functional map on the first 30 eigenpairs (least squares over all template
correspondences), with ``--zoomout-samples N`` sampled vertices (0: all; default the
service's). ``--no-refine`` skips ZoomOut (``.../raw``), ``--no-polish`` only the
chosen map's all-vertex ZoomOut (:data:`lscnn.matching.POLISH_K`), ``--no-repair`` only the
landmark repair of the finished maps; ``--channels C`` fits on
C principal channels of the descriptors (0: all) instead of the service's ``FIT_CHANNELS``.
``--split val`` scores the validation shapes (all their pairs), for choosing models and
settings; test pairs are for reporting.
``--choice`` also records, per pair, every fit's mean error and the map energy
(:func:`lscnn.matching.map_energy`) of its refined map, and scores two choices among the
fits run (``<model>/choice[...]``): the one of lowest energy on each pair (what more
candidates could give with the service's criterion) and the one of lowest error (the best
any criterion could pick from those fits).
"""

from __future__ import annotations

import argparse
import inspect
import json
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    from lscnn import fmap
    from lscnn.matching import CANDIDATES, FIT_CHANNELS, FIT_K, REFINED_K, match
    from lscnn.registry import ModelRegistry
    from lscnn.spectrum import SpectralShape, SpectrumCache
    from lscnn.training.data import CACHE_DIR, load_items, split
    from lscnn.training.geodesics import geodesics_from

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--models", nargs="+", default=["lscnn2", "wks"])
    parser.add_argument("--pairs", type=int, default=190)
    parser.add_argument("--points", type=int, default=1000)
    parser.add_argument("--test", choices=["faust_r", "scape_r"], default="faust_r")
    parser.add_argument("--split", choices=["test", "val"], default="test")
    parser.add_argument("--fits", nargs="+", default=["service"])
    parser.add_argument("--no-refine", action="store_true")
    parser.add_argument(
        "--no-polish", action="store_true", help="skip the chosen map's all-vertex ZoomOut"
    )
    parser.add_argument(
        "--no-repair", action="store_true", help="skip the landmark repair of the finished maps"
    )
    parser.add_argument(
        "--channels", type=int, default=None, help="fit channels (default: the service's)"
    )
    parser.add_argument("--no-nn", action="store_true", help="skip method=nn")
    parser.add_argument(
        "--zoomout-samples", type=int, default=None, help="oracle fit only (0: all vertices)"
    )
    parser.add_argument("--model-dir", type=Path, default=None, help="default: the shipped")
    parser.add_argument("--out", type=Path, default=None, help="default: correspond_<test>.json")
    parser.add_argument(
        "--choice", action="store_true", help="per-pair errors and energies, choices among fits"
    )
    args = parser.parse_args()
    channels = FIT_CHANNELS if args.channels is None else (args.channels or None)
    # ZoomOut as the service's fmap_correspondence runs it (its defaults), for the oracle
    served = inspect.signature(fmap.fmap_correspondence).parameters
    zoomout_settings = {k: served[k].default for k in ("step", "n_samples", "orthogonal")}
    if args.zoomout_samples is not None:
        zoomout_settings["n_samples"] = args.zoomout_samples or None
    tag = args.test if args.split == "test" else f"{args.test}_val"
    out = args.out or ROOT / f"benchmarks/results/correspond_{tag}.json"
    registry = ModelRegistry.discover(args.model_dir)
    items = load_items(split(args.test, args.split), registry.get(args.models[0]).settings)
    rng = np.random.default_rng(0)
    pts = np.sort(rng.choice(items[0].t2v.shape[0], size=args.points, replace=False))
    geo = [geodesics_from(it, it.t2v[pts]) for it in items]
    geo_sym = []
    for it in items:
        assert it.t2v_sym is not None
        geo_sym.append(geodesics_from(it, it.t2v_sym[pts]))
    pairs = [(i, j) for i in range(len(items)) for j in range(i + 1, len(items))][: args.pairs]
    results: dict[str, Any] = {}
    for name in args.models:
        model = registry.get(name)
        cache = SpectrumCache(len(items), CACHE_DIR)  # the preprocessing cache
        shapes = [SpectralShape(it.shape, model.settings, cache) for it in items]
        desc = [model.describe(sh) for sh in shapes]
        runs = [] if args.no_nn else [("nn", "nn")]
        for fit in args.fits:
            key = "fmap" if fit == "service" else f"fmap[{fit}]"
            runs.append((key + ("/raw" if args.no_refine else ""), fit))
        per_pair: dict[str, list[tuple[float, float]]] = {}  # fit -> (error, energy) per pair
        for method, fit in runs:
            errs, flips, times = [], [], []
            for i, j in pairs:
                t0 = time.perf_counter()
                si, sj = shapes[i].spectrum, shapes[j].spectrum
                if fit == "nn":
                    p2p = fmap.nn_correspondence(desc[i], desc[j])
                elif fit == "oracle":  # ZoomOut from the true C_21 on FIT_K eigenpairs
                    phi_i = si.evecs[items[i].t2v, :FIT_K]
                    c_21 = np.linalg.lstsq(phi_i, sj.evecs[items[j].t2v, :FIT_K], rcond=None)[0]
                    k_end = FIT_K if args.no_refine else REFINED_K
                    _, p2p = fmap.zoomout(
                        c_21, sj.evecs, si.evecs, si.mass, k_end, **zoomout_settings
                    )
                else:  # the service's matching stage, or one fixed initialisation
                    cand = CANDIDATES if fit == "service" else tuple(fit.split(","))
                    found = match(
                        si, desc[i], sj, desc[j],
                        vertices1=items[i].shape.vertices, faces1=items[i].shape.faces,
                        vertices2=items[j].shape.vertices, faces2=items[j].shape.faces,
                        refine=not args.no_refine, candidates=cand, channels=channels,
                        polish=not args.no_polish, repair=not args.no_repair,
                    )  # fmt: skip
                    p2p = found.p2p_12
                times.append(time.perf_counter() - t0)
                hit = p2p[items[i].t2v[pts]]
                e = geo[j][np.arange(args.points), hit]
                es = geo_sym[j][np.arange(args.points), hit]
                errs.append(e)
                flips.append((e > 0.05) & (es <= 0.05))
                if args.choice and fit not in ("nn", "oracle"):
                    per_pair.setdefault(fit, []).append(
                        (float(e.mean()), float(found.energies[found.init]))
                    )
            e_all = np.concatenate(errs)
            results[f"{name}/{method}"] = {
                "mean_geodesic_error": float(e_all.mean()),
                "acc_r005": float(np.mean(e_all <= 0.05)),
                "flip_share": float(np.mean(np.concatenate(flips))),
                "median_seconds_per_pair": statistics.median(times),
                "pairs": len(pairs),
            }
            print(name, method, {k: round(v, 4) for k, v in results[f"{name}/{method}"].items()})
        if args.choice and per_pair:
            fits = list(per_pair)
            table = np.array([per_pair[f] for f in fits])  # (fits, pairs, [error, energy])
            lowest_energy = table[np.argmin(table[:, :, 1], axis=0), np.arange(len(pairs)), 0]
            summary = {
                "lowest_energy_mean_error": float(lowest_energy.mean()),
                "best_of_fits_mean_error": float(table[:, :, 0].min(axis=0).mean()),
                "pairs": len(pairs),
            }
            print(name, "choice", summary)
            results[f"{name}/choice[{','.join(fits)}]"] = {
                **summary,
                "per_pair": {
                    f"{items[i].ref.name}-{items[j].ref.name}": {
                        f: {"error": per_pair[f][p][0], "energy": per_pair[f][p][1]} for f in fits
                    }
                    for p, (i, j) in enumerate(pairs)
                },
            }
    report = {
        "command": "python benchmarks/correspond_faust_r.py "
        + " ".join(["--models", *args.models, "--pairs", str(args.pairs)])
        + ("" if args.test == "faust_r" else f" --test {args.test}")
        + ("" if args.split == "test" else " --split val")
        + ("" if args.fits == ["service"] else " --fits " + " ".join(args.fits))
        + (" --no-refine" if args.no_refine else "")
        + (" --no-polish" if args.no_polish else "")
        + (" --no-repair" if args.no_repair else "")
        + (" --no-nn" if args.no_nn else "")
        + (" --choice" if args.choice else "")
        + ("" if args.channels is None else f" --channels {args.channels}")
        + ("" if args.zoomout_samples is None else f" --zoomout-samples {args.zoomout_samples}")
        + ("" if args.model_dir is None else f" --model-dir {args.model_dir}")
        + ("" if args.out is None else f" --out {args.out}"),
        "protocol": f"{args.test} {args.split}, pairs (i<j) of its {len(items)} shapes, "
        f"{args.points} fixed template points, heat-method geodesics on unit-area targets",
        "models": {
            name: {
                k: v
                for k, v in registry.get(name).info()["metadata"].items()
                if k in ("weights_sha256", "config", "k_used")
            }
            for name in args.models
        },
        "results": results,
    }
    out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
