#!/usr/bin/env bash
# Configures and builds clawplan into ./build (or $CLAWPLAN_BUILD_DIR).
# Shared by test.sh, demo.sh and the Dockerfile, so all build the same way.
# Arguments go to the configure step (cmake -D...); CLAWPLAN_BUILD_TARGETS
# ("grasp_server grasp_client") builds only those targets, default all.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAWPLAN_BUILD_DIR:-$root/build}"
jobs="${CLAWPLAN_JOBS:-$(nproc)}"
read -r -a targets <<< "${CLAWPLAN_BUILD_TARGETS:-}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${CLAWPLAN_BUILD_TYPE:-RelWithDebInfo}" "$@"
cmake --build "$build" -j "$jobs" ${targets[@]+--target "${targets[@]}"}
