#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a graspability analysis over
# the network: installs what is missing, builds, starts grasp_server on
# loopback, has grasp_client analyse the bundled sample wall (a real rock
# scan) through it, prints the summary, writes an SVG top view, stops the
# server. Then the paper's scale on a generated wall, in-process, claw pose
# plans, and the robot side (claw_adapter) against a simulated claw.
# Results land in ./demo-out/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAWPLAN_BUILD_DIR:-$root/build}"
out="${CLAWPLAN_DEMO_OUT:-$root/demo-out}"
"$root/deploy/install-deps.sh"
echo "building (log: $out.build.log) ..."
"$root/deploy/build.sh" > "$out.build.log" 2>&1 || { tail -50 "$out.build.log"; exit 1; }
rm -f "$out.build.log"
mkdir -p "$out"
client="$build/bin/grasp_client"
server="$build/bin/grasp_server"

# Start the server on a free loopback port; it prints "listening on ADDR".
"$server" --listen 127.0.0.1:0 --log-level warn > "$out/server.stdout" 2> "$out/server.log" &
server_pid=$!
trap 'kill -TERM $server_pid 2>/dev/null || true; wait $server_pid 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  grep -q "^listening on " "$out/server.stdout" 2>/dev/null && break
  sleep 0.1
done
address=$(sed -n 's/^listening on //p' "$out/server.stdout")
[[ -n "$address" ]] || { echo "grasp_server did not start:"; cat "$out/server.log"; exit 1; }
"$client" health --server "$address" > /dev/null
echo
echo "== grasp_server on $address ($("$client" info --server "$address" | head -1))"

echo
echo "== 1. Real rock scan (deploy/sample) through the server, at its millimetre scale"
echo "   wall frame fitted, resampled to 0.1 mm, hook radius 0.25 mm, theta_min 30 deg,"
echo "   the four secondary claws' drag directions (see deploy/sample/README.md)"
"$client" analyze "$root/deploy/sample/rock_fracture_izok.xyz" --server "$address" --units mm \
  --wall-frame --resample 0.1mm --hook-radius 0.25mm --theta-min 30 --claw-directions \
  --json "$out/rock.json" --dump-points "$out/rock_analysed.xyz" --svg "$out/rock.svg" \
  --ply "$out/rock.ply"

kill -TERM "$server_pid"
wait "$server_pid" && echo "   (server stopped cleanly)"
trap - EXIT

echo
echo "== 2. Generated rough wall at the paper's scale (4 um grid, RMS 30 um), in-process"
"$client" synth "$out/paper_wall.xyz" --nx 100 --ny 100 --spacing 4um --rms 30um \
  --correlation 30um --seed 2020
for r in 10um 20um; do
  "$client" analyze "$out/paper_wall.xyz" --local --hook-radius "$r" --theta-min 40 \
    --claw-directions --json "$out/paper_wall_r$r.json" --svg "$out/paper_wall_r$r.svg"
done

echo
echo "== 3. Recommended claw poses (grasp_client plan)"
echo "   rock sample, the paper's claw scaled by 1/5 (deploy/sample/rock_demo_claw.json):"
"$client" plan "$root/deploy/sample/rock_fracture_izok.xyz" --local --units mm --wall-frame \
  --resample 0.1mm --claw "$root/deploy/sample/rock_demo_claw.json" --top 3 \
  --json "$out/rock_plan.json" --svg "$out/rock_plan.svg"
echo "   generated wall at the paper's hook scale, yaw -30..30 deg (deploy/sample/paper_scale_claw.json):"
"$client" plan "$out/paper_wall.xyz" --local --claw "$root/deploy/sample/paper_scale_claw.json" \
  --yaw-range 30 --yaw-step 5 --top 3 --json "$out/paper_wall_plan.json" --svg "$out/paper_wall_plan.svg"

echo "   the paper's claw, unscaled (arms 40 mm, 8 hooks 2 mm apart, 17.5 mm stroke, 10 um"
echo "   tips), on a claw-size scan (150 x 150 mm at 0.5 mm) with a 2 x 2 mm fine patch at"
echo "   4 um under the upper arm: hooks in the patch are exact, the others estimated"
echo "   (docs/multiscale.md):"
"$client" synth "$out/claw_wall.xyz" --nx 300 --ny 300 --spacing 0.5mm --rms 1mm \
  --correlation 5mm --seed 7
"$client" synth "$out/claw_wall_fine.xyz" --fine-patch-of "$out/claw_wall.xyz" \
  --centre 0,40mm --size 2mm --seed 7
"$client" plan "$out/claw_wall.xyz" --local --fine-patch "$out/claw_wall_fine.xyz" \
  --yaw-range 30 --yaw-step 5 --top 3 --json "$out/claw_wall_plan.json" \
  --svg "$out/claw_wall_plan.svg"

