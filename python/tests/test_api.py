"""The module's interface: scenes from files and dicts, errors, arrays (dtypes and shapes),
time, reset, and the summary's energies."""

import math

import numpy as np
import pytest

import fascia
from conftest import EXAMPLES, beam_scene


def test_a_dict_scene_runs_and_its_summary_has_the_probes(beam):
    sim = fascia.Simulation(beam)
    assert sim.bodies == ["beam"]
    assert sim.status == "running"
    assert sim.solve_static() == "converged"
    s = sim.summary()
    assert s["status"] == "converged"
    assert set(s["probes"]) == {"tip"}
    # No load, no gravity: the rest state is the equilibrium.
    assert np.allclose(s["probes"]["tip"]["displacement"], 0.0, atol=1e-14)


def test_a_bad_key_in_a_dict_raises_scene_error_with_its_key_path():
    scene = beam_scene()
    scene["bodies"][0]["material"]["poisson"] = 0.5
    with pytest.raises(fascia.SceneError) as e:
        fascia.Simulation(scene)
    message = str(e.value)
    assert message.startswith("<scene dict>:"), message
    assert "bodies[0].material.poisson" in message, message


def test_an_unknown_key_in_a_file_names_file_line_and_key(tmp_path):
    path = tmp_path / "bad.yaml"
    text = (EXAMPLES / "cantilever.yaml").read_text().replace("mass: 31200", "mass: 31200\n    colour: red")
    path.write_text(text)
    with pytest.raises(fascia.SceneError) as e:
        fascia.Simulation(path)
    message = str(e.value)
    line = next(k for k, l in enumerate(text.splitlines(), 1) if "colour" in l)
    assert f"bad.yaml:{line}:" in message and "colour" in message, message


def test_a_missing_file_and_a_wrong_type_are_errors(tmp_path):
    with pytest.raises(fascia.SceneError):
        fascia.Simulation(tmp_path / "none.yaml")
    with pytest.raises(TypeError):
        fascia.Simulation(3)


def test_arrays_have_their_dtypes_and_shapes_and_are_copies(beam):
    sim = fascia.Simulation(beam)
    x = sim.positions("beam")
    assert x.dtype == np.float64 and x.shape == (81, 3)
    r = sim.rotations("beam")
    assert r.shape == (81, 3, 3)
    assert np.allclose(r, np.eye(3))
    surf = sim.surface("beam")
    n = surf["points"].shape[0]
    assert surf["triangles"].dtype == np.int32 and surf["triangles"].shape[1] == 3
    assert surf["triangles"].min() >= 0 and surf["triangles"].max() < n
    assert surf["rest_points"].shape == (n, 3) and surf["displacement"].shape == (n, 3)
    assert surf["von_mises"].shape == (n,)
    pts = sim.integration_points("beam")
    m = pts["points"].shape[0]
    assert pts["green_strain"].shape == (m, 3, 3) and pts["pk2_stress"].shape == (m, 3, 3)
    assert pts["volume"].shape == (m,)
    assert math.isclose(pts["volume"].sum(), 2 * 0.2 * 0.2, rel_tol=1e-12)
    x[:] = 0.0  # a copy: the simulation does not see it
    assert sim.positions("beam")[-1, 0] == pytest.approx(2.0)
    with pytest.raises(KeyError):
        sim.positions("liver")


def test_a_uniform_stretch_gives_its_exact_strain_and_stress():
    # An StVK hex block pulled along x with free sides (symmetry planes held): the homogeneous
    # state E_xx = e + e^2 / 2, E_yy = E_zz = -nu E_xx, S_xx = Y E_xx, S_yy = S_zz = 0.
    e, young, nu = 0.02, 1.0e4, 0.3

    def plane(axis, at):  # the nodes on the plane x_axis = at
        low, high = [-1.0] * 3, [2.0] * 3
        low[axis], high[axis] = at - 1e-6, at + 1e-6
        return {"box": {"min": low, "max": high}}

    scene = {
        "bodies": [{"name": "block", "model": "fem_hex", "formulation": "stvk",
                    "geometry": {"box": {"min": [0, 0, 0], "max": [1, 0.5, 0.5]}}, "mesh": {"grid": [4, 2, 2]},
                    "material": {"law": "stvk", "young": young, "poisson": nu}, "mass": 1.0}],
        "constraints": [
            {"body": "block", "region": plane(0, 0.0), "fix": ["x"]},
            {"body": "block", "region": plane(1, 0.0), "fix": ["y"]},
            {"body": "block", "region": plane(2, 0.0), "fix": ["z"]},
            {"body": "block", "region": plane(0, 1.0), "translate": [e, 0, 0], "dofs": ["x"]},
        ],
        "solver": {"kind": "static", "tolerance": 1e-12},
    }
    sim = fascia.Simulation(scene)
    assert sim.solve_static() == "converged"
    pts = sim.integration_points("block")
    exx = e + 0.5 * e * e
    strain = np.diag([exx, -nu * exx, -nu * exx])
    assert np.allclose(pts["green_strain"], strain, rtol=0, atol=1e-9)
    assert np.allclose(pts["pk2_stress"], np.diag([young * exx, 0, 0]), rtol=0, atol=1e-9 * young)


def test_time_advances_by_dt_and_reset_returns_to_rest():
    scene = beam_scene(gravity=[0, 0, -9.81], solver={"kind": "implicit_euler", "dt": 0.01, "steps": 5})
    sim = fascia.Simulation(scene)
    rest = sim.positions("beam")
    assert sim.step(3) == "converged"
    assert sim.time == pytest.approx(0.03) and sim.steps_done == 3
    assert sim.positions("beam")[-1, 2] < rest[-1, 2]
    sim.reset()
    assert sim.time == 0.0 and sim.steps_done == 0
    assert np.array_equal(sim.positions("beam"), rest)
    with pytest.raises(ValueError):
        sim.step(-1)


def test_step_on_a_static_scene_says_to_solve_it(beam):
    with pytest.raises(ValueError, match="solve_static"):
        fascia.Simulation(beam).step()


def test_the_reported_energies_add_up_to_the_total(beam):
    scene = beam_scene(loads=[{"body": "beam", "point": [2, 0, 0], "force": [0, 0, -200]}])
    sim = fascia.Simulation(scene)
    sim.solve_static()
    energy = sim.summary()["energy"]
    terms = energy["terms"]
    assert sum(t["energy"] for t in terms) == pytest.approx(energy["total_potential"], rel=1e-12)
    assert energy["elastic"] > 0 and energy["external"] < 0
    # At equilibrium under a dead load, the elastic energy is minus half the load's potential.
    assert energy["elastic"] == pytest.approx(-0.5 * energy["external"], rel=2e-2)
