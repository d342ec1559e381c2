#!/usr/bin/env python3
"""Measures the acceptance figures of the core engine (docs/validation.md) with the fascia CLI.

Usage: scripts/validate_core.py [--fascia build/release/apps/fascia/fascia] [--quick] > table.md

Each case writes a scene to a temporary folder, runs `fascia run --no-vtk` and reads summary.json.
Standard library only (no numpy), so it runs with any python3.
"""
import argparse
import json
import math
import os
import subprocess
import tempfile
import time

CANTILEVER = """gravity: [0, 0, -9.81]
bodies:
  - name: beam
    model: frames
    geometry: {{box: {{min: [0, -0.25, -0.25], max: [16, 0.25, 0.25]}}}}
    frames: {{grid: [{nx}, {ny}, {nz}]}}
    integration: {{per_cell: 2}}
    shape_function: {shape}
    material: {{law: stvk, young: 200.0e9, poisson: {nu}}}
    mass: 31200
constraints:
  - {{body: beam, region: {{box: {{min: [-0.001, -1, -1], max: [0.001, 1, 1]}}}}, fix: all}}
solver: {{kind: static, load_steps: 1, tolerance: 1.0e-10, linear_solver: {solver}}}
probes:
  - {{name: tip, body: beam, point: [16, 0, 0]}}
"""

FIGURE8 = """gravity: [0, 0, -9.81]
bodies:
  - name: beam
    geometry: {{box: {{min: [0, -0.5, -0.5], max: [16, 0.5, 0.5]}}}}
    frames: {{grid: [{nx}, {ny}, {nz}]}}
    integration: {{per_cell: 2}}
    shape_function: {shape}
    material: {{law: stvk, young: 40000, poisson: 0.3}}
    mass: 5
constraints:
  - {{body: beam, region: {{box: {{min: [-0.001, -1, -1], max: [0.001, 1, 1]}}}}, fix: all}}
solver: {{kind: static, load_steps: 20, tolerance: 1.0e-10, max_iterations: 30}}
probes:
  - {{name: tip, body: beam, point: [16, 0, 0]}}
"""


def run(fascia, text, name):
    with tempfile.TemporaryDirectory() as tmp:
        scene = os.path.join(tmp, name + ".yaml")
        with open(scene, "w") as f:
            f.write(text)
        out = os.path.join(tmp, "out")
        started = time.time()
        proc = subprocess.run([fascia, "run", scene, "-o", out, "--no-vtk"], capture_output=True, text=True)
        wall = time.time() - started
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        summary["exit_code"] = proc.returncode
        summary["wall"] = wall
        return summary


def cantilever_table(fascia, quick):
    ref = 0.1502
    print("### Figures 6-7 cantilever: tip deflection against the section's frames (length 25 frames)\n")
    print("| frames | DOF | integration points | tip deflection (m) | error vs 0.1502 m | Newton iterations | wall (s) |")
    print("|---|---|---|---|---|---|---|")
    sections = [3, 5, 7] if quick else [3, 5, 7, 9]
    for n in sections:
        s = run(fascia, CANTILEVER.format(nx=25, ny=n, nz=n, shape="trilinear", nu=0.3, solver="ldlt"), "c")
        z = -s["probes"]["tip"]["displacement"][2]
        b = s["bodies"]["beam"]
        print(f"| 25 x {n} x {n} | {b['dofs']} | {b['integration_points']} | {z:.5f} | {100 * (z - ref) / ref:+.2f} % "
              f"| {s['solver']['newton_iterations']} | {s['wall']:.1f} |")
    print()
    print("### Figures 6-7 cantilever: tip deflection against the length's frames (section 5 x 5)\n")
    print("| frames | DOF | tip deflection (m) | error vs 0.1502 m |")
    print("|---|---|---|---|")
    for n in ([9, 17, 25] if quick else [9, 13, 17, 25, 33]):
        s = run(fascia, CANTILEVER.format(nx=n, ny=5, nz=5, shape="trilinear", nu=0.3, solver="ldlt"), "c")
        z = -s["probes"]["tip"]["displacement"][2]
        print(f"| {n} x 5 x 5 | {s['bodies']['beam']['dofs']} | {z:.5f} | {100 * (z - ref) / ref:+.2f} % |")
    print()
    print("### Poisson stiffening (SPEC 6b item 3): the same beam with nu = 0 against Timoshenko\n")
    # Timoshenko with nu = 0: E-B plus shear, kappa = 5/6, G = E / 2.
    E, b, L, m, g = 200e9, 0.5, 16.0, 31200.0, 9.81
    q = m * g / L
    I = b ** 4 / 12
    timo = q * L ** 4 / (8 * E * I) + q * L ** 2 / (2 * (5 / 6) * (E / 2) * b * b)
    s = run(fascia, CANTILEVER.format(nx=25, ny=5, nz=5, shape="trilinear", nu=0.0, solver="ldlt"), "c")
    z = -s["probes"]["tip"]["displacement"][2]
    print(f"25 x 5 x 5, nu = 0: tip {z:.5f} m, Timoshenko {timo:.5f} m, error {100 * (z - timo) / timo:+.2f} %\n")


def solver_agreement(fascia):
    print("### Direct and CG solvers give the same probe displacement (25 x 5 x 5 beam)\n")
    print("| linear solver | tip displacement z (m) | Newton iterations | wall (s) |")
    print("|---|---|---|---|")
    zs = {}
    for solver in ["ldlt", "cg"]:
        s = run(fascia, CANTILEVER.format(nx=25, ny=5, nz=5, shape="trilinear", nu=0.3, solver=solver), "c")
        zs[solver] = s["probes"]["tip"]["displacement"][2]
        print(f"| {solver} | {zs[solver]:.12f} | {s['solver']['newton_iterations']} | {s['wall']:.1f} |")
    print(f"\nrelative difference: {abs(zs['ldlt'] - zs['cg']) / abs(zs['ldlt']):.2e}\n")


def figure8_table(fascia, quick):
    print("### Figure 8 beam (16 x 1 x 1 m, 5 kg, E = 40 kPa, own weight): large deflection, 20 load steps\n")
    print("| shape | frames | DOF | tip displacement x (m) | tip displacement z (m) | converged | Newton iterations | wall (s) |")
    print("|---|---|---|---|---|---|---|---|")
    grids = [(9, 2, 2), (13, 3, 3), (21, 3, 3)] if quick else [(9, 2, 2), (13, 3, 3), (21, 3, 3), (29, 4, 4), (41, 5, 5)]
    for shape in ["trilinear", "linear"]:
        for nx, ny, nz in grids:
            s = run(fascia, FIGURE8.format(nx=nx, ny=ny, nz=nz, shape=shape), "f8")
            d = s["probes"]["tip"]["displacement"]
            print(f"| {shape} | {nx} x {ny} x {nz} | {s['bodies']['beam']['dofs']} | {d[0]:.4f} | {d[2]:.4f} | "
                  f"{s['solver']['converged']} | {s['solver']['newton_iterations']} | {s['wall']:.1f} |")
    print()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--fascia", default="build/release/apps/fascia/fascia")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--only", default="all")
    a = parser.parse_args()
    if a.only in ("all", "cantilever"):
        cantilever_table(a.fascia, a.quick)
    if a.only in ("all", "solvers"):
        solver_agreement(a.fascia)
    if a.only in ("all", "figure8"):
        figure8_table(a.fascia, a.quick)


if __name__ == "__main__":
    main()
