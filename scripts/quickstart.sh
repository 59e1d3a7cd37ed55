#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install the dependencies, build, and certify the
# shipped rover gains (prints the verdict; the JSON result is written to build/rover-certificate.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/fbverify --version
./build/fbverify selftest
./build/fbverify --certify models/rover/gains-certified.yaml --time-limit 10 --json-out build/rover-certificate.json
echo "full result: build/rover-certificate.json"
