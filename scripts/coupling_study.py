#!/usr/bin/env python3
"""The coupling study of docs/validation.md ("Coupling"): organ / tissue / organ stacks pulled
along z with free sides, against their exact answers, through `fascia run`.

    python3 scripts/coupling_study.py [--fascia build/release/apps/fascia/fascia] [--quick]

Prints one line per case: the coupling, the organ elements, the tissue's frame radius, the
penalty factor, the force on the pulled face, the exact force and the relative error, the largest
lateral reaction, the Newton iterations and the wall time. Exact answers: one material, a
homogeneous uniaxial state (E A strain); three materials with nu = 0, springs in series.
"""
import argparse
import json
import pathlib
import subprocess
import tempfile
import time

PULL = 1.5e-3  # m, over the stack's 1.5 m


def stack_yaml(element, organ_e, tissue_e, nu, radius, coupling, extra=""):
    organ = f"{{young: {organ_e}, poisson: {nu}}}"
    lines = [
        "bodies:",
        f"  - {{name: lower, model: {element}, geometry: {{box: {{min: [0, 0, 0], max: [1, 1, 0.5]}}}}, mesh: {{grid: [4, 4, 2]}}, material: {organ}, density: 1000}}",
        f"  - {{name: upper, model: {element}, geometry: {{box: {{min: [0, 0, 1.0], max: [1, 1, 1.5]}}}}, mesh: {{grid: [4, 4, 2]}}, material: {organ}, density: 1000}}",
        "  - name: tissue",
        "    model: tissue",
        "    region: {box: {min: [0, 0, 0.5], max: [1, 1, 1.0]}}",
        f"    frames: {{poisson_radius: {radius}, seed: 7}}",
        f"    material: {{young: {tissue_e}, poisson: {nu}}}",
        "    density: 1000",
        f"    coupling: {coupling}",
    ]
    lines += ["    " + e for e in extra.split(";") if e]
    lines += [
        "constraints:",
        "  - {body: lower, region: {box: {min: [-1, -1, -0.001], max: [2, 2, 0.001]}}, fix: [z]}",
    ]
    for body in ("lower", "upper"):
        lines.append(f"  - {{body: {body}, region: {{box: {{min: [-0.001, -1, -1], max: [0.001, 2, 2]}}}}, fix: [x]}}")
        lines.append(f"  - {{body: {body}, region: {{box: {{min: [-1, -0.001, -1], max: [2, 0.001, 2]}}}}, fix: [y]}}")
    lines.append(f"  - {{body: upper, region: {{box: {{min: [-1, -1, 1.499], max: [2, 2, 1.501]}}}}, translate: [0, 0, {PULL}], dofs: [z]}}")
    lines.append("solver: {kind: static}")
    return "\n".join(lines) + "\n"


def run(fascia, text, work):
    scene = work / "stack.yaml"
    scene.write_text(text)
    out = work / "out"
    started = time.perf_counter()
    subprocess.run([fascia, "run", str(scene), "-o", str(out), "--no-vtk"], capture_output=True, text=True)
    wall = time.perf_counter() - started
    s = json.loads((out / "summary.json").read_text())
    reactions = [c["reaction_force"] for c in s["constraints"]]
    lateral = max(max(abs(v) for v in r) for r in reactions[1:-1])
    return reactions[-1][2], lateral, s["solver"]["newton_iterations"], s["solver"]["converged"], wall


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fascia", default="build/release/apps/fascia/fascia")
    p.add_argument("--quick", action="store_true", help="the default radius only")
    a = p.parse_args()
    radii = [0.2] if a.quick else [0.2, 0.12, 0.08]
    cases = []
    for r in radii:
        for coupling in ("shared_frames", "penalty"):
            cases.append(("fem_hex", 1e4, 1e4, 0.3, r, coupling, ""))
    cases.append(("fem_tet", 1e4, 1e4, 0.0, 0.2, "shared_frames", ""))
    cases.append(("fem_tet", 1e4, 1e4, 0.0, 0.2, "penalty", ""))
    cases.append(("fem_tet", 1e4, 2e3, 0.0, 0.2, "penalty", ""))
    cases.append(("fem_hex", 1e4, 2e3, 0.0, 0.12, "penalty", ""))
    for kappa in (10, 100, 1000, 10000):
        cases.append(("fem_hex", 1e4, 1e4, 0.3, 0.2, "penalty", f"penalty_factor: {kappa}"))
    for gauge in ("1.0e-7", "1.0e-5", "1.0e-3"):
        cases.append(("fem_hex", 1e4, 1e4, 0.3, 0.2, "penalty", f"gauge_stabilization: {gauge}"))
    print("| coupling | organs | tissue E | nu | r (m) | extra | force (N) | exact (N) | error | lateral (N) | Newton | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp)
        for element, eo, et, nu, r, coupling, extra in cases:
            exact = PULL / (0.5 / eo + 0.5 / et + 0.5 / eo)
            force, lateral, newton, converged, wall = run(a.fascia, stack_yaml(element, eo, et, nu, r, coupling, extra), work)
            flag = "" if converged else " (not converged)"
            print(f"| {coupling} | {element} | {et:g} | {nu} | {r} | {extra or '-'} | {force:.4f}{flag} | {exact:.4f} | "
                  f"{force / exact - 1:+.2e} | {lateral:.1e} | {newton} | {wall:.1f} |", flush=True)


if __name__ == "__main__":
    main()
