"""Dense correspondence on FAUST_r: WKS nearest neighbours against functional maps.

For each pair (shape 1, shape 2) of the FAUST_r test split (``tr_reg_080`` …
``tr_reg_099``) listed in ``FAUST_r/test_pairs.txt`` (24 pairs: 20 within a
subject, 4 across subjects), computes ``p2p_12`` with

* ``nn``: nearest neighbour in (normalised) WKS space;
* ``fmap``: :func:`lscnn.fmap.fmap_correspondence` without the orientation term;
* ``fmap+orient``: the same with the orientation-preserving term;

and scores it on the 5000 template points of the ``.vts`` ground truth:
error = geodesic distance on shape 2 between the predicted and the true
vertex, on the unit-area mesh (potpourri3d heat method), i.e. in units of
``sqrt(area)``. A *flip* is an error above 0.05 whose prediction lies within
0.05 of the left–right mirrored ground truth (``.sym.vts``).

Spectra: ``SpectralSettings(k=200)`` (cotangent, unit area). Descriptors: WKS
on those 200 eigenpairs with 100 energies, every 5th kept (20 columns), as in
pyFM. The timing per pair covers ``fmap_correspondence`` only (orientation
operators, fit, ZoomOut, final nearest neighbours), not the eigenbasis or the
descriptors.

    python benchmarks/fmap_faust_r.py [--pairs 24] [--out results.json]

Measured (all 24 pairs, defaults of ``fmap_correspondence``; 2 CPU cores shared with
two training runs, ``OPENBLAS_NUM_THREADS=1``)::

    method        mean    median  acc@0.05  flips   s/pair
    nn            0.2138  0.0644  0.474     0.261   0.03
    fmap          0.0845  0.0343  0.780     0.111   0.44
    fmap+orient   0.0416  0.0166  0.896     0.013   0.48

Spectra and geodesic distance matrices are cached under ``.cache/fmap_faust_r``.
Set ``OPENBLAS_NUM_THREADS=1`` on a machine whose cores are busy: multithreaded
BLAS then spins and small dense solves get 50-100× slower.
"""

from __future__ import annotations

import argparse
import json
import logging
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from lscnn.descriptors import wks
from lscnn.fmap import fmap_correspondence, nn_correspondence
from lscnn.groundtruth import read_vts
from lscnn.io import load_shape
from lscnn.spectrum import SpectralSettings, SpectralShape, SpectrumCache

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data" / "FAUST_r"
CACHE = ROOT / ".cache" / "fmap_faust_r"
TEST_SPLIT = range(80, 100)
FLIP_RADIUS = 0.05

log = logging.getLogger("fmap_faust_r")


def test_pairs(data: Path) -> list[tuple[str, str]]:
    """The pairs of ``test_pairs.txt`` whose shapes are both in the test split."""
    pairs = []
    for line in (data / "test_pairs.txt").read_text().splitlines():
        if line.strip():
            a, b = line.split()
            if int(a[-3:]) in TEST_SPLIT and int(b[-3:]) in TEST_SPLIT:
                pairs.append((a, b))
    return pairs


def descriptors(spec: SpectralShape) -> NDArray[np.float64]:
    return wks(spec.evals, spec.evecs, q=100)[:, ::5]


def geodesic_matrix(spec: SpectralShape, name: str, cache: Path) -> NDArray[np.float32]:
    """All-pairs heat-method distances on the unit-area mesh, ``(N, N)`` float32."""
    path = cache / f"geodesics_{name}_{spec.key[:16]}.npy"
    if path.exists():
        return np.load(path, mmap_mode="r")
    import potpourri3d as pp3d

    assert spec.shape.faces is not None
    solver = pp3d.MeshHeatMethodDistanceSolver(
        spec.shape.vertices * spec.spectrum.scale, spec.shape.faces
    )
    dist = np.stack([solver.compute_distance(i) for i in range(spec.shape.n_vertices)])
    dist = dist.astype(np.float32)
    tmp = path.with_suffix(".tmp.npy")
    np.save(tmp, dist)
    tmp.replace(path)
    return dist


