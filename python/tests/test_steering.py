"""Steering a simulation while it runs: loads, gravity, prescribed motion, grabbing springs;
Ctrl-C, the GIL, and memory over a long run."""

import os
import signal
import threading

import numpy as np
import pytest

import fascia
from conftest import EXAMPLES, beam_scene

TIP = [2.0, 0.0, 0.0]


def tip_displacement(sim):
    return np.array(sim.summary()["probes"]["tip"]["displacement"])


def test_a_grab_at_equilibrium_equals_the_point_load_of_its_spring_force():
    # Static: the spring pulls the tip towards target; at equilibrium its force f = k (t - x)
    # must be what a point load f at the tip gives, and what the clamp carries.
    k, target = 2.0e4, np.array(TIP) + [0.0, 0.03, -0.05]
    grabbed = fascia.Simulation(beam_scene())
    grabbed.grab("beam", TIP, target=target, stiffness=k)
    assert grabbed.solve_static() == "converged"
    s = grabbed.summary()
    x = np.array(s["probes"]["tip"]["position"])
    f = k * (target - x)
    assert np.linalg.norm(x - TIP) > 1e-3  # it moved

    loaded = fascia.Simulation(beam_scene(loads=[{"body": "beam", "point": TIP, "force": f.tolist()}]))
    assert loaded.solve_static() == "converged"
    assert np.allclose(tip_displacement(loaded), s["probes"]["tip"]["displacement"], rtol=1e-6, atol=1e-10)
    reaction = np.array(s["constraints"][0]["reaction_force"])
    assert np.allclose(reaction, -f, rtol=1e-6, atol=1e-6 * np.linalg.norm(f))
    assert any(t["potential"] == "grab_springs" for t in s["energy"]["terms"])


def test_set_load_and_scale_load_change_the_answer_linearly_in_small_strain():
    sim = fascia.Simulation(beam_scene(loads=[{"body": "beam", "point": TIP, "force": [0, 0, -10]}]))
    sim.solve_static()
    u1 = tip_displacement(sim)
    sim.reset()
    sim.set_load(0, [0, 0, -20])
    sim.solve_static()
    u2 = tip_displacement(sim)
    sim.reset()
    sim.scale_load(0, 2.0)
    sim.solve_static()
    u3 = tip_displacement(sim)
    assert u2[2] == pytest.approx(2 * u1[2], rel=1e-3)  # the deflection; the shortening is quadratic
    assert np.allclose(u3, u2, rtol=1e-12)
    with pytest.raises(ValueError):
        sim.set_load(1, [0, 0, 1])


def test_gravity_and_a_moved_constraint_act_from_the_next_step():
    scene = beam_scene(solver={"kind": "implicit_euler", "dt": 0.01, "steps": 10, "rayleigh_mass": 20})
    scene["constraints"].append({"body": "beam", "region": {"box": {"min": [1.999, -1, -1], "max": [2.001, 1, 1]}},
                                 "fix": "all"})
    sim = fascia.Simulation(scene)
    sim.step(2)
    assert np.allclose(sim.positions("beam")[-1], [2, 0.1, 0.1])
    sim.move_constraint(1, [0.0, 0.0, 0.02])
    sim.step(1)
    tip = sim.positions("beam")
    assert np.allclose(tip[-1], [2, 0.1, 0.12], atol=1e-12)  # held DOF at rest + translation
    sim.set_gravity([0, 0, -9.81])
    sim.step(1)
    assert sim.status == "converged"
    with pytest.raises(ValueError):
        sim.move_constraint(5, [0, 0, 0])


def test_grabbing_the_liver_moves_it_the_way_it_is_pulled_and_it_springs_back():
    sim = fascia.Simulation(EXAMPLES / "liver_ligament.yaml")
    sim.step(5)
    surf = sim.surface("liver")
    v = int(np.argmax(surf["rest_points"][:, 0]))  # the liver's right-most surface point
    rest_point, start = surf["rest_points"][v], surf["points"][v]
    pull = np.array([0.03, 0.0, 0.0])
    grab = sim.grab("liver", rest_point, target=start)
    for k in range(1, 6):
        sim.move_grab(grab, start + pull * k / 5)
        assert sim.step(2) == "converged"
    moved = sim.surface("liver")["points"][v] - start
    assert moved @ pull > 0.3 * pull @ pull, moved  # it follows the pull
    sim.release(grab)
    sim.step(20)
    back = sim.surface("liver")["points"][v] - start
    assert back @ pull < 0.5 * (moved @ pull), back  # and springs back once released


