"""How much of the strict Princeton score the left/right symmetry leaves to an
intrinsic descriptor, and how much side information a model has learned.

    python -m lscnn.training.symmetry --test faust \\
        --methods hks lscnn2=runs/faust_faust_r/lscnn2/best.pt

Same protocol as ``lscnn.training.evaluate`` (the same 1000 template points, all test
pairs, heat-method geodesics on unit-area targets). Every match is put in a
bin by ``d_mirror``: the geodesic distance, on the target, from the ground
truth to its mirrored ground truth (``.sym.vts``). Per bin:

* ``strict``: matches within 0.05 of the ground truth (the issue's score);
* ``mirror_allowed``: within 0.05 of the ground truth or of its mirror;
* ``wrong_side``: the share of the mirror-allowed matches that are not strict.

Where the two 0.05-balls are disjoint (``d_mirror > 0.1``), a descriptor that
cannot tell left from right puts half its localised matches on the wrong
side: ``wrong_side`` = 0.5. Below 0.5 is side information the model has.
``side_blind_bound`` is the strict score of a descriptor that is perfect up to
the mirror and picks a side at random: a point counts if it lies within 0.05
of its own mirror, and half of it otherwise.

Writes ``<out>/symmetry__<test>.json`` and ``symmetry__<test>.png``.
"""

from __future__ import annotations

import argparse
import itertools
import json
import logging
import sys
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.training.data import Item, load_items, split
from lscnn.training.evaluate import (
    Describe,
    add_protocol_arguments,
    match_errors,
    parse_methods,
    protocol_geodesics,
    protocol_pairs,
)
from lscnn.training.geodesics import GEO_CACHE

log = logging.getLogger(__name__)

RADIUS = 0.05
BIN_EDGES = np.array([0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0, np.inf])


def mirror_distances(
    pts: NDArray[np.int64], items: list[Item], geo: list[NDArray[np.float32]]
) -> list[NDArray[np.float64]]:
    """``d_mirror`` per item: (S,) distances from each point's ground truth to
    its mirrored ground truth, in units of sqrt(area)."""
    out = []
    for it, g in zip(items, geo, strict=True):
        assert it.t2v_sym is not None  # protocol_geodesics checked it
        out.append(g[np.arange(len(pts)), it.t2v_sym[pts]].astype(np.float64))
    return out


def side_blind_bound(d_mirror: NDArray[np.float64], radius: float = RADIUS) -> float:
    """Strict score of a descriptor perfect up to the mirror, side picked at random.

    Parameters
    ----------
    d_mirror : (S,) float
        Distance of each scored point's ground truth to its mirror.
    """
    d = np.asarray(d_mirror, dtype=np.float64)
    return float(np.mean(np.where(d <= radius, 1.0, 0.5)))


def binned(
    e: NDArray[np.float64],
    e_sym: NDArray[np.float64],
    d_mirror: NDArray[np.float64],
    edges: NDArray[np.float64] = BIN_EDGES,
    radius: float = RADIUS,
) -> dict[str, Any]:
    """Strict, mirror-allowed and wrong-side shares, overall and per ``d_mirror`` bin.

    Parameters
    ----------
    e, e_sym : (S,) float
        Error of each match against the ground truth and against its mirror.
    d_mirror : (S,) float
        Distance of each ground truth to its mirror.
    """
    if not (e.shape == e_sym.shape == d_mirror.shape and e.ndim == 1):
        raise ValueError(
            f"expected three (S,) arrays, got {e.shape}, {e_sym.shape}, {d_mirror.shape}"
        )
    strict = e <= radius
    allowed = strict | (e_sym <= radius)

    def shares(mask: NDArray[np.bool_]) -> dict[str, float]:
        n = int(mask.sum())
        n_allowed = int(allowed[mask].sum())
        return {
            "points": n,
            "strict": float(strict[mask].mean()) if n else float("nan"),
            "mirror_allowed": float(allowed[mask].mean()) if n else float("nan"),
            "wrong_side": (
                float(1.0 - strict[mask].sum() / n_allowed) if n_allowed else float("nan")
            ),
        }

    every = np.ones_like(strict)
    lateral = d_mirror > 2 * radius
    bins = []
    for lo, hi in itertools.pairwise(edges):
        row = shares((d_mirror > lo) & (d_mirror <= hi) if lo > 0 else d_mirror <= hi)
        bins.append({"d_mirror_lo": float(lo), "d_mirror_hi": float(hi), **row})
    return {"all": shares(every), "lateral": shares(lateral), "bins": bins}


