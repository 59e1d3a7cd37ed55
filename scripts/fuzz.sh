#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang, ASan and UBSan (build-fuzz/) and runs
# each for SECONDS (default 60), as many at a time as there are cores. A harness's corpus is the seeds
# (BUILD/fuzz-seeds/NAME: models/ files, copied at configure time), the committed
# tests/fuzz/seeds/NAME, and what earlier runs found (BUILD/fuzz-corpus/NAME, where new
# inputs go). A crash, a sanitizer report, an input slower than 10 s or an exception other than
# fbv::InputError stops that harness, writes the input to BUILD/fuzz-crashes/ and fails
# the script; the other harnesses still run. Usage: scripts/fuzz.sh [SECONDS] [NAME...]
# Environment: BUILD_DIR, a build directory already configured with FBV_FUZZ (the sanitizer
# job's build-asan/); unset, build-fuzz/ is configured here. FUZZ_SEED and FUZZ_RUNS (inputs per
# harness, SECONDS then only caps the time) make a run repeatable: the same seed, corpus, count
# and checkout path try the same inputs (address randomisation off, below). Unset, libFuzzer
# picks a new seed each run, which is what exploring for new bugs wants.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
if [ -z "${BUILD_DIR:-}" ]; then
  BUILD_DIR=build-fuzz
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DFBV_FUZZ=ON \
    -DFBV_BUILD_TESTS=OFF -DFBV_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$BUILD_DIR" -j"$(nproc)" --target fuzzers
# Absolute paths: a harness makes its scratch folder the working folder (tests/fuzz/fuzz_inputs.hpp).
BUILD_DIR=$(realpath "$BUILD_DIR")
root=$PWD
# A repeatable run also needs the same addresses: libFuzzer traces comparisons, some of them
# between pointers, so with address randomisation the same seed tried different inputs from its
# first mutation on. setarch -R turns it off where the machine allows it.
fixed_layout=()
if [ -n "${FUZZ_SEED:-}" ] && setarch "$(uname -m)" -R true 2>/dev/null; then fixed_layout=(setarch "$(uname -m)" -R); fi
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for binary in "$BUILD_DIR"/tests/fuzz/fuzz_*; do
    case "$binary" in *_replay) ;; *) names+=("${binary##*/fuzz_}") ;; esac
  done
fi
mkdir -p "$BUILD_DIR"/fuzz-crashes
# One harness: its log in BUILD/fuzz-NAME.log, its status (ok or FAILED) in BUILD/fuzz-NAME.status.
fuzz_one() {
  local name=$1 status=FAILED
  mkdir -p "$BUILD_DIR/fuzz-corpus/$name"
  local options=()
  if [ -f "tests/fuzz/$name.dict" ]; then options+=(-dict="$root/tests/fuzz/$name.dict"); fi
  # -reload=0: a repeatable run must not pick up corpus files that another run writes meanwhile.
  if [ -n "${FUZZ_SEED:-}" ]; then options+=(-seed="$FUZZ_SEED" -reload=0); fi
  if [ -n "${FUZZ_RUNS:-}" ]; then options+=(-runs="$FUZZ_RUNS"); fi
  if "${fixed_layout[@]}" "$BUILD_DIR"/tests/fuzz/fuzz_"$name" "$BUILD_DIR/fuzz-corpus/$name" "$BUILD_DIR/fuzz-seeds/$name" \
       "$root/tests/fuzz/seeds/$name" "${options[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
       -artifact_prefix="$BUILD_DIR/fuzz-crashes/$name-" -print_final_stats=1 >"$BUILD_DIR/fuzz-$name.log" 2>&1; then
    status=ok
  fi
  echo "$status" >"$BUILD_DIR/fuzz-$name.status"
}
# The harnesses share the cores: nproc at a time, each for SECONDS.
jobs_at_once=$(nproc)
running=0
rm -f "$BUILD_DIR"/fuzz-*.status
for name in "${names[@]}"; do
  echo "== fuzz_$name for ${seconds} s"
  fuzz_one "$name" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs_at_once" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait
failed=()
for name in "${names[@]}"; do
  status=$(cat "$BUILD_DIR/fuzz-$name.status" 2>/dev/null || echo FAILED)
  [ "$status" = ok ] || failed+=("$name")
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$BUILD_DIR/fuzz-$name.log")
  echo "fuzz_$name: $status, ${executions:-?} executions, $(ls "$BUILD_DIR/fuzz-corpus/$name" | wc -l) corpus files" \
       "(log: $BUILD_DIR/fuzz-$name.log)"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: ${failed[*]} failed; the inputs are in $BUILD_DIR/fuzz-crashes/" >&2
  exit 1
fi
