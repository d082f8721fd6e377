"""Training through a functional-map layer (deep functional maps on an LSCNN).

    python -m lscnn.training.train_fmap --config lscnn2_fmap --out runs/lscnn2_fmap
    python -m lscnn.training.train_fmap --resume runs/fmap_sup/last.pt
    python -m lscnn.training.train_fmap --resume runs/fmap_sup/last.pt --set updates=3000 \
        lr_anneal_start=2000

A resumed run may change the fields of ``lscnn.training.train.EXTENDABLE`` (the number of
updates, the name, an annealing that starts after the updates already made): it is
then step for step the run that the new config would have trained from the start.

Each update takes two shapes of one collection (a training shape or one of its
robustness variants, :mod:`lscnn.training.augment`), computes the LSCNN descriptors
on all their vertices, projects them on the first ``fmap_k`` eigenvectors and
solves for ``C_12`` and ``C_21`` with :func:`lscnn.training.fmap_layer.fmap_layer`.
``loss = fmap_supervised`` compares both with the ground-truth maps from the
template correspondences; ``fmap_unsupervised`` uses no correspondence at
all: bijectivity, orthogonality and the coupling with the soft point map.

Validation (every ``val_every`` updates) runs on fixed pairs of each training
collection's validation split: the layer's ``C_12`` turned into a point map by
nearest neighbours in the spectral embedding, scored by the mean Euclidean
error of the template points on the unit-area shape (lower is better; the
geodesic evaluation is the benchmarks'). ``best.pt`` keeps the best mean over
the collections, ``last.pt`` allows resuming; both embed the
:class:`~lscnn.training.config.TrainConfig` and load with
``lscnn.export.export.load_checkpoint``.
"""

from __future__ import annotations

import argparse
import logging
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from scipy.spatial import cKDTree

from lscnn.errors import OrientationError
from lscnn.export.export import spectral_support
from lscnn.registry import within_support
from lscnn.training.augment import variant_items
from lscnn.training.config import NAMED_CONFIGS, TrainConfig, named_config
from lscnn.training.data import CACHE_DIR, Item, correspondence, load_items, model_inputs, split
from lscnn.training.fmap_layer import (
    bijectivity_loss,
    coupling_loss,
    fmap_layer,
    gt_fmap,
    orthogonality_loss,
    spectral_coefficients,
)
from lscnn.training.models import build_model
from lscnn.training.train import (
    Tensors,
    _record,
    _summary,
    checkpoint_state,
    input_stats,
    load_resume,
    parse_overrides,
)

log = logging.getLogger(__name__)

__all__ = ["FmapValidator", "matched", "pair_loss", "train_fmap"]


def matched(a: Item, b: Item) -> tuple[np.ndarray, np.ndarray]:
    """Template correspondences of two items, without points a variant removed."""
    ia, ib = correspondence(a, b)
    keep = (ia >= 0) & (ib >= 0)
    return ia[keep], ib[keep]


def pair_loss(
    cfg: TrainConfig,
    model: torch.nn.Module,
    ta: Tensors,
    tb: Tensors,
    gt: tuple[torch.Tensor, torch.Tensor] | None,
    rows: tuple[torch.Tensor, torch.Tensor] | None,
) -> tuple[torch.Tensor, dict[str, float]]:
    """The loss of one pair; ``gt = (C_12, C_21)`` for the supervised loss,
    ``rows`` the sampled vertices of (shape 2, shape 1) for the coupling term."""
    k = cfg.fmap_k
    fa, fb = model(*ta.args()), model(*tb.args())
    a1 = spectral_coefficients(fa, ta.evecs, ta.mass, k)
    a2 = spectral_coefficients(fb, tb.evecs, tb.mass, k)
    ev1, ev2 = ta.evals[:k], tb.evals[:k]
    c_12 = fmap_layer(a1, a2, ev1, ev2, cfg.fmap_lambda)
    c_21 = fmap_layer(a2, a1, ev2, ev1, cfg.fmap_lambda)
    if cfg.loss == "fmap_supervised":
        assert gt is not None
        loss = ((c_12 - gt[0]) ** 2).sum() + ((c_21 - gt[1]) ** 2).sum()
        return loss, {"sup": float(loss.detach())}
    assert rows is not None
    bij = bijectivity_loss(c_12, c_21)
    orth = orthogonality_loss(c_12) + orthogonality_loss(c_21)
    couple = coupling_loss(
        c_12, fa, fb, ta.evecs, tb.evecs, tb.mass, cfg.coupling_tau, rows[0]
    ) + coupling_loss(c_21, fb, fa, tb.evecs, ta.evecs, ta.mass, cfg.coupling_tau, rows[1])
    loss = cfg.w_bij * bij + cfg.w_orth * orth + cfg.w_couple * couple
    return loss, {
        "bij": float(bij.detach()),
        "orth": float(orth.detach()),
        "couple": float(couple.detach()),
    }


