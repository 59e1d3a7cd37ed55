#!/usr/bin/env bash
# Regenerates docs/payload.md: the payload and passive-domain sweeps of the rover's
# gains-certified.yaml, the original authors' loaded-link variants and the planar domain sweep,
# at ten times docs/paper-reproduction.md's box budget. The prose is scripts/payload.md.in; the
# numbers come from the built fbverify's JSON (scripts/payload-docs.jq renders them).
#
# Usage: scripts/payload-docs.sh [--check]
#   --check  regenerate into a temporary file and fail (exit 1, with a diff) if it differs from
#            the committed docs/payload.md
# Every run uses a box budget (--time-limit 0 --max-boxes N): the document is the same on any
# machine and under any load. About 15 minutes on one core. Needs jq.
#
# Environment: BUILD_DIR [build] (fbverify is built there; the JSON results are kept in
# BUILD_DIR/payload-docs/), REUSE [0] (1: only render, from the kept JSON results).
set -euo pipefail
cd "$(dirname "$0")/.."

NAME=payload-docs
# Parses --check, sets BUILD_DIR and REUSE, builds fbverify, and defines fbv_json, merge_runs and
# write_or_check.
# shellcheck source=scripts/generated-doc.sh
source scripts/generated-doc.sh "$@"
OUT=docs/payload.md
TEMPLATE=scripts/payload.md.in
ROVER_BOXES=20000
PLANAR_BOXES=5000
PAYLOAD_TOLERANCE=0.1   # kg
DOMAIN_TOLERANCE=0.25   # passive-box scale
PLANAR_TOLERANCE=0.05

rover=(--time-limit 0 --max-boxes "$ROVER_BOXES")
planar=(--time-limit 0 --max-boxes "$PLANAR_BOXES")
gains=models/rover/gains-certified.yaml

fbv_json sweep-payload certify "$gains" --model models/rover/model-payload.yaml --max-payload \
  --tolerance "$PAYLOAD_TOLERANCE" "${rover[@]}"
fbv_json authors-1.2kg certify "$gains" --model models/rover/model-payload-1.2kg.yaml "${rover[@]}"
fbv_json authors-2.4kg certify "$gains" --model models/rover/model-payload-2.4kg.yaml "${rover[@]}"
fbv_json sweep-domain certify "$gains" --sweep-domain --sweep-max 5 --tolerance "$DOMAIN_TOLERANCE" "${rover[@]}"
fbv_json sweep-planar certify models/planar/gains-paper.yaml --sweep-domain --tolerance "$PLANAR_TOLERANCE" "${planar[@]}"

merge_runs
render() { jq -r -n --arg block "$1" --slurpfile all "$merged" -L scripts -f scripts/payload-docs.jq; }
substitute() {
  sed -e "s/{{rover_boxes}}/$ROVER_BOXES/g" -e "s/{{planar_boxes}}/$PLANAR_BOXES/g" \
    -e "s/{{payload_tolerance}}/$PAYLOAD_TOLERANCE/g" -e "s/{{domain_tolerance}}/$DOMAIN_TOLERANCE/g" \
    -e "s/{{planar_tolerance}}/$PLANAR_TOLERANCE/g"
}
write_or_check