echo
echo "== 4. The robot side without hardware"
echo "   sim_claw (a simulated claw: four pneumatic cylinders behind a Modbus TCP valve"
echo "   controller), a fresh grasp_server, and claw_adapter between them: it plans on the"
echo "   generated wall with the paper-scale claw and drives the simulated claw as the motion"
echo "   side asks (grasp, status once holding, release). Its events, one JSON line each:"
sim_claw="$build/bin/sim_claw"
claw_adapter="$build/bin/claw_adapter"
robot_pids=()
stop_robot() {
  local pid
  for pid in "${robot_pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${robot_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_robot EXIT
"$sim_claw" --host 127.0.0.1 --port 0 > "$out/sim_claw.stdout" 2> "$out/sim_claw.log" &
robot_pids+=($!)
"$server" --listen 127.0.0.1:0 --log-level warn > "$out/robot_server.stdout" 2> "$out/robot_server.log" &
robot_pids+=($!)
for _ in $(seq 1 100); do
  grep -q "^listening on " "$out/sim_claw.stdout" 2>/dev/null &&
    grep -q "^listening on " "$out/robot_server.stdout" 2>/dev/null && break
  sleep 0.1
done
modbus=$(sed -n 's/^listening on //p' "$out/sim_claw.stdout")
robot_server=$(sed -n 's/^listening on //p' "$out/robot_server.stdout")
[[ -n "$modbus" ]] || { echo "sim_claw did not start:"; cat "$out/sim_claw.log"; exit 1; }
[[ -n "$robot_server" ]] || { echo "grasp_server did not start:"; cat "$out/robot_server.log"; exit 1; }
coproc ADAPTER { exec "$claw_adapter" --server "$robot_server" --modbus "$modbus" \
  --scans "$out/paper_wall.xyz" --claw "$root/deploy/sample/paper_scale_claw.json" \
  --tick-ms 10 2> "$out/claw_adapter.log"; }
adapter_pid=$ADAPTER_PID
robot_pids+=("$adapter_pid")
# Our own copies of the coprocess's pipes (bash closes its own when it reaps
# the coprocess); its stdin is then only ours, so closing it ends the input.
exec {adapter_out}<&"${ADAPTER[0]}" {adapter_in}>&"${ADAPTER[1]}"
eval "exec ${ADAPTER[1]}>&- ${ADAPTER[0]}<&-"
: > "$out/claw_adapter_events.jsonl"
# The motion side: one command per milestone; every event printed without t_ms.
send() { if [[ -n "$adapter_in" ]]; then echo "$1" >&"$adapter_in"; fi; }
while true; do
  if ! IFS= read -r -t 60 event <&"$adapter_out"; then
    echo "   claw_adapter: no event within 60 s (or it exited); its log:"; cat "$out/claw_adapter.log"
    exit 1
  fi
  printf '%s\n' "$event" >> "$out/claw_adapter_events.jsonl"
  echo "   $(sed -e 's/,"t_ms":[0-9]*//' <<< "$event")"
  case "$event" in
    '{"event":"plan"'*) send '{"command":"grasp"}' ;;
    '{"event":"state"'*'"state":"holding"'*) send '{"command":"status"}' ;;
    '{"event":"status"'*) send '{"command":"release","other_claws_holding":true}' ;;
    '{"event":"state"'*'"state":"idle"'*)  # the end of the commands
      if [[ -n "$adapter_in" ]]; then exec {adapter_in}>&-; adapter_in=""; fi ;;
    '{"event":"exit"'*) break ;;
  esac
done
exec {adapter_out}<&-
if wait "$adapter_pid"; then
  echo "   (claw_adapter exited cleanly at the end of its commands; the claw released)"
else
  echo "   claw_adapter failed; its log:"; cat "$out/claw_adapter.log"; exit 1
fi
stop_robot
trap - EXIT

echo
echo "Results in $out/: rock.svg (open it in a browser: top view coloured by height, graspable"
echo "  points marked per drag direction), rock.ply (CloudCompare/MeshLab), rock.json,"
echo "  paper_wall_r10um.{json,svg}, paper_wall_r20um.{json,svg}, rock_plan.{json,svg},"
echo "  paper_wall_plan.{json,svg} (best claw poses drawn), claw_wall_plan.{json,svg} (the"
echo "  paper's claw on a claw-size scan with a fine patch); rock_analysed.xyz is the cloud"
echo "  the indices in rock.json refer to; claw_adapter_events.jsonl (the robot side's events,"
echo "  section 4) with claw_adapter.log, sim_claw.log and robot_server.log"
