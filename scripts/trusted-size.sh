#!/usr/bin/env bash
# Prints the size in lines of the trusted part (docs/architecture.md, "What is trusted"): the
# interval core, the certificate reader and the checker, file by file and in total. What the
# replay re-evaluates each box with (models, dynamics, the constants' problems and the eigenvalue
# bounds) and what it derives the verdict with (gains, conditions) are counted apart: they are
# trusted as well, and tested against MPFR, KDL and MuJoCo rather than kept tiny. Last, the
# checker's whole link closure of fbverify's own code (BUILD_DIR [build] holds the layer table).
set -euo pipefail
cd "$(dirname "$0")/.."
count() {
  local title=$1 total=0 lines
  shift
  echo "$title"
  for file in "$@"; do
    lines=$(wc -l <"$file")
    total=$((total + lines))
    printf '  %6d  %s\n' "$lines" "$file"
  done
  printf '  %6d  total\n' "$total"
}
count "the trusted core: intervals, rounding, elementary functions, the certificate reader, the checker" \
  include/fbv/core/*.hpp src/core/*.cpp src/conditions/certificate.cpp include/fbv/conditions/certificate.hpp \
  include/fbv/checker/*.hpp src/checker/*.cpp
count "what the replay re-evaluates boxes with: models, dynamics, problems, eigenvalue bounds" \
  include/fbv/model/*.hpp include/fbv/model/detail/*.hpp src/model/*.cpp include/fbv/dynamics/*.hpp include/fbv/linalg/*.hpp src/linalg/*.cpp \
  include/fbv/bnb/*.hpp src/bnb/*.cpp include/fbv/problems/*.hpp src/problems/*.cpp
count "what it derives the verdict with: the gains, the conditions" \
  include/fbv/gains/*.hpp src/gains/*.cpp include/fbv/conditions/conditions.hpp src/conditions/conditions.cpp
# Everything fbv_checker links of fbverify's own, by the layer table the build writes: the three
# parts above and the io layer, and nothing of the search.
table="${BUILD_DIR:-build}/layers.txt"
if [[ -f $table ]]; then
  layers=$(grep '^checker=' "$table" | cut -d= -f2 | tr , ' ')
  total=0
  for layer in $layers; do
    lines=$(find "src/$layer" "include/fbv/$layer" -name '*.[ch]pp' 2>/dev/null | xargs -r cat | wc -l || true)
    total=$((total + lines))
  done
  printf 'fbv_checker links the layers %s: %d lines\n' "$layers" "$total"
fi
