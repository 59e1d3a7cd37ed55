#!/usr/bin/env bash
# Regenerates the stability-region figures of docs/figures/ (Fig. 3 / Fig. 5 of the paper, with
# {l > 0} excluded by interval cells): one folder per model and gains file, each with
# region.json, region-<slice>.svg and the CSVs behind them. Box budgets, not time limits, so the
# figures regenerate identically on any machine (the certified cases need lambda_min(H) proven
# positive: 150000 boxes on the rover, 30000 on the planar model; about 8 and 2 CPU minutes).
# Usage: scripts/region-figures.sh [scale of every budget, default 1]. Needs a built ./build/fbverify.
set -uo pipefail
cd "$(dirname "$0")/.."
scale="${1:-1}"
run() {  # name boxes gains [model]
  local name="$1" boxes="$2" gains="$3" model="${4:-}"
  mkdir -p "docs/figures/$name"
  ./build/fbverify region "$gains" ${model:+--model "$model"} --time-limit 0 \
    --max-boxes "$(awk -v b="$boxes" -v s="$scale" 'BEGIN { printf "%d", b * s }')" --quiet \
    --out "docs/figures/$name" | tee "docs/figures/$name/region.txt"
  echo "exit code ${PIPESTATUS[0]} (0 guaranteed, 1 gains not certified, 2 gains undecided or region not proven)" \
    | tee -a "docs/figures/$name/region.txt"
}
run rover-certified 150000 models/rover/gains-certified.yaml
run planar-certified 30000 models/planar/gains-paper-tuned.yaml
run rover-paper 20000 models/rover/gains-paper.yaml
run planar-paper 20000 models/planar/gains-paper.yaml
