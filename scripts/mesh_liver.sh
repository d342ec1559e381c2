#!/usr/bin/env bash
# Regenerates the meshes of examples/liver_ligament.yaml from their gmsh scripts:
#   examples/meshes/liver_organ.geo    -> liver_organ.msh    (tetrahedra, ASCII 2.2, mm)
#   examples/meshes/diaphragm_dome.geo -> diaphragm_dome.msh (triangles, ASCII 2.2, mm)
# Usage: scripts/mesh_liver.sh  (needs gmsh >= 4.8 on PATH; the .msh files are committed).
set -euo pipefail
cd "$(dirname "$0")/../examples/meshes"
command -v gmsh >/dev/null || { echo "mesh_liver.sh: gmsh not found on PATH" >&2; exit 1; }
gmsh -3 -format msh22 liver_organ.geo -o liver_organ.msh -v 2
gmsh -2 -format msh22 diaphragm_dome.geo -o diaphragm_dome.msh -v 2
for f in liver_organ.msh diaphragm_dome.msh; do
  echo "$f: $(awk '/\$Nodes/{getline; print $1 " nodes"; exit}' "$f"), $(awk '/\$Elements/{f=1; getline; next} /\$EndElements/{f=0} f && $2 == 4 {t++} f && $2 == 2 {s++} END {print t+0 " tetrahedra, " s+0 " triangles"}' "$f")"
done
