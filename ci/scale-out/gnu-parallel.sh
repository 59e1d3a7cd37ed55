#!/usr/bin/env bash
# One certification split into shards that GNU parallel runs, on this machine or on several over
# ssh (docs/scale-out.md): plan-shards, run-shard for each job file, merge, and check.
#
# Usage: ci/scale-out/gnu-parallel.sh GAINS OUT [SHARDS [PIECES]] [-- PLAN-OPTIONS...]
#   GAINS    the gains file (its `model:`, or --model among the plan options)
#   OUT      the folder for jobs/, parts/, merged.cert.json, merged.html and merged.xml
#   SHARDS   the number of shards [8]; PIECES the pieces per constant [4 x SHARDS]
#   PLAN-OPTIONS  more options of plan-shards, e.g. --max-boxes 20000 (the total per constant)
# Environment: FBVERIFY [fbverify]; JOBS [the number of cores] shards at a time per host;
# SSHLOGIN: GNU parallel's --sshlogin (e.g. "2/node1,2/node2"): the hosts must see OUT and the
# inputs at the same paths (a shared file system) and have fbverify at the same path.
# Exit: merge's verdict (0 certified, 1 not certified, 2 inconclusive), or check's 5 if the
# merged certificate does not replay.
set -euo pipefail
[ $# -ge 2 ] || { sed -n 5,12p "$0" >&2; exit 3; }
gains=$1 out=$2
shift 2
shards=8
if [ $# -gt 0 ] && [ "$1" != -- ]; then shards=$1; shift; fi
pieces=$((4 * shards))
if [ $# -gt 0 ] && [ "$1" != -- ]; then pieces=$1; shift; fi
[ "${1:-}" != -- ] || shift
fbverify=${FBVERIFY:-fbverify}
remote=()
[ -z "${SSHLOGIN:-}" ] || remote=(--sshlogin "$SSHLOGIN" --workdir "$PWD")

mkdir -p "$out/parts"
"$fbverify" plan-shards "$gains" --shards "$shards" --pieces "$pieces" --out "$out/jobs" "$@"
# --halt now,fail=1: one failed shard stops the run (merge would refuse the missing part anyway).
parallel --will-cite --halt now,fail=1 -j "${JOBS:-100%}" "${remote[@]}" \
  "$fbverify" run-shard {} --out "$out/parts/{/.}.part.json" ::: "$out"/jobs/shard-*.json
status=0
"$fbverify" merge "$out"/parts/*.part.json --cert "$out/merged.cert.json" --report "$out/merged.html" \
  --junit "$out/merged.xml" || status=$?
[ "$status" -lt 3 ] || exit "$status"
# The merged certificate is a normal one: the same replay as any other, trusting nothing in it.
# Its exit 1 or 2 repeats merge's verdict; 3 to 5 (bad input, internal error, no replay) fail the run.
check_status=0
"$fbverify" check "$out/merged.cert.json" >"$out/check.txt" || check_status=$?
if [ "$check_status" -ge 3 ]; then
  cat "$out/check.txt" >&2
  exit "$check_status"
fi
exit "$status"
