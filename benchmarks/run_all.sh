#!/usr/bin/env bash
# Every performance benchmark of issue 6, one after the other, on a quiet machine.
# Each writes its JSON under benchmarks/results/; benchmarks/results/performance.md
# is made from those files (python -m benchmarks.report). Needs ../shared/data (FAUST, FAUST_r) and the shipped models;
# pyFM for the correspondence baseline: pip install -e ".[bench]".
#   bash benchmarks/run_all.sh            (about 15 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
python benchmarks/spectral.py --k 100 300 --repeats 9
# LSCNN2's FAUST test accuracy with spectra recomputed by today's eigensolver
rm -rf .cache/spectra-eigencheck
python -m lscnn.training.evaluate --test faust --methods lscnn2=lscnn/models/lscnn2.onnx \
    --tag sliced-eigensolver --cache .cache/spectra-eigencheck --out benchmarks/results/eigen_accuracy
python benchmarks/onnx_stage.py
python -m benchmarks.service_latency --cold 9 --warm 30
python -m benchmarks.correspond_speed --pairs 10
python -m benchmarks.big_mesh --repeats 3
python -m benchmarks.load --clients 4 --seconds 60
python -m benchmarks.load --clients 16 --seconds 30
python -m benchmarks.report
