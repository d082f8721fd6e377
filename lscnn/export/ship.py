"""Ship trained models: ONNX files, slim checkpoints and the model cards.

    python -m lscnn.export.ship --train-set faust_faust_r
    python -m lscnn.export.ship --fmap-run runs/lscnn2_fmap --name lscnn2_fmap

For each of osd, nn1, lscnn1, lscnn2, lscnn2_oriented in ``runs/<train-set>/``: strip the
checkpoint to config + weights + history (``lscnn/models/checkpoints/<name>.pt``),
export ``lscnn/models/<name>.onnx`` with the evaluation numbers of
``benchmarks/results/eval/<train-set>-trained__*.json`` in its metadata, and
write ``lscnn/models/README.md``.

``--fmap-run`` ships one model trained through the functional-map layer
(``lscnn.training.train_fmap``) the same way, with the correspondence numbers of
``benchmarks/results/correspond_{faust_r,scape_r}_<name>.json`` (its ``fmap`` and ``nn`` rows),
and writes its card into ``lscnn/models/README.md`` after the others.
"""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path
from typing import Any

import torch

from lscnn.export.export import export
from lscnn.registry import OnnxDescriptor, default_model_dir
from lscnn.training.config import TrainConfig
from lscnn.training.data import RESULTS_DIR

MODELS = ("osd", "nn1", "lscnn1", "lscnn2", "lscnn2_oriented")
EVAL = RESULTS_DIR / "eval"
TESTS = {"faust": "FAUST test", "faust_r": "FAUST_r test", "scape_r": "SCAPE_r test"}


def evaluations(train_set: str, model: str) -> dict[str, dict[str, float]]:
    out = {}
    for path in sorted(EVAL.glob(f"{train_set}-trained__*.json")):
        rep = json.loads(path.read_text())
        res = rep["results"].get(model)
        if res is not None:
            out[rep["test"]] = {
                k: res[k] for k in ("acc_r005", "mean_geodesic_error", "cmc1", "eer", "flip_share")
            }
    return out


def _schedule(cfg: dict[str, Any]) -> str:
    c = TrainConfig.from_dict(cfg)
    if c.lr_anneal_start is None:
        return f" (lr = {c.lr})"
    return (
        f" (lr = {c.lr} to update {c.lr_anneal_start}, then a half cosine down to "
        f"{c.lr_at(c.updates):g} at update {c.updates})"
    )


def card(name: str, train_set: str, m: OnnxDescriptor) -> str:
    meta = m.metadata
    cfg = meta["config"]
    val = meta.get("validation", {})
    n_train = len(meta["training_data"]["train_shapes"])
    copies = cfg.get("stretch_copies", 0)  # train_shapes: the sources, then `copies` per source
    sources = n_train // (1 + copies)
    augmented = (
        f" and {n_train - sources} copies of them stretched by up to "
        f"{100 * cfg['stretch']:g}% along random axes, an augmentation not in the paper"
        if copies
        else ""
    )
    sigma = f"\u03c3 = {cfg['window_sigma']:g}"  # the window width of TrainConfig
    window = {
        "lscnn1": f", fixed Gaussian window {sigma}",
        "lscnn2": f", learned windows starting as Gaussians of {sigma}",
    }.get(m.kind, "")
    scales = cfg.get("orientation_scales", 0)
    inputs = (
        [
            f"* Input: the M geometry vectors and {m.n_inputs - cfg['spectral']['bspline_m']} "
            f"orientation channels (HKS scale pairs of {scales} scales, low-passed on "
            f"{cfg['orientation_smooth']} eigenfunctions; `lscnn.orientation`, not in the "
            "paper). They change sign under a left/right flip, so the descriptor can tell the "
            "sides apart. Needs triangle meshes with a consistent winding: point clouds get "
            "422 `unoriented_shape`."
        ]
        if scales
        else []
    )
    lines = [
        f"## `{name}` ({m.kind}, Q = {m.dim})",
        "",
        *inputs,
        f"* Trained on: {', '.join(cfg['train_collections'])} training split "
        f"({sources} shapes{augmented}), validation split of "
        f"{cfg['val_collection']} ({len(meta['training_data']['val_shapes'])} shapes), "
        f"checkpoint selected at update {val.get('step')} of {cfg['updates']} "
        f"(validation score {val.get('val_acc_r005_euclid', float('nan')):.3f}).",
        f"* Config `{cfg['name']}`: K = {cfg['spectral']['k']}, M = {cfg['spectral']['bspline_m']}"
        f" on {cfg['spectral']['bspline_interval']}, P = {cfg['p']}, K_out = {cfg['k_out']}"
        f"{window}, μ = {cfg['mu']}, margin = {cfg['margin']}, Adadelta{_schedule(cfg)}; "
        "the selected checkpoint was reached after "
        f"{(meta['training'].get('wall_clock_s') or 0) / 60:.1f} min of training "
        "(threads and full-run times: benchmarks/results/training/).",
        f"* Terms: {meta['training_data']['terms']}. The weights derive from these data: "
        "research use only.",
        f"* Weights SHA-256 `{meta['weights_sha256'][:16]}…`, lscnn {meta['lscnn_version']}.",
        "",
        "| test set | acc r<=0.05 | mean geodesic error | CMC@1 | EER | flips |",
        "|---|---|---|---|---|---|",
    ]
    for test, r in meta.get("evaluation", {}).items():
        lines.append(
            f"| {TESTS.get(test, test)} | {r['acc_r005']:.3f} | {r['mean_geodesic_error']:.3f} | "
            f"{r['cmc1']:.3f} | {r['eer']:.3f} | {r['flip_share']:.3f} |"
        )
    lines += [
        "",
        f"Rebuild: `bash lscnn/training/reproduce.sh && python -m lscnn.export.ship --train-set "
        f"{train_set}`.",
        "",
    ]
    return "\n".join(lines)


