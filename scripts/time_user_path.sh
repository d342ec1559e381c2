#!/usr/bin/env bash
# What a user gets (docs/performance.md): every examples/*.yaml and bench/scenes/*.yaml run by the
# Release CLI as written and, for implicit-Euler scenes, in two more configurations made from it:
#   interactive: the solver keys that pick a method (mode, max_iterations, tolerance,
#                linear_solver, linear_tolerance, linear_max_iterations, preconditioner,
#                geometric_stiffness) dropped and `mode: interactive` added: its defaults alone;
#   converged:   the same keys dropped and `tolerance: 1.0e-8` added: Newton to 1e-8 at every
#                step with the default direct solver (cholmod), the reference of the accuracy columns.
# Prints a markdown table: the solver's mean ms a step (summary.json timing.step_ms_mean) and
# steps a second, the interactive run's factorisations and CG iterations a step, and the accuracy
# of the as-written and interactive runs against the converged one: the largest difference of
# any probe's displacement over the whole history, relative to the largest probe displacement.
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

METHOD_KEYS = ("mode", "max_iterations", "tolerance", "linear_solver", "linear_tolerance", "linear_max_iterations",
               "preconditioner", "geometric_stiffness")

def variant(path, added):
    """The scene's text with its block `solver:` map's method keys replaced by `added`, relative
    mesh files made absolute (the copy lives elsewhere); None unless it is implicit Euler."""
    spec = yaml.safe_load(open(path))
    if (spec.get("solver") or {}).get("kind") != "implicit_euler":
        return None
    out, in_solver, found = [], False, False
    for line in open(path).read().splitlines():
        if re.match(r"^solver:\s*$", line):
            in_solver = found = True
            out.append(line)
            out.append("  " + added)
            continue
        if in_solver and not line.startswith(" "):
            in_solver = False
        if in_solver and re.match(r"^\s+(" + "|".join(METHOD_KEYS) + "):", line):
            continue
        out.append(line)
    if not found:
        raise SystemExit(f"{path}: its solver is not a block map; write the variants by hand")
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

def run_variant(scene, flat, suffix, added):
    text = variant(scene, added)
    path = os.path.join(tmp, f"{flat}_{suffix}.yaml")
    open(path, "w").write(text)
    return run(path, f"{flat}_{suffix}")

scenes = [os.path.join(root, "examples", f) for f in sorted(os.listdir(os.path.join(root, "examples"))) if f.endswith(".yaml")]
scenes += [os.path.join(root, "bench", "scenes", f) for f in sorted(os.listdir(os.path.join(root, "bench", "scenes")))
           if f.endswith(".yaml")]
print("| scene | DOF | solver as written | ms a step | steps a second | error | interactive: ms a step "
      "| steps a second | factorisations | CG iterations a step | error | converged: ms a step |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for scene in scenes:
    name = os.path.relpath(scene, root)[:-5]
    flat = name.replace("/", "_")
    spec = yaml.safe_load(open(scene))
    written, status = run(scene, flat)
    if written is None:
        print(f"| {name} | failed (exit {status}) ||||||||||")
        continue
    sv = written["solver"]
    how = sv["kind"].replace("_", " ")
    if sv["kind"] != "static":
        linearised = (spec["solver"].get("max_iterations") == 1) or sv.get("mode") == "interactive"
        how += ", " + (sv["mode"] if sv.get("mode") == "interactive" else "linearised" if linearised else "Newton")
    row = f"| {name} | {written['dofs']} | {how}, {sv['linear_solver']} | {rate(written)} "
    if variant(scene, "") is None:
        print(row + "| - | - | - | - | - | - | - |")
        continue
    converged, cstatus = run_variant(scene, flat, "converged", "tolerance: 1.0e-8")
    fast, fstatus = run_variant(scene, flat, "interactive", "mode: interactive")
    error = lambda s: f"{probe_error(converged, s):.1e}" if converged else "-"
    row += f"| {error(written)} "
    if fast is None:
        row += f"| failed (exit {fstatus}) | | | | "
    else:
        fs = fast["solver"]
        steps = max(fs["steps"], 1)
        row += (f"| {rate(fast)} | {fs['factorizations']} of {steps} | {fs['linear_iterations'] / steps:.1f} "
                f"| {error(fast)} ")
    row += f"| {converged['timing']['step_ms_mean']:.1f} |" if converged else f"| failed (exit {cstatus}) |"
    print(row)
PY
