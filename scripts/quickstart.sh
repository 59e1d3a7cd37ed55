#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install the dependencies, build, and run fbverify
# on the shipped models.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/fbverify --version
./build/fbverify selftest
./build/fbverify info models/rover/model.yaml
./build/fbverify constants models/planar/model.yaml --time-limit 10