RESULTS = RESULTS_DIR
FMAP_CARDS = "<!-- cards of the models trained through the functional-map layer -->"


def correspondence_numbers(model: str) -> dict[str, dict[str, float]]:
    """``{test: {fmap_mean_geodesic_error, fmap_acc_r005, nn_...}}`` of ``model`` in the
    committed correspondence benchmarks."""
    out: dict[str, dict[str, float]] = {}
    for test in TESTS:
        path = RESULTS / f"correspond_{test}_{model}.json"
        if not path.exists():
            continue
        res = json.loads(path.read_text())["results"]
        row = {}
        for method in ("fmap", "nn"):
            r = res.get(f"{model}/{method}")
            if r is not None:
                row[f"{method}_mean_geodesic_error"] = r["mean_geodesic_error"]
                row[f"{method}_acc_r005"] = r["acc_r005"]
        if row:
            out[test] = row
    return out


def fmap_card(name: str, m: OnnxDescriptor) -> str:
    """The model card of a model trained through the functional-map layer."""
    meta = m.metadata
    cfg = meta["config"]
    val = meta.get("validation", {})
    data = meta["training_data"]
    n_sources = sum(1 for s in data["train_shapes"] if "~" not in s)
    n_variants = len(data["train_shapes"]) - n_sources
    scales = cfg.get("orientation_scales", 0)
    lines = [
        f"## `{name}` ({m.kind}, Q = {m.dim})",
        "",
        "* Trained through a functional-map layer (`lscnn.training.train_fmap`, loss "
        f"`{cfg['loss']}`, k = {cfg['fmap_k']}, mask weight λ = {cfg['fmap_lambda']:g}): "
        f"{', '.join(cfg['train_collections'])} training splits ({n_sources} shapes and "
        f"{n_variants} robustness variants of them, `lscnn.training.augment`), validation splits "
        f"of the same collections ({len(data['val_shapes'])} shapes), checkpoint selected "
        f"at update {val.get('step')} of {cfg['updates']} (validation mean Euclidean error "
        f"of the layer's map {val.get('val_err', float('nan')):.4f}).",
        f"* Input: the M geometry vectors and {m.n_inputs - cfg['spectral']['bspline_m']} "
        f"orientation channels ({scales} HKS scales); triangle meshes only (point clouds "
        "are triangulated into working copies first)."
        if scales
        else "* Input: the M geometry vectors.",
        f"* Config `{cfg['name']}`: K = {cfg['spectral']['k']}, M = "
        f"{cfg['spectral']['bspline_m']}, P = {cfg['p']}, K_out = {cfg['k_out']}, learned "
        f"windows starting as Gaussians of \u03c3 = {cfg['window_sigma']:g}, "
        f"{cfg['optimizer']}{_schedule(cfg)}, initialised from `{cfg['init_from']}` where "
        "the shapes match; the selected checkpoint was reached after "
        f"{(meta['training'].get('wall_clock_s') or 0) / 60:.1f} min of training.",
        f"* Terms: {data['terms']}. The weights derive from these data: research use only.",
        f"* Weights SHA-256 `{meta['weights_sha256'][:16]}…`, lscnn {meta['lscnn_version']}.",
        "",
        "| test set (190 pairs) | fmap mean geodesic error | fmap acc r<=0.05 | "
        "nn mean geodesic error | nn acc r<=0.05 |",
        "|---|---|---|---|---|",
    ]
    for test, r in meta.get("evaluation", {}).items():
        lines.append(
            f"| {TESTS.get(test, test)} | {r.get('fmap_mean_geodesic_error', float('nan')):.4f} "
            f"| {r.get('fmap_acc_r005', float('nan')):.3f} | "
            f"{r.get('nn_mean_geodesic_error', float('nan')):.3f} | "
            f"{r.get('nn_acc_r005', float('nan')):.3f} |"
        )
    lines += [
        "",
        f"Rebuild: `python -m lscnn.training.train_fmap --config {cfg['name']} --out RUN && "
        f"python -m lscnn.export.ship --fmap-run RUN --name {name}`.",
        "",
    ]
    return "\n".join(lines)


