#!/usr/bin/env bash
# scripts/ci-gate.sh, what action.yml and the GitLab template run: every file is run and reported
# even after a failure, the exit code is the first failure's, and check passes a shipped proof.
# Usage: tests/scripts/ci_gate_test.sh FBVERIFY SOURCE_DIR
set -uo pipefail
export FBVERIFY=$1
cd "$2"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "ci_gate_test: $*" >&2; exit 1; }

# Not certified first, then certified: the exit is the first's (1), and both are reported.
FBVERIFY_ARGS="--time-limit 0 --max-boxes 5000" bash scripts/ci-gate.sh certify "$out" \
  models/planar/gains-paper.yaml models/planar/gains-paper-tuned.yaml >/dev/null 2>"$out/stderr"
status=$?
[ "$status" -eq 1 ] || fail "certify exited $status, expected 1 (not certified): $(cat "$out/stderr")"
grep -q 'models/planar/gains-paper.yaml: exit 1' "$out/stderr" || fail "no line names the failing file"
for name in models-planar-gains-paper models-planar-gains-paper-tuned; do
  for ext in cert.json html xml txt; do [ -s "$out/$name.$ext" ] || fail "$name.$ext not written"; done
done
grep -q '^CERTIFIED' "$out/models-planar-gains-paper-tuned.txt" || fail "the tuned gains did not certify"

bash scripts/ci-gate.sh check "$out" proofs/planar-gains-paper-tuned.cert.json >/dev/null || fail "check of a shipped proof failed"
grep -q 'CERTIFIED' "$out/check.txt" || fail "check.txt lacks the verdict"
# The not-certified certificate replays (exit 1): the gate fails on it.
bash scripts/ci-gate.sh check "$out" "$out/models-planar-gains-paper.cert.json" >/dev/null 2>&1
status=$?
[ "$status" -eq 1 ] || fail "check of a not-certified certificate exited $status, expected 1"
bash scripts/ci-gate.sh bogus "$out" x >/dev/null 2>&1
[ $? -eq 3 ] || fail "an unknown mode is not exit 3"
echo "ci_gate_test: ok"
