#!/usr/bin/env bash
# Regenerates the stability-region figures of docs/figures/ (Fig. 3 / Fig. 5 of the paper, with
# {l > 0} excluded by interval cells): one folder per model and gains file, each with
# region.json, region-<slice>.svg and the CSVs behind them. Usage: scripts/region-figures.sh
# [seconds per constant, default 30]. Needs a built ./build/fbverify.
set -uo pipefail
cd "$(dirname "$0")/.."
limit="${1:-30}"
run() {  # name gains [model]
  local name="$1" gains="$2" model="${3:-}"
  mkdir -p "docs/figures/$name"
  ./build/fbverify region "$gains" ${model:+--model "$model"} --time-limit "$limit" --quiet \
    --out "docs/figures/$name" | tee "docs/figures/$name/region.txt"
  echo "exit code ${PIPESTATUS[0]} (0 guaranteed, 1 gains not certified, 2 gains undecided or region not proven)" \
    | tee -a "docs/figures/$name/region.txt"
}
run rover-certified models/rover/gains-certified.yaml
run rover-paper models/rover/gains-paper.yaml
run planar-paper models/planar/gains-paper.yaml
