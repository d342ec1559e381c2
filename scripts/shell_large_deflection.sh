#!/usr/bin/env bash
# A plate at large deflection as a shell (both membrane strains) and as a 3D frame box: issue 13's
# check that the shell's membrane is right at large deflection (docs/validation.md, "Shells at
# large deflection"). The plate: 1 x 1 x 0.02 m, E = 25 kPa, nu = 0.3, clamped on x = 0 and
# x = 1, 300 N down on the central 0.2 x 0.2 m patch (a pressure of 7500 Pa on the shell, a body
# force on the box), 20 static load steps. Prints the centre's deflection for each model.
#
# Usage: scripts/shell_large_deflection.sh [FASCIA_CLI]   (default build/release/apps/fascia/fascia)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cli="${1:-$root/build/release/apps/fascia/fascia}"
[[ -x "$cli" ]] || { echo "shell_large_deflection.sh: no CLI at $cli (build the release preset first)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

clamps='constraints:
  - {body: plate, region: {box: {min: [-0.001, -1, -1], max: [0.001, 2, 1]}}, fix: all}
  - {body: plate, region: {box: {min: [0.999, -1, -1], max: [1.001, 2, 1]}}, fix: all}'
solver='solver: {kind: static, load_steps: 20, tolerance: 1.0e-8}'

shell_scene() {  # formulation, cells per side
  cat <<YAML
bodies:
  - name: plate
    model: shell
    thickness: 0.02
    geometry: {sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.02}}
    mesh: {grid: [$2, $2]}
    formulation: $1
    material: {young: 25000, poisson: 0.3}
    density: 1000
$clamps
loads:
  - {body: plate, region: {box: {min: [0.399, 0.399, -1], max: [0.601, 0.601, 1]}}, pressure: -7500}
probes:
  - {name: centre, body: plate, frame_near: [0.5, 0.5, 0]}
$solver
YAML
}

box_scene() {  # frames per side
  cat <<YAML
bodies:
  - name: plate
    geometry: {box: {min: [0, 0, -0.01], max: [1, 1, 0.01]}}
    frames: {grid: [$1, $1, 2]}
    enhanced_strain: false
    material: {young: 25000, poisson: 0.3}
    density: 1000
$clamps
loads:
  - {body: plate, region: {box: {min: [0.4, 0.4, -1], max: [0.6, 0.6, 1]}}, force_density: [0, 0, -375000]}
probes:
  - {name: centre, body: plate, point: [0.5, 0.5, 0]}
$solver
YAML
}

run() {  # name, then the scene on stdin
  cat >"$tmp/$1.yaml"
  "$cli" run "$tmp/$1.yaml" -o "$tmp/$1" --no-vtk >"$tmp/$1.log" 2>&1 || true
  python3 - "$1" "$tmp/$1/summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[2]))
print(f"| {sys.argv[1]} | {d['status']} | {-d['probes']['centre']['displacement'][2]:.4f} | {d['solver']['newton_iterations']} | {d['timing']['wall_s']:.1f} |")
PY
}

echo "| model | status | centre deflection (m) | Newton iterations | s |"
echo "|---|---|---|---|---|"
for n in 20 30; do
  for f in corotational stvk; do shell_scene "$f" "$n" | run "shell_${f}_${n}x${n}"; done
done
for n in 21 31; do box_scene "$n" | run "frame_box_${n}x${n}x2"; done
