#!/usr/bin/env bash
# Builds the clawplan image from a clean clone of this repository's HEAD
# (uncommitted files and build trees never enter) and runs it for real:
#   - the image holds no compiler, no -dev/test packages, no source tree;
#   - the server runs as the image's non-root user (uid 10001) as PID 1;
#   - health (host grasp_client on a published loopback port, and the image's
#     own HEALTHCHECK command), the startup log line with the settings;
#   - Analyze of the bundled sample (deploy/sample) and a PlanGrasp from the
#     host's grasp_client, each answer equal to the host's --local one;
#   - SIGTERM during a long Analyze: the call still finishes OK, new calls
#     are refused, the container exits 0.
# Every container, the clone and the image it built are removed at exit
# (--tag NAME keeps the image as NAME, e.g. --tag clawplan:latest for
# deploy/docker-compose.yml or deploy/k8s). Exits 1 on the first failure,
# naming it and printing the container's logs.
#
#   deploy/image-check.sh [--tag NAME]
#   CLAWPLAN_ENGINE=podman|docker   the engine (default: podman if present, else docker)
#   CLAWPLAN_CLIENT=PATH            a host grasp_client to use (default: build the target
#                                   grasp_client in $CLAWPLAN_BUILD_DIR, default ./build)
#   CLAWPLAN_<server variable>      any variable `grasp_server --help` lists is passed to
#                                   the container (except CLAWPLAN_LISTEN), e.g.
#                                   CLAWPLAN_MAX_POINTS=-5 must make the check fail.
# Not run by CI (it builds the image: ~15 min on 2 cores); run it by hand.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
start_s=$SECONDS

keep_tag=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --tag) keep_tag="${2:?--tag needs a name}"; shift 2 ;;
    -h | --help) sed -n '2,24s/^# \{0,1\}//p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "image-check: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

engine="${CLAWPLAN_ENGINE:-}"
if [[ -z "$engine" ]]; then
  if command -v podman > /dev/null; then engine=podman
  elif command -v docker > /dev/null; then engine=docker
  else echo "image-check: FAIL neither podman nor docker is installed" >&2; exit 1
  fi
fi
command -v "$engine" > /dev/null || { echo "image-check: FAIL $engine is not installed" >&2; exit 1; }
rm_now=()
if [[ "$engine" == podman ]]; then rm_now=(--time 0); fi  # docker rm -f kills at once anyway

work="$(mktemp -d "${TMPDIR:-/tmp}/clawplan-image-check.XXXXXX")"
name="clawplan-check-$$"
tag="${keep_tag:-localhost/clawplan-check:$$}"
cid=""          # the running container, once started
logs_shown=0
client_pid=""

