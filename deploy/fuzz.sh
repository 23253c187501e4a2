#!/usr/bin/env bash
# libFuzzer runs of clawplan's fuzz targets (tests/fuzz/README.md).
#
#   deploy/fuzz.sh TARGET SECONDS    build (if needed) and fuzz TARGET for
#                                    SECONDS from a fresh copy of its seed
#                                    corpus and regressions
#   deploy/fuzz.sh --smoke [SECONDS] every target for SECONDS each (default 60),
#                                    from seed CLAWPLAN_FUZZ_SEED (default 1;
#                                    0 = a random seed each run)
#   deploy/fuzz.sh --list            the targets
#   deploy/fuzz.sh --build           only configure + build them
#   deploy/fuzz.sh --regressions     build, then ctest the seed corpora and
#                                    regressions once (no mutation)
#
# The build is build-fuzz/ (CLAWPLAN_FUZZ_BUILD_DIR), configured with
# CC=clang-14 CXX=clang++-14 -DCLAWPLAN_BUILD_FUZZERS=ON: all project code
# with -fsanitize=address,undefined, the targets with -fsanitize=fuzzer.
# The work corpus of a run is build-fuzz/fuzz-work/TARGET/corpus (the
# committed tests/fuzz/corpus/ is never written); crashes, leaks and
# timeouts land in build-fuzz/fuzz-work/TARGET/artifacts/ and make the
# script exit non-zero. Copy a crashing input to
# tests/fuzz/regressions/TARGET/ once the bug is fixed (see the README).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAWPLAN_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${CLAWPLAN_JOBS:-$(nproc)}"
fuzz_src="$root/tests/fuzz"

# Targets and their -max_len (bytes): scan files up to 64 KiB, requests up
# to 128 KiB (2,000 points as doubles are 48 KB), Modbus replies are tiny.
declare -A MAX_LEN=(
  [pcd_reader_fuzzer]=65536
  [ply_reader_fuzzer]=65536
  [xyz_reader_fuzzer]=65536
  [analyze_request_fuzzer]=131072
  [plan_grasp_request_fuzzer]=131072
  [modbus_reply_fuzzer]=64
)
TARGETS=(pcd_reader_fuzzer ply_reader_fuzzer xyz_reader_fuzzer
         analyze_request_fuzzer plan_grasp_request_fuzzer modbus_reply_fuzzer)

usage() {
  sed -n '4,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

configure_and_build() {
  if [[ ! -f "$build/build.ninja" ]]; then
    CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCLAWPLAN_BUILD_FUZZERS=ON -DCLAWPLAN_BUILD_TESTS=OFF \
      -DCLAWPLAN_BUILD_BENCHMARKS=OFF
  fi
  cmake --build "$build" -j "$jobs" --target "$@"
}

# fuzz_one TARGET SECONDS [SEED]: 0 when the run ended without a finding.
# SEED fixes libFuzzer's mutation sequence, so a smoke run explores the same
# inputs on every machine (only how far it gets in SECONDS varies); without
# it (or with 0) libFuzzer picks a new seed each run, which is what long runs
# want.
fuzz_one() {
  local target="$1" seconds="$2" seed="${3:-0}"
  local work="$build/fuzz-work/$target"
  rm -rf "$work/corpus"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp "$fuzz_src/corpus/$target"/* "$work/corpus/"
  if [[ -d "$fuzz_src/regressions/$target" ]]; then
    cp "$fuzz_src/regressions/$target"/* "$work/corpus/" 2>/dev/null || true
  fi
  local log="$work/fuzz.log"
  local status=0
  # -timeout: one input may take 10 s; -rss_limit_mb: 2 GiB; findings
  # (crash, leak, timeout, OOM) stop the run with a non-zero status.
  "$build/tests/fuzz/$target" "$work/corpus" \
    -max_total_time="$seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
    -max_len="${MAX_LEN[$target]}" -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" >"$log" 2>&1 || status=$?
  local done_line
  done_line="$(grep -E '^#[0-9]+[[:space:]]' "$log" | tail -1 | tr '\t' ' ' || true)"
  done_line="$done_line; $(grep -E '^Done [0-9]+ runs' "$log" | tail -1 || true)"
  local eps
  eps="$(grep -E 'stat::average_exec_per_sec' "$log" | awk '{print $2}' | tail -1 || true)"
  if [[ $status -ne 0 ]]; then
    echo "$target: FAILED (status $status) after ${seconds}s; log $log" >&2
    grep -E 'ERROR|SUMMARY|invariant|Test unit written|runtime error' "$log" | head -20 >&2 || true
    return "$status"
  fi
  local seed_line
  seed_line="$(grep -E '^INFO: Seed: [0-9]+' "$log" | head -1 | awk '{print $3}' || true)"
  echo "$target: ok, ${seconds}s, seed ${seed_line:-?}, ${eps:-?} exec/s; final: $done_line"
  return 0
}

case "${1:-}" in
  --list)
    printf '%s\n' "${TARGETS[@]}"
    ;;
  --build)
    configure_and_build fuzzers
    ;;
  --regressions)
    configure_and_build fuzzers
    (cd "$build" && ctest --output-on-failure -L fuzz)
    ;;
  --smoke)
    seconds="${2:-60}"
    configure_and_build fuzzers
    failed=()
    for t in "${TARGETS[@]}"; do
      fuzz_one "$t" "$seconds" "${CLAWPLAN_FUZZ_SEED:-1}" || failed+=("$t")
    done
    if [[ ${#failed[@]} -gt 0 ]]; then
      echo "fuzz smoke: findings in ${failed[*]}" >&2
      exit 1
    fi
    echo "fuzz smoke: all ${#TARGETS[@]} targets ran ${seconds}s without a finding"
    ;;
  ""|-h|--help)
    usage
    ;;
  *)
    target="$1"
    seconds="${2:-}"
    [[ -n "${MAX_LEN[$target]:-}" ]] || { echo "unknown target $target (--list)" >&2; exit 2; }
    [[ "$seconds" =~ ^[0-9]+$ ]] || usage
    configure_and_build "$target"
    fuzz_one "$target" "$seconds"
    ;;
esac
