#!/usr/bin/env python3
"""Renders the last time step of a `fascia run` output folder (scene.pvd and its ASCII .vtu
files) to a PNG with matplotlib: body surfaces as shaded polygons, frames as dots.
Usage: render_scene.py OUTPUT_DIR picture.png [--elev 20] [--azim -60]"""
import argparse
import os
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


def array(piece, path, name=None):
    node = piece.find(path)
    for a in node.iter("DataArray"):
        if name is None or a.get("Name") == name:
            return a.text.split()
    raise ValueError(f"no DataArray {name} under {path}")


def read_vtu(path):
    piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")
    xyz = [float(v) for v in array(piece, "Points")]
    points = [xyz[i:i + 3] for i in range(0, len(xyz), 3)]
    cells = []
    node = piece.find("Cells")
    if node is not None:
        conn = [int(v) for v in array(piece, "Cells", "connectivity")]
        offsets = [int(v) for v in array(piece, "Cells", "offsets")]
        start = 0
        for end in offsets:
            cells.append(conn[start:end])
            start = end
    return points, cells


def last_step_files(folder):
    root = ET.parse(os.path.join(folder, "scene.pvd")).getroot()
    sets = root.find("Collection").findall("DataSet")
    last = max(float(d.get("timestep")) for d in sets)
    return [(d.get("name"), os.path.join(folder, d.get("file"))) for d in sets if float(d.get("timestep")) == last]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("folder")
    parser.add_argument("png")
    parser.add_argument("--elev", type=float, default=20.0)
    parser.add_argument("--azim", type=float, default=-60.0)
    args = parser.parse_args()
    fig = plt.figure(figsize=(7, 5))
    ax = fig.add_subplot(projection="3d")
    colours = ["#d98c8c", "#8cb3d9", "#a6d98c", "#d9c98c", "#c08cd9"]
    lo, hi = [1e30] * 3, [-1e30] * 3
    for k, (name, path) in enumerate(sorted(f for f in last_step_files(args.folder) if f[0].endswith("_surface"))):
        points, cells = read_vtu(path)
        polys = [[points[i] for i in c] for c in cells if len(c) >= 3]
        ax.add_collection3d(Poly3DCollection(polys, facecolor=colours[k % len(colours)], edgecolor="k",
                                             linewidth=0.2, alpha=0.55, label=name[: -len("_surface")]))
        for p in points:
            lo = [min(a, b) for a, b in zip(lo, p)]
            hi = [max(a, b) for a, b in zip(hi, p)]
    files = last_step_files(args.folder)
    with_surface = {name[: -len("_surface")] for name, path in files if name.endswith("_surface") and read_vtu(path)[1]}
    for name, path in files:
        body, _, kind = name.rpartition("_")
        if body in with_surface or kind not in ("frames", "points"):
            if kind == "frames":
                points, _ = read_vtu(path)
                ax.scatter(*zip(*points), s=4, color="k")
            continue
        # A body without a surface (a tissue filling a gap): its integration points as a cloud,
        # its frames as large dots.
        points, _ = read_vtu(path)
        if not points:
            continue
        if kind == "points":
            ax.scatter(*zip(*points), s=2, color="#5b8fd9", alpha=0.35, depthshade=False)
        else:
            ax.scatter(*zip(*points), s=26, color="#1f4e9c", depthshade=False, label=body + " frames")
    span = max(h - l for l, h in zip(lo, hi))
    centre = [(l + h) / 2 for l, h in zip(lo, hi)]
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - span / 2, c + span / 2)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(args.elev, args.azim)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)


if __name__ == "__main__":
    main()
