#!/usr/bin/env bash
# The region-of-attraction cross-check on both shipped models (docs/simulation.md,
# "--from-region"): `fbverify simulate GAINS --from-region N` inside each case's region.json;
# writes benchmarks/results/from-region.md.
#
# By default the regions are the shipped docs/figures/<case>-certified/region.json of
# scripts/region-figures.sh: computed with box budgets, so they are the same on every machine,
# and guaranteed. REGION=compute runs `fbverify region --time-limit TIME_LIMIT` instead, whose
# result depends on the machine's speed and may not be guaranteed.
#
# When a region is not guaranteed, there is nothing proven to check; the run then samples the
# sublevel set at FALLBACK_FRACTION times the largest level whose xi_sound sublevel set fits the
# passive domain along ||x~_p|| (xi_sound at the passive reach), with --level, and the results
# say so.
#
#   N                  [1000] initial states per model (half per slice)
#   REGION             [shipped] or compute
#   TIME_LIMIT         [30]   with REGION=compute: seconds per constant and per level search
#   FALLBACK_FRACTION  [0.9]
#   BIN                [build/fbverify]
#   OUT                [benchmarks/results/from-region.md]
#   CASES              ["rover planar"]
#   WORK               [a temporary folder] keeps each case's region.json, JSON result and run facts
#   RENDER_ONLY        [0]      1: only rewrite OUT from WORK's results (the cases run before)
#   NOTE               []       a paragraph for the page (e.g. why the cases ran with different N)
# Exit status: 0 when no run found a counterexample, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
N=${N:-1000}
REGION=${REGION:-shipped}
TIME_LIMIT=${TIME_LIMIT:-30}
FALLBACK_FRACTION=${FALLBACK_FRACTION:-0.9}
BIN=${BIN:-build/fbverify}
OUT=${OUT:-benchmarks/results/from-region.md}
RENDER_ONLY=${RENDER_ONLY:-0}
if [ -n "${WORK:-}" ]; then
  work=$WORK
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

read -r -a cases <<<"${CASES:-rover planar}"
declare -A gains=([rover]=models/rover/gains-certified.yaml [planar]=models/planar/gains-paper-tuned.yaml)
declare -A model=([rover]=models/rover/model-small-passive.yaml [planar]=models/planar/model-pitch-1.4.yaml)
declare -A level_option=() region_command=() region_seconds=() simulate_seconds=() command=() status=()
worst=0

run_case() {
  local c=$1 start level
  start=$SECONDS
  mkdir -p "$work/$c"
  if [ "$REGION" = shipped ]; then
    cp "docs/figures/$c-certified/region.json" "$work/$c/region.json"
    region_command[$c]="cp docs/figures/$c-certified/region.json region.json"
  else
    echo "from-region: $c: fbverify region" >&2
    "$BIN" region "${gains[$c]}" --model "${model[$c]}" --time-limit "$TIME_LIMIT" --out "$work/$c" >"$work/$c-region.txt" || true
    region_command[$c]="fbverify region ${gains[$c]} --model ${model[$c]} --time-limit $TIME_LIMIT --out ."
  fi
  region_seconds[$c]=$((SECONDS - start))
  level_option[$c]=""
  if [ "$(jq .guaranteed "$work/$c/region.json")" != true ]; then
    level=$(jq --argjson f "$FALLBACK_FRACTION" \
      '.xi_sound as $k | .constants.passive_reach as $r | $f * ($k.h * $k.alpha * $k.alpha + $k.q) / 2 * $r * $r' \
      "$work/$c/region.json")
    level_option[$c]="--level $(printf '%.4g' "$level")"
  fi
  if [ "${level_option[$c]}" = "--level 0" ]; then  # no passive reach proven: nothing to sample
    command[$c]="(not run: the region's passive reach is 0; raise TIME_LIMIT)"
    status[$c]=2 simulate_seconds[$c]=0
    save_facts "$c"
    return
  fi
  command[$c]="fbverify simulate ${gains[$c]} --model ${model[$c]} --from-region $N --region-json region.json ${level_option[$c]}"
  echo "from-region: $c: ${command[$c]}" >&2
  start=$SECONDS
  set +e
  # shellcheck disable=SC2086  # level_option is two words or none
  "$BIN" simulate "${gains[$c]}" --model "${model[$c]}" --from-region "$N" --region-json "$work/$c/region.json" \
    ${level_option[$c]} --json >"$work/$c.json"
  status[$c]=$?
  set -e
  simulate_seconds[$c]=$((SECONDS - start))
  save_facts "$c"
}

