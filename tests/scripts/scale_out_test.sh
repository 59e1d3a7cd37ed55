#!/usr/bin/env bash
# ci/scale-out/gnu-parallel.sh, the GNU parallel recipe of docs/scale-out.md: 8 shards on this
# machine's cores for the planar tuned gains give the verdict of the single run with the same
# budget, and the merged certificate replays (the recipe runs `fbverify check` on it).
# Usage: tests/scripts/scale_out_test.sh FBVERIFY SOURCE_DIR
set -uo pipefail
export FBVERIFY=$1
cd "$2"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "scale_out_test: $*" >&2; exit 1; }
gains=models/planar/gains-paper-tuned.yaml
# 40000 boxes per constant: 5000 per piece at 8 pieces, enough for k_x's pieces on the passive
# boundary (at 625 per piece they are not proven; docs/scale-out.md).
budget=(--max-boxes 40000)

JOBS=2 bash ci/scale-out/gnu-parallel.sh "$gains" "$out" 8 8 -- "${budget[@]}" >"$out/log" 2>&1
sharded=$?
"$FBVERIFY" --certify "$gains" --time-limit 0 "${budget[@]}" --quiet >/dev/null
single=$?
[ "$sharded" -eq "$single" ] || fail "sharded exit $sharded, single run exit $single: $(tail -5 "$out/log")"
[ "$single" -eq 0 ] || fail "the single run did not certify (exit $single)"
[ "$(ls "$out"/parts/*.part.json | wc -l)" -eq 8 ] || fail "not 8 parts"
grep -q 'CERTIFIED' "$out/check.txt" || fail "check did not replay the merged certificate as certified: $(cat "$out/check.txt")"
for f in merged.cert.json merged.html merged.xml; do [ -s "$out/$f" ] || fail "$f not written"; done
echo "scale_out_test: ok (8 shards, exit $sharded as the single run)"
