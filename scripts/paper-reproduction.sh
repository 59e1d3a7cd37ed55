#!/usr/bin/env bash
# Regenerates docs/paper-reproduction.md: every constant of the paper next to fbverify's
# enclosure, the verdicts on the published gains files, the α ranges, the payload and domain
# sweeps. The paper's values (with sources and explanations) are in scripts/paper-values.json,
# the prose in scripts/paper-reproduction.md.in; the numbers come from the built fbverify's JSON.
#
# Usage: scripts/paper-reproduction.sh [--check]
#   --check  regenerate into a temporary file and fail (exit 1, with a diff) if it differs from
#            the committed docs/paper-reproduction.md
# Every run uses a box budget (--time-limit 0 --max-boxes N), so the document is the same on any
# machine and under any load. Needs jq and a configured build directory; the original authors'
# data are models/rover/authors_*.
#
# Environment: BUILD_DIR [build] (fbverify is built there; the JSON results are kept in
# BUILD_DIR/paper-reproduction/), REUSE [0] (1: only render, from the
# kept JSON results).
set -euo pipefail
cd "$(dirname "$0")/.."

NAME=paper-reproduction
# Parses --check, sets BUILD_DIR and REUSE, builds fbverify, and defines fbv_json, merge_runs and
# write_or_check.
# shellcheck source=scripts/generated-doc.sh
source scripts/generated-doc.sh "$@"
OUT=docs/paper-reproduction.md
VALUES=scripts/paper-values.json
TEMPLATE=scripts/paper-reproduction.md.in
# Box budgets per constant: those of proofs/README.md, so the verdicts are the certificates'.
PLANAR_BOXES=5000
ROVER_BOXES=2000
PAYLOAD_TOLERANCE=0.1   # kg
DOMAIN_TOLERANCE=0.25   # passive-box scale
ros_file="models/rover/authors_ros1_joints.yaml"
authors_csv="models/rover/authors_constants.csv"
for file in "$ros_file" "$authors_csv"; do
  [ -f "$file" ] || { echo "paper-reproduction: $file not found" >&2; exit 3; }
done

mkdir -p "$runs/estimates"
start_seconds=$SECONDS

planar_budget=(--time-limit 0 --max-boxes "$PLANAR_BOXES")
rover_budget=(--time-limit 0 --max-boxes "$ROVER_BOXES")

# estimates RUN: the paper's values of RUN's rows, the file fbverify constants --compare classifies.
estimates() {
  jq --arg run "$1" '[.rows[] | select(.run == $run and .paper != null) | {(.constant): .paper}] | add' "$VALUES" \
    >"$runs/estimates/$1.json"
  echo "$runs/estimates/$1.json"
}
fbv_json constants-planar constants models/planar/model.yaml --compare "$(estimates constants-planar)" "${planar_budget[@]}"
fbv_json constants-planar-pitch constants models/planar/model-pitch-1.4.yaml \
  --compare "$(estimates constants-planar-pitch)" "${planar_budget[@]}"
# The authors computed their constants with the wrist active (docs/method.md, "The two case studies").
fbv_json constants-rover-wrist constants models/rover/model-wrist.yaml --compare "$(estimates constants-rover-wrist)" \
  "${rover_budget[@]}"

# GAINS name | file | --model (or empty) | label | budget (planar or rover)
gains_runs="certify-planar-paper|models/planar/gains-paper.yaml||Table I|planar
certify-planar-pitch|models/planar/gains-paper-pitch-1.4.yaml||Table I|planar
certify-planar-tuned|models/planar/gains-paper-tuned.yaml||nearest certified to Table I|planar
certify-rover-paper|models/rover/gains-paper.yaml||eq. (62)|rover
certify-rover-paper-small|models/rover/gains-paper-small-passive.yaml||eq. (62)|rover
certify-rover-ros|$ros_file|models/rover/model.yaml|authors' ROS 1 file|rover
certify-rover-ros-small|$ros_file|models/rover/model-small-passive.yaml|authors' ROS 1 file|rover
certify-rover-tuned|models/rover/gains-paper-tuned.yaml||nearest certified to eq. (62)|rover
certify-rover-certified|models/rover/gains-certified.yaml||authors' 1.2 kg tuning|rover"
while IFS="|" read -r name gains model _label budget; do
  budget_args=("${planar_budget[@]}")
  [ "$budget" = rover ] && budget_args=("${rover_budget[@]}")
  fbv_json "$name" --certify "$gains" ${model:+--model "$model"} "${budget_args[@]}"
done <<<"$gains_runs"

fbv_json tune-planar-pitch tune models/planar/model-pitch-1.4.yaml "${planar_budget[@]}"
fbv_json tune-rover-small tune models/rover/model-small-passive.yaml "${rover_budget[@]}"
fbv_json sweep-payload certify models/rover/gains-certified.yaml --model models/rover/model-payload.yaml \
  --max-payload --tolerance "$PAYLOAD_TOLERANCE" "${rover_budget[@]}"
fbv_json sweep-domain certify models/rover/gains-certified.yaml --sweep-domain --sweep-max 5 \
  --tolerance "$DOMAIN_TOLERANCE" "${rover_budget[@]}"
echo "$NAME: fbverify runs took $((SECONDS - start_seconds)) s" >&2

# The copied authors' values must be the CSV's, digit for digit.
while IFS=$'\t' read -r key value; do
  csv_value=$(tr -d '\r' <"$authors_csv" | awk -F, -v key="$key" '$1 == key {print $2}')
  if [ "$csv_value" != "$value" ]; then
    echo "$NAME: $VALUES has $key = $value, $authors_csv has '$csv_value'" >&2
    exit 3
  fi
done < <(jq -r '.rows[] | select(.csv) | "\(.csv)\t\(.paper)"' "$VALUES")

merge_runs
# render BLOCK: one block of the document (scripts/paper-reproduction.jq).
render() {
  jq -r -n --arg block "$1" --arg gains_runs "$gains_runs" \
    --arg planar_boxes "$PLANAR_BOXES" --arg rover_boxes "$ROVER_BOXES" \
    --slurpfile values "$VALUES" --slurpfile all "$merged" -L scripts -f scripts/paper-reproduction.jq
}
substitute() { sed -e "s/{{payload_tolerance}}/$PAYLOAD_TOLERANCE/g" -e "s/{{domain_tolerance}}/$DOMAIN_TOLERANCE/g"; }
write_or_check
