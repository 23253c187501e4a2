#!/usr/bin/env bash
# install_test.sh BUILD_DIR WORK_DIR [CXX [CXX_FLAGS]]: installs BUILD_DIR into WORK_DIR/prefix,
# checks that only public headers were installed, then configures, builds
# and runs tests/install/consumer against the installed tree alone.
set -euo pipefail
build="$1"
work="$2"
cxx="${3:-c++}"
cxx_flags="${4:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

fail() { echo "install_test: $*" >&2; exit 1; }
# Public headers only: the core's internals (core/<concept>/*.h), the
# service, the CLI, the robot side and the codecs stay out.
for internal in discriminator/radius_grid.h discriminator/parallel_chunks.h geometry/orient2d.h \
                io/patch_builder.h io/lzf.h; do
  [[ ! -e "$prefix/include/$internal" && ! -e "$prefix/include/clawplan/$internal" ]] \
    || fail "internal header $internal was installed"
done
for dir in server cli robot flags api; do
  [[ ! -e "$prefix/include/$dir" ]] || fail "include/$dir was installed"
done
for public in clawplan/status.h clawplan/pipeline/analysis.h clawplan/client/planner_client.h \
              grasp/v1/grasp.pb.h grasp/v1/grasp.grpc.pb.h; do
  [[ -f "$prefix/include/$public" ]] || fail "public header $public is missing"
done
for bin in grasp_server grasp_client claw_adapter sim_claw; do
  [[ -x "$prefix/bin/$bin" ]] || fail "bin/$bin is missing"
done
headers=$(find "$prefix/include" -name '*.h' | wc -l)

cmake -S "$here/consumer" -B "$work/consumer-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_PREFIX_PATH="$prefix" > "$work/consumer-configure.log" 2>&1 \
  || { cat "$work/consumer-configure.log"; fail "consumer does not configure"; }
cmake --build "$work/consumer-build" > "$work/consumer-build.log" 2>&1 \
  || { cat "$work/consumer-build.log"; fail "consumer does not build"; }
"$work/consumer-build/consumer"
echo "install_test: $headers public headers installed; consumer built and ran against $prefix"
