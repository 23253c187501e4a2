#!/usr/bin/env bash
# Installs the Debian 12 packages clawplan needs; the one list of them.
# Idempotent: packages already present are skipped, so a second run costs a
# few seconds. Used by deploy/test.sh, deploy/demo.sh, .ci/run (through
# test.sh) and both stages of the Dockerfile, so that all of them agree.
#
#   deploy/install-deps.sh            build + test packages (default: all
#                                     that deploy/test.sh needs)
#   deploy/install-deps.sh --build    only what building the products
#                                     needs (-DCLAWPLAN_BUILD_TESTS=OFF
#                                     -DCLAWPLAN_BUILD_BENCHMARKS=OFF; the
#                                     Dockerfile's builder stage)
#   deploy/install-deps.sh --runtime  only the shared libraries the binaries
#                                     load (the Dockerfile's runtime stage)
#   add --list to print the packages of a set instead of installing them
set -euo pipefail

usage() { sed -n '2,15s/^# \{0,1\}//p' "${BASH_SOURCE[0]}"; }

# Configure + build every product (grasp_server, grasp_client, claw_adapter,
# sim_claw, the libraries) without the tests and benchmarks.
BUILD_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev            # linear algebra in the geometry core
  libspdlog-dev            # structured logs (server, adapter)
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  libmodbus-dev            # claw valve manifold / pressure regulators
  nlohmann-json3-dev       # JSON output and claw-model files (client tools)
  prometheus-cpp-dev       # grasp_server's Prometheus metrics (--metrics-listen)
  libcivetweb-dev          # the metrics' HTTP server (prometheus-cpp's Exposer runs on it)
)

# Tests, benchmarks, fuzzing and the checks around the repository.
TEST_PACKAGES=(
  git                      # the repository; deploy/image-check.sh clones it
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  python3-grpcio python3-grpc-tools  # tests: a Python client from proto/ unchanged
  python3-yaml             # tests: deploy manifests parse and agree
  python3-prometheus-client  # tests: /metrics parsed by Prometheus's own Python parser
  openssl                  # tests: throwaway TLS certificates
  libpcl-dev               # tests only: PCL writes the reference PCD files
  clang-14 libclang-rt-14-dev  # deploy/fuzz.sh: libFuzzer + ASan/UBSan runtimes
)

# What the installed binaries (grasp_server, grasp_client) load; the
# project's own libraries are linked statically.
RUNTIME_PACKAGES=(
  libstdc++6 ca-certificates
  libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623 libspdlog1.10 libfmt9
  libprometheus-cpp-core1.0 libprometheus-cpp-pull1.0 libcivetweb1  # grasp_server's metrics
)

set_name=all
list=0
for arg in "$@"; do
  case "$arg" in
    --build) set_name=build ;;
    --runtime) set_name=runtime ;;
    --list) list=1 ;;
    -h | --help) usage; exit 0 ;;
    *) echo "install-deps: unknown argument '$arg'" >&2; usage >&2; exit 2 ;;
  esac
done
case "$set_name" in
  all) packages=("${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}") ;;
  build) packages=("${BUILD_PACKAGES[@]}") ;;
  runtime) packages=("${RUNTIME_PACKAGES[@]}") ;;
esac
if [[ $list -eq 1 ]]; then
  printf '%s\n' "${packages[@]}"
  exit 0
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
