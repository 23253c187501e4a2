#!/usr/bin/env bash
# Sanitizer builds of clawplan, one command each:
#
#   deploy/sanitize.sh asan   g++ with AddressSanitizer + UndefinedBehavior-
#                             Sanitizer into build-asan/, the whole test suite
#                             (benchmarks off), then ctest.
#   deploy/sanitize.sh tsan   g++ with ThreadSanitizer into build-tsan/, the
#                             server's concurrency tests: everything under
#                             tests/server, tests/client, tests/cli and tests/robot.
#
# Environment: CLAWPLAN_ASAN_BUILD_DIR / CLAWPLAN_TSAN_BUILD_DIR (build
# directories), CLAWPLAN_JOBS (build jobs, default nproc),
# CLAWPLAN_TEST_JOBS (ctest -j, default 2), CLAWPLAN_SANITIZE_CTEST_ARGS
# (extra ctest arguments, e.g. "-R io_").
#
# gRPC, protobuf, abseil, libmodbus and PCL are Debian's uninstrumented
# shared libraries; the few reports that come from inside them are
# suppressed in tests/sanitizers/*.supp (one comment per entry). Every
# sanitizer report from our code fails the run. The test binaries spawn
# grasp_server / grasp_client / claw_adapter (and python3 spawns
# grasp_server); those children inherit the *SAN_OPTIONS exported here.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
supp="$root/tests/sanitizers"
jobs="${CLAWPLAN_JOBS:-$(nproc)}"
test_jobs="${CLAWPLAN_TEST_JOBS:-2}"
mode="${1:-}"

usage() {
  echo "usage: deploy/sanitize.sh asan|tsan" >&2
  exit 2
}

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.0f s", b - a }'; }

case "$mode" in
  asan)
    build="${CLAWPLAN_ASAN_BUILD_DIR:-$root/build-asan}"
    flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
    # detect_leaks: LSan at exit of every process. halt_on_error: the first
    # report ends the process with a non-zero status, so ctest sees it.
    export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_init_order=1:check_initialization_order=1:print_suppressions=0"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="suppressions=$supp/ubsan.supp:print_stacktrace=1:halt_on_error=1:print_suppressions=0"
    build_targets=(all)
    test_dirs=(.)
    # Excluded: ServiceAnalyze.DeadlineStopsTheWorkPromptly asserts that the
    # server burns at most 0.3 s of CPU after a deadline, a budget for the
    # optimized build: under ASan every step between two cancellation polls
    # is 2-3x slower, so on a loaded machine it would fail on timing, not
    # on a sanitizer report. (python_client stays in: Debian's python3 imports
    # the uninstrumented grpcio and only spawns our instrumented
    # grasp_server, so it needs no LD_PRELOAD of the ASan runtime.)
    # catch_calibration: 15 walls of 1e6 points discriminated for the
    # ground truth, about 4 min optimized and half an hour under ASan; the
    # code it runs is what multiscale_test and multiscale_planner_test
    # cover under ASan.
    exclude="^ServiceAnalyze\.DeadlineStopsTheWorkPromptly$|^catch_calibration$"
    ;;
  tsan)
    build="${CLAWPLAN_TSAN_BUILD_DIR:-$root/build-tsan}"
    flags="-fsanitize=thread -fno-omit-frame-pointer"
    # second_deadlock_stack: both stacks of a lock-order inversion.
    # halt_on_error: first report fails the process (and the test).
    export TSAN_OPTIONS="suppressions=$supp/tsan.supp:second_deadlock_stack=1:halt_on_error=1:exitcode=66:print_suppressions=0"
    # The concurrency tests and the binaries they spawn.
    build_targets=(grasp_server grasp_client claw_adapter
                   service_unit_test grasp_service_test plan_grasp_test
                   client_retry_policy_test planner_client_test plan_grasp_client_test
                   remote_cli_test fan_out_test tile_request_test
                   claw_adapter_test claw_adapter_units_test)
    test_dirs=(tests/server tests/client tests/cli tests/robot)
    # Only the targets above are built: tests of other executables that
    # live in these folders show up as <target>_NOT_BUILT placeholders.
    exclude="_NOT_BUILT$"
    ;;
  *)
    usage
    ;;
esac

echo "== sanitize $mode: configure + build in $build"
t0="$(now)"
cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" \
  -DCLAWPLAN_BUILD_BENCHMARKS=OFF -DCLAWPLAN_BUILD_FUZZERS=OFF
# The build runs the test binaries (gtest_discover_tests), so the
# sanitizer options above already apply here.
cmake --build "$build" -j "$jobs" --target "${build_targets[@]}"
echo "== sanitize $mode: configure + build took $(elapsed "$t0")"

t1="$(now)"
status=0
for dir in "${test_dirs[@]}"; do
  args=(--output-on-failure -j "$test_jobs" --timeout 1800)
  if [[ -n "$exclude" ]]; then args+=(-E "$exclude"); fi
  # shellcheck disable=SC2206
  extra=(${CLAWPLAN_SANITIZE_CTEST_ARGS:-})
  (cd "$build/$dir" && ctest "${args[@]}" "${extra[@]}") || status=$?
done
echo "== sanitize $mode: tests took $(elapsed "$t1") (status $status)"
exit "$status"
