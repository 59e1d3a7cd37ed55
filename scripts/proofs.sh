#!/usr/bin/env bash
# Regenerates the shipped tuned gains files, tune's figures of two of them (docs/figures/tune-*/)
# and every certificate in proofs/ (proofs/README.md):
# box budgets (--time-limit 0 --max-boxes N), so the same inputs give the same files on any
# machine and under any load. Fails if a certificate's verdict is not "certified".
# Environment: BUILD_DIR [build].
set -euo pipefail
cd "$(dirname "$0")/.."
fbv="${BUILD_DIR:-build}/fbverify"

# tuned MODEL ALPHA KI BOXES OUT LINE...: `fbverify tune` writes OUT; the LINEs (where the file
# comes from) go above tune's own header. With FIGURES=DIR, tune's figures go to DIR too.
tuned() {
  local model=$1 alpha=$2 ki=$3 boxes=$4 out=$5 figures=()
  shift 5
  if [ -n "${FIGURES:-}" ]; then figures=(--figures "$FIGURES"); fi
  "$fbv" tune "$model" --alpha "$alpha" --ki "$ki" --time-limit 0 --max-boxes "$boxes" --out "$out" "${figures[@]}" \
    --quiet >/dev/null
  local body
  body=$(cat "$out")
  { printf '%s\n' "$@" \
      "#   fbverify tune $model --alpha $alpha --ki $ki --time-limit 0 --max-boxes $boxes --out ... (scripts/proofs.sh)"
    printf '%s\n' "$body"; } >"$out"
}

certify() {  # GAINS BOXES CERT
  local status=0
  "$fbv" --certify "$1" --time-limit 0 --max-boxes "$2" --quiet --cert "$3" >/dev/null || status=$?
  if [ "$status" -ne 0 ]; then
    echo "proofs.sh: $1 is not certified with $2 boxes (exit $status)" >&2
    exit 1
  fi
  echo "proofs.sh: $3 (certified, $2 boxes per constant)"
}

FIGURES=docs/figures/tune-rover tuned models/rover/model-small-passive.yaml 0.5 25 2000 models/rover/gains-paper-tuned.yaml \
  "# The certified gains nearest to the paper's eq. (62) on model-small-passive.yaml: the same alpha" \
  "# (0.5) and K_I (25 I); K_P and K_D 10% above the proven bounds of (46), (47). Made by"
FIGURES=docs/figures/tune-planar tuned models/planar/model-pitch-1.4.yaml 0.8 45 5000 models/planar/gains-paper-tuned.yaml \
  "# The certified gains nearest to the paper's Table I on model-pitch-1.4.yaml: the same alpha (0.8)" \
  "# and K_I (45 I); K_P and K_D 10% above the proven bounds of (46), (47). Made by"
tuned models/jaco-on-rover/model-3-joints.yaml 0.705 42.5 2000 models/jaco-on-rover/gains-tuned-3-joints.yaml \
  "# Gains for the Jaco 2 on the rover with joints 1-3 active (model-3-joints.yaml): alpha 0.705 and" \
  "# K_I 42.5 I are what tune chooses there at this budget; K_P and K_D 10% above (46), (47). Made by"
tuned models/jaco-on-rover/model.yaml 0.581 42.4 30000 models/jaco-on-rover/gains-tuned.yaml \
  "# Gains for the Jaco 2 on the rover with joints 1-6 active (model.yaml): alpha 0.581 and K_I" \
  "# 42.4 I are what tune chooses there at this budget; K_P and K_D 10% above (46), (47). Made by"

certify models/rover/gains-certified.yaml 2000 proofs/rover-gains-certified.cert.json
certify models/rover/gains-paper-tuned.yaml 2000 proofs/rover-gains-paper-tuned.cert.json
certify models/planar/gains-paper-tuned.yaml 5000 proofs/planar-gains-paper-tuned.cert.json
certify models/jaco-on-rover/gains-tuned-3-joints.yaml 2000 proofs/jaco-on-rover-3-joints-gains-tuned.cert.json
certify models/jaco-on-rover/gains-tuned.yaml 30000 proofs/jaco-on-rover-gains-tuned.cert.json