def ship_fmap(run: Path, name: str, out_dir: Path) -> Path:
    """Slim checkpoint, ONNX file and card of one functional-map-trained model."""
    ck = torch.load(run / "best.pt", weights_only=False)
    keep = ("config", "state_dict", "step", "history", "elapsed_s", "train_shapes", "val_shapes")
    dst = out_dir / "checkpoints" / f"{name}.pt"
    torch.save({k: ck[k] for k in keep}, dst)
    path = export(dst, out_dir / f"{name}.onnx", name, correspondence_numbers(name))
    text = fmap_card(name, OnnxDescriptor(path))
    readme = out_dir / "README.md"
    old = readme.read_text()
    head, _, cards = old.partition(FMAP_CARDS)
    blocks = [b for b in cards.split("\n## ") if b.strip()]
    kept = [b if b.startswith("## ") else "## " + b for b in blocks]
    kept = [b for b in kept if not b.startswith(f"## `{name}`")]
    body = "\n".join([b.rstrip() + "\n" for b in kept] + [text])
    readme.write_text(head.rstrip() + "\n\n" + FMAP_CARDS + "\n\n" + body)
    return path


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--train-set", default="faust_faust_r")
    parser.add_argument("--runs", type=Path, default=Path("runs"))
    parser.add_argument("--fmap-run", type=Path, default=None, help="a train_fmap run folder")
    parser.add_argument("--name", default="lscnn2_fmap", help="registry name of --fmap-run")
    parser.add_argument(
        "--models", type=Path, default=default_model_dir(), help="where the ONNX files go"
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO)
    out_dir = args.models
    (out_dir / "checkpoints").mkdir(parents=True, exist_ok=True)
    if args.fmap_run is not None:
        ship_fmap(args.fmap_run, args.name, out_dir)
        return
    cards = []
    for name in MODELS:
        src = args.runs / args.train_set / name / "best.pt"
        ck = torch.load(src, weights_only=False)
        slim = {
            k: ck[k]
            for k in (
                "config",
                "state_dict",
                "step",
                "history",
                "elapsed_s",
                "train_shapes",
                "val_shapes",
            )
        }
        dst = out_dir / "checkpoints" / f"{name}.pt"
        torch.save(slim, dst)
        path = export(dst, out_dir / f"{name}.onnx", name, evaluations(args.train_set, name))
        cards.append(card(name, args.train_set, OnnxDescriptor(path)))
    header = (
        "# Shipped models\n\nEach `.onnx` file is self-describing (`metadata_props`, see "
        "`lscnn/registry.py`); `checkpoints/` holds the torch weights it was exported from. "
        "Numbers: the training-side evaluator (`python -m lscnn.training.evaluate`), 190 test "
        "pairs, "
        "1000 template points each, heat-method geodesic errors in units of sqrt(area). "
        f"Trained on `{args.train_set}`.\n\n"
    )
    readme = out_dir / "README.md"
    fmap_cards = readme.read_text().partition(FMAP_CARDS)[2] if readme.exists() else ""
    tail = f"\n{FMAP_CARDS}{fmap_cards}" if fmap_cards else ""
    readme.write_text(header + "\n".join(cards) + tail)


if __name__ == "__main__":
    main()
