#!/usr/bin/env bash
# Installs every Debian 12 package clawplan needs to build, test and run.
# Idempotent: packages already present are skipped, so a second run costs a
# few seconds. Used by deploy/test.sh, deploy/demo.sh, .ci/run (through
# test.sh) and the Dockerfile's builder stage, so that all of them agree.
#
#   deploy/install-deps.sh            build + test packages (default)
#   deploy/install-deps.sh --runtime  only the shared libraries the binaries
#                                     load (for the Docker runtime stage)
set -euo pipefail

BUILD_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev            # linear algebra in the geometry core
  libspdlog-dev            # structured logs (server, adapter)
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  libmodbus-dev            # claw valve manifold / pressure regulators
  nlohmann-json3-dev       # JSON output and claw-model files (client tools)
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  python3-grpcio python3-grpc-tools  # tests: a Python client from proto/ unchanged
  python3-yaml             # tests: deploy manifests parse and agree
  openssl                  # tests: throwaway TLS certificates
  libpcl-dev               # tests only: PCL writes the reference PCD files
  clang-14 libclang-rt-14-dev  # deploy/fuzz.sh: libFuzzer + ASan/UBSan runtimes
)

# What the installed binaries (grasp_server, grasp_client) load; the
# project's own libraries are linked statically.
RUNTIME_PACKAGES=(
  libstdc++6 ca-certificates
  libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623 libspdlog1.10 libfmt9
)

packages=("${BUILD_PACKAGES[@]}")
if [[ "${1:-}" == "--runtime" ]]; then
  packages=("${RUNTIME_PACKAGES[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