def analyse(
    items: list[Item],
    methods: dict[str, Describe],
    n_points: int = 1000,
    seed: int = 0,
    geo_cache: Path = GEO_CACHE,
) -> dict[str, Any]:
    """Run the symmetry analysis on all pairs of ``items`` for every method."""
    rng = np.random.default_rng(seed)
    pts, geo, geo_sym = protocol_geodesics(items, rng, n_points, False, geo_cache)
    d_mirror = mirror_distances(pts, items, geo)
    pairs = protocol_pairs(len(items))
    d_all = np.concatenate([d_mirror[j] for _, j in pairs])
    out: dict[str, Any] = {
        "pairs": len(pairs),
        "points_per_pair": n_points,
        "side_blind_bound": side_blind_bound(d_all),
        "share_within_radius_of_own_mirror": float(np.mean(d_all <= RADIUS)),
        "share_lateral": float(np.mean(d_all > 2 * RADIUS)),
        "methods": {},
    }
    for name, describe in methods.items():
        desc = [describe(it) for it in items]
        e, es = [], []
        for i, j in pairs:
            _, e_ij, es_ij = match_errors(desc[i][items[i].t2v[pts]], desc[j], geo[j], geo_sym[j])
            e.append(e_ij)
            es.append(es_ij)
        res = binned(
            np.concatenate(e).astype(np.float64), np.concatenate(es).astype(np.float64), d_all
        )
        out["methods"][name] = res
        log.info(
            "%s: strict %.3f, mirror allowed %.3f, wrong side %.3f (lateral points: %.3f)",
            name,
            res["all"]["strict"],
            res["all"]["mirror_allowed"],
            res["all"]["wrong_side"],
            res["lateral"]["wrong_side"],
        )
    return out


def plot(report: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    res = report["results"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    names = list(res["methods"])
    labels: list[str] = []
    for c, name in enumerate(names):
        r = res["methods"][name]
        b = [x for x in r["bins"] if x["points"] > 0]
        labels = [f"{x['d_mirror_lo']:g}-{x['d_mirror_hi']:g}" for x in b]
        xs = np.arange(len(b))
        color = f"C{c}"
        axes[0].plot(xs, [x["wrong_side"] for x in b], "o-", color=color, label=name)
        axes[1].plot(xs, [x["mirror_allowed"] for x in b], "o-", color=color, label=name)
        axes[1].plot(xs, [x["strict"] for x in b], "x--", color=color)
    for ax in axes[:2]:
        ax.set_xticks(np.arange(len(labels)), labels, rotation=30)
        ax.set_xlabel("distance of the ground truth to its mirror (√area)")
        ax.grid(alpha=0.3)
    axes[0].axhline(0.5, color="k", lw=0.8, ls=":")
    axes[0].set_ylabel("wrong-side share of mirror-allowed matches")
    axes[0].set_title("wrong side (0.5: no left/right information)")
    axes[0].legend(fontsize=8)
    axes[1].set_ylabel("share within r = 0.05")
    axes[1].set_title("solid: mirror allowed, dashed: strict")
    xs = np.arange(len(names))
    allowed = [res["methods"][n]["all"]["mirror_allowed"] for n in names]
    strict = [res["methods"][n]["all"]["strict"] for n in names]
    axes[2].bar(xs - 0.2, allowed, 0.4, color="0.75", label="mirror allowed")
    axes[2].bar(xs + 0.2, strict, 0.4, color=[f"C{c}" for c in xs], label="strict")
    axes[2].axhline(res["side_blind_bound"], color="k", ls="--", lw=1)
    axes[2].text(-0.45, res["side_blind_bound"] - 0.04, "side-blind bound", fontsize=8)
    axes[2].axhline(0.6, color="r", ls=":", lw=1)
    axes[2].text(-0.45, 0.61, "issue 3 target 0.60", fontsize=8, color="r")
    axes[2].set_xticks(xs, names)
    axes[2].set_ylim(0, 1)
    axes[2].set_title(f"{report['test']} test: side-blind bound {res['side_blind_bound']:.3f}")
    axes[2].legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter
    )
    add_protocol_arguments(parser)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s")
    from lscnn.spectrum import SpectralSettings

    methods, info = parse_methods(args.methods, args.k_classic)
    items = load_items(split(args.test, "test"), SpectralSettings(), args.cache)
    report = {
        "test": args.test,
        "command": "python -m lscnn.training.symmetry " + " ".join(argv or sys.argv[1:]),
        "radius": RADIUS,
        "methods": info,
        "results": analyse(items, methods, n_points=args.points),
    }
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / f"symmetry__{args.test}.json"
    path.write_text(json.dumps(report, indent=1))
    plot(report, path.with_suffix(".png"))
    log.info("wrote %s and its PNG", path)


if __name__ == "__main__":
    main()
