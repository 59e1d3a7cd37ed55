#!/usr/bin/env bash
# One command from a fresh Debian 12 machine: install the dependencies, build, and certify the
# shipped rover gains (prints the verdict and writes the report, the JSON result and the
# certificate to build/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/fbverify --version
./build/fbverify selftest
# A box budget (not a time limit): the same constants, hence the same verdict, on any machine.
status=0
./build/fbverify --certify models/rover/gains-certified.yaml --time-limit 0 --max-boxes 2000 \
  --report build/rover-report.html --json-out build/rover-result.json --cert build/rover.cert.json || status=$?
echo
echo "report:      build/rover-report.html (open it in a browser)"
echo "result:      build/rover-result.json"
echo "certificate: build/rover.cert.json (replay: ./build/fbverify check build/rover.cert.json)"
exit "$status"
