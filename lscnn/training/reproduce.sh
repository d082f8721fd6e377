#!/usr/bin/env bash
# Reproduce every trained model and every evaluation in benchmarks/results/.
# Two lanes of single-threaded training run side by side (2 cores).
#   bash lscnn/training/reproduce.sh            # train (fast config) + evaluate
# Logs: logs/train_*.log; checkpoints: runs/<train-set>/<model>/{best,last}.pt
set -euo pipefail
cd "$(dirname "$0")/../.."
mkdir -p logs runs
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
python -m lscnn.training.data --workers 2          # preprocessing (cached)

t() {  # train SET MODEL [collections...]
  local set=$1 model=$2; shift 2
  local val=faust; [ "$set" = scape_r ] && val=scape_r
  python -m lscnn.training.train --config "${CONFIG:-fast}" --model "$model" --train "$@" --val "$val" \
    --out "runs/$set/$model" --threads 1 > "logs/train_${set}_${model}.log" 2>&1
}
(
  t faust lscnn2 faust
  # the shipped LSCNN2 (seed 1), on stretched copies too, window σ = 1600 at the start: 89 min on one
  # core beside the LSCNN1 run below (about 46 min alone on 2 threads), plus 7 min once for
  # the copies' spectra
  CONFIG=lscnn2 t faust_faust_r lscnn2 faust faust_r
  CONFIG=long t scape_r lscnn2 scape_r  # 43 min
  # LSCNN2 with orientation channels (not in the paper; the shipped lscnn2_oriented): the seed-0
  # LSCNN2 config with S = 6 HKS scales of orientation input, 49 min alone on 2 threads
  python -m lscnn.training.train --config lscnn2_oriented \
    --model lscnn2 --train faust faust_r --val faust --out runs/faust_faust_r/lscnn2_oriented \
    --threads 1 > logs/train_faust_faust_r_lscnn2_oriented.log 2>&1
) &
(
  t faust lscnn1 faust; t faust osd faust; t faust nn1 faust
  # each shipped model's config is the one with its best validation score
  CONFIG=lscnn1 t faust_faust_r lscnn1 faust faust_r  # 86 min on one core beside the LSCNN2 run (seed 1, measured)
  CONFIG=osd t faust_faust_r osd faust faust_r
  CONFIG=nn1 t faust_faust_r nn1 faust faust_r
  t scape_r lscnn1 scape_r; t scape_r osd scape_r; t scape_r nn1 scape_r
) &
wait
bash lscnn/training/evaluate_all.sh
# which steps of the paper's ordering the test shapes resolve (shape bootstrap)
for test in faust faust_r scape_r; do
  python -m lscnn.training.compare "benchmarks/results/eval/faust_faust_r-trained__${test}.json"
done
