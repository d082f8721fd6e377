"""``/correspond`` on shapes that are not people: synthetic four-legged creatures in poses.

The benchmark data (FAUST_r, SCAPE_r) are people, and the models were trained on them; the
service is also used on animals. This benchmark builds creatures of our own, with ground
truth by construction, and sends pairs of poses of each through the real HTTP API
(``benchmarks/live.py``), for the default model and ``model=hks`` / ``model=wks`` (fmap and
nn), with pyFM in the same run as the outside anchor.

* **Shapes.** A creature is a skeleton of round cones (a segment whose radius varies
  linearly along it): two spine bones, four legs of thigh, shin and paw, a neck, a head and a
  tail of three bones. A pose sets joint angles (legs swung and bent, neck and tail turned,
  spine bent), drawn from a seeded generator. The surface is the zero set of the cones'
  distances blended by a smooth minimum, meshed by marching cubes (scikit-image) on a grid
  and decimated to about :data:`VERTICES` vertices (fast-simplification): every pose has its
  own connectivity; every mesh is closed and wound outward.
* **Ground truth.** Each source vertex is carried rigidly by its nearest bone (in that bone's
  frame) into the target's pose, and its image is the target vertex nearest the carried
  point. Near joints, where the blend stretches, this is approximate (a resampling ground
  truth; each pair's ``gt_offset`` in the JSON is the carried points' distance to the
  vertex taken, over sqrt(area): median about 0.006, at most 0.063).
* **Errors.** Heat-method geodesic distance on the target mesh over sqrt(its area), from the
  true image to the predicted one, at :data:`POINTS` seeded source vertices; acc@0.05 as in
  ``benchmarks.robustness``.

Three creatures (``dog``, ``horse``: long legs and neck, ``lizard``: low body, short legs,
long tail), four poses each, all six pairs of poses per creature, from the lower pose
index to the higher (0 → 1, 0 → 2, 0 → 3, 1 → 2, 1 → 3, 2 → 3):

    python -m benchmarks.creatures --out benchmarks/results/creatures.json

writes the JSON, a PNG of the error per variant and method, and the meshes' PLY files
under ``--meshes`` if given. ``--variants`` applies the robustness benchmark's variants
(``benchmarks.robustness.SPECS``: noise, cuts, holes, point clouds, ...) to every pair;
pyFM runs on the mesh variants only. ``--seed`` draws other poses and placements of the same
creatures (the default, 0, is the set the service's acceptance rule was chosen on; 1 is held
out).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from benchmarks import robustness as rb

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_OUT = ROOT / "benchmarks/results/creatures.json"
VERTICES = 5000
POINTS = 1000
POSES = 4
PAIRS = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
METHODS = ("default/fmap", "hks/fmap", "wks/fmap", "default/nn", "pyfm")
SEED = 0
#: Smooth-minimum width of the blend between bones, in units of the body length.
BLEND = 0.06


@dataclass(frozen=True)
class Creature:
    """Proportions, in units of the spine length (1)."""

    name: str
    body_r: float  # spine radius
    leg: tuple[float, float, float]  # thigh, shin, paw lengths
    leg_r: tuple[float, float, float]  # radius at hip, knee, paw
    width: float  # half the distance between left and right legs
    neck: float
    head: float
    head_r: float
    tail: float  # total length of the three tail bones
    tail_r: float


CREATURES = (
    Creature(
        "dog", 0.16, (0.36, 0.34, 0.12), (0.08, 0.05, 0.04), 0.13, 0.30, 0.30, 0.10, 0.50, 0.05
    ),
    Creature(
        "horse", 0.17, (0.55, 0.50, 0.08), (0.08, 0.04, 0.035), 0.13, 0.55, 0.40, 0.09, 0.35, 0.05
    ),
    Creature(
        "lizard", 0.11, (0.20, 0.18, 0.10), (0.05, 0.035, 0.03), 0.15, 0.12, 0.24, 0.08, 1.10, 0.07
    ),
)


def _rot(axis: str, angle: float) -> NDArray[np.float64]:
    c, s = np.cos(angle), np.sin(angle)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


@dataclass(frozen=True)
class Bone:
    """A round cone from ``start`` along ``frame @ (1, 0, 0)`` for ``length``."""

    start: NDArray[np.float64]  # (3,)
    frame: NDArray[np.float64]  # (3, 3), columns: the bone's axes in space
    length: float
    r0: float
    r1: float

    @property
    def end(self) -> NDArray[np.float64]:
        return self.start + self.length * self.frame[:, 0]


def pose_angles(rng: np.random.Generator, rest: bool) -> dict[str, float]:
    """Joint angles (radians) of a pose; ``rest``: the standing pose."""
    a: dict[str, float] = {}
    for leg in ("fl", "fr", "hl", "hr"):
        a[leg + "_swing"] = 0.0 if rest else float(rng.uniform(-0.6, 0.6))
        a[leg + "_spread"] = 0.0 if rest else float(rng.uniform(-0.15, 0.25))
        a[leg + "_knee"] = 0.15 if rest else float(rng.uniform(0.0, 0.9))
    a["spine_yaw"] = 0.0 if rest else float(rng.uniform(-0.35, 0.35))
    a["spine_pitch"] = 0.0 if rest else float(rng.uniform(-0.2, 0.2))
    a["neck_pitch"] = 0.0 if rest else float(rng.uniform(-0.5, 0.4))
    a["neck_yaw"] = 0.0 if rest else float(rng.uniform(-0.6, 0.6))
    a["head_pitch"] = 0.0 if rest else float(rng.uniform(-0.4, 0.4))
    a["tail_pitch"] = 0.0 if rest else float(rng.uniform(-0.5, 0.5))
    a["tail_yaw"] = 0.0 if rest else float(rng.uniform(-0.5, 0.5))
    return a


def skeleton(c: Creature, a: dict[str, float]) -> list[Bone]:
    """The bones of creature ``c`` in pose ``a`` (x forward, y up, z to the left)."""
    eye = np.eye(3)
    hip = np.array([0.0, 0.0, 0.0])
    back = Bone(hip, eye, 0.5, c.body_r, c.body_r * 1.05)
    front_frame = _rot("y", a["spine_yaw"]) @ _rot("z", a["spine_pitch"])
    front = Bone(back.end, front_frame, 0.5, c.body_r * 1.05, c.body_r)
    bones = [back, front]
    down = _rot("z", -np.pi / 2)  # a leg's x axis points down
    for leg in ("fl", "fr", "hl", "hr"):
        parent = front if leg[0] == "f" else back
        side = 1.0 if leg[1] == "l" else -1.0
        root = (parent.end if leg[0] == "f" else parent.start) + side * c.width * parent.frame[:, 2]
        f_thigh = (
            parent.frame
            @ _rot("x", side * a[leg + "_spread"])
            @ _rot("z", a[leg + "_swing"])
            @ down
        )
        thigh = Bone(root, f_thigh, c.leg[0], c.leg_r[0], c.leg_r[1])
        bend = -1.0 if leg[0] == "f" else 1.0  # elbows bend back, knees forward
        f_shin = f_thigh @ _rot("z", bend * a[leg + "_knee"])
        shin = Bone(thigh.end, f_shin, c.leg[1], c.leg_r[1], c.leg_r[2])
        f_paw = f_shin @ _rot("z", np.pi / 2 - bend * a[leg + "_knee"] * 0.5)
        paw = Bone(shin.end, f_paw, c.leg[2], c.leg_r[2], c.leg_r[2] * 0.8)
        bones += [thigh, shin, paw]
    f_neck = front.frame @ _rot("y", a["neck_yaw"]) @ _rot("z", 0.7 + a["neck_pitch"])
    neck = Bone(front.end, f_neck, c.neck, c.body_r * 0.7, c.head_r * 0.9)
    f_head = f_neck @ _rot("z", -1.2 + a["head_pitch"])
    head = Bone(neck.end, f_head, c.head, c.head_r, c.head_r * 0.45)
    bones += [neck, head]
    frame = back.frame @ _rot("y", np.pi)  # the tail points back
    start, r = back.start, c.body_r * 0.6
    for i in range(3):
        frame = (
            frame @ _rot("y", a["tail_yaw"] / 3) @ _rot("z", -0.25 * (i == 0) + a["tail_pitch"] / 3)
        )
        r_next = c.tail_r * (1.0 - 0.25 * (i + 1))
        bone = Bone(start, frame, c.tail / 3, r, r_next)
        bones.append(bone)
        start, r = bone.end, r_next
    return bones


def bone_distances(bones: Sequence[Bone], points: NDArray[np.float64]) -> NDArray[np.float64]:
    """(B, P) signed distance-like values of ``points`` to each round cone."""
    out = np.empty((len(bones), len(points)))
    for i, b in enumerate(bones):
        d = points - b.start
        t = np.clip(d @ b.frame[:, 0] / b.length, 0.0, 1.0)
        near = b.start + (t * b.length)[:, None] * b.frame[:, 0]
        out[i] = np.linalg.norm(points - near, axis=1) - (b.r0 + t * (b.r1 - b.r0))
    return out


def blended(dist: NDArray[np.float64], k: float) -> NDArray[np.float64]:
    """Polynomial smooth minimum over the rows of ``dist``."""
    out = dist[0].copy()
    for row in dist[1:]:
        h = np.maximum(k - np.abs(out - row), 0.0) / k
        out = np.minimum(out, row) - h * h * k / 4.0
    return out


def mesh_of(bones: Sequence[Bone]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """A closed mesh of about :data:`VERTICES` vertices, wound outward."""
    import fast_simplification
    from skimage.measure import marching_cubes

    from lscnn.working import consistent_winding

    ends = np.array([p for b in bones for p in (b.start, b.end)])
    pad = max(max(b.r0, b.r1) for b in bones) + BLEND
    lo, hi = ends.min(axis=0) - pad, ends.max(axis=0) + pad
    h = 0.012
    axes = [np.arange(lo[i], hi[i] + h, h) for i in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    sdf = blended(bone_distances(bones, grid), BLEND).reshape([len(x) for x in axes])
    verts, faces, _, _ = marching_cubes(sdf, 0.0, spacing=(h, h, h))
    verts = verts + lo
    faces = faces.astype(np.int64)
    reduction = 1.0 - VERTICES / len(verts)
    v, f = fast_simplification.simplify(verts, faces, target_reduction=max(reduction, 0.0))
    v, f = np.asarray(v, np.float64), np.asarray(f, np.int64)
    kept = rb._submesh(v, f, np.ones(len(f), dtype=bool))  # unreferenced vertices dropped
    assert kept.faces is not None
    return kept.vertices, consistent_winding(kept.faces, kept.vertices)


@dataclass
class Posed:
    name: str
    vertices: NDArray[np.float64]
    faces: NDArray[np.int64]
    bones: list[Bone]
    motion: tuple[NDArray[np.float64], NDArray[np.float64]]  # (R, t): mesh = R x + t


def posed(c: Creature, index: int, seed: int = SEED) -> Posed:
    """Pose ``index`` of creature ``c`` (0: standing), meshed; ``seed`` draws the poses
    and placements (another seed: other poses of the same creatures)."""
    rng = np.random.default_rng([seed, CREATURES.index(c), index])
    bones = skeleton(c, pose_angles(rng, rest=index == 0))
    # a rigid motion of its own, so that nothing relies on a shared placement
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.linalg.det(q))
    t = rng.normal(size=3)
    v, f = mesh_of(bones)
    return Posed(f"{c.name}_{index}", v @ q.T + t, f, bones, (q, t))


def ground_truth(
    src: Posed, tgt: Posed, vertices: NDArray[np.int64]
) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """Target vertex of each given source vertex, carried by its nearest bone, and the
    distance from the carried point to that vertex over sqrt(the target's area)."""
    from scipy.spatial import cKDTree

    r_s, t_s = src.motion
    r_t, t_t = tgt.motion
    p = (src.vertices[vertices] - t_s) @ r_s  # back into the skeleton's frame
    nearest = np.argmin(bone_distances(src.bones, p), axis=0)
    carried = np.empty_like(p)
    for b in np.unique(nearest):
        rows = nearest == b
        local = (p[rows] - src.bones[b].start) @ src.bones[b].frame
        carried[rows] = tgt.bones[b].start + local @ tgt.bones[b].frame.T
    dist, idx = cKDTree(tgt.vertices).query(carried @ r_t.T + t_t)
    area = rb.mesh_area(tgt.vertices, tgt.faces)
    return np.asarray(idx, dtype=np.int64), np.asarray(dist) / np.sqrt(area)


def case_of(src: Posed, tgt: Posed, variant: str = "clean") -> tuple[rb.Case, NDArray[np.float64]]:
    """The :class:`benchmarks.robustness.Case` of a pair of poses under a robustness
    variant (its builders carry the ground truth), and the ground truth's offsets
    (:func:`ground_truth`) at the evaluated source vertices.

    The "template" is the source's own vertex list: its map to the target is
    :func:`ground_truth`, and the template points are :data:`POINTS` seeded source vertices.
    """
    n_s = len(src.vertices)
    every = np.arange(n_s)
    gt, offsets = ground_truth(src, tgt, every)
    pts = np.sort(np.random.default_rng([SEED, 7]).choice(n_s, min(POINTS, n_s), replace=False))
    case = rb.make_case(
        "creatures",
        variant,
        rb.Clean(src.name, Path(src.name), src.vertices, src.faces, every),
        rb.Clean(tgt.name, Path(tgt.name), tgt.vertices, tgt.faces, gt),
        pts,
    )
    case.geo_key = ("creatures", variant, src.name, tgt.name, str(len(pts)))  # per pair
    return case, offsets[pts]


def aggregate(records: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Per variant, creature (and ``all``) and method: mean error, acc@0.05, failures and
    median seconds."""
    out: dict[str, Any] = {}
    for variant in dict.fromkeys(r["variant"] for r in records):
        per_creature: dict[str, Any] = {}
        for name in [c.name for c in CREATURES] + ["all"]:
            per: dict[str, Any] = {}
            for m in dict.fromkeys(r["method"] for r in records):
                rows = [
                    r
                    for r in records
                    if r["variant"] == variant
                    and r["method"] == m
                    and name in ("all", r["creature"])
                ]
                if not rows:
                    continue
                ok = [r for r in rows if r["status"] == 200]
                n = sum(r["n_eval"] for r in ok)
                per[m] = {
                    "pairs": len(rows),
                    "failed": len(rows) - len(ok),
                    "mean_geodesic_error": sum(r["err_sum"] for r in ok) / n if n else None,
                    "acc_0.05": sum(r["n_acc"] for r in ok) / n if n else None,
                    "median_seconds": float(np.median([r["seconds"] for r in ok])) if ok else None,
                }
            if per:
                per_creature[name] = per
        out[variant] = per_creature
    return out


def plot(report: dict[str, Any], path: Path) -> None:
    """Mean error per variant (all creatures) and method, bars."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    results = report["results"]
    variants = list(results)
    methods = list(dict.fromkeys(m for v in variants for m in results[v]["all"]))
    fig, ax = plt.subplots(figsize=(max(6.0, 1.4 * len(variants) + 2), 3.8))
    width = 0.8 / len(methods)
    for i, m in enumerate(methods):
        vals = [
            (results[v]["all"].get(m) or {}).get("mean_geodesic_error") or 0.0 for v in variants
        ]
        ax.bar(
            np.arange(len(variants)) + (i - (len(methods) - 1) / 2) * width, vals, width, label=m
        )
    ax.set_xticks(np.arange(len(variants)), variants, rotation=20)
    ax.set_ylabel("mean geodesic error / sqrt(area)")
    ax.set_title("Synthetic creatures (dog, horse, lizard), pairs of poses, over HTTP")
    ax.legend(fontsize=8, ncol=3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--creatures", nargs="+", default=[c.name for c in CREATURES])
    parser.add_argument("--variants", nargs="+", default=["clean"], choices=rb.VARIANTS)
    parser.add_argument("--methods", nargs="+", default=list(METHODS), choices=METHODS)
    parser.add_argument("--meshes", type=Path, default=None, help="write each pose's PLY here")
    parser.add_argument("--seed", type=int, default=SEED, help="draws the poses (see posed)")
    args = parser.parse_args(argv)
    import httpx
    from tqdm import tqdm

    from benchmarks.live import ply_bytes, server

    chosen = [c for c in CREATURES if c.name in args.creatures]
    t_start = time.perf_counter()
    shapes = {c.name: [posed(c, i, args.seed) for i in range(POSES)] for c in chosen}
    if args.meshes is not None:
        args.meshes.mkdir(parents=True, exist_ok=True)
        for poses in shapes.values():
            for p in poses:
                (args.meshes / f"{p.name}.ply").write_bytes(ply_bytes(p.vertices, p.faces))
    records: list[dict[str, Any]] = []
    log_path = args.out.with_name(args.out.stem + "_server.log")
    with (
        server(env={"LSCNN_REQUEST_TIMEOUT_S": "600"}, log_path=log_path) as (base, _),
        httpx.Client(base_url=base, timeout=httpx.Timeout(900.0, connect=30.0)) as client,
    ):
        todo = [(v, c.name, i, j) for v in args.variants for c in chosen for i, j in PAIRS]
        for variant, name, i, j in tqdm(todo, desc="creature pairs", file=sys.stderr):
            case, offsets = case_of(shapes[name][i], shapes[name][j], variant)
            gt_offset = {"median": float(np.median(offsets)), "max": float(offsets.max())}
            line = {}
            for m in args.methods:
                if m == "pyfm":
                    if not rb.SPECS[variant].meshes:
                        continue
                    rec = rb.run_pyfm(case)
                else:
                    model, method = m.split("/")
                    rec = rb.run_http(client, case, model, method)
                rec.update(
                    variant=variant, creature=name, pair=[i, j], method=m, gt_offset=gt_offset
                )
                records.append(rec)
                line[m] = round(rec.get("mean_error") or -1.0, 4)
            print(f"{variant} {name} {i}->{j}: {line}", file=sys.stderr, flush=True)
    given = sys.argv[1:] if argv is None else argv
    report = {
        "command": "python -m benchmarks.creatures " + " ".join(given),
        "protocol": (
            "synthetic creatures (round-cone skeletons blended by a smooth minimum, marching "
            f"cubes, decimated to about {VERTICES} vertices), {POSES} poses each, pairs "
            f"{list(PAIRS)}; ground truth: each source vertex carried rigidly by its nearest "
            "bone into the target pose, then the nearest target vertex (resampling); the "
            "variants are benchmarks.robustness's builders, which carry it on; errors: "
            f"heat-method geodesics over sqrt(area) at {POINTS} source vertices, on the "
            "target variant where it is one mesh, else on the clean target"
        ),
        "variants": {v: rb.SPECS[v].text for v in args.variants},
        "seed": args.seed,
        "n_vertices": {p.name: len(p.vertices) for ps in shapes.values() for p in ps},
        "results": aggregate(records),
        "pairs": records,
        "elapsed_seconds": time.perf_counter() - t_start,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=1))
    png = args.out.with_suffix(".png")
    plot(report, png)
    print(f"wrote {args.out} and {png}")


if __name__ == "__main__":
    main()
