#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz with clang, ASan and UBSan (build-fuzz/) and runs
# each for SECONDS (default 60), one after the other. A harness's corpus is the seeds
# (build-fuzz/fuzz-seeds/NAME: models/ files, copied at configure time), the committed
# tests/fuzz/seeds/NAME, and what earlier runs found (build-fuzz/fuzz-corpus/NAME, where new
# inputs go). A crash, a sanitizer report, an input slower than 10 s or an exception other than
# fbv::InputError stops that harness, writes the input to build-fuzz/fuzz-crashes/ and fails
# the script; the other harnesses still run. Usage: scripts/fuzz.sh [SECONDS] [NAME...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DFBV_FUZZ=ON \
  -DFBV_BUILD_TESTS=OFF -DFBV_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzzers
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for binary in build-fuzz/tests/fuzz/fuzz_*; do names+=("${binary##*/fuzz_}"); done
fi
mkdir -p build-fuzz/fuzz-crashes
failed=()
for name in "${names[@]}"; do
  mkdir -p "build-fuzz/fuzz-corpus/$name"
  dictionary=()
  if [ -f "tests/fuzz/$name.dict" ]; then dictionary=(-dict="tests/fuzz/$name.dict"); fi
  echo "== fuzz_$name for ${seconds} s"
  if build-fuzz/tests/fuzz/fuzz_"$name" "build-fuzz/fuzz-corpus/$name" "build-fuzz/fuzz-seeds/$name" \
       "tests/fuzz/seeds/$name" "${dictionary[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
       -artifact_prefix="build-fuzz/fuzz-crashes/$name-" -print_final_stats=1 >"build-fuzz/fuzz-$name.log" 2>&1; then
    status=ok
  else
    status=FAILED
    failed+=("$name")
  fi
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "build-fuzz/fuzz-$name.log")
  echo "fuzz_$name: $status, ${executions:-?} executions, $(ls "build-fuzz/fuzz-corpus/$name" | wc -l) corpus files" \
       "(log: build-fuzz/fuzz-$name.log)"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: ${failed[*]} failed; the inputs are in build-fuzz/fuzz-crashes/" >&2
  exit 1
fi
