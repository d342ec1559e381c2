"""The liver ligament (examples/liver_ligament.yaml) in the interactive configuration and as a
plain linearised step, against Newton converged at every step: the fast path must follow the
converged motion, and a linearised run that blows up must say so instead of finishing."""

import re

import numpy as np
import pytest

import fascia
from conftest import EXAMPLES

LIVER = EXAMPLES / "liver_ligament.yaml"


def liver_variant(tmp_path, solver_lines):
    """The liver scene with its Newton keys replaced by `solver_lines`, mesh paths made absolute."""
    text = LIVER.read_text()
    text = re.sub(r"file: meshes/", f"file: {EXAMPLES}/meshes/", text)
    text = re.sub(r"\n  tolerance: [^\n]*\n  max_iterations: [^\n]*\n", "\n" + solver_lines, text)
    assert solver_lines in text
    path = tmp_path / "liver_variant.yaml"
    path.write_text(text)
    return path


def probe_histories(sim):
    return {name: np.array(p["history"]["displacement"]) for name, p in sim.summary()["probes"].items()}


@pytest.fixture(scope="module")
def newton():
    sim = fascia.Simulation(LIVER)
    assert sim.step(50) == "converged"
    return probe_histories(sim)


def test_the_interactive_liver_follows_the_converged_motion(tmp_path, newton):
    sim = fascia.Simulation(liver_variant(tmp_path, "  mode: interactive\n"))
    assert sim.step(50) == "converged"
    fast = probe_histories(sim)
    largest = max(np.abs(h).max() for h in newton.values())
    worst = max(np.abs(fast[name] - newton[name]).max() for name in newton)
    # Measured 0.86 % (docs/performance.md, "What a user gets"): the linearised step's own error.
    assert worst < 0.02 * largest, (worst, largest)
    solver = sim.summary()["solver"]
    assert solver["mode"] == "interactive"
    assert solver["linear_solver"] == "ldlt_reused"


def test_a_linearised_liver_either_follows_newton_or_stops_with_a_message(tmp_path, newton):
    # max_iterations: 1 with the default symmetric geometric stiffness: the Hessian of the tie turning
    # with its frames goes indefinite and the linearised steps ran away (elastic energy 1.9e9 J,
    # the apex 0.64 m off) while the run reported success. Now the run stops, or stays right.
    sim = fascia.Simulation(liver_variant(tmp_path, "  max_iterations: 1\n"))
    status = sim.step(50)
    summary = sim.summary()
    if status == "converged":
        largest = max(np.abs(h).max() for h in newton.values())
        worst = max(np.abs(h - newton[name]).max() for name, h in probe_histories(sim).items())
        assert worst < 0.05 * largest, (worst, largest)
    else:
        assert "run away" in summary["solver"]["message"], summary["solver"]["message"]
        assert summary["solver"]["steps"] < 50
