#!/usr/bin/env python3
"""Log-log plots of bench_scaling's CSV: ms per step against integration points and against
neighbours, with a slope-1 reference line. Usage: plot_scaling.py scaling.csv out.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, out):
    rows = list(csv.DictReader(open(path)))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    LABELS = {"ms": "step", "assembly": "assembly (system fill)", "force": "force + stiffness pass", "solve": "solve (60 CG)"}
    for ax, kind, x_key, label in ((axes[0], "points", "points", "integration points (72 frames, 4 neighbours)"),
                                   (axes[1], "neighbours", "neighbours", "neighbours per point (20,000 points)")):
        sel = [r for r in rows if r["kind"] == kind]
        x = [float(r[x_key]) for r in sel]
        for key, style in (("ms", "o-"), ("assembly", "s--"), ("force", "^--"), ("solve", "v--")):
            ax.loglog(x, [max(float(r[key]), 1e-4) for r in sel], style, label=LABELS[key])
        if x:
            ref = float(sel[-1]["ms"]) / x[-1]
            ax.loglog(x, [ref * v for v in x], "k:", label="slope 1")
        ax.set_xlabel(label)
        ax.set_ylabel("ms per step")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
