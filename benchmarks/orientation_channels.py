"""How well the orientation channels tell left from right on the real test shapes.

For every test shape of FAUST, FAUST_r and SCAPE_r: the correlation of each
channel with itself at the mirrored ground-truth point (``.sym.vts``; the
FAUST registrations through ``lscnn.training.data.faust_template_mirror``), -1 for
an exactly antisymmetric field; and the correlation with the same channel on
another shape at the ground-truth match (FAUST: the other 19 test shapes
through the shared template; FAUST ↔ FAUST_r: the same body remeshed). The
channels' geometry vectors are the shipped config's (S = 6 scales, 60
eigenfunctions). Writes ``benchmarks/results/orientation_channels.json``.

    python benchmarks/orientation_channels.py [--scales 6] [--smooth 60]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _corr(a: np.ndarray, b: np.ndarray) -> float:
    """Mean over channels of the Pearson correlation of the columns of a and b."""
    return float(np.mean([np.corrcoef(a[:, c], b[:, c])[0, 1] for c in range(a.shape[1])]))


def main() -> None:
    from lscnn.orientation import orientation_features
    from lscnn.spectrum import SpectralSettings
    from lscnn.training.data import load_items, split

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--scales", type=int, default=6)
    parser.add_argument("--smooth", type=int, default=60)
    args = parser.parse_args()
    out: dict[str, object] = {
        "command": "python benchmarks/orientation_channels.py --scales "
        f"{args.scales} --smooth {args.smooth}",
        "protocol": "test splits; mean over channels of the Pearson correlation over the "
        "template points",
    }
    feats: dict[str, list[np.ndarray]] = {}
    seconds = []
    for test in ("faust", "faust_r", "scape_r"):
        items = load_items(split(test, "test"), SpectralSettings())
        anti, on_template = [], []
        for it in items:
            s = it.spectrum
            t0 = time.perf_counter()
            o = orientation_features(
                it.shape.vertices,
                it.shape.faces,
                s.evals,
                s.evecs,
                s.mass,
                scales=args.scales,
                smooth=args.smooth,
            )
            seconds.append(time.perf_counter() - t0)
            if it.t2v_sym is not None:
                anti.append(_corr(o[it.t2v], o[it.t2v_sym]))
            on_template.append(o[it.t2v])
        feats[test] = on_template
        pairs = [_corr(a, b) for i, a in enumerate(on_template) for b in on_template[i + 1 :]]
        out[test] = {
            "shapes": len(items),
            "mirror_corr_median": statistics.median(anti),
            "mirror_corr_range": [min(anti), max(anti)],
            "cross_shape_corr_median": statistics.median(pairs),
            "cross_shape_corr_range": [min(pairs), max(pairs)],
        }
    remesh = [_corr(a, b) for a, b in zip(feats["faust"], feats["faust_r"], strict=True)]
    out["faust_vs_faust_r_same_body"] = {
        "median": statistics.median(remesh),
        "range": [min(remesh), max(remesh)],
    }
    out["median_seconds_per_shape"] = statistics.median(seconds)
    path = ROOT / "benchmarks" / "results" / "orientation_channels.json"
    path.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
