"""A parameter sweep from Python: cantilevers of length L = 2 to 12 m (square section 0.5 m,
steel, a tip load of 1 kN) against Euler-Bernoulli's tip deflection F L^3 / (3 E I).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/cantilever_sweep.py [out.png]

Prints a table and plots deflection and ratio against slenderness (matplotlib). Short beams sag
more than Euler-Bernoulli says (shear, which beam theory leaves out: +2.6 % at L/h = 4); from
L/h = 8 on Fascia is within 0.5 % of it (measured: 0.4 to 0.5 % stiffer, the frames' discretisation
with two grid cells per section height).
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import fascia  # noqa: E402

E, NU, H, F = 200.0e9, 0.3, 0.5, 1.0e3


def cantilever(length):
    cells = max(4, round(2 * length / H))  # two grid cells per section height
    return {
        "bodies": [{
            "name": "beam",
            "geometry": {"box": {"min": [0, -H / 2, -H / 2], "max": [length, H / 2, H / 2]}},
            "frames": {"grid": [cells + 1, 3, 3]},
            "integration": {"per_cell": 2},
            "shape_function": "trilinear",
            "material": {"law": "stvk", "young": E, "poisson": NU},
            "mass": 1.0,
        }],
        "constraints": [{"body": "beam", "region": {"box": {"min": [-1e-3, -1, -1], "max": [1e-3, 1, 1]}},
                         "fix": "all"}],
        "loads": [{"body": "beam", "point": [length, 0, 0], "force": [0, 0, -F]}],
        "solver": {"kind": "static", "tolerance": 1e-10},
        "probes": [{"name": "tip", "body": "beam", "point": [length, 0, 0]}],
    }


def euler_bernoulli(length):
    return F * length**3 / (3 * E * H**4 / 12)


def main():
    lengths = [2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 12.0]
    fascia_tip, beam_theory = [], []
    print(f"{'L (m)':>6} {'L/h':>5} {'fascia (mm)':>12} {'E-B (mm)':>10} {'ratio':>7}")
    for length in lengths:
        sim = fascia.Simulation(cantilever(length))
        if sim.solve_static() != "converged":
            raise SystemExit(f"L = {length}: {sim.summary()['solver'].get('message')}")
        w = -sim.summary()["probes"]["tip"]["displacement"][2]
        fascia_tip.append(w)
        beam_theory.append(euler_bernoulli(length))
        print(f"{length:6.1f} {length / H:5.0f} {1e3 * w:12.5f} {1e3 * beam_theory[-1]:10.5f} {w / beam_theory[-1]:7.4f}")

    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.loglog(lengths, [1e3 * w for w in fascia_tip], "o-", label="Fascia")
    a.loglog(lengths, [1e3 * w for w in beam_theory], "k--", label="Euler-Bernoulli")
    a.set(xlabel="length L (m)", ylabel="tip deflection (mm)", title="Cantilever, 1 kN at the tip")
    a.legend()
    b.plot([length / H for length in lengths], [w / eb for w, eb in zip(fascia_tip, beam_theory)], "o-")
    b.axhline(1.0, color="k", ls="--")
    b.set(xlabel="slenderness L / h", ylabel="Fascia / Euler-Bernoulli", title="Ratio to beam theory")
    fig.tight_layout()
    out = sys.argv[1] if len(sys.argv) > 1 else "cantilever_sweep.png"
    fig.savefig(out, dpi=100)
    print("wrote", out)


if __name__ == "__main__":
    main()
