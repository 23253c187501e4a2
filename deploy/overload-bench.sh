#!/usr/bin/env bash
# The service's overload figures: one grasp_server on loopback and
# `grasp_client bench` as the load generator in its own process, first
# unloaded (1 client), then overloaded twice, each request one attempt:
#  - "polite": many clients that honour the refusals' RetryInfo (wait the
#    advised 100 ms before their next request, as the C++ client library,
#    grpc-js and Python clients with a retry policy do); the targets are
#    checked on this run:
#      admitted p99 <= 2 x unloaded p99, refusal p99 <= 5 ms,
#      no answer but OK and RESOURCE_EXHAUSTED;
#  - "flood": the same clients sending again at once after a refusal (a
#    client that ignores RetryInfo, i.e. a denial of service): printed for
#    the record, only the "no other answer" rule checked.
#
#   ./deploy/overload-bench.sh
#
# Settings (environment):
#   CLAWPLAN_OVERLOAD_SERVER_CPUS  CPUs the server may use (taskset list),
#                                  default: all but CPU 0 ("" = no pinning)
#   CLAWPLAN_OVERLOAD_CLIENT_CPUS  CPUs of the load generator, default 0
#                                  ("" = no pinning: it shares the server's)
#   CLAWPLAN_OVERLOAD_CLIENTS (24), CLAWPLAN_OVERLOAD_REQUESTS (20 per
#   client), CLAWPLAN_OVERLOAD_POINTS (1225: 35 x 35, the paper's patch),
#   CLAWPLAN_OVERLOAD_SERVER_FLAGS (extra grasp_server flags, e.g.
#   "--queue 0"; default none: the server's defaults).
# With the default pinning the server sizes itself to its CPUs (its
# --compute-threads default follows the affinity mask), and the load
# generator's threads never take the server's cores: the machine-sharing
# the figures depend on is stated, not accidental. Exits 1 when a target is
# missed. Keeps its files in a temporary directory it names.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAWPLAN_BUILD_DIR:-$root/build}"
cpus="$(nproc --all)"
default_server_cpus=""
[[ $cpus -ge 2 ]] && default_server_cpus="1-$((cpus - 1))"
server_cpus="${CLAWPLAN_OVERLOAD_SERVER_CPUS-$default_server_cpus}"
client_cpus="${CLAWPLAN_OVERLOAD_CLIENT_CPUS-0}"
clients="${CLAWPLAN_OVERLOAD_CLIENTS:-24}"
requests="${CLAWPLAN_OVERLOAD_REQUESTS:-20}"
points="${CLAWPLAN_OVERLOAD_POINTS:-1225}"
read -r -a server_flags <<<"${CLAWPLAN_OVERLOAD_SERVER_FLAGS:-}"
server_bin="$build/bin/grasp_server"
client_bin="$build/bin/grasp_client"
if [[ ! -x "$server_bin" || ! -x "$client_bin" ]]; then "$root/deploy/build.sh"; fi

pin() {  # pin CPUS COMMAND...: run COMMAND on CPUS, or unpinned for ""
  local list="$1"
  shift
  if [[ -n "$list" ]]; then taskset -c "$list" "$@"; else "$@"; fi
}

out="$(mktemp -d /tmp/clawplan-overload.XXXXXX)"
echo "overload: files in $out"
# exec, so that $! is the server itself (a function in the background is a
# subshell, and TERM to it would leave the server running).
(
  if [[ -n "$server_cpus" ]]; then pinned=(taskset -c "$server_cpus"); else pinned=(); fi
  exec "${pinned[@]}" "$server_bin" --listen 127.0.0.1:0 --log-level warn "${server_flags[@]}"
) >"$out/server.out" 2>"$out/server.log" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true' EXIT
for _ in $(seq 200); do
  grep -q '^listening on ' "$out/server.out" 2>/dev/null && break
  sleep 0.05
done
address="$(sed -n 's/^listening on //p' "$out/server.out" | head -1)"
[[ -n "$address" ]] || { echo "overload: the server did not start:"; cat "$out/server.log"; exit 1; }
echo "overload: $(nproc --all) CPUs; server on CPUs '${server_cpus:-all}'," \
     "load generator on CPUs '${client_cpus:-all}'; server flags: ${server_flags[*]:-(defaults)}"

bench() { pin "$client_cpus" "$client_bin" bench --server "$address" --points "$points" --attempts 1 "$@"; }
bench --clients 1 --requests 30 >/dev/null  # warm-up: connections, caches
echo "== unloaded: 1 client x 300"
bench --clients 1 --requests 300 | tee "$out/unloaded.txt"
echo "== overloaded, polite: $clients clients x $requests, honouring RetryInfo"
bench --clients "$clients" --requests "$requests" --honour-retry-info | tee "$out/overload.txt"
echo "== overloaded, flood: $clients clients x $requests, ignoring RetryInfo"
bench --clients "$clients" --requests "$requests" | tee "$out/flood.txt"
kill -TERM "$pid"
wait "$pid" || true
trap - EXIT

p99_ok() { sed -n 's/.*OK requests (s): .* p99 \([0-9.]*\).*/\1/p' "$1"; }
unloaded="$(p99_ok "$out/unloaded.txt")"
admitted="$(p99_ok "$out/overload.txt")"
refused="$(sed -n 's/.*status RESOURCE_EXHAUSTED: .*p99 \([0-9.]*\) s).*/\1/p' "$out/overload.txt")"
status=0
ms() { awk -v s="$1" 'BEGIN { printf "%.1f ms", 1000 * s }'; }
echo "overload: unloaded p99 $(ms "${unloaded:-0}"); polite overload: admitted p99 $(ms "${admitted:-0}")" \
     "(target <= $(ms "$(awk -v u="${unloaded:-0}" 'BEGIN { print 2 * u }')")), refusals p99" \
     "$(ms "${refused:-0}") (target <= 5 ms)"
if [[ -z "$unloaded" || -z "$admitted" ]]; then
  echo "overload: FAILED: no OK answers to measure"
  status=1
elif ! awk -v a="$admitted" -v u="$unloaded" 'BEGIN { exit !(a <= 2 * u) }'; then
  echo "overload: MISSED: admitted p99 above 2 x unloaded p99"
  status=1
fi
if [[ -n "$refused" ]] && ! awk -v r="$refused" 'BEGIN { exit !(r <= 0.005) }'; then
  echo "overload: MISSED: refusal p99 above 5 ms"
  status=1
fi
flood_admitted="$(p99_ok "$out/flood.txt")"
flood_refused="$(sed -n 's/.*status RESOURCE_EXHAUSTED: .*p99 \([0-9.]*\) s).*/\1/p' "$out/flood.txt")"
echo "overload: flood (RetryInfo ignored): admitted p99 $(ms "${flood_admitted:-0}"), refusals p99" \
     "$(ms "${flood_refused:-0}") (not a target)"
if cat "$out/overload.txt" "$out/flood.txt" | grep -E '^  status ' |
   grep -vqE 'status (OK|RESOURCE_EXHAUSTED):'; then
  echo "overload: FAILED: answers other than OK and RESOURCE_EXHAUSTED (above)"
  status=1
fi
[[ $status == 0 ]] && echo "overload: targets met"
exit $status
