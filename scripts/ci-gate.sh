#!/usr/bin/env bash
# The CI gate that action.yml (GitHub Actions) and ci/fbverify.gitlab-ci.yml (GitLab CI) run, so
# both behave the same (docs/ci-gate.md).
#
#   scripts/ci-gate.sh install BUILD_DIR   prints the path of an fbverify to use: FBVERIFY_DEB set,
#                                           that package installed; else built from this source
#                                           tree into BUILD_DIR (the build's log on stderr)
#   scripts/ci-gate.sh certify OUT GAINS... --certify each gains file: OUT/NAME.cert.json, .html,
#                                           .xml (JUnit) and .txt (the screen), NAME the file's
#                                           path without extension, '/' replaced by '-'
#   scripts/ci-gate.sh check OUT CERT...    replays the certificates: OUT/check.txt
#
# Environment: FBVERIFY [fbverify] the binary; FBVERIFY_MODEL: certify's --model; FBVERIFY_ARGS:
# more options, split on spaces (e.g. "--time-limit 60").
# Exit: 0 when every file passes; else the exit code of the first file that did not, after every
# file has been run and its reports written (docs/ci-gate.md, "Exit codes").
set -uo pipefail

usage() {
  echo "usage: scripts/ci-gate.sh install BUILD_DIR | certify OUT GAINS... | check OUT CERT..." >&2
  exit 3
}
[ $# -ge 2 ] || usage
mode=$1 out=$2
shift 2
fbverify=${FBVERIFY:-fbverify}
read -r -a extra <<<"${FBVERIFY_ARGS:-}"

case "$mode" in
  install)
    set -e
    if [ -n "${FBVERIFY_DEB:-}" ]; then
      sudo=()
      [ "$(id -u)" -eq 0 ] || sudo=(sudo)
      "${sudo[@]}" apt-get update -qq >&2
      "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$(realpath "$FBVERIFY_DEB")" >&2
      command -v fbverify
    else
      source_dir=$(cd "$(dirname "$0")/.." && pwd)
      bash "$source_dir/scripts/install-deps.sh" >&2
      cmake -S "$source_dir" -B "$out" -DCMAKE_BUILD_TYPE=Release -DFBV_BUILD_TESTS=OFF -DFBV_BUILD_BENCHMARKS=OFF >&2
      cmake --build "$out" -j"$(nproc)" --target fbverify >&2
      echo "$(cd "$out" && pwd)/fbverify"
    fi
    exit 0
    ;;
  certify | check) [ $# -ge 1 ] || { echo "ci-gate: no files given" >&2; exit 3; } ;;
  *) usage ;;
esac

mkdir -p "$out" || exit 3
first_failure=0
note() {  # note FILE STATUS: remember the first failure
  if [ "$2" -ne 0 ]; then
    echo "ci-gate: $1: exit $2 (docs/ci-gate.md, \"Exit codes\")" >&2
    [ "$first_failure" -ne 0 ] || first_failure=$2
  fi
}

if [ "$mode" = check ]; then
  "$fbverify" check "$@" "${extra[@]}" | tee "$out/check.txt"
  note "check $*" "${PIPESTATUS[0]}"
else
  model=()
  [ -z "${FBVERIFY_MODEL:-}" ] || model=(--model "$FBVERIFY_MODEL")
  for gains in "$@"; do
    name=${gains%.*}
    name=${name//\//-}
    "$fbverify" --certify "$gains" "${model[@]}" "${extra[@]}" --quiet --cert "$out/$name.cert.json" \
      --report "$out/$name.html" --junit "$out/$name.xml" | tee "$out/$name.txt"
    note "$gains" "${PIPESTATUS[0]}"
  done
fi
exit "$first_failure"