class FmapValidator:
    """Mean Euclidean error of the layer's point map on fixed validation pairs."""

    def __init__(
        self, items: dict[str, list[Item]], k: int, lam: float, seed: int, pairs: int = 10
    ):
        self.k, self.lam = k, lam
        rng = np.random.default_rng(seed)
        self.sets: dict[str, tuple[list[Item], list[Tensors], list[tuple[int, int]]]] = {}
        for name, its in items.items():
            all_pairs = [(i, j) for i in range(len(its)) for j in range(len(its)) if i != j]
            pick = sorted(rng.permutation(len(all_pairs))[:pairs])
            self.sets[name] = (its, [Tensors.of(it) for it in its], [all_pairs[p] for p in pick])

    @torch.no_grad()
    def __call__(self, model: torch.nn.Module) -> dict[str, float]:
        model.eval()
        out: dict[str, float] = {}
        for name, (its, tens, pairs) in self.sets.items():
            feats = [model(*t.args()) for t in tens]
            errs = []
            for i, j in pairs:
                ta, tb = tens[i], tens[j]
                a1 = spectral_coefficients(feats[i], ta.evecs, ta.mass, self.k)
                a2 = spectral_coefficients(feats[j], tb.evecs, tb.mass, self.k)
                c_12 = fmap_layer(a1, a2, ta.evals[: self.k], tb.evals[: self.k], self.lam)
                emb2 = (tb.evecs[:, : self.k] @ c_12).numpy()
                _, p2p_21 = cKDTree(ta.evecs[:, : self.k].numpy()).query(emb2)
                ia, ib = matched(its[i], its[j])
                v1 = its[i].scaled_vertices
                errs.append(float(np.linalg.norm(v1[p2p_21[ib]] - v1[ia], axis=1).mean()))
            out[f"val_err_{name}"] = float(np.mean(errs))
        model.train()
        out["val_err"] = float(np.mean([out[f"val_err_{n}"] for n in self.sets]))
        return out


def _init_weights(model: torch.nn.Module, path: str) -> list[str]:
    """Load the tensors of checkpoint ``path`` whose names and shapes match; the names loaded."""
    state = torch.load(path, weights_only=False)["state_dict"]
    own = model.state_dict()
    take = {k: v for k, v in state.items() if k in own and own[k].shape == v.shape}
    own.update(take)
    model.load_state_dict(own)
    return sorted(take)


def restrict_support(item: Item, support: float, cfg: TrainConfig) -> Item:
    """The item as the served model sees it: eigenpairs at or above ``support``
    left out of the geometry vectors and zeroed in the eigenbasis the WFT uses
    (:func:`lscnn.registry.within_support`, as the registry serves it); the orientation channels,
    built on the first eigenpairs, are kept."""
    s = item.spectrum
    restricted = within_support(s.evals, s.evecs, support, cfg.spectral)
    if restricted is None:
        return item
    geo, evecs = restricted
    geovec = np.concatenate([geo, item.geovec[:, cfg.spectral.bspline_m :]], axis=1)
    return replace(item, geovec=geovec, spectrum=replace(s, evecs=evecs))


