#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a graspability analysis:
# installs what is missing, builds, and runs the main job on the bundled
# sample wall (a real rock scan), then on a generated wall at the paper's
# scale. Results land in ./demo-out/ (JSON and the analysed clouds).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAWPLAN_BUILD_DIR:-$root/build}"
out="${CLAWPLAN_DEMO_OUT:-$root/demo-out}"
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh" > "$out.build.log" 2>&1 || { cat "$out.build.log"; exit 1; }
rm -f "$out.build.log"
mkdir -p "$out"
client="$build/client/grasp_client"

echo
echo "== 1. Real rock scan (deploy/sample), analysed at its millimetre scale"
echo "   wall frame fitted, resampled to 0.1 mm, hook radius 0.25 mm, theta_min 30 deg,"
echo "   the four secondary claws' drag directions (see deploy/sample/README.md)"
"$client" analyze "$root/deploy/sample/rock_fracture_izok.xyz" --local --units mm \
  --wall-frame --resample 0.1mm --hook-radius 0.25mm --theta-min 30 --claw-directions \
  --json "$out/rock.json" --dump-points "$out/rock_analysed.xyz" --svg "$out/rock.svg" \
  --ply "$out/rock.ply"

echo
echo "== 2. Generated rough wall at the paper's scale (4 um grid, RMS 30 um)"
"$client" synth "$out/paper_wall.xyz" --nx 100 --ny 100 --spacing 4um --rms 30um \
  --correlation 30um --seed 2020
for r in 10um 20um; do
  "$client" analyze "$out/paper_wall.xyz" --local --hook-radius "$r" --theta-min 40 \
    --claw-directions --json "$out/paper_wall_r$r.json"
done

echo
echo "Results in $out/: rock.svg (open it in a browser: top view, graspable points per"
echo "  drag direction), rock.ply (CloudCompare/MeshLab), rock.json, paper_wall_r10um.json,"
echo "  paper_wall_r20um.json; rock_analysed.xyz is the cloud the indices in rock.json refer to"
