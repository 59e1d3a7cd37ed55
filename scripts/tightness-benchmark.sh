#!/usr/bin/env bash
# Writes benchmarks/results/tightness.md: issue 14's tightness targets, measured. Each constant
# is searched once, at the finest gap its target or the table needs, for the target's time limit
# and with all threads; the gaps are monotone in time, so "within the limit" is read off the
# enclosure at the end, and the times to the 1e-2 and 1e-3 gaps off `gap_reached`
# (docs/cli.md). With BASELINE_DIR, the same runs on that build's fbverify (e.g. the previous
# main's) follow each one, in the same run and under the same load.
# Environment:
#   BUILD_DIR       [build]   the build measured
#   BASELINE_DIR    [none]    a build to measure beside it
#   BASELINE_LABEL  [BASELINE_DIR/fbverify]  what the document calls it
#   ARM_TIME_LIMIT  [120]     the arm's limit per constant, seconds (the target's is 120)
#   THREAD_BOXES    [20000]   the box budget of the thread-scaling runs
#   TIME_SCALE      [1]       multiplies the rover's and planar limits (a quick look; the document
#                             says so, and its "met" then means met within the scaled limit)
#   OUT             [benchmarks/results/tightness.md]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BASELINE_DIR=${BASELINE_DIR:-}
BASELINE_LABEL=${BASELINE_LABEL:-$BASELINE_DIR/fbverify}
ARM_TIME_LIMIT=${ARM_TIME_LIMIT:-120}
THREAD_BOXES=${THREAD_BOXES:-20000}
TIME_SCALE=${TIME_SCALE:-1}
OUT=${OUT:-benchmarks/results/tightness.md}
# fbverify, its warnings kept out of the way (shown if it fails).
fbv() {  # BUILD ARGS...
  local b=$1
  shift
  if ! "$b/fbverify" "$@" 2>"$tmp/stderr"; then
    cat "$tmp/stderr" >&2
    echo "tightness-benchmark.sh: $b/fbverify $* failed" >&2
    exit 1
  fi
}
scaled() { awk -v s="$1" -v k="$TIME_SCALE" 'BEGIN { print s * k }'; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
builds=("$BUILD_DIR")
[ -n "$BASELINE_DIR" ] && builds+=("$BASELINE_DIR")
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

# One row's figures from a `constants --json` entry: the ratio of the enclosure's ends (upper /
# lower for a supremum, lower / upper for an infimum: the target's form), the gap, the times to
# 1e-2 and 1e-3 (or "-"), the seconds spent.
figures() {  # JSON CONSTANT
  jq -r --arg c "$2" "$jq_defs"'.constants[$c] as $e
    | def at($g): ([($e.gap_reached // [])[] | select(.gap == $g) | .seconds][0] // null);
      def s: if . == null then "-" else (. * 10 | round / 10 | tostring) + " s" end;
    [(if $e.sense == "supremum" then ratio($e.upper; $e.lower) else ratio($e.lower; $e.upper) end),
     (gap($e) | . * 1000 | round / 1000), (at(0.01) | s), (at(0.001) | s), ($e.seconds * 10 | round / 10),
     ($e.lower | tostring), ($e.upper | tostring),
     (if $e.sense == "supremum" then rawratio($e.upper; $e.lower) else rawratio($e.lower; $e.upper) end), gap($e)] | @tsv' "$1"
}
# The relative gap as the search defines it (0 when both ends are 0), and a ratio of ends.
jq_defs='def gap($e): ([($e.upper | fabs), ($e.lower | fabs)] | max) as $m
    | if $m == 0 then 0 else ($e.upper - $e.lower) / $m end;
  def rawratio($a; $b): if $a == $b then 1 elif $b == 0 then "inf" else $a / $b end;
  def ratio($a; $b): rawratio($a; $b) | if type == "number" then . * 10000 | round / 10000 else . end; '

# read_figures JSON CONSTANT: sets ratio rgap t2 t3 secs exact_ratio exact_gap, and lo, hi to 6 digits.
read_figures() {
  IFS=$'\t' read -r ratio rgap t2 t3 secs lo hi exact_ratio exact_gap < <(figures "$1" "$2")
  lo=$(printf '%.6g' "$lo") hi=$(printf '%.6g' "$hi")
}

rows=()
met_list=()
missed_list=()
tally() {  # NAME VERDICT
  if [ "$2" = met ]; then met_list+=("$1"); else missed_list+=("$1"); fi
}
# case LABEL MODEL CONSTANT RUN_GAP LIMIT TARGET_RATIO TARGET_TEXT: TARGET_RATIO bounds
# upper/lower (supremum) from above, lower/upper (infimum) from below.
case_row() {
  local label=$1 model=$2 constant=$3 gap=$4 limit target=$6 text=$7 i=0 cells="" verdict=""
  limit=$(scaled "$5")
  for b in "${builds[@]}"; do
    fbv "$b" constants "$model" --only "$constant" --gap "$gap" --time-limit "$limit" --json --quiet \
      >"$tmp/$i.json"
    read_figures "$tmp/$i.json" "$constant"
    if [ "$i" = 0 ]; then
      verdict=$(awk -v r="$exact_ratio" -v t="$target" 'BEGIN { print (r != "inf" && ((t >= 1 && r <= t) || (t < 1 && r >= t))) ? "met" : "not met" }')
      cells="[$lo, $hi] | $ratio | $rgap | $t2 | $t3 | **$verdict**"
    else
      cells="$cells | $ratio | $t2 | $t3"
    fi
    i=$((i + 1))
  done
  rows+=("| $label | $constant | $text in ≤ $limit s | $cells |")
  tally "$label $constant" "$verdict"
}

# The paper's headline case: its gains (eq. 62) on its rover, `--certify` with default options,
# timed. Target: a decided verdict in <= 10 min. Undecided conditions are listed, with the k_g
# that (46) needs: (46) holds once k_g's proven bound is below its bound now plus (46)'s margin
# at the conservative sides (value lower end - threshold upper end).
headline=models/rover/gains-paper.yaml
headline_rows=()
# headline_row OPTIONS...: one row of the headline table, `--certify` with OPTIONS on every build;
# only the default options' row counts for the target.
headline_row() {
  local cells="" i=0 code seconds start verdict undecided margin46 kg kg_needed met
  for b in "${builds[@]}"; do
    start=$(date +%s.%N)
    code=0
    "$b/fbverify" --certify "$headline" "$@" --json --quiet >"$tmp/headline$i.json" 2>"$tmp/stderr" || code=$?
    if [ "$code" -gt 2 ]; then  # 0, 1, 2 are verdicts
      cat "$tmp/stderr" >&2
      echo "tightness-benchmark.sh: $b/fbverify --certify $headline $* failed" >&2
      exit 1
    fi
    seconds=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.0f", e - s }')
    IFS=$'\t' read -r verdict undecided margin46 kg kg_needed < <(jq -r '(.conditions[] | select(.id == "46")) as $c
      | .constants.k_g as $k | def r4: . * 10000 | round / 10000;
      [.verdict, ([.conditions[] | select(.decides and .truth == "undecided") | "(" + .id + ")"] | join(", ") | if . == "" then "none" else . end),
       "[\($c.margin[0] | r4), \($c.margin[1] | r4)]", "[\($k.lower | r4), \($k.upper | r4)] (\($k.upper / $k.lower | r4)×)",
       "\(($k.upper + $c.margin[0]) | r4) (\(($k.upper + $c.margin[0]) / $k.lower | r4)× attained)"] | @tsv' "$tmp/headline$i.json")
    if [ "$i" = 0 ]; then
      met=$(awk -v v="$verdict" -v s="$seconds" 'BEGIN { print (v != "inconclusive" && s <= 600) ? "met" : "not met" }')
      if [ "$#" = 0 ]; then
        tally headline "$met"
        met="**$met**"
      else
        met="($met: not the target's options)"
      fi
      cells="${*:-default} | $verdict | $seconds s | $undecided | $margin46 | $kg | $kg_needed | $met"
    else
      cells="$cells | $verdict, $seconds s, k_g $kg"
    fi
    i=$((i + 1))
  done
  headline_rows+=("| $cells |")
}
headline_row
headline_row --time-limit 120

rover=models/rover/model.yaml
case_row rover "$rover" k_g 1e-3 60 1.01 "≤ 1.01×"
case_row rover "$rover" lambda_max_H 1e-4 10 1.001 "≤ 1.001×"
case_row rover "$rover" k_x 1e-3 60 1.002 "≤ 1.002×"
case_row rover "$rover" k_K 1e-3 60 1.05 "≤ 1.05×"
case_row rover "$rover" lambda_min_H 1e-3 60 0.5 "≥ 0.5×"
case_row rover "$rover" k_C 1e-3 120 1.10 "≤ 1.10×"

# The planar model: every constant to 1e-3 within 10 s in total, lambda_min_H to 1e-2 within 5 s.
planar=models/planar/model-pitch-1.4.yaml
planar_cells=""
planar_verdict=""
i=0
for b in "${builds[@]}"; do
  fbv "$b" constants "$planar" --gap 1e-3 --time-limit "$(scaled 10)" --json --quiet >"$tmp/planar$i.json"
  read -r total reached worst lmin2 < <(jq -r "$jq_defs"'[.constants[] | .seconds] as $s
    | [([$s[]] | add * 100 | round / 100),
       ([.constants[] | select(.status == "gap_reached")] | length | tostring) + "/" + (.constants | length | tostring),
       ([.constants[] | gap(.)] | max | . * 10000 | round / 10000),
       ([(.constants.lambda_min_H.gap_reached // [])[] | select(.gap == 0.01) | .seconds][0] // "-")] | @tsv' "$tmp/planar$i.json")
  if [ "$i" = 0 ]; then
    planar_verdict=$(awk -v t="$total" -v w="$worst" -v l="$lmin2" 'BEGIN { print (t <= 10 && w <= 1e-3 && l != "-" && l <= 5) ? "met" : "not met" }')
    planar_cells="$total s, $reached at 1e-3, worst gap $worst; lambda_min_H 1e-2 at $lmin2 s | **$planar_verdict**"
  else
    planar_cells="$planar_cells | $total s, $reached, worst $worst; lambda_min_H 1e-2 at $lmin2 s"
  fi
  i=$((i + 1))
done
tally planar "$planar_verdict"

# The arm: the shipped Kinova Jaco 2 on the rover (6 active joints, 9 coordinates), every
# constant that (45)-(50) use, to 1e-2.
arm=models/jaco-on-rover/model.yaml
arm_constants=(lambda_max_H k_g k_K k_x min_lambda_min_K_s min_lambda_min_B_s max_skew_K_s max_skew_B_s)
only=()
for constant in "${arm_constants[@]}"; do only+=(--only "$constant"); done
i=0
for b in "${builds[@]}"; do  # one run per build: k_x, which the minima over ||x_p|| <= k_x need, is searched once
  fbv "$b" constants "$arm" "${only[@]}" --gap 1e-2 --time-limit "$ARM_TIME_LIMIT" --json --quiet >"$tmp/arm$i.json"
  i=$((i + 1))
done
arm_rows=()
for constant in "${arm_constants[@]}"; do
  cells=""
  i=0
  for b in "${builds[@]}"; do
    read_figures "$tmp/arm$i.json" "$constant"
    if [ "$i" = 0 ]; then
      verdict=$(awk -v g="$exact_gap" 'BEGIN { print (g <= 1e-2) ? "met" : "not met" }')
      cells="[$lo, $hi] | $rgap | $t2 | $secs s | **$verdict**"
      tally "arm $constant" "$verdict"
    else
      cells="$cells | $rgap | $t2"
    fi
    i=$((i + 1))
  done
  arm_rows+=("| $constant | $cells |")
done

# Threads: boxes per second on the rover's k_g, one box budget, 1 thread and 2.
thread_cells=""
i=0
for b in "${builds[@]}"; do
  for t in 1 2; do
    fbv "$b" constants "$rover" --only k_g --time-limit 0 --max-boxes "$THREAD_BOXES" --threads "$t" --json --quiet \
      >"$tmp/threads$t.json"
  done
  read -r rate1 rate2 ratio < <(jq -rs '[.[] | .constants.k_g | .boxes / .seconds] | [(.[0] | round), (.[1] | round), (.[1] / .[0] * 100 | round / 100)] | @tsv' \
    "$tmp/threads1.json" "$tmp/threads2.json")
  if [ "$i" = 0 ]; then
    thread_verdict=$(awk -v r="$ratio" 'BEGIN { print (r >= 1.8) ? "met" : "not met" }')
    thread_cells="$rate1 | $rate2 | $ratio | **$thread_verdict**"
    tally threads "$thread_verdict"
  else
    thread_cells="$thread_cells | $ratio"
  fi
  i=$((i + 1))
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

baseline_head=""
baseline_sep=""
arm_head=""
arm_sep=""
planar_head=""
planar_sep=""
thread_head=""
thread_sep=""
headline_head=""
headline_sep=""
if [ -n "$BASELINE_DIR" ]; then
  headline_head=" B |"
  headline_sep="---|"
  baseline_head=" B: ratio | B: 1e-2 | B: 1e-3 |"
  baseline_sep="---:|---:|---:|"
  arm_head=" B: gap | B: 1e-2 |"
  arm_sep="---:|---:|"
  planar_head=" B |"
  planar_sep="---|"
  thread_head=" B: speed-up |"
  thread_sep="---:|"
fi
scale_note=""
[ "$TIME_SCALE" != 1 ] && scale_note=" **The rover's and planar limits are scaled by $TIME_SCALE in this run.**"
join() { local IFS=';'; echo "$*" | sed 's/;/, /g'; }
{
  cat <<EOF
# Tightness (issue 14's targets)

Generated by \`scripts/tightness-benchmark.sh\`; do not edit. Machine: $(nproc) cores, load average
$load_before before the run and $load_after after it. All threads, wall time. Each constant is
searched once for its target's time limit; "ratio" is upper / lower for a supremum and lower /
upper for an infimum (the form of the target), "1e-2" and "1e-3" the time the search first proved
that relative gap ("-": not within the limit), "met?" is read off the final enclosure.$scale_note ${BASELINE_DIR:+The columns marked B are $BASELINE_LABEL, measured in the same run.}

**Met:** $(join "${met_list[@]:-none}").
**Not met:** $(join "${missed_list[@]:-none}").

## The paper's headline case, \`fbverify --certify $headline\`

Target: a decided verdict (certified or not certified) in ≤ 10 min with the default options.
"(46) needs k_g ≤" is the proven bound of k_g at which (46), with the other enclosures as they
are, would hold. The second row gives each constant 120 s instead of the default 30 s.

| options | verdict | wall time | undecided | (46) margin | k_g | (46) needs k_g ≤ | met? |$headline_head
|---|---|---:|---|---|---|---|---|$headline_sep
EOF
  printf '%s\n' "${headline_rows[@]}"
  cat <<EOF

## Rover, \`$rover\` (±0.5 rad passive domain)

| model | constant | target | enclosure | ratio | gap | 1e-2 | 1e-3 | met? |$baseline_head
|---|---|---|---|---:|---:|---:|---:|---|$baseline_sep
EOF
  printf '%s\n' "${rows[@]}"
  cat <<EOF

## Planar, \`$planar\`

Target: every constant to a 1e-3 gap in ≤ 10 s in total, lambda_min_H to 1e-2 in ≤ 5 s (10 s per
constant allowed here, so a miss shows by how much).

| figures | met? |$planar_head
|---|---|$planar_sep
| $planar_cells |

## Arm, \`$arm\` (Kinova Jaco 2, 6 active joints on the rover, 9 coordinates)

Target: every constant that (45)–(50) use to a 1e-2 gap in ≤ 120 s each; this run's limit is
$ARM_TIME_LIMIT s per constant. No 7-joint model ships (the Jaco 2 has 6 joints), so the 7-joint
target is not measured here.

| constant | enclosure | gap | 1e-2 | seconds | met? |$arm_head
|---|---|---:|---:|---:|---|$arm_sep
EOF
  printf '%s\n' "${arm_rows[@]}"
  cat <<EOF

## Threads, the rover's k_g

The same $THREAD_BOXES boxes (a box budget: the same search) with 1 and with 2 threads; target:
boxes per second with 2 threads ≥ 1.8 × with 1.

| boxes/s, 1 thread | boxes/s, 2 threads | speed-up | met? |$thread_head
|---:|---:|---:|---|$thread_sep
| $thread_cells |
EOF
} >"$OUT"
echo "tightness-benchmark.sh: wrote $OUT"
