"""Training CLI: siamese loss (eq. 24–25), the paper's pair sampling, Adadelta.

    python -m lscnn.training.train --config fast --model lscnn2 --out runs/faust_lscnn2
    python -m lscnn.training.train --resume runs/faust_lscnn2/last.pt
    python -m lscnn.training.train --resume runs/faust_lscnn2/last.pt --updates 24000 \
        --set name=fast_24k --out runs/faust_lscnn2_24k

A resumed run may change only the fields in ``EXTENDABLE`` (the number of
updates, the config's name and a learning-rate annealing that starts no
earlier than the checkpoint): the extended run is then step for step the run
that would have been trained with the new config from the start.

Each update samples two training shapes; the positives are their
corresponding points (a random subset of ``n_pairs`` of them, or all), the
negatives pair the same points of the first shape with a random permutation of
the second shape's vertices. Validation on FAUST subject 8 every
``val_every`` updates selects the best checkpoint (``best.pt``); ``last.pt``
allows resuming. Both embed the full :class:`TrainConfig`.
"""

from __future__ import annotations

import argparse
import json
import logging
import shutil
import time
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import IO, Any

import numpy as np
import torch
from scipy.spatial import cKDTree

from lscnn.training.config import NAMED_CONFIGS, TrainConfig, named_config
from lscnn.training.data import (
    CACHE_DIR,
    Item,
    correspondence,
    load_items,
    model_inputs,
    split,
    stretched_items,
)
from lscnn.training.models import build_model

log = logging.getLogger(__name__)


@dataclass
class Tensors:
    """One shape's model inputs as torch tensors."""

    geovec: torch.Tensor
    evecs: torch.Tensor
    evals: torch.Tensor
    mass: torch.Tensor

    @classmethod
    def of(cls, item: Item) -> Tensors:
        s = item.spectrum
        return cls(
            torch.from_numpy(np.ascontiguousarray(item.geovec)),
            torch.from_numpy(np.ascontiguousarray(s.evecs)),
            torch.from_numpy(np.ascontiguousarray(s.evals)),
            torch.from_numpy(np.ascontiguousarray(s.mass)),
        )

    def args(self) -> tuple[torch.Tensor, ...]:
        return self.geovec, self.evecs, self.evals, self.mass


