"""The performance table, made from the benchmark JSON files.

Reads ``benchmarks/results/{spectral,onnx_stage,service_latency,correspond_speed,
big_mesh,big_pair,load_4clients,load_16clients,batch}.json`` and writes the table of what
each measured, with the command behind it, to ``benchmarks/results/performance.md``.

    python -m benchmarks.report
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"


def _load(name: str) -> dict[str, Any] | None:
    path = RESULTS / f"{name}.json"
    return json.loads(path.read_text()) if path.exists() else None


def rows() -> list[tuple[str, str, str]]:
    """(what, measured, command) for every benchmark with results."""
    out: list[tuple[str, str, str]] = []
    spec = _load("spectral")
    if spec is not None:
        r = spec["results"]["per_k"].get("300")
        if r is not None:
            base_ms = r["baseline_eigsh"]["median_s"] * 1e3
            variants = [  # (how, time, speed-up, eigenvalue error) keys of spectral.json
                (
                    "(one process)",
                    "eigenbasis",
                    "speedup_vs_baseline",
                    "eigenvalue_max_rel_diff_vs_baseline",
                ),
                (
                    "on the 2 cores: the caller and one worker process solve slices side by "
                    "side (as the service runs a lone spectrum)",
                    "eigenbasis_2_cores",
                    "speedup_vs_baseline_2_cores",
                    "eigenvalue_max_rel_diff_2_cores",
                ),
            ]
            for label, key, ratio_key, err_key in variants:
                if key not in r:
                    continue
                ratio, err = r[ratio_key], r[err_key]
                out.append(
                    (
                        f"eigenbasis K = 300, 6890 vertices, against `eigsh` {label}",
                        f"{r[key]['median_s'] * 1e3:.0f} ms vs {base_ms:.0f} ms: {ratio:.2f}x; "
                        f"max rel. eigenvalue diff {err:.1e}",
                        spec["command"],
                    )
                )
    acc = RESULTS / "eigen_accuracy" / "sliced-eigensolver__faust.json"
    ref = RESULTS / "eigen_accuracy" / "arpack__faust.json"
    if acc.exists() and ref.exists():
        a = json.loads(acc.read_text())["results"]["lscnn2"]["acc_r005"]
        b = json.loads(ref.read_text())["results"]["lscnn2"]["acc_r005"]
        out.append(
            (
                "LSCNN2 FAUST test acc@0.05 on sliced-eigensolver spectra against ARPACK ones",
                f"{a:.4f} with the new solver vs {b:.4f} (ARPACK)",
                "; ".join(
                    [
                        "python -m lscnn.training.data --collections faust --split test "
                        "--cache .cache/spectra-arpack --eigensolver arpack",
                        *(json.loads(f.read_text())["command"] for f in (ref, acc)),
                    ]
                ),
            )
        )
    lat = _load("service_latency")
    if lat is not None:
        out.append(
            (
                "cold `POST /descriptors`, 6890 vertices",
                f"p50 {lat['cold_npy']['p50_s'] * 1e3:.0f} ms, p90 "
                f"{lat['cold_npy']['p90_s'] * 1e3:.0f} ms ({lat['model']})",
                lat["command"],
            )
        )
        out.append(
            (
                "warm `POST /descriptors` (by `shape_id`)",
                f"p50 {lat['warm_npy']['p50_s'] * 1e3:.1f} ms (.npy), "
                f"{lat['warm_json']['p50_s'] * 1e3:.1f} ms (JSON)",
                lat["command"],
            )
        )
    onnx = _load("onnx_stage")
    if onnx is not None:
        for model in ("lscnn2_fmap", "lscnn2"):
            if model not in onnx["results"]:
                continue
            rates = {n: v["onnx_vertices_per_s"] for n, v in onnx["results"][model].items()}
            out.append(
                (
                    f"ONNX stage throughput, `{model}`",
                    ", ".join(f"{float(v) / 1e3:.0f}k/s at N = {n}" for n, v in rates.items()),
                    onnx["command"],
                )
            )
    big = _load("big_mesh")
    if big is not None:
        h = big["http"]
        gib = h["server_peak_rss_bytes"]["max"] / 2**30
        out.append(
            (
                f"{big['n_vertices']:,}-vertex mesh end to end, server peak memory",
                f"{h['end_to_end_s']['median']:.1f} s, server peak RSS {gib:.2f} GiB "
                f"(spectrum on a {h.get('computed_on', '?')}-vertex proxy)",
                big["command"],
            )
        )
        if "accuracy" in big:
            a2 = big["accuracy"]
            accs = a2["acc_r005_mean_over_targets"]
            out.append(
                (
                    "what the proxy costs (198K mesh vs original, 19 FAUST targets)",
                    f"descriptor distance at true points / random pairs {a2['ratio']:.3f}; "
                    f"acc@0.05 {accs['big_via_proxy']:.3f} vs {accs['original']:.3f}",
                    big["command"],
                )
            )
    cor = _load("correspond_speed")
    if cor is not None:
        pyfm = cor.get("pyfm")
        ref_txt = ""
        if isinstance(pyfm, dict):
            ref_txt = (
                f"; pyFM {pyfm['p50_s']:.2f} s, error {pyfm['mean_geodesic_error']:.4f} "
                f"(same pairs, same process)"
            )
        out.append(
            (
                "`/correspond` fmap, two ~5K FAUST_r uploads",
                f"cold p50 {cor['ours_cold']['p50_s']:.2f} s, warm "
                f"{cor['ours_warm']['p50_s']:.2f} s, error "
                f"{cor['ours_mean_geodesic_error']:.4f} √area" + ref_txt,
                cor["command"],
            )
        )
    pair = _load("big_pair")
    if pair is not None:
        res = pair["result"]
        out.append(
            (
                "`/correspond` on two ~80K-vertex meshes (120 s request timeout)",
                f"status {res['status']}, cold {res['cold_seconds']:.1f} s, warm "
                f"{res.get('warm_seconds', float('nan')):.1f} s (both on 20K proxies), server "
                f"peak RSS {res['server_peak_rss_bytes'] / 2**30:.2f} GiB",
                pair["command"],
            )
        )
    for clients in (4, 16):
        ld = _load(f"load_{clients}clients")
        if ld is None:
            continue
        ep = ld["endpoints"]
        per = "; ".join(
            f"{k} {v['ok_per_s']:.2f}/s p50 {v['ok_p50_s'] * 1e3:.0f} p99 "
            f"{v['ok_p99_s'] * 1e3:.0f} ms"
            for k, v in ep.items()
        )
        p503 = max(
            (v["503_p99_s"] for v in ep.values() if v["status_counts"].get("503")), default=0.0
        )
        if clients == 4:
            what = "load, 4 clients, 60 s"
        else:
            what = "load, 16 clients, 30 s"
        out.append(
            (
                what,
                f"{ld['requests_per_s']:.1f} req/s, codes {ld['status_counts']}, "
                f"503 p99 {p503 * 1e3:.0f} ms; {per}",
                ld["command"],
            )
        )
    batch = _load("batch")
    if batch is not None:
        for task, label in (
            ("describe", "describe"),
            ("correspond_template", "correspond --template"),
        ):
            r = batch[task]
            engines = ("jobs1", "jobs2", "dask2")
            rss = max(r[e]["peak_rss_mb_per_worker"] for e in engines)
            rerun = max(r[e]["rerun_done_seconds"] for e in engines)
            out.append(
                (
                    f"`lscnn batch {label}`, {batch['n_shapes']} FAUST_r + SCAPE_r shapes",
                    f"{r['jobs1']['shapes_per_minute']:.1f} shapes/min with --jobs 1, "
                    f"{r['jobs2']['shapes_per_minute']:.1f} with --jobs 2 "
                    f"({r['speedup_1_to_jobs2']:.2f}x), {r['dask2']['shapes_per_minute']:.1f} on a "
                    f"two-worker Dask LocalCluster ({r['speedup_1_to_dask2']:.2f}x); peak RSS "
                    f"{rss:.0f} MB per worker; a rerun with all done {rerun:.1f} s",
                    batch["command"],
                )
            )
    return out


def table() -> str:
    lines = ["| what | measured | command |", "|---|---|---|"]
    for what, measured, command in rows():
        lines.append(f"| {what} | {measured} | `{command}` |")
    return "\n".join(lines) + "\n"


def main() -> None:
    text = table()
    (RESULTS / "performance.md").write_text("# Performance\n\n" + text)
    print(text)


if __name__ == "__main__":
    main()
