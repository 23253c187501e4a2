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

# Hardening: the ASan/UBSan build with the whole suite, and one minute of
# libFuzzer per fuzz target (deploy/sanitize.sh, deploy/fuzz.sh; each builds
# into its own directory). CLAWPLAN_SKIP_HARDENING=1 skips both.
if [[ "${CLAWPLAN_SKIP_HARDENING:-0}" == "1" ]]; then
  echo "test.sh: hardening (deploy/sanitize.sh asan, deploy/fuzz.sh --smoke 60) skipped: CLAWPLAN_SKIP_HARDENING=1"
else
  "$root/deploy/sanitize.sh" asan
  "$root/deploy/fuzz.sh" --smoke 60
fi
