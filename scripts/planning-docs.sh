#!/usr/bin/env bash
# Regenerates docs/planning.md and its figures (docs/figures/planning-*/): the reference
# governor's cross-check in MuJoCo on both certified regions (200 targets each), and one move per
# model drawn. The prose is scripts/planning.md.in; the numbers come from the built fbverify's
# JSON (scripts/planning-docs.jq renders them). The regions are the ones scripts/region-figures.sh
# writes (docs/figures/*-certified/region.json). Deterministic: no time limit is involved.
#
# Usage: scripts/planning-docs.sh [--check]
#   --check  regenerate into a temporary file and fail (exit 1, with a diff) if it differs from
#            the committed docs/planning.md
# About 100 CPU minutes, 55 minutes on 2 cores (measured 2026-12-24, beside other work): the
# rover's governed moves are slow, its region is small. Needs jq.
#
# Environment: BUILD_DIR [build], REUSE [0] (1: only render, from the JSON kept in
# BUILD_DIR/planning-docs/).
set -euo pipefail
cd "$(dirname "$0")/.."

NAME=planning-docs
# shellcheck source=scripts/generated-doc.sh
source scripts/generated-doc.sh "$@"
OUT=docs/planning.md
TEMPLATE=scripts/planning.md.in
TARGETS=200
ROVER_PERIOD=0.05
SETTLE_TIME=10

planar=(models/planar/gains-paper-tuned.yaml --model models/planar/model-pitch-1.4.yaml
  --region docs/figures/planar-certified/region.json)
rover=(models/rover/gains-certified.yaml --model models/rover/model-small-passive.yaml
  --region docs/figures/rover-certified/region.json)

cross=(--settle-time "$SETTLE_TIME" --planner mpc)
fbv_json cross-planar govern "${planar[@]}" --cross-check "$TARGETS" --replay-step 1e-4 "${cross[@]}"
fbv_json cross-rover govern "${rover[@]}" --cross-check "$TARGETS" --period "$ROVER_PERIOD" "${cross[@]}"
fbv_json move-planar govern "${planar[@]}" --to q_A=1.5,q_B=-1 --figures docs/figures/planning-planar
fbv_json move-rover govern "${rover[@]}" --to Joint_1=0.6,Joint_2=-1.2,Joint_3=1.2 --period "$ROVER_PERIOD" \
  --figures docs/figures/planning-rover

merge_runs
render() { jq -r -n --arg block "$1" --slurpfile all "$merged" -L scripts -f scripts/planning-docs.jq; }
substitute() {
  sed -e "s/{{targets}}/$TARGETS/g" -e "s/{{rover_period}}/$ROVER_PERIOD/g"
}
write_or_check
