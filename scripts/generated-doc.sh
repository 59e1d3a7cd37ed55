# Sourced by the scripts that generate a document from fbverify's JSON output
# (scripts/paper-reproduction.sh, scripts/payload-docs.sh): run fbverify, merge the runs, fill the
# template, write the document or check that the committed one is up to date.
#
# The sourcing script sets NAME (scripts/NAME.sh, for messages), passes its arguments
# ([--check]), and before write_or_check sets OUT (the document) and TEMPLATE and defines render
# BLOCK, which prints the block that replaces a template line @@BLOCK@@, and substitute, a filter
# for {{...}} fields. Environment: BUILD_DIR [build], REUSE [0] (1: only render, from the runs
# kept in BUILD_DIR/NAME/).

check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: scripts/$NAME.sh [--check]" >&2; exit 3 ;;
esac
BUILD_DIR=${BUILD_DIR:-build}
REUSE=${REUSE:-0}
fbv="$BUILD_DIR/fbverify"
runs="$BUILD_DIR/$NAME"
mkdir -p "$runs"
[ "$REUSE" = 1 ] || cmake --build "$BUILD_DIR" -j2 --target fbverify >/dev/null

# fbv_json RUN ARGS...: fbverify's JSON in $runs/RUN.json. Exit codes 1 (not certified) and 2
# (inconclusive) are results; 3 and 4 stop the script.
fbv_json() {
  local run="$1" status=0
  shift
  [ "$REUSE" = 1 ] && return
  echo "$NAME: $run" >&2
  "$fbv" "$@" --json >"$runs/$run.json" || status=$?
  if [ "$status" -ge 3 ]; then
    echo "$NAME: fbverify $* failed (exit $status)" >&2
    exit "$status"
  fi
}

# merge_runs: the runs' JSON as one object {RUN: result} in the file $merged.
merge_runs() {
  merged=$(mktemp)
  trap 'rm -f "$merged" "${fresh:-}"' EXIT
  for f in "$runs"/*.json; do jq -c --arg n "$(basename "$f" .json)" '{($n): .}' "$f"; done | jq -s add >"$merged"
}

generate() {
  local line
  while IFS= read -r line; do
    if [[ "$line" =~ ^@@([a-z-]+)@@$ ]]; then
      render "${BASH_REMATCH[1]}"
    else
      printf '%s\n' "$line"
    fi
  done <"$TEMPLATE" | substitute
}

# write_or_check: writes $OUT, or with check=1 fails (exit 1, with a diff) if it is out of date.
write_or_check() {
  if [ "$check" = 1 ]; then
    fresh=$(mktemp)
    generate >"$fresh"
    if ! diff -u "$OUT" "$fresh"; then
      echo "$NAME: $OUT is out of date: run scripts/$NAME.sh and commit it" >&2
      exit 1
    fi
    echo "$NAME: $OUT is up to date" >&2
  else
    generate >"$OUT"
    echo "$NAME: wrote $OUT" >&2
  fi
}
