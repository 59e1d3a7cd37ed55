#!/usr/bin/env bash
# Installs exactly the Debian 12 packages fbverify needs to build, test and benchmark.
# Idempotent; run as root (or with sudo available) on a fresh Debian 12 machine.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libboost-dev libtbb-dev
  liburdfdom-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libssl-dev
  libtinyxml-dev libgtest-dev libgmock-dev libbenchmark-dev
  # MPFI: `fbverify check --exact` links it (the tests use it as an oracle); these bring the
  # runtime libraries libmpfi0, libmpfr6 and libgmp10 with them.
  libmpfr-dev libmpfi-dev libgmp-dev
  liborocos-kdl-dev libmujoco-dev libnlopt-dev
  libceres-dev  # Levenberg-Marquardt of the model-predictive planner, src/simulate/mpc_planner.cpp
  jq  # scripts/simulation-docs.sh, scripts/paper-reproduction.sh, scripts/payload-docs.sh
  parallel  # ci/scale-out/gnu-parallel.sh, which a ctest runs
  clang-14 libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer and clang's sanitizer runtimes
)

if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then exec sudo -E bash "$0" "$@"; fi
  echo "install-deps.sh: run as root (apt-get needs it)" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${packages[@]}" >/dev/null
echo "install-deps.sh: ${#packages[@]} packages present"