def _prepare(cfg: TrainConfig, items: list[Item]) -> list[Item]:
    """Model inputs (orientation channels); a shape whose winding cannot carry
    them is left out with a warning."""
    if not cfg.orientation_scales:
        return items
    out = []
    for it in items:
        try:
            out.append(model_inputs(it, cfg.orientation_scales, cfg.orientation_smooth))
        except OrientationError as exc:
            log.warning("left out %s/%s: %s", it.ref.collection, it.ref.name, exc)
    return out


def train_fmap(
    cfg: TrainConfig,
    out: Path,
    *,
    resume: Path | None = None,
    cache_dir: Path = CACHE_DIR,
    progress: bool = True,
    threads: int | None = None,
    items: tuple[dict[str, list[Item]], dict[str, list[Item]]] | None = None,
) -> dict[str, Any]:
    """Train one model through the functional-map layer; returns the summary
    (also ``summary.json``). ``items`` = (train, val) per collection replaces
    the benchmark splits (the tests' synthetic shapes)."""
    from tqdm import tqdm

    if cfg.loss == "siamese":
        raise ValueError(
            "expected an fmap_* loss; the siamese loss trains with lscnn.training.train"
        )
    if threads:
        torch.set_num_threads(threads)
    out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    t0 = time.perf_counter()
    if items is None:
        train_sets = {
            c: load_items(split(c, "train"), cfg.spectral, cache_dir) for c in cfg.train_collections
        }
        val_sets = {
            c: load_items(split(c, "val"), cfg.spectral, cache_dir) for c in cfg.train_collections
        }
    else:
        train_sets, val_sets = items
    if cfg.augment_copies:
        for c, its in train_sets.items():
            train_sets[c] = its + variant_items(
                its, cfg.augment_copies, cfg.spectral, seed=cfg.seed, cache_dir=cache_dir,
                workers=threads or 1, progress=progress, p_noise=cfg.augment_noise,
                noise_max=cfg.augment_noise_max, p_cut=cfg.augment_cut,
                cut_min=cfg.augment_cut_min,
            )  # fmt: skip
    train_sets = {c: _prepare(cfg, its) for c, its in train_sets.items()}
    val_sets = {c: _prepare(cfg, its) for c, its in val_sets.items()}
    log.info(
        "loaded %s train and %s val shapes in %.1fs",
        {c: len(v) for c, v in train_sets.items()},
        {c: len(v) for c, v in val_sets.items()},
        time.perf_counter() - t0,
    )
    names = sorted(train_sets)
    weights = np.array([len(train_sets[c]) for c in names], dtype=float)

    model = build_model(cfg)
    loaded: list[str] = []
    if cfg.init_from is not None:
        loaded = _init_weights(model, cfg.init_from)
        log.info("initialised %s from %s", loaded, cfg.init_from)
    if "g_mean" not in loaded:
        mean, std = input_stats([it for c in names for it in train_sets[c]])
        model.set_input_stats(mean, std)  # type: ignore[operator]
    support = spectral_support(cfg, model)
    train_sets = {c: [restrict_support(it, support, cfg) for it in train_sets[c]] for c in names}
    val_sets = {c: [restrict_support(it, support, cfg) for it in v] for c, v in val_sets.items()}
    tensors = {c: [Tensors.of(it) for it in train_sets[c]] for c in names}
    opt: torch.optim.Optimizer = (
        torch.optim.Adam(model.parameters(), lr=cfg.lr)
        if cfg.optimizer == "adam"
        else torch.optim.Adadelta(model.parameters(), lr=cfg.lr, rho=cfg.rho, eps=cfg.eps)
    )
    validator = FmapValidator(val_sets, cfg.fmap_k, cfg.fmap_lambda, cfg.seed + 1)

    history: list[dict[str, Any]] = []
    step, best, elapsed = 0, float("inf"), 0.0
    if resume is not None:
        step, best, history, elapsed = load_resume(resume, cfg, model, opt, rng)

    def state() -> dict[str, Any]:
        return checkpoint_state(
            cfg, model, opt, rng,
            {"step": step, "best": best, "history": history, "elapsed_s": elapsed},
            [f"{c}/{it.ref.name}" for c in names for it in train_sets[c]],
            [f"{c}/{it.ref.name}" for c in val_sets for it in val_sets[c]],
        )  # fmt: skip

    log_file = (out / "train_log.jsonl").open("a")
    bar = tqdm(
        total=cfg.updates,
        initial=step,
        desc=f"train {cfg.name}",
        disable=not progress,
        mininterval=10.0,
    )
    t_start = time.perf_counter() - elapsed
    model.train()
    running: list[float] = []
    parts: dict[str, float] = {}
    while step < cfg.updates:
        c = names[int(rng.choice(len(names), p=weights / weights.sum()))]
        i, j = rng.choice(len(train_sets[c]), size=2, replace=False)
        a, b = train_sets[c][i], train_sets[c][j]
        gt = rows = None
        if cfg.loss == "fmap_supervised":
            ia, ib = matched(a, b)
            ea, eb = a.spectrum.evecs, b.spectrum.evecs
            gt = (
                torch.from_numpy(gt_fmap(ea, eb, ia, ib, cfg.fmap_k)),
                torch.from_numpy(gt_fmap(eb, ea, ib, ia, cfg.fmap_k)),
            )
        else:
            rows = (
                torch.from_numpy(
                    rng.choice(b.n_vertices, min(cfg.coupling_rows, b.n_vertices), replace=False)
                ),
                torch.from_numpy(
                    rng.choice(a.n_vertices, min(cfg.coupling_rows, a.n_vertices), replace=False)
                ),
            )
        loss, parts = pair_loss(cfg, model, tensors[c][i], tensors[c][j], gt, rows)
        opt.zero_grad()
        loss.backward()
        for group in opt.param_groups:
            group["lr"] = cfg.lr_at(step)
        opt.step()
        step += 1
        running.append(float(loss.detach()))
        bar.update()
        if step % 10 == 0:
            bar.set_postfix(loss=f"{np.mean(running[-50:]):.3f}", best=f"{best:.4f}")
        if step % cfg.val_every == 0 or step == cfg.updates:
            elapsed = time.perf_counter() - t_start
            metrics = validator(model)
            rec = {"step": step, "loss": float(np.mean(running[-cfg.val_every :])), **parts,
                   "elapsed_s": elapsed, **metrics}  # fmt: skip
            improved = metrics["val_err"] < best
            best = min(best, metrics["val_err"])
            _record(out, rec, history, log_file, bar, state(), improved=improved)
    bar.close()
    log_file.close()
    return _summary(out, cfg, step, t_start, history, {"best_val_err": best})


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--config", default="lscnn2_fmap", choices=sorted(NAMED_CONFIGS))
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--resume", type=Path, default=None)
    parser.add_argument("--set", nargs="*", default=[], metavar="FIELD=VALUE")
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument("--cache", type=Path, default=CACHE_DIR)
    parser.add_argument("--no-progress", action="store_true")
    return parser


def main(argv: list[str] | None = None) -> None:
    args = make_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    if args.resume is not None:
        ck = torch.load(args.resume, weights_only=False)
        cfg = replace(TrainConfig.from_dict(ck["config"]), **parse_overrides(args.set))
        out = args.out or args.resume.parent
    else:
        cfg = named_config(args.config, **parse_overrides(args.set))
        out = args.out or Path("runs") / cfg.name
    train_fmap(cfg, out, resume=args.resume, cache_dir=args.cache, progress=not args.no_progress,
               threads=args.threads)  # fmt: skip


if __name__ == "__main__":
    main()
