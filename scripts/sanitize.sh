#!/usr/bin/env bash
# The sanitizer job (.ci/run runs it after the Release suite): clang with AddressSanitizer and
# UndefinedBehaviorSanitizer (FBV_FUZZ, which implies FBV_SANITIZE; build-asan/, the Release FP
# flags) on the code that reads input: the model tests, the gains tests, the CLI's bad-input
# tests, every fuzz corpus replayed through the harnesses, and the corpora through the CLI. Then
# each libFuzzer harness tries FUZZ_RUNS new inputs (default 20000) from seed FUZZ_SEED (default
# 1), within FUZZ_SECONDS (default 300; 0 skips), from the same build (scripts/fuzz.sh): a crash,
# a sanitizer report or an exception other than fbv::InputError fails the job. A fixed seed and
# count make the gate repeatable: a rerun in the same checkout tries the same inputs, so a failure
# reproduces. A checkout at another path changes a few comparisons at start-up (the paths the
# harnesses are built with), and its run drifts from this one: CI and a clean clone here try
# mostly, not exactly, the same inputs. (With a new seed each run, CI once tried an input no run
# here had, and found a TinyXML over-read.) Searching for new bugs is scripts/fuzz.sh's default. The suites that are not about
# input (dynamics, constants, simulation, ...) are not built, nor the checker's: replaying a
# certificate re-evaluates every box of its covers, 500 s a test under ASan.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 -g1: what ASan's reports need (inlining kept in check, line numbers), in about a third
# less compile time than -O2 -g (the same quarter of the build took 4.5 min instead of 6.5); the
# FP flags come from the project as in every build.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS="-O1 -g1" \
  -DFBV_FUZZ=ON -DFBV_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$(nproc)" --target fbverify model_tests gains_tests cli_tests \
  fuzz_model_replay fuzz_urdf_replay fuzz_gains_replay fuzz_certificate_replay fuzzers
tests=(
  'Expression|ModelErrors|PayloadErrors|PayloadModel|PayloadRover|LinkOverride|RoverModel|PlanarClosedForm|MujocoOracle'  # tests/model
  'FbverifyGains|Ros1Gains|Ros2Gains|RosGains'                                           # tests/gains/gains_test
  'CliErrors|CliEval|FuzzCorpusCli'                                                      # tests/cli
  '^fuzz_replay_'                                                                        # tests/fuzz
)
regex=$(IFS='|'; echo "${tests[*]}")
# -fno-sanitize-recover=undefined and ASan's defaults make the first report fail its test.
UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build-asan -R "$regex" --output-on-failure -j"$(nproc)" --timeout 1800
if [ "${FUZZ_SECONDS:-300}" != 0 ]; then
  BUILD_DIR=build-asan FUZZ_SEED="${FUZZ_SEED:-1}" FUZZ_RUNS="${FUZZ_RUNS:-20000}" bash scripts/fuzz.sh "${FUZZ_SECONDS:-300}"
fi
