#!/usr/bin/env bash
# Prints the size in lines of the trusted part (docs/architecture.md, "What is trusted"): the
# interval core, the certificate reader and the checker, file by file and in total. What the
# replay re-evaluates each box with (models, dynamics, the constants' objectives and the eigenvalue
# bounds) is counted apart: it is trusted as well, and tested against MPFR, KDL and MuJoCo rather
# than kept tiny.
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
  include/fbv/core/*.hpp src/core/*.cpp src/certify/certificate.cpp include/fbv/certify/certificate.hpp \
  include/fbv/checker/*.hpp src/checker/*.cpp
count "what the replay re-evaluates boxes with: models, dynamics, objectives, eigenvalue bounds" \
  include/fbv/model/*.hpp include/fbv/model/detail/*.hpp src/model/*.cpp include/fbv/dynamics/*.hpp include/fbv/linalg/*.hpp src/linalg/*.cpp \
  include/fbv/bnb/box.hpp include/fbv/bnb/cover.hpp include/fbv/bnb/function_objective.hpp \
  include/fbv/constants/matrix_eigen_objective.hpp src/constants/*_constant*.cpp src/constants/equilibrium_bound.cpp
