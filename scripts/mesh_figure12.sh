#!/usr/bin/env bash
# Regenerates the figure 12 organ surfaces (examples/meshes/figure12_*.msh) from their gmsh .geo
# files: 2-D triangle meshes of the closed surfaces, gmsh 2.2 ASCII (read by `model: shell`,
# `mesh.file`). Needs gmsh (tested with 4.8.4) on the PATH.
set -euo pipefail
cd "$(dirname "$0")/../examples/meshes"
for organ in uterus bladder; do
  gmsh "figure12_${organ}.geo" -2 -format msh22 -o "figure12_${organ}.msh" -v 2
done