# What the section of a case needs besides its JSON, kept in WORK so that RENDER_ONLY can use it.
save_facts() {
  printf 'region_command[%s]=%q\nregion_seconds[%s]=%q\nsimulate_seconds[%s]=%q\nstatus[%s]=%q\ncommand[%s]=%q\n' \
    "$1" "${region_command[$1]}" "$1" "${region_seconds[$1]}" "$1" "${simulate_seconds[$1]}" "$1" "${status[$1]}" \
    "$1" "${command[$1]}" >"$work/$1.facts"
}

for c in "${cases[@]}"; do
  [ "$RENDER_ONLY" = 1 ] || run_case "$c"
  # shellcheck disable=SC1090
  source "$work/$c.facts"
  [ "${status[$c]}" -le "$worst" ] || worst=${status[$c]}
done

# One case's section from its JSON.
section() {
  local c=$1 j=$work/$1.json
  if [ ! -s "$j" ]; then
    echo "## ${c}: ${gains[$c]} on ${model[$c]}"; echo; echo "${command[$c]}"; echo; return
  fi
  echo "## ${c}: ${gains[$c]} on ${model[$c]}"
  echo
  echo '```sh'
  if [ "$REGION" = shipped ]; then echo "${region_command[$c]}"; else echo "${region_command[$c]}   # ${region_seconds[$c]} s"; fi
  echo "${command[$c]}   # ${simulate_seconds[$c]} s, exit ${status[$c]}"
  echo '```'
  echo
  jq -r '.region | if .guaranteed then "Region **guaranteed**, sound level \(.sound_level)."
                   else "Region **NOT GUARANTEED**: \(.why_not)" end' "$j"
  jq -r --arg f "$FALLBACK_FRACTION" 'if .region.sampled_level != .region.sound_level then
    "Sampled instead: the sublevel set ξ_sound < \(.region.sampled_level) (--level, \($f) × ξ_sound at the passive reach): **not a proven region**; a counterexample here would bound the true region, not show a soundness bug."
    else "Sampled: the proven region itself." end' "$j"
  echo
  jq -r '"Target \(.target | to_entries | map("\(.key) = \(.value)") | join(", ")); base equilibrium \(.base_equilibrium | to_entries | map("\(.key) = \(.value | . * 1e6 | round / 1e6)") | join(", ")); ã(0) = 0; \(.samples) states, seed \(.seed), \(.duration) s each, RK4 step \(.time_step) s."' "$j"
  echo
  echo "| slice | samples | converged (V(T) ≤ 0.01 V(0)) | counterexamples | max over samples of (max_{t>0} V − V(0))/V(0) | max step increase of V / V(0) | max V(T)/V(0) | max final ‖x̃‖ |"
  echo "|---|---|---|---|---|---|---|---|"
  jq -r '.slices[] | [.slice, .samples, .converged, .counterexamples, .max_relative_increase, .max_step_increase,
                      .max_final_V_fraction, .max_final_position_error] | @tsv' "$j" |
    awk -F'\t' '{ printf "| %s | %d | %d | %d | %.3g | %.3g | %.3g | %.3g |\n", $1, $2, $3, $4, $5, $6, $7, $8 }'
  echo
  jq -r '.worst | "Worst case (#\(.index), \(.slice)): V(0) = \(.V0), max V(t > 0) = \(.V_max_after_start) at t = \(.time_of_max) s, V(T) = \(.V_final); initial x = \(.x | tostring), ẋ = \(.x_dot | tostring)."' "$j"
  echo
  jq -r 'if (.counterexamples | length) == 0 then "**No counterexample.**"
         else "**\(.counterexamples | length) counterexamples**; the first ones:\n" +
           (.counterexamples[:10] | map("- #\(.index) (\(.slice)): V_ok \(.V_ok), converged \(.converged), diverged \(.diverged); V(0) = \(.V0), max V(t>0) = \(.V_max_after_start), V(T) = \(.V_final); x = \(.x | tostring), ẋ = \(.x_dot | tostring)") | join("\n"))
         end' "$j"
  echo
}

{
  echo "# Region-of-attraction cross-check (\`simulate --from-region\`)"
  echo
  echo "*Generated by \`scripts/from-region.sh\` (N=$N, REGION=$REGION) on $(date -u +%Y-%m-%d); do not edit by hand.*"
  echo
  echo "N initial states inside the region of \`fbverify region\` (half on each slice), each simulated in"
  echo "MuJoCo for 10 s; V (15) must never exceed V(0) (tolerance 1e-6 |V(0)| + 1e-9 J) and must fall"
  echo "to 1% of V(0). What is sampled and why: docs/simulation.md, \"Region-of-attraction cross-check\"."
  echo
  [ -z "${NOTE:-}" ] || printf '%s\n\n' "$NOTE"
  for c in "${cases[@]}"; do section "$c"; done
} >"$OUT"
echo "from-region: wrote $OUT" >&2
exit $((worst == 0 ? 0 : 1))
