#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a green (or red) test suite:
# installs what is missing, configures, builds and runs every test (ctest).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAWPLAN_BUILD_DIR:-$root/build}"
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
cd "$build"
ctest --output-on-failure -j "${CLAWPLAN_TEST_JOBS:-2}" --timeout 900
