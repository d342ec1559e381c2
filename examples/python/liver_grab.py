"""A scripted grab of the liver (examples/liver_ligament.yaml): the liver settles on its
ligament, then a spring takes its right-most surface point, pulls it 3 cm to the side and
back, and lets go. Prints the grabbed point's displacement and the spring's pull.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/liver_grab.py
"""

import pathlib

import numpy as np

import fascia

SCENE = pathlib.Path(__file__).resolve().parents[1] / "liver_ligament.yaml"


def main():
    sim = fascia.Simulation(SCENE)
    sim.step(10)  # settle a little under gravity
    surface = sim.surface("liver")
    v = int(np.argmax(surface["rest_points"][:, 0]))
    material_point, start = surface["rest_points"][v], surface["points"][v]
    stiffness = 200.0  # N/m
    grab = sim.grab("liver", material_point, target=start, stiffness=stiffness)
    path = [start + np.array([0.03 * np.sin(np.pi * k / 20), 0.0, 0.0]) for k in range(1, 21)]
    print(f"{'t (s)':>6} {'target dx (mm)':>15} {'point dx (mm)':>14} {'pull (N)':>9}")
    for target in path:
        sim.move_grab(grab, target)
        if sim.step(1) != "converged":
            raise SystemExit(sim.summary()["solver"].get("message"))
        x = sim.surface("liver")["points"][v]
        print(f"{sim.time:6.2f} {1e3 * (target - start)[0]:15.2f} {1e3 * (x - start)[0]:14.2f} "
              f"{stiffness * np.linalg.norm(target - x):9.3f}")
    sim.release(grab)
    sim.step(10)
    x = sim.surface("liver")["points"][v]
    print(f"released: the point is {1e3 * (x - start)[0]:.2f} mm from where it was grabbed (x)")


if __name__ == "__main__":
    main()
