#!/usr/bin/env bash
# Configures and builds fbverify (Release, the flags of cmake/FloatingPointFlags.cmake).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
