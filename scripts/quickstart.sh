#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install the dependencies, build, and run fbverify
# on a shipped model.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/fbverify --version
./build/fbverify selftest
