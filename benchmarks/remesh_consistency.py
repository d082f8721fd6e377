"""Descriptor consistency between FAUST shapes and their remeshed FAUST_r twins.

For each shape, true pairs are ``FAUST[sampleID[t]] <-> FAUST_r[X.vts[t]]``
(5000 template points); random pairs match the same FAUST vertices to random
FAUST_r vertices. Reports the median descriptor distance of each, and their
ratio, per descriptor. Writes ``benchmarks/results/remesh_consistency.json``.

    python benchmarks/remesh_consistency.py [--k 100] [--shapes 080 081 ...]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from lscnn.groundtruth import read_vts
from lscnn.io import load_shape
from lscnn.spectrum import SpectralSettings, SpectralShape

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"


def descriptor_sets(sshape: SpectralShape) -> dict[str, np.ndarray]:
    return {"hks": sshape.hks(), "wks": sshape.wks(), "geovec": sshape.geometry_vectors}


def consistency(name: str, k: int, seed: int = 0, data: Path = DATA) -> dict[str, dict]:
    """Median descriptor distance of true and random FAUST/FAUST_r pairs for one shape."""
    st = SpectralSettings(k=k)
    a = SpectralShape(load_shape(data / "FAUST" / "off" / f"{name}.off"), st)
    b = SpectralShape(load_shape(data / "FAUST_r" / "off" / f"{name}.off"), st)
    ia = read_vts(data / "FAUST_r" / "corres" / "sampleID.vts")
    ib = read_vts(data / "FAUST_r" / "corres" / f"{name}.vts")
    rand = np.random.default_rng(seed).integers(0, b.shape.n_vertices, size=ia.size)
    out = {}
    da, db = descriptor_sets(a), descriptor_sets(b)
    for key in da:
        true_d = np.linalg.norm(da[key][ia] - db[key][ib], axis=1)
        rand_d = np.linalg.norm(da[key][ia] - db[key][rand], axis=1)
        out[key] = {
            "median_true": float(np.median(true_d)),
            "median_random": float(np.median(rand_d)),
            "ratio": float(np.median(true_d) / np.median(rand_d)),
        }
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--k", type=int, nargs="+", default=[100, 300])
    parser.add_argument("--shapes", nargs="+", default=["tr_reg_080", "tr_reg_090", "tr_reg_099"])
    parser.add_argument(
        "--out", default=str(ROOT / "benchmarks" / "results" / "remesh_consistency.json")
    )
    args = parser.parse_args()
    t0 = time.perf_counter()
    results = {str(k): {name: consistency(name, k) for name in args.shapes} for k in args.k}
    report = {
        "what": "median descriptor distance at true FAUST<->FAUST_r pairs vs random pairs",
        "command": "python benchmarks/remesh_consistency.py",
        "settings": "unit area, operator auto (cotangent), Q=16, M=150",
        "results": results,
        "seconds": time.perf_counter() - t0,
    }
    Path(args.out).write_text(json.dumps(report, indent=2))
    for k, per in results.items():
        for name, r in per.items():
            print(k, name, {d: round(v["ratio"], 3) for d, v in r.items()})


if __name__ == "__main__":
    main()