def siamese_loss(
    f: torch.Tensor, f_pos: torch.Tensor, f_neg: torch.Tensor, mu: float, margin: float
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Eq. 24–25: ``(1-μ) mean ||f - f⁺||² + μ mean max(0, M - ||f - f⁻||²)``."""
    pos = ((f - f_pos) ** 2).sum(dim=1).mean()
    neg = torch.relu(margin - ((f - f_neg) ** 2).sum(dim=1)).mean()
    return (1.0 - mu) * pos + mu * neg, pos, neg


def input_stats(items: list[Item]) -> tuple[np.ndarray, np.ndarray]:
    """Mass-weighted mean and std of the geometry vectors over the training shapes."""
    total = 0.0
    s1 = np.zeros(items[0].geovec.shape[1])
    s2 = np.zeros(items[0].geovec.shape[1])
    for it in items:
        w = it.spectrum.mass.astype(np.float64)[:, None]
        g = it.geovec.astype(np.float64)
        total += float(w.sum())
        s1 = s1 + (w * g).sum(axis=0)
        s2 = s2 + (w * g * g).sum(axis=0)
    mean = s1 / total
    std = np.sqrt(np.maximum(s2 / total - mean**2, 0.0))
    return mean, std


class Validator:
    """Euclidean proxy of the Princeton score at r = 0.05 on fixed validation pairs.

    Nearest neighbour in descriptor space from ``val_points`` fixed template
    points; a hit is a match within Euclidean distance 0.05 of the ground
    truth on the unit-area target (geodesics are used in the real evaluation).
    """

    def __init__(self, items: list[Item], n_points: int, seed: int, max_pairs: int = 20):
        self.items = items
        rng = np.random.default_rng(seed)
        pairs = [(i, j) for i in range(len(items)) for j in range(i + 1, len(items))]
        order = rng.permutation(len(pairs))[:max_pairs]
        self.pairs = [pairs[k] for k in sorted(order)]
        self.samples = {}
        for i, j in self.pairs:
            ia, ib = correspondence(items[i], items[j])
            pick = rng.choice(len(ia), size=min(n_points, len(ia)), replace=False)
            self.samples[(i, j)] = (ia[pick], ib[pick])
        self.tensors = [Tensors.of(it) for it in items]

    @torch.no_grad()
    def __call__(self, model: torch.nn.Module) -> dict[str, float]:
        model.eval()
        desc = [model(*t.args()).numpy() for t in self.tensors]
        model.train()
        hits, top1 = [], []
        for (i, j), (ia, ib) in self.samples.items():
            tree = cKDTree(desc[j])
            _, nn = tree.query(desc[i][ia], k=1)
            vj = self.items[j].scaled_vertices
            err = np.linalg.norm(vj[nn] - vj[ib], axis=1)
            hits.append(np.mean(err <= 0.05))
            top1.append(np.mean(nn == ib))
        return {"val_acc_r005_euclid": float(np.mean(hits)), "val_cmc1": float(np.mean(top1))}


def _save(path: Path, state: dict[str, Any]) -> None:
    tmp = path.with_suffix(".tmp")
    torch.save(state, tmp)
    tmp.replace(path)


def _record(
    out: Path,
    rec: dict[str, Any],
    history: list[dict[str, Any]],
    log_file: IO[str],
    bar: Any,
    state: dict[str, Any],
    *,
    improved: bool,
) -> None:
    """One validation point: appended to ``history`` and the JSONL log, shown under the
    progress bar; ``last.pt`` always and ``best.pt`` when ``improved`` get ``state``."""
    history.append(rec)
    log_file.write(json.dumps(rec) + "\n")
    log_file.flush()
    if improved:
        _save(out / "best.pt", state)
    _save(out / "last.pt", state)
    bar.write(json.dumps(rec))


def _summary(
    out: Path,
    cfg: TrainConfig,
    steps: int,
    t_start: float,
    history: list[dict[str, Any]],
    best: dict[str, float],
) -> dict[str, Any]:
    """The run's ``summary.json`` (config, steps, wall clock, ``best``, history), written
    and returned."""
    summary = {
        "config": cfg.to_dict(),
        "steps": steps,
        "wall_clock_s": time.perf_counter() - t_start,
        **best,
        "history": history,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


EXTENDABLE = ("updates", "name", "lr_anneal_start", "lr_anneal_to")
"""Config fields a resumed run may change, as long as the learning rate of
every update already made stays what it was (:func:`same_past`)."""


def same_past(old: TrainConfig, new: TrainConfig, steps: int) -> bool:
    """Whether ``new`` trains the first ``steps`` updates exactly as ``old`` did."""
    if replace(old, **_extendable(new)) != new:
        return False
    return all(old.lr_at(s) == new.lr_at(s) for s in range(steps))


def _extendable(cfg: TrainConfig) -> dict[str, Any]:
    return {k: getattr(cfg, k) for k in EXTENDABLE}


def load_resume(
    resume: Path,
    cfg: TrainConfig,
    model: torch.nn.Module,
    opt: torch.optim.Optimizer,
    rng: np.random.Generator,
) -> tuple[int, Any, list[dict[str, Any]], float]:
    """Restore a run from checkpoint ``resume`` into ``model``, ``opt`` and the random
    generators; returns ``(step, best, history, elapsed_s)``.

    Refuses a checkpoint whose config differs from ``cfg`` other than by
    :data:`EXTENDABLE` fields (:func:`same_past`), or that is past ``cfg.updates``.
    """
    ck = torch.load(resume, weights_only=False)
    if not same_past(TrainConfig.from_dict(ck["config"]), cfg, ck["step"]):
        raise ValueError(
            f"checkpoint {resume} was trained with another config; a resumed run "
            f"may change only {list(EXTENDABLE)}, and not the learning rate of the "
            f"{ck['step']} updates it has made"
        )
    if ck["step"] > cfg.updates:
        raise ValueError(
            f"checkpoint {resume} is at step {ck['step']}, beyond updates={cfg.updates}"
        )
    model.load_state_dict(ck["state_dict"])
    opt.load_state_dict(ck["optimizer"])
    rng.bit_generator.state = ck["numpy_rng"]
    torch.set_rng_state(ck["torch_rng"])
    log.info("resumed %s at step %d", resume, ck["step"])
    return ck["step"], ck["best"], ck["history"], ck["elapsed_s"]


def checkpoint_state(
    cfg: TrainConfig,
    model: torch.nn.Module,
    opt: torch.optim.Optimizer,
    rng: np.random.Generator,
    progress: dict[str, Any],
    train_shapes: list[str],
    val_shapes: list[str],
) -> dict[str, Any]:
    """What ``best.pt`` / ``last.pt`` hold: config, weights, optimiser, random states,
    ``progress`` (step, best, history, elapsed_s) and the shapes trained on."""
    return {
        "config": cfg.to_dict(),
        "state_dict": model.state_dict(),
        "optimizer": opt.state_dict(),
        **progress,
        "numpy_rng": rng.bit_generator.state,
        "torch_rng": torch.get_rng_state(),
        "train_shapes": train_shapes,
        "val_shapes": val_shapes,
    }


def train(
    cfg: TrainConfig,
    out: Path,
    *,
    resume: Path | None = None,
    cache_dir: Path = CACHE_DIR,
    progress: bool = True,
    threads: int | None = None,
    items: tuple[list[Item], list[Item]] | None = None,
) -> dict[str, Any]:
    """Train one model; returns the final summary (also written to ``summary.json``).

    ``items`` = (train, val) preloaded shapes replaces the benchmark splits
    (used by the tests on synthetic shapes).
    """
    from tqdm import tqdm

    if threads:
        torch.set_num_threads(threads)
    out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)

    t0 = time.perf_counter()
    if items is None:
        train_refs = [r for c in cfg.train_collections for r in split(c, "train")]
        val_refs = split(cfg.val_collection, "val")
        train_items = load_items(train_refs, cfg.spectral, cache_dir)
        val_items = load_items(val_refs, cfg.spectral, cache_dir)
    else:
        train_items, val_items = items
        train_refs, val_refs = [it.ref for it in train_items], [it.ref for it in val_items]
    if cfg.stretch_copies:
        train_items = train_items + stretched_items(
            train_items,
            cfg.stretch_copies,
            cfg.stretch,
            cfg.spectral,
            seed=cfg.seed,
            cache_dir=cache_dir,
            workers=threads or 1,
            progress=progress,
        )
        train_refs = [it.ref for it in train_items]
    log.info(
        "loaded %d train and %d val shapes in %.1fs",
        len(train_items),
        len(val_items),
        time.perf_counter() - t0,
    )
    if cfg.orientation_scales:
        t1 = time.perf_counter()
        train_items = [
            model_inputs(it, cfg.orientation_scales, cfg.orientation_smooth) for it in train_items
        ]
        val_items = [
            model_inputs(it, cfg.orientation_scales, cfg.orientation_smooth) for it in val_items
        ]
        log.info(
            "orientation channels (%d) for %d shapes in %.1fs",
            cfg.n_orientation,
            len(train_items) + len(val_items),
            time.perf_counter() - t1,
        )
    tensors = [Tensors.of(it) for it in train_items]

    model = build_model(cfg)
    mean, std = input_stats(train_items)
    model.set_input_stats(mean, std)  # type: ignore[operator]
    opt = torch.optim.Adadelta(model.parameters(), lr=cfg.lr, rho=cfg.rho, eps=cfg.eps)
    validator = Validator(val_items, cfg.val_points, cfg.seed + 1)

    history: list[dict[str, Any]] = []
    step, best, elapsed = 0, -1.0, 0.0
    if cfg.init_from is not None and resume is None:
        init = torch.load(cfg.init_from, weights_only=False)
        init_cfg = TrainConfig.from_dict(init["config"])
        arch = (
            "model",
            "spectral",
            "q",
            "p",
            "k_out",
            "window_m",
            "window_sigma",
        )
        if any(getattr(init_cfg, f) != getattr(cfg, f) for f in arch):
            raise ValueError(
                f"init_from {cfg.init_from}: expected the same {arch} as the config, got "
                + ", ".join(f"{f}={getattr(init_cfg, f)!r}" for f in arch)
            )
        model.load_state_dict(init["state_dict"])
        log.info("initialised from %s (step %d)", cfg.init_from, init["step"])
    if resume is not None:
        step, best, history, elapsed = load_resume(resume, cfg, model, opt, rng)
        if out.resolve() != resume.parent.resolve():
            # a new run directory continues the old one's log and best checkpoint
            for f in ("train_log.jsonl", "best.pt"):
                if (resume.parent / f).exists() and not (out / f).exists():
                    shutil.copy2(resume.parent / f, out / f)

    def state() -> dict[str, Any]:
        return checkpoint_state(
            cfg, model, opt, rng,
            {"step": step, "best": best, "history": history, "elapsed_s": elapsed},
            [f"{r.collection}/{r.name}" for r in train_refs],
            [f"{r.collection}/{r.name}" for r in val_refs],
        )  # fmt: skip

    log_file = (out / "train_log.jsonl").open("a")
    bar = tqdm(
        total=cfg.updates,
        initial=step,
        desc=f"train {cfg.model}",
        disable=not progress,
        mininterval=10.0,
    )
    t_start = time.perf_counter() - elapsed
    model.train()
    running: list[float] = []
    while step < cfg.updates:
        i, j = rng.choice(len(train_items), size=2, replace=False)
        a, b = train_items[i], train_items[j]
        ia, ib = correspondence(a, b)
        n = len(ia) if cfg.n_pairs is None else min(cfg.n_pairs, len(ia))
        pick = rng.choice(len(ia), size=n, replace=False) if n < len(ia) else np.arange(n)
        pa, pb = ia[pick], ib[pick]
        neg = (
            rng.permutation(b.n_vertices)[:n]
            if n <= b.n_vertices
            else rng.integers(0, b.n_vertices, n)
        )
        fa = model(*tensors[i].args(), torch.from_numpy(pa.astype(np.int64)))
        fb = model(*tensors[j].args(), torch.from_numpy(np.concatenate([pb, neg]).astype(np.int64)))
        loss, pos, negl = siamese_loss(fa[:n], fb[:n], fb[n : 2 * n], cfg.mu, cfg.margin)
        opt.zero_grad()
        loss.backward()
        for group in opt.param_groups:
            group["lr"] = cfg.lr_at(step)
        opt.step()
        step += 1
        running.append(float(loss.detach()))
        bar.update()
        if step % 10 == 0:
            bar.set_postfix(loss=f"{np.mean(running[-50:]):.4f}", best=f"{best:.3f}")
        if step % cfg.val_every == 0 or step == cfg.updates:
            elapsed = time.perf_counter() - t_start
            metrics = validator(model)
            rec = {
                "step": step,
                "loss": float(np.mean(running[-cfg.val_every :])),
                "pos": float(pos.detach()),
                "neg": float(negl.detach()),
                "elapsed_s": elapsed,
                **metrics,
            }
            improved = metrics["val_acc_r005_euclid"] > best
            best = max(best, metrics["val_acc_r005_euclid"])
            _record(out, rec, history, log_file, bar, state(), improved=improved)
    bar.close()
    log_file.close()
    return _summary(out, cfg, step, t_start, history, {"best_val_acc_r005_euclid": best})


def parse_overrides(specs: list[str]) -> dict[str, Any]:
    """``["k_out=64", "n_pairs=none"]`` -> typed :class:`TrainConfig` overrides."""
    types = {f.name: f.type for f in fields(TrainConfig)}
    out: dict[str, Any] = {}
    for spec in specs:
        key, sep, raw = spec.partition("=")
        if not sep or key not in types or key in ("spectral", "train_collections"):
            allowed = sorted(set(types) - {"spectral", "train_collections"})
            raise ValueError(f"expected FIELD=VALUE with FIELD in {allowed}, got {spec!r}")
        kind = str(types[key])
        if raw.lower() == "none" and "None" in kind:
            out[key] = None
        elif kind.startswith("int"):
            out[key] = int(raw)
        elif kind.startswith("float"):
            out[key] = float(raw)
        else:
            out[key] = raw
    return out


def make_parser() -> argparse.ArgumentParser:
    """The training CLI's arguments (``--set`` may be repeated)."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter
    )
    parser.add_argument("--config", default="fast", help=" | ".join(NAMED_CONFIGS))
    parser.add_argument("--model", default=None, help="osd | nn1 | lscnn1 | lscnn2")
    parser.add_argument("--train", nargs="+", default=None, help="collections, e.g. faust faust_r")
    parser.add_argument("--val", default=None, help="validation collection (default faust)")
    parser.add_argument("--updates", type=int, default=None)
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument("--out", type=Path, required=False)
    parser.add_argument("--resume", type=Path, default=None)
    parser.add_argument("--cache", type=Path, default=CACHE_DIR)
    parser.add_argument("--threads", type=int, default=None)
    parser.add_argument(
        "--set",
        nargs="+",
        action="extend",
        default=[],
        metavar="FIELD=VALUE",
        help="override TrainConfig fields, e.g. --set k_out=64 window_sigma=200",
    )
    return parser


