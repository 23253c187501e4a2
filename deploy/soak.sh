#!/usr/bin/env bash
# Soak run of grasp_server at saturation: one server on loopback,
# `grasp_client bench` keeping it overloaded for DURATION seconds after a
# warm-up, the server's resident memory (VmRSS) sampled throughout.
#
#   ./deploy/soak.sh [DURATION_S]        # default 600 (10 minutes)
#
# Settings (environment): CLAWPLAN_SOAK_WARMUP_S (60), CLAWPLAN_SOAK_CLIENTS
# (8 client threads), CLAWPLAN_SOAK_POINTS (1200 points per request),
# CLAWPLAN_SOAK_WORKERS (2) and CLAWPLAN_SOAK_QUEUE (4) for the server.
# Prints the bench report, the RSS after warm-up, at the end and its range;
# exits 1 if any answer was an error other than RESOURCE_EXHAUSTED (the
# server refusing work beyond workers + queue) or if the RSS at the end is
# more than 5% above its value after warm-up. Keeps its files in a
# temporary directory it names.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAWPLAN_BUILD_DIR:-$root/build}"
duration="${1:-600}"
warmup="${CLAWPLAN_SOAK_WARMUP_S:-60}"
clients="${CLAWPLAN_SOAK_CLIENTS:-8}"
points="${CLAWPLAN_SOAK_POINTS:-1200}"
workers="${CLAWPLAN_SOAK_WORKERS:-2}"
queue="${CLAWPLAN_SOAK_QUEUE:-4}"
server_bin="$build/bin/grasp_server"
client_bin="$build/bin/grasp_client"
if [[ ! -x "$server_bin" || ! -x "$client_bin" ]]; then "$root/deploy/build.sh"; fi

out="$(mktemp -d /tmp/clawplan-soak.XXXXXX)"
echo "soak: files in $out"
# warn: one log line per failed call only, so the log stays small.
"$server_bin" --listen 127.0.0.1:0 --workers "$workers" --queue "$queue" --log-level warn \
  >"$out/server.out" 2>"$out/server.log" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true; kill "${sampler:-0}" 2>/dev/null || true' EXIT
for _ in $(seq 200); do
  grep -q '^listening on ' "$out/server.out" 2>/dev/null && break
  sleep 0.05
done
address="$(sed -n 's/^listening on //p' "$out/server.out" | head -1)"
[[ -n "$address" ]] || { echo "soak: the server did not start:"; cat "$out/server.log"; exit 1; }
rss_kib() { awk '/^VmRSS:/ {print $2}' "/proc/$pid/status"; }

bench=("$client_bin" bench --server "$address" --clients "$clients" --points "$points" --attempts 1)
echo "soak: server $address (pid $pid, workers $workers, queue $queue), RSS at start $(rss_kib) KiB"
echo "soak: warm-up ${warmup} s"
"${bench[@]}" --duration-s "$warmup" >"$out/warmup.txt"
rss_start="$(rss_kib)"
echo "soak: RSS after warm-up $rss_start KiB; soaking ${duration} s"
( while sleep 10; do echo "$(date +%s) $(rss_kib)"; done ) >"$out/rss.log" 2>/dev/null &
sampler=$!
"${bench[@]}" --duration-s "$duration" | tee "$out/soak.txt"
rss_end="$(rss_kib)"
kill "$sampler" 2>/dev/null || true
kill -TERM "$pid"
wait "$pid" || true
trap - EXIT

read -r rss_min rss_max < <(awk '{ if (min == "" || $2 < min) min = $2; if ($2 > max) max = $2 }
                                END { print min, max }' "$out/rss.log")
echo "soak: RSS after warm-up $rss_start KiB, at the end $rss_end KiB" \
     "($(awk -v a="$rss_start" -v b="$rss_end" 'BEGIN { printf "%+.2f%%", 100 * (b - a) / a }')," \
     "range over the run $rss_min..$rss_max KiB, $(wc -l <"$out/rss.log") samples)"
status=0
if grep -E '^  status ' "$out/soak.txt" | grep -vqE 'status (OK|RESOURCE_EXHAUSTED):'; then
  echo "soak: FAILED: answers other than OK and RESOURCE_EXHAUSTED (above)"
  status=1
fi
if ! awk -v a="$rss_start" -v b="$rss_end" 'BEGIN { exit !(b <= 1.05 * a) }'; then
  echo "soak: FAILED: resident memory grew more than 5% after warm-up"
  status=1
fi
[[ $status == 0 ]] && echo "soak: passed"
exit $status
