#!/usr/bin/env bash
# Times every examples/*.yaml with the Release CLI and prints a markdown table (docs/performance.md,
# "Examples: time per step"): model kinds, counts of frames, FEM / shell nodes, integration
# points, FEM elements and shell triangles, DOF, solver, steps, the solver's mean time per step
# and the run's wall time, all read from each run's summary.json.
#
# Usage: scripts/time_examples.sh [--vtk] [FASCIA_CLI]
#   --vtk       also write the ParaView output (default: --no-vtk, summary.json only)
#   FASCIA_CLI  default build/release/apps/fascia/fascia (cmake --preset release &&
#               cmake --build --preset release --target fascia_cli)
# Needs python3 with PyYAML (to read the model kinds from the scenes). Runs the examples one
# after the other; a scene that fails is listed with its exit status and the table goes on.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
vtk_flag="--no-vtk"
if [[ "${1:-}" == "--vtk" ]]; then vtk_flag=""; shift; fi
cli="${1:-$root/build/release/apps/fascia/fascia}"
[[ -x "$cli" ]] || { echo "time_examples.sh: no CLI at $cli (build the release preset first)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

for scene in "$root"/examples/*.yaml; do
  name="$(basename "$scene" .yaml)"
  echo "running $name ..." >&2
  status=0
  "$cli" run "$scene" -o "$tmp/$name" $vtk_flag >"$tmp/$name.log" 2>&1 || status=$?
  echo "$status" >"$tmp/$name.status"
done

python3 - "$root/examples" "$tmp" <<'PY'
import json, os, sys, yaml

examples, tmp = sys.argv[1], sys.argv[2]
print("| example | models | frames | FEM / shell nodes | integration points | FEM elements / shell triangles "
      "| DOF | solver | steps | ms per step | total s |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for scene in sorted(f for f in os.listdir(examples) if f.endswith(".yaml")):
    name = scene[:-5]
    with open(os.path.join(examples, scene)) as f:
        spec = yaml.safe_load(f)
    kinds = [b.get("model", "frames") for b in spec["bodies"]]
    models = ", ".join(sorted(set(kinds), key=kinds.index))
    status = open(os.path.join(tmp, name + ".status")).read().strip()
    summary_path = os.path.join(tmp, name, "summary.json")
    if status != "0" or not os.path.exists(summary_path):
        print(f"| {name} | {models} | failed (exit {status}) |||||||||")
        continue
    s = json.load(open(summary_path))
    bodies = s["bodies"].values()
    meshed = [b for b in bodies if "nodes" in b]
    frames = sum(b["frames"] for b in bodies if "nodes" not in b)
    nodes = sum(b["nodes"] for b in meshed)
    points = sum(b["integration_points"] for b in bodies)
    elements = sum(b.get("elements", 0) for b in meshed)
    triangles = sum(b.get("triangles", 0) for b in meshed)
    cells = " / ".join(x for x in (f"{elements} el." if elements else "", f"{triangles} tri." if triangles else "") if x) or "-"
    solver = s["solver"]
    kind = "static" if solver["kind"] == "static" else "implicit Euler"
    t = s["timing"]
    print(f"| {name} | {models} | {frames} | {nodes or '-'} | {points} | {cells} | {s['dofs']} "
          f"| {kind}, {solver['linear_solver']} | {solver['steps']} | {t['step_ms_mean']:.1f} | {t['wall_s']:.2f} |")
PY