def main(argv: list[str] | None = None) -> None:
    parser = make_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s")
    try:
        set_fields = parse_overrides(args.set)
    except ValueError as exc:
        parser.error(str(exc))
    if args.resume is not None:
        ck = torch.load(args.resume, weights_only=False)
        cfg = TrainConfig.from_dict(ck["config"])
        extend = dict(set_fields)
        if args.updates:
            extend["updates"] = args.updates
        bad = sorted(set(extend) - set(EXTENDABLE))
        if bad or args.model or args.train or args.val or args.seed is not None:
            parser.error(
                f"--resume may change only {list(EXTENDABLE)} (--updates, --set ...); "
                f"got {bad or 'a model, data or seed option'}"
            )
        cfg = replace(cfg, **extend)
        out = args.out or args.resume.parent
    else:
        overrides: dict[str, Any] = {}
        if args.model:
            overrides["model"] = args.model
        if args.train:
            overrides["train_collections"] = tuple(args.train)
        if args.val:
            overrides["val_collection"] = args.val
        if args.updates:
            overrides["updates"] = args.updates
        if args.seed is not None:
            overrides["seed"] = args.seed
        overrides.update(set_fields)
        try:
            cfg = named_config(args.config, **overrides)
        except ValueError as exc:
            parser.error(str(exc))
        if args.out is None:
            parser.error("--out is required unless --resume is given")
        out = args.out
    train(cfg, out, resume=args.resume, cache_dir=args.cache, threads=args.threads)


if __name__ == "__main__":
    main()
