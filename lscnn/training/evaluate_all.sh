#!/usr/bin/env bash
# Every evaluation of benchmarks/results/eval/, then the plots and the table.
set -euo pipefail
cd "$(dirname "$0")/../.."
ev() {  # TRAINSET TEST
  local set=$1 test=$2 m=()
  local out="benchmarks/results/eval/${set}-trained__${test}.json"
  # up to date already (newer than every checkpoint it reads): skip
  if [ -f "$out" ] && [ -z "$(find runs/$set -name best.pt -newer "$out")" ]; then return; fi
  for model in osd nn1 lscnn1 lscnn2 lscnn2_oriented; do
    [ -f "runs/$set/$model/best.pt" ] && m+=("$model=runs/$set/$model/best.pt")
  done
  python -m lscnn.training.evaluate --test "$test" --tag "${set}-trained" --methods hks wks gps "${m[@]}"
}
ev faust faust; ev faust faust_r; ev faust scape_r
ev faust_faust_r faust; ev faust_faust_r faust_r; ev faust_faust_r scape_r
ev scape_r scape_r; ev scape_r faust
python -m lscnn.training.plots
