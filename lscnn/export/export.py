"""Checkpoint -> ``lscnn/models/<name>.onnx``, one self-describing file per model.

    python -m lscnn.export.export runs/faust/lscnn2/best.pt --name lscnn2 [--eval JSON ...]

The graph takes dense arrays only (``geovec [N, M + C]``, C orientation channels, ``evecs [N, K]``,
``evals [K]``, ``mass [N]``, N dynamic) and returns ``descriptors [N, Q]``;
it contains the whole learned part, the WFT with its learned windows
included. ``metadata_props`` carry everything the service needs to compute
the inputs (see :mod:`lscnn.registry` for the keys).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
from pathlib import Path
from typing import Any

import numpy as np
import onnx
import torch
from torch import Tensor, nn

import lscnn
from lscnn.registry import (
    FORMAT_VERSION,
    INPUT_NAMES,
    META_PREFIX,
    OUTPUT_NAME,
    default_model_dir,
)
from lscnn.training.config import TrainConfig
from lscnn.training.models import build_model

log = logging.getLogger(__name__)

OPSET = 17


class _Graph(nn.Module):
    """The model with the dense-input signature of the exported graph."""

    def __init__(self, model: nn.Module):
        super().__init__()
        self.model = model

    def forward(self, geovec: Tensor, evecs: Tensor, evals: Tensor, mass: Tensor) -> Tensor:
        out = self.model(geovec, evecs, evals, mass, None)
        # OSD and NN1 read geovec only; a zero term on one element of each other
        # input keeps every input in the graph, so all models share one signature.
        keep = evecs[:1, :1].sum() + evals[:1].sum() + mass[:1].sum()
        return out + 0.0 * keep


def load_checkpoint(path: Path) -> tuple[TrainConfig, nn.Module, dict[str, Any]]:
    """Config, model (eval mode) and the raw checkpoint dict."""
    ck = torch.load(path, weights_only=False)
    cfg = TrainConfig.from_dict(ck["config"])
    model = build_model(cfg)
    model.load_state_dict(ck["state_dict"])
    model.eval()
    return cfg, model, ck


def weights_hash(model: nn.Module) -> str:
    """SHA-256 over the state dict (names, shapes and float32 bytes, sorted)."""
    h = hashlib.sha256()
    for name, value in sorted(model.state_dict().items()):
        arr = value.detach().cpu().numpy()
        h.update(name.encode())
        h.update(str(arr.shape).encode())
        h.update(np.ascontiguousarray(arr, dtype=np.float32).tobytes())
    return h.hexdigest()


#: A geometry-vector channel whose training standard deviation is at most this
#: (the floor of ``set_input_stats`` is 1e-6) never saw a non-zero value.
UNSEEN_STD = 1e-5


def spectral_support(cfg: TrainConfig, model: nn.Module) -> float:
    """The eigenvalue from which on the model saw no geometry-vector input in training.

    The start of the support of the lowest B-spline channel from which every
    channel up has a training spread of at most :data:`UNSEEN_STD`; the
    interval's upper end when every channel saw data. See :mod:`lscnn.registry`.
    """
    from lscnn.bspline import bspline_knots

    st = cfg.spectral
    std = model.g_std.detach().cpu().numpy()[: st.bspline_m]  # type: ignore[operator]
    seen = np.flatnonzero(std > UNSEEN_STD)
    first_unseen = int(seen[-1]) + 1 if seen.size else 0
    if first_unseen >= st.bspline_m:
        return float(st.bspline_interval[1])
    return float(bspline_knots(st.bspline_m, st.bspline_interval)[first_unseen])


def metadata(
    name: str,
    cfg: TrainConfig,
    model: nn.Module,
    ck: dict[str, Any],
    evaluations: dict[str, Any] | None = None,
) -> dict[str, str]:
    """The ``metadata_props`` of an exported model (all values are strings)."""
    history = ck.get("history", [])
    best: dict[str, Any] = {}
    if history and cfg.loss == "siamese":
        best = max(history, key=lambda r: r.get("val_acc_r005_euclid", -1))
    elif history:  # trained through the functional-map layer: the lowest validation error
        best = min(history, key=lambda r: r.get("val_err", float("inf")))
    meta: dict[str, Any] = {
        "format_version": FORMAT_VERSION,
        "name": name,
        "kind": cfg.model,
        "dim": cfg.q,
        "lscnn_version": lscnn.__version__,
        "weights_sha256": weights_hash(model),
        "config": cfg.to_dict(),
        "spectral": cfg.spectral.to_dict(),
        "spectral_support": spectral_support(cfg, model),
        "training_data": {
            "collections": list(cfg.train_collections),
            "train_shapes": ck.get("train_shapes", []),
            "val_shapes": ck.get("val_shapes", []),
            "split": "FAUST: train 000-069, val 070-079, test 080-099; "
            "SCAPE_r: train mesh000-045, val mesh046-050, test mesh052-071",
            "terms": "FAUST / FAUST_r: MPI FAUST licence (non-commercial research); "
            "SCAPE_r: CC BY-NC 4.0",
        },
        "validation": {"step": best.get("step"), **{k: v for k, v in best.items() if "val" in k}},
        "training": {"steps": ck.get("step"), "wall_clock_s": ck.get("elapsed_s")},
        "evaluation": evaluations or {},
    }
    return {
        f"{META_PREFIX}{k}": v if isinstance(v, str) else json.dumps(v) for k, v in meta.items()
    }


def export(
    checkpoint: Path,
    out: Path,
    name: str,
    evaluations: dict[str, Any] | None = None,
) -> Path:
    """Write one ONNX file; returns its path."""
    cfg, model, ck = load_checkpoint(checkpoint)
    graph = _Graph(model).eval()
    n, k, m = 64, cfg.spectral.k, cfg.n_inputs
    rng = np.random.default_rng(0)
    example = (
        torch.tensor(rng.random((n, m)), dtype=torch.float32),
        torch.tensor(rng.normal(size=(n, k)), dtype=torch.float32),
        torch.linspace(0, 3000, k),
        torch.full((n,), 1.0 / n),
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    torch.onnx.export(
        graph,
        example,
        str(out),
        input_names=list(INPUT_NAMES),
        output_names=[OUTPUT_NAME],
        dynamic_axes={
            "geovec": {0: "N"},
            "evecs": {0: "N"},
            "mass": {0: "N"},
            OUTPUT_NAME: {0: "N"},
        },
        opset_version=OPSET,
        dynamo=False,
    )
    proto = onnx.load(str(out))
    for key, value in metadata(name, cfg, model, ck, evaluations).items():
        entry = proto.metadata_props.add()
        entry.key, entry.value = key, value
    proto.doc_string = f"lscnn {cfg.model} descriptor model '{name}' (Q={cfg.q})"
    onnx.checker.check_model(proto)
    onnx.save(proto, str(out))
    log.info("wrote %s (%d bytes)", out, out.stat().st_size)
    return out


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter
    )
    parser.add_argument("checkpoint", type=Path)
    parser.add_argument("--name", required=True, help="registry name, e.g. lscnn2")
    parser.add_argument("--out", type=Path, default=None, help="default lscnn/models/<name>.onnx")
    parser.add_argument(
        "--eval",
        type=Path,
        nargs="*",
        default=[],
        help="evaluation JSONs whose numbers for this model go into the metadata",
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO)
    cfg, _, _ = load_checkpoint(args.checkpoint)
    evaluations = {}
    for path in args.eval:
        rep = json.loads(path.read_text())
        res = rep["results"].get(cfg.model)
        if res is not None:
            evaluations[rep["test"]] = {
                key: res[key]
                for key in ("acc_r005", "mean_geodesic_error", "cmc1", "eer", "flip_share")
            }
    export(
        args.checkpoint,
        args.out or default_model_dir() / f"{args.name}.onnx",
        args.name,
        evaluations,
    )


if __name__ == "__main__":
    main()