def test_the_liver_grabbed_sideways_keeps_converging():
    # A stiff grab pulled 1 cm along +x at the liver's +y side, after 10 steps: the step's Hessian
    # has negative eigenvalues, and Newton solves those iterations with the material stiffness
    # (docs/reliability.md); before, it stalled two steps after the pull.
    sim = fascia.Simulation(EXAMPLES / "liver_ligament.yaml")
    sim.step(10)
    surf = sim.surface("liver")
    v = int(np.argmax(surf["rest_points"][:, 1]))
    sim.grab("liver", surf["rest_points"][v], surf["points"][v] + [0.01, 0.0, 0.0], 200.0)
    assert sim.step(5) == "converged"
    assert sim.summary()["solver"]["material_fallbacks"] > 0
    moved = sim.surface("liver")["points"][v] - surf["points"][v]
    assert moved[0] > 0.002, moved  # it follows the pull


def test_ctrl_c_stops_a_long_static_solve():
    scene = beam_scene(loads=[{"body": "beam", "point": TIP, "force": [0, 0, -2.0e4]}],
                       solver={"kind": "static", "load_steps": 400, "tolerance": 1e-12})
    scene["bodies"][0]["frames"] = {"grid": [41, 5, 5]}
    sim = fascia.Simulation(scene)
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.solve_static()
    timer.join()
    assert sim.status == "interrupted"


def test_step_releases_the_gil():
    scene = beam_scene(gravity=[0, 0, -9.81], solver={"kind": "implicit_euler", "dt": 0.01, "steps": 10})
    scene["bodies"][0]["frames"] = {"grid": [17, 5, 5]}
    sim = fascia.Simulation(scene)
    sim.step(1)
    worker = threading.Thread(target=sim.step, args=(20,))
    count = 0
    worker.start()
    while worker.is_alive():
        count += 1
    worker.join()
    assert sim.steps_done == 21
    assert count > 10000, count  # this thread ran Python while the other stepped


def test_calls_from_another_thread_wait_for_the_step_in_progress():
    # A viewer reads the surface while a worker steps: each read sees a whole step, never half.
    scene = beam_scene(gravity=[0, 0, -9.81], solver={"kind": "implicit_euler", "dt": 0.01, "steps": 10})
    sim = fascia.Simulation(scene)
    worker = threading.Thread(target=lambda: [sim.step() for _ in range(30)])
    worker.start()
    seen = []
    while worker.is_alive():
        surf = sim.surface("beam")
        seen.append((sim.steps_done, surf["points"].shape))
    worker.join()
    assert sim.steps_done == 30
    assert all(shape == seen[0][1] for _, shape in seen)
    assert [n for n, _ in seen] == sorted(n for n, _ in seen)


def rss_kib():
    with open("/proc/self/status") as f:
        return next(int(l.split()[1]) for l in f if l.startswith("VmRSS:"))


def test_ten_thousand_steps_do_not_grow_memory():
    scene = beam_scene(gravity=[0, 0, -9.81], solver={"kind": "implicit_euler", "dt": 0.01, "steps": 100,
                                                      "rayleigh_mass": 5})
    scene["bodies"][0]["frames"] = {"grid": [5, 2, 2]}
    sim = fascia.Simulation(scene)
    for _ in range(2000):
        sim.step()
    sim.summary()
    before = rss_kib()
    for _ in range(8000):
        sim.step()
    s = sim.summary()
    after = rss_kib()
    assert sim.steps_done == 10000 and s["status"] == "converged"
    assert len(s["probes"]["tip"]["history"]["step"]) <= 1500
    assert after - before < 1024, (before, after)  # KiB
