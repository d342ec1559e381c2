#!/usr/bin/env python3
"""CalculiX reference of examples/tissue_hanging_block.yaml: the same column as one conforming
mesh of C3D20R hexahedra (quadratic, reduced integration), three materials, NLGEOM (CalculiX's
*ELASTIC under NLGEOM is Saint Venant-Kirchhoff, the example's law).

    python3 scripts/calculix_hanging_block.py [--cells 4 8 12]

Geometry and loads as in the example: lower block z in [0, 0.5] (E = 1e7 Pa, 1000 kg/m^3), tissue
[0.5, 1] (E = 1e6 Pa, 100 kg/m^3), upper block [1, 1.5] (E = 1e7 Pa), nu = 0.3, 1 x 1 m across;
the upper block fixed (every node with z >= 1), gravity 9.81 m/s^2 along -z. Prints the
displacement of the point (0.5, 0.5, 0) (the example's probe `bottom`) for each mesh: `cells`
elements per 0.5 m along each axis. Needs `ccx` (Debian: calculix-ccx).
"""
import argparse
import pathlib
import re
import subprocess
import tempfile

LAYERS = [(0.0, 0.5, "BLOCK"), (0.5, 1.0, "TISSUE"), (1.0, 1.5, "BLOCK")]
MATERIALS = {"BLOCK": (1.0e7, 0.3, 1000.0), "TISSUE": (1.0e6, 0.3, 100.0)}


def mesh(n):
    """C3D20 nodes and elements on the column, n cells per 0.5 m (2 n across, 3 n along z)."""
    h = 0.25 / n  # the spacing of the doubled grid (corner and mid-edge nodes)
    ids = {}
    nodes = []

    def node(i, j, k):
        key = (i, j, k)
        if key not in ids:
            ids[key] = len(nodes) + 1
            nodes.append((i * h, j * h, k * h))
        return ids[key]

    elements = []
    for ez in range(3 * n):
        for ey in range(2 * n):
            for ex in range(2 * n):
                i, j, k = 2 * ex, 2 * ey, 2 * ez
                c = [(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0), (0, 0, 2), (2, 0, 2), (2, 2, 2), (0, 2, 2)]
                mid = [(1, 0, 0), (2, 1, 0), (1, 2, 0), (0, 1, 0), (1, 0, 2), (2, 1, 2), (1, 2, 2), (0, 1, 2),
                       (0, 0, 1), (2, 0, 1), (2, 2, 1), (0, 2, 1)]
                conn = [node(i + a, j + b, k + d) for a, b, d in c + mid]
                zc = (ez + 0.5) * 0.5 / n
                layer = next(name for lo, hi, name in LAYERS if lo <= zc < hi)
                elements.append((conn, layer, ez < n))
    return nodes, elements


def deck(n):
    nodes, elements = mesh(n)
    out = ["*HEADING", "hanging block reference", "*NODE"]
    out += [f"{k + 1}, {x:.12g}, {y:.12g}, {z:.12g}" for k, (x, y, z) in enumerate(nodes)]
    sets = {"LOWER": [], "TISSUE": [], "UPPER": []}
    out.append("*ELEMENT, TYPE=C3D20R, ELSET=EALL")
    for e, (conn, layer, lower) in enumerate(elements):
        out.append(f"{e + 1}, " + ", ".join(str(c) for c in conn[:15]) + ",")
        out.append(", ".join(str(c) for c in conn[15:]))
        sets["TISSUE" if layer == "TISSUE" else ("LOWER" if lower else "UPPER")].append(e + 1)
    for name, members in sets.items():
        out.append(f"*ELSET, ELSET=E{name}")
        out += [", ".join(str(m) for m in members[i:i + 12]) for i in range(0, len(members), 12)]
    fixed = [k + 1 for k, (x, y, z) in enumerate(nodes) if z >= 1.0 - 1e-9]
    out.append("*NSET, NSET=NFIX")
    out += [", ".join(str(m) for m in fixed[i:i + 12]) for i in range(0, len(fixed), 12)]
    probe = [k + 1 for k, (x, y, z) in enumerate(nodes) if abs(x - 0.5) < 1e-9 and abs(y - 0.5) < 1e-9 and abs(z) < 1e-9]
    out += ["*NSET, NSET=NPROBE", str(probe[0])]
    for name, (young, nu, rho) in MATERIALS.items():
        out += [f"*MATERIAL, NAME={name}", "*ELASTIC", f"{young}, {nu}", "*DENSITY", f"{rho}"]
    out += ["*SOLID SECTION, ELSET=ELOWER, MATERIAL=BLOCK", "*SOLID SECTION, ELSET=EUPPER, MATERIAL=BLOCK",
            "*SOLID SECTION, ELSET=ETISSUE, MATERIAL=TISSUE", "*BOUNDARY", "NFIX, 1, 3, 0.0",
            "*STEP, NLGEOM, INC=1000", "*STATIC", "0.25, 1.0", "*DLOAD", "EALL, GRAV, 9.81, 0., 0., -1.",
            "*NODE PRINT, NSET=NPROBE", "U", "*END STEP"]
    return "\n".join(out) + "\n", len(nodes)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cells", type=int, nargs="+", default=[4, 8])
    a = p.parse_args()
    print("| cells per 0.5 m | nodes | u_z at (0.5, 0.5, 0) (m) |")
    print("|---|---|---|")
    for n in a.cells:
        text, count = deck(n)
        with tempfile.TemporaryDirectory() as tmp:
            inp = pathlib.Path(tmp) / "block.inp"
            inp.write_text(text)
            subprocess.run(["ccx", "-i", "block"], cwd=tmp, capture_output=True, text=True, check=True)
            dat = (pathlib.Path(tmp) / "block.dat").read_text()
        rows = [l.split() for l in dat.splitlines() if re.match(r"^\s+\d+\s+[-\d.Ee+]+\s+[-\d.Ee+]+\s+[-\d.Ee+]+\s*$", l)]
        print(f"| {n} | {count} | {float(rows[-1][3]):.6e} |", flush=True)


if __name__ == "__main__":
    main()
