#!/usr/bin/env bash
# Regenerates the meshes of examples/liver_ligament.yaml from their gmsh scripts:
#   examples/meshes/liver_organ.geo    -> liver_organ.msh    (tetrahedra, ASCII 2.2, mm)
#   examples/meshes/diaphragm_dome.geo -> diaphragm_dome.msh (triangles, ASCII 2.2, mm)
# or, with --fine, those of bench/scenes/liver_fine_interactive.yaml (about four times finer):
#   bench/scenes/meshes/liver_organ_fine.geo, diaphragm_dome_fine.geo -> *_fine.msh
# Usage: scripts/mesh_liver.sh [--fine]  (needs gmsh >= 4.8 on PATH, Debian's `gmsh` package;
# the .msh files are committed).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [[ "${1:-}" == "--fine" ]]; then
  cd "$root/bench/scenes/meshes"
  organ=liver_organ_fine dome=diaphragm_dome_fine
else
  cd "$root/examples/meshes"
  organ=liver_organ dome=diaphragm_dome
fi
command -v gmsh >/dev/null || { echo "mesh_liver.sh: gmsh not found on PATH" >&2; exit 1; }
gmsh -3 -format msh22 "$organ.geo" -o "$organ.msh" -v 2
gmsh -2 -format msh22 "$dome.geo" -o "$dome.msh" -v 2
for f in "$organ.msh" "$dome.msh"; do
  echo "$f: $(awk '/\$Nodes/{getline; print $1 " nodes"; exit}' "$f"), $(awk '/\$Elements/{f=1; getline; next} /\$EndElements/{f=0} f && $2 == 4 {t++} f && $2 == 2 {s++} END {print t+0 " tetrahedra, " s+0 " triangles"}' "$f")"
done