class Item:
    def __init__(self, name: str, data: Path, spectra: SpectrumCache, cache: Path):
        self.name = name
        shape = load_shape(data / "off" / f"{name}.off")
        self.spec = SpectralShape(shape, SpectralSettings(k=200), cache=spectra)
        _ = self.spec.spectrum
        self.desc = descriptors(self.spec)
        self.gt = read_vts(data / "corres" / f"{name}.vts")
        self.sym = read_vts(data / "corres" / f"{name}.sym.vts")
        self.geo = geodesic_matrix(self.spec, name, cache)


def score(p2p_12: NDArray[np.int64], one: Item, two: Item) -> dict[str, float]:
    pred = p2p_12[one.gt]
    err = np.asarray(two.geo[two.gt, pred], dtype=np.float64)
    err_sym = np.asarray(two.geo[two.sym, pred], dtype=np.float64)
    flips = (err > FLIP_RADIUS) & (err_sym <= FLIP_RADIUS)
    return {
        "mean": float(err.mean()),
        "median": float(np.median(err)),
        "acc@0.05": float(np.mean(err <= FLIP_RADIUS)),
        "flips": float(flips.mean()),
    }


METHODS: dict[str, dict[str, Any]] = {
    "nn": {},
    "fmap": {"orientation": False},
    "fmap+orient": {"orientation": True},
}


def run(n_pairs: int | None, data: Path, cache: Path) -> dict[str, Any]:
    cache.mkdir(parents=True, exist_ok=True)
    spectra = SpectrumCache(directory=cache / "spectra")
    pairs = test_pairs(data)[:n_pairs]
    items: dict[str, Item] = {}
    rows = []
    for a, b in pairs:
        for n in (a, b):
            if n not in items:
                log.info("preparing %s", n)
                items[n] = Item(n, data, spectra, cache)
        one, two = items[a], items[b]
        row: dict[str, Any] = {"pair": [a, b]}
        for method, kw in METHODS.items():
            t = time.perf_counter()
            if method == "nn":
                p2p = nn_correspondence(
                    one.desc, two.desc, mass1=one.spec.mass, mass2=two.spec.mass
                )
            else:
                p2p = fmap_correspondence(one.spec, one.desc, two.spec, two.desc, **kw)
            seconds = time.perf_counter() - t
            row[method] = score(p2p, one, two) | {"seconds": seconds}
        rows.append(row)
        print(
            f"{a} {b}  "
            + "  ".join(f"{m} {row[m]['mean']:.4f} ({row[m]['flips']:.3f})" for m in METHODS)
            + f"  t {row['fmap+orient']['seconds']:.2f}s",
            flush=True,
        )
    summary = {
        m: {
            key: float(np.mean([r[m][key] for r in rows]))
            for key in ("mean", "median", "acc@0.05", "flips", "seconds")
        }
        for m in METHODS
    }
    return {
        "pairs": rows,
        "summary": summary,
        "units": "geodesic error / sqrt(area) of shape 2",
        "machine": {"python": platform.python_version(), "processor": platform.processor()},
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pairs", type=int, default=None, help="first N test pairs (default all)")
    ap.add_argument("--data", type=Path, default=DATA)
    ap.add_argument("--cache", type=Path, default=CACHE)
    ap.add_argument("--out", type=Path, default=None, help="write the results as JSON")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    res = run(args.pairs, args.data, args.cache)
    print("\nmethod        mean    median  acc@0.05  flips   s/pair   (error / sqrt(area))")
    for m, s in res["summary"].items():
        print(
            f"{m:12s}  {s['mean']:.4f}  {s['median']:.4f}  {s['acc@0.05']:.3f}     "
            f"{s['flips']:.3f}   {s['seconds']:.2f}"
        )
    if args.out is not None:
        args.out.write_text(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