log() { printf 'image-check: %s\n' "$*"; }
pass() { printf 'image-check: PASS %s\n' "$*"; }
show_logs() {
  if [[ -n "$cid" && $logs_shown -eq 0 ]]; then
    logs_shown=1
    echo "----- container $name logs -----"
    "$engine" logs "$cid" 2>&1 || echo "(no logs: $engine logs failed)"
    echo "----- end of container logs -----"
  fi
}
fail() {
  printf 'image-check: FAIL %s\n' "$*" >&2
  show_logs
  exit 1
}
cleanup() {
  local rc=$?
  trap - EXIT
  if [[ $rc -ne 0 ]]; then show_logs; fi
  if [[ -n "$client_pid" ]]; then kill "$client_pid" 2> /dev/null || true; wait "$client_pid" 2> /dev/null || true; fi
  if [[ -n "$cid" ]]; then "$engine" rm -f "${rm_now[@]}" "$cid" > /dev/null 2>&1 || true; fi
  if [[ -z "$keep_tag" ]]; then "$engine" rmi -f "$tag" > /dev/null 2>&1 || true; fi
  rm -rf "$work"
  log "cleaned up (container $name, ${keep_tag:+kept image $keep_tag, }temporary files) after $((SECONDS - start_s)) s; exit $rc"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Time one step: "step NAME command..." prints how long it took.
step() {
  local what="$1" t0=$SECONDS
  shift
  "$@"
  log "$what: $((SECONDS - t0)) s"
}

# ---------------------------------------------------------------- clean clone
rev="$(git -C "$root" rev-parse HEAD)"
if [[ -n "$(git -C "$root" status --porcelain --untracked-files=no)" ]]; then
  log "note: $root has uncommitted changes; they are NOT in the image (it builds HEAD $rev)"
fi
git clone --quiet --no-hardlinks "$root" "$work/src" || fail "git clone $root"
git -C "$work/src" checkout --quiet --detach "$rev" || fail "git checkout $rev in the clone"
src="$work/src"
log "engine $engine ($("$engine" --version | head -1)); clone of $rev in $src"

# ---------------------------------------------------------------- image
build_args=()
if [[ "$engine" == podman ]]; then
  # Never pull (the base images are local); docker format keeps the HEALTHCHECK.
  build_args=(--pull=never --format docker)
fi
build_image() {
  if ! nice -n 10 "$engine" build "${build_args[@]}" -t "$tag" "$src" > "$work/build.log" 2>&1; then
    tail -40 "$work/build.log"
    fail "$engine build of the clone (last 40 lines above)"
  fi
}
step "image $tag built" build_image
size_bytes="$("$engine" image inspect --format '{{.Size}}' "$tag")"
log "image size $((size_bytes / 1000000)) MB ($size_bytes bytes)"

# ---------------------------------------------------------------- host grasp_client
client="${CLAWPLAN_CLIENT:-}"
if [[ -z "$client" ]]; then
  build_client() {
    local build="${CLAWPLAN_BUILD_DIR:-$root/build}"
    if ! CLAWPLAN_BUILD_TARGETS=grasp_client nice -n 10 "$root/deploy/build.sh" > "$work/client-build.log" 2>&1; then
      tail -40 "$work/client-build.log"
      fail "building grasp_client on the host in $build (deploy/install-deps.sh --build installs what it needs)"
    fi
    client="$build/bin/grasp_client"
  }
  step "host grasp_client built" build_client
fi
[[ -x "$client" ]] || fail "no host grasp_client at $client"
log "host client $client"

# ---------------------------------------------------------------- image contents
# Run as root for dpkg and find; the checks read only.
# shellcheck disable=SC2016  # expanded by the container's shell
contents="$("$engine" run --rm --pull=never --no-healthcheck --network none --user 0 --entrypoint /bin/sh "$tag" -c '
  for c in gcc g++ cc c++ cpp clang clang++ ld as make cmake ninja; do
    if command -v "$c" > /dev/null; then echo "BAD tool $c at $(command -v "$c")"; fi
  done
  for d in /src /build; do if [ -e "$d" ]; then echo "BAD directory $d"; fi; done
  if [ -n "$(ls -A /usr/include 2>/dev/null)" ]; then echo "BAD headers in /usr/include"; fi
  find / -xdev \( -name CMakeLists.txt -o -name "*.cc" -o -name "*.cpp" -o -name "*.proto" \) -print 2>/dev/null |
    head -5 | sed "s/^/BAD source file /"
  dpkg-query -W -f "\${Package}\n" | grep -E -- "-dev$|^(gcc|g\+\+|cpp|clang|binutils|make|cmake|ninja-build)(-[0-9]+)?$|gtest|gmock|googletest|benchmark|pcl|python3" |
    sed "s/^/BAD package /"
  echo "packages $(dpkg-query -W -f "\${Package}\n" | wc -l)"
  echo "user $(id -u clawplan):$(id -g clawplan)"
  sha256sum /usr/local/share/clawplan/sample/rock_fracture_izok.xyz
')" || fail "could not inspect the image's contents"
if grep -q '^BAD' <<< "$contents"; then
  grep '^BAD' <<< "$contents" >&2
  fail "the image holds build tools, -dev/test packages or sources (listed above)"
fi
pass "image has no compiler or build tool, no /src or /build, no headers, no sources, no -dev/test packages ($(sed -n 's/^packages //p' <<< "$contents") packages)"
image_user="$("$engine" image inspect --format '{{.Config.User}}' "$tag")"
[[ "$(sed -n 's/^user //p' <<< "$contents")" == "10001:10001" && -n "$image_user" && "$image_user" != root && "$image_user" != 0 ]] ||
  fail "image user: USER '$image_user', clawplan is $(sed -n 's/^user //p' <<< "$contents") (want 10001:10001)"
pass "image USER $image_user (uid:gid 10001:10001)"
sample="$src/deploy/sample/rock_fracture_izok.xyz"
[[ "$(awk '/rock_fracture_izok/ {print $1}' <<< "$contents")" == "$(sha256sum "$sample" | cut -d' ' -f1)" ]] ||
  fail "the image's /usr/local/share/clawplan/sample differs from deploy/sample"
pass "bundled sample in the image equals deploy/sample"
# shellcheck disable=SC2016  # a Go template
mapfile -t health_cmd < <("$engine" image inspect --format '{{range $i, $a := .Config.Healthcheck.Test}}{{if $i}}{{$a}}{{"\n"}}{{end}}{{end}}' "$tag")
[[ ${#health_cmd[@]} -gt 1 && "${health_cmd[1]}" == health ]] ||
  fail "the image has no HEALTHCHECK 'grasp_client health ...' (podman: build with --format docker)"

# ---------------------------------------------------------------- run
# The server's own variables from the environment (so that a bad value shows
# the server refusing to start); the names come from the image's --help.
env_args=()
while read -r var; do
  if [[ "$var" != CLAWPLAN_LISTEN && -n "${!var+set}" ]]; then
    env_args+=(-e "$var=${!var}")
    log "passing $var=${!var} to the container"
  fi
done < <("$engine" run --rm --pull=never --no-healthcheck --network none "$tag" --help | sed -n 's/.*env \(CLAWPLAN_[A-Z0-9_]*\).*/\1/p')
# debug: the server logs "admitted" when a call starts (the drain test waits for it)
[[ -n "${CLAWPLAN_LOG_LEVEL+set}" ]] || env_args+=(-e CLAWPLAN_LOG_LEVEL=debug)

cid="$("$engine" run -d --pull=never --name "$name" -p 127.0.0.1::50051 "${env_args[@]}" "$tag" 2> "$work/run.err")" ||
  { cat "$work/run.err" >&2; fail "$engine run $tag"; }
if grep -q 'systemd connection' "$work/run.err"; then
  log "note: $engine cannot schedule the periodic HEALTHCHECK here (no systemd); it is run by hand below"
elif [[ -s "$work/run.err" ]]; then
  cat "$work/run.err" >&2
fi
# The server's log so far, in a file: grep the file, never `logs | grep -m1`
# (grep quitting early fails the pipeline under pipefail).
server_log() { "$engine" logs "$cid" > "$work/server.log" 2>&1 || true; echo "$work/server.log"; }
state() { "$engine" inspect --format '{{.State.Status}} {{.State.ExitCode}}' "$cid"; }
hostport="$("$engine" port "$cid" 50051/tcp 2> /dev/null | head -1 || true)"
address="127.0.0.1:${hostport##*:}"
if [[ -n "$hostport" ]]; then
  log "container $name (${cid:0:12}) published on $address"
else
  log "container $name (${cid:0:12}): no published port (state: $(state))"
fi

serving=0
for _ in $(seq 1 60); do
  read -r status code <<< "$(state)"
  if [[ "$status" == exited ]]; then
    fail "the server exited with code $code before serving"
  fi
  if "$client" health --server "$address" --deadline-s 2 --attempts 1 > /dev/null 2>&1; then serving=1; break; fi
  sleep 0.5
done
[[ $serving -eq 1 ]] || fail "no SERVING health answer on $address within 30 s (state: $(state))"
pass "health SERVING on $address from the host's grasp_client"
"$engine" exec "$cid" "${health_cmd[@]}" > /dev/null || fail "the image's HEALTHCHECK command (${health_cmd[*]}) inside the container"
if [[ "$engine" == podman ]]; then
  podman healthcheck run "$cid" > /dev/null || fail "podman healthcheck run"
fi
pass "the image's HEALTHCHECK command answers inside the container"
startup="$(grep -m1 ' serving ' "$(server_log)")" || fail "no 'serving ...' startup line in the server's log"
log "server: ${startup#* info }"

# The process: PID 1 is grasp_server, as uid/gid 10001, not root.
proc="$("$engine" exec "$cid" cat /proc/1/comm /proc/1/status)" || fail "reading /proc/1 in the container"
comm="$(head -1 <<< "$proc")"
uids="$(awk '/^Uid:/ {print $2, $3, $4, $5}' <<< "$proc")"
gids="$(awk '/^Gid:/ {print $2, $3, $4, $5}' <<< "$proc")"
[[ "$comm" == grasp_server ]] || fail "PID 1 in the container is '$comm', not grasp_server"
[[ "$uids" == "10001 10001 10001 10001" && "$gids" == "10001 10001 10001 10001" ]] ||
  fail "grasp_server runs with uids '$uids' gids '$gids' (want 10001 throughout)"
pass "PID 1 is grasp_server with uid/gid 10001 (real, effective, saved, fs), not root"

# ---------------------------------------------------------------- Analyze and PlanGrasp
same_answer() {  # NAME SERVER_OUT LOCAL_OUT: equal but for the timing line
  if ! diff <(grep -v '^  time ' "$2") <(grep -v '^  time ' "$3") > "$work/diff.txt"; then
    cat "$work/diff.txt"
    fail "$1: the server's answer differs from the host's --local one (diff above)"
  fi
}
analyze_flags=(--units mm --wall-frame --resample 0.1mm --hook-radius 0.25mm --theta-min 30 --claw-directions)
"$client" analyze "$sample" --server "$address" --deadline-s 120 "${analyze_flags[@]}" > "$work/analyze.txt" 2>&1 ||
  { cat "$work/analyze.txt"; fail "grasp_client analyze of the bundled sample on $address"; }
"$client" analyze "$sample" --local "${analyze_flags[@]}" > "$work/analyze_local.txt" 2>&1 ||
  { cat "$work/analyze_local.txt"; fail "grasp_client analyze --local of the bundled sample"; }
same_answer Analyze "$work/analyze.txt" "$work/analyze_local.txt"
pass "Analyze of deploy/sample/rock_fracture_izok.xyz: $(grep -c 'graspable points' "$work/analyze.txt") directions, $(grep -m1 'drag' "$work/analyze.txt" | sed 's/^ *//'), ...; equal to --local"

# PlanGrasp: the demo's paper-scale claw on a generated wall at its scale.
"$client" synth "$work/paper_wall.xyz" --nx 100 --ny 100 --spacing 4um --rms 30um --correlation 30um --seed 2020 > /dev/null ||
  fail "grasp_client synth (the PlanGrasp wall)"
plan_flags=(--claw "$src/deploy/sample/paper_scale_claw.json" --yaw-range 30 --yaw-step 5 --top 3)
"$client" plan "$work/paper_wall.xyz" --server "$address" --deadline-s 120 "${plan_flags[@]}" > "$work/plan.txt" 2>&1 ||
  { cat "$work/plan.txt"; fail "grasp_client plan (PlanGrasp) on $address"; }
"$client" plan "$work/paper_wall.xyz" --local "${plan_flags[@]}" > "$work/plan_local.txt" 2>&1 ||
  { cat "$work/plan_local.txt"; fail "grasp_client plan --local"; }
same_answer PlanGrasp "$work/plan.txt" "$work/plan_local.txt"
grep -q '^#1 centre' "$work/plan.txt" || { cat "$work/plan.txt"; fail "PlanGrasp returned no pose"; }
pass "PlanGrasp: $(head -1 "$work/plan.txt" | sed 's/^[^:]*: //'); best $(grep -m1 '^#1' "$work/plan.txt"); equal to --local"

# ---------------------------------------------------------------- drain on SIGTERM
# A long Analyze (700 x 700 points, 4 directions: seconds of work), SIGTERM
# once the server has admitted it: the call must still finish OK.
"$client" synth "$work/long.xyz" --nx 700 --ny 700 --spacing 4um --rms 30um --correlation 30um --seed 3 > /dev/null ||
  fail "grasp_client synth (the long request)"
calls_before="$(grep -c 'admitted=yes rpc=' "$(server_log)" || true)"
"$client" analyze "$work/long.xyz" --server "$address" --deadline-s 120 --claw-directions > "$work/long.txt" 2>&1 &
client_pid=$!
admitted=0
for _ in $(seq 1 600); do
  if [[ "$(grep -c 'admitted=yes rpc=' "$(server_log)" || true)" -gt "$calls_before" ]]; then admitted=1; break; fi
  kill -0 "$client_pid" 2> /dev/null || break
  sleep 0.1
done
if [[ $admitted -eq 0 ]]; then
  if [[ -z "${CLAWPLAN_LOG_LEVEL+set}" ]]; then fail "the long Analyze was never admitted (no 'admitted=yes rpc=' in 60 s)"; fi
  sleep 2  # a log level without 'admitted' lines: give the upload time
fi
t_term=$SECONDS
"$engine" kill --signal TERM "$cid" > /dev/null || fail "$engine kill --signal TERM"
log "SIGTERM sent during the long Analyze"
sleep 0.3
if "$client" health --server "$address" --deadline-s 2 --attempts 1 > /dev/null 2>&1; then
  fail "health still SERVING after SIGTERM"
fi
pass "after SIGTERM health is no longer SERVING (the server refuses new work)"
client_rc=0
wait "$client_pid" || client_rc=$?
client_pid=""
[[ $client_rc -eq 0 ]] || { cat "$work/long.txt"; fail "the Analyze in flight at SIGTERM failed (grasp_client exit $client_rc)"; }
grep -q 'graspable points' "$work/long.txt" || { cat "$work/long.txt"; fail "the Analyze in flight at SIGTERM gave no result"; }
exit_code="$(timeout 60 "$engine" wait "$cid" | tail -1)" || fail "the container did not exit within 60 s of SIGTERM"
[[ "$exit_code" == 0 ]] || fail "the container exited with $exit_code after SIGTERM (want 0)"
shutdown_line="$(grep -m1 'shutting down' "$(server_log)")" || fail "no 'shutting down' line in the server's log"
grep -q 'running=1' <<< "$shutdown_line" || fail "SIGTERM did not reach the server during the call: $shutdown_line"
grep -q 'rpc=Analyze .*points=490000 .*status=OK' "$(server_log)" ||
  fail "no status=OK record of the 490000-point Analyze in the server's log"
pass "drain: the Analyze in flight at SIGTERM finished OK ($(grep -m1 '^  time' "$work/long.txt" | sed 's/^ *//')), container exited 0 $((SECONDS - t_term)) s after SIGTERM"
log "server: ${shutdown_line#* info }"
log "server: $(sed -n 's/.* info \(stopped after.*\)/\1/p' "$(server_log)")"

log "ALL PASSED in $((SECONDS - start_s)) s (image $((size_bytes / 1000000)) MB)"
