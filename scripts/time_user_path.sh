#!/usr/bin/env bash
# What a user gets (docs/performance.md): every examples/*.yaml and bench/scenes/*.yaml run by the
# Release CLI as written, and every implicit-Euler scene again in the interactive configuration
# (`solver: {mode: interactive}` added, the Newton keys max_iterations and tolerance dropped).
# Prints a markdown table: the solver's mean ms a step (summary.json timing.step_ms_mean) and
# steps a second both ways, the interactive run's factorisations and CG iterations a step, and
# its accuracy against the scene as written: the largest difference of any probe's displacement
# over the whole history, relative to the largest probe displacement.
#
# Usage: scripts/time_user_path.sh [--threads N] [FASCIA_CLI]
#   --threads N  OMP_NUM_THREADS for the runs (default: OpenMP's own, all cores)
#   FASCIA_CLI   default build/release/apps/fascia/fascia
# Needs python3 with PyYAML. Scenes run one after the other; a failed run is listed with its
# exit status and the table goes on.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [[ "${1:-}" == "--threads" ]]; then export OMP_NUM_THREADS="$2"; shift 2; fi
cli="${1:-$root/build/release/apps/fascia/fascia}"
[[ -x "$cli" ]] || { echo "time_user_path.sh: no CLI at $cli (build the release preset first)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

python3 - "$root" "$tmp" "$cli" <<'PY'
import json, os, re, subprocess, sys, yaml

root, tmp, cli = sys.argv[1:4]

def interactive_variant(path):
    """The scene's text with mode: interactive in its block `solver:` map, Newton's keys dropped,
    relative mesh files made absolute (the copy lives elsewhere); None if it is not implicit Euler
    or is interactive already."""
    spec = yaml.safe_load(open(path))
    solver = spec.get("solver") or {}
    if solver.get("kind") != "implicit_euler" or solver.get("mode") == "interactive":
        return None
    out, in_solver = [], False
    for line in open(path).read().splitlines():
        if re.match(r"^solver:\s*$", line):
            in_solver = True
            out.append(line)
            out.append("  mode: interactive")
            continue
        if in_solver and not line.startswith(" "):
            in_solver = False
        if in_solver and re.match(r"^\s+(max_iterations|tolerance):", line):
            continue
        out.append(line)
    if not any(l.strip() == "mode: interactive" for l in out):
        raise SystemExit(f"{path}: its solver is not a block map; write the interactive variant by hand")
    here = os.path.dirname(path)
    text = "\n".join(out) + "\n"
    return re.sub(r"file: ([^\s,}]+)", lambda m: "file: " + (m.group(1) if os.path.isabs(m.group(1))
                  else os.path.join(here, m.group(1))), text)

def run(scene, name):
    out = os.path.join(tmp, name)
    print(f"running {name} ...", file=sys.stderr)
    status = subprocess.run([cli, "run", scene, "-o", out, "--no-vtk"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL).returncode
    path = os.path.join(out, "summary.json")
    if status != 0 or not os.path.exists(path):
        return None, status
    return json.load(open(path)), 0

def probe_error(a, b):
    worst = largest = 0.0
    for name, p in a["probes"].items():
        for x, y in zip(p["history"]["displacement"], b["probes"][name]["history"]["displacement"]):
            worst = max(worst, max(abs(u - v) for u, v in zip(x, y)))
            largest = max(largest, max(abs(u) for u in x))
    return worst / largest if largest > 0 else float("nan")

def rate(s):
    ms = s["timing"]["step_ms_mean"]
    return f"{ms:.1f} | {1000.0 / ms:.0f}" if ms > 0 else "- | -"

scenes = [os.path.join(root, "examples", f) for f in sorted(os.listdir(os.path.join(root, "examples"))) if f.endswith(".yaml")]
scenes += [os.path.join(root, "bench", "scenes", f) for f in sorted(os.listdir(os.path.join(root, "bench", "scenes")))
           if f.endswith(".yaml")]
print("| scene | DOF | solver as written | ms a step | steps a second | interactive: ms a step | steps a second "
      "| factorisations | CG iterations a step | probe error against as written |")
print("|---|---|---|---|---|---|---|---|---|---|")
for scene in scenes:
    name = os.path.relpath(scene, root)[:-5]
    flat = name.replace("/", "_")
    written, status = run(scene, flat)
    if written is None:
        print(f"| {name} | failed (exit {status}) |||||||||")
        continue
    sv = written["solver"]
    kind = sv["kind"].replace("_", " ") + (", " + sv.get("mode", "converged") if sv["kind"] != "static" else "")
    row = f"| {name} | {written['dofs']} | {kind}, {sv['linear_solver']} | {rate(written)} "
    variant = interactive_variant(scene)
    if variant is None:
        print(row + "| - | - | - | - | - |")
        continue
    variant_path = os.path.join(tmp, flat + "_interactive.yaml")
    open(variant_path, "w").write(variant)
    fast, status = run(variant_path, flat + "_interactive")
    if fast is None:
        print(row + f"| failed (exit {status}) |||||")
        continue
    fs = fast["solver"]
    steps = max(fs["steps"], 1)
    print(row + f"| {rate(fast)} | {fs['factorizations']} of {steps} | {fs['linear_iterations'] / steps:.1f} "
          f"| {probe_error(written, fast):.2e} |")
PY
