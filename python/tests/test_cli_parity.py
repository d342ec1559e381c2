"""The module gives the numbers of the CLI: every example run both ways, summary.json compared
entry by entry to 1e-12 relative (timings aside)."""

import json
import math

import pytest

import fascia
from conftest import EXAMPLES, example_scenes, run_cli

RELATIVE = 1e-12
SKIPPED_KEYS = {"timing"}


def numbers_match(a, b, path, scale=None):
    """Asserts that two JSON trees hold the same keys, strings and numbers; numbers to RELATIVE
    times the largest magnitude of their array (a zero residual next to 1e3 ones is a round-off
    zero, not a relative quantity)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), f"{path}: keys {sorted(a)} != {sorted(b)}"
        for k in a:
            if k not in SKIPPED_KEYS:
                numbers_match(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths differ"
        flat = [abs(x) for x in a if isinstance(x, (int, float)) and not isinstance(x, bool)]
        row_scale = max(flat) if flat else None
        for k, (x, y) in enumerate(zip(a, b)):
            numbers_match(x, y, f"{path}[{k}]", row_scale)
    elif isinstance(a, bool) or a is None or isinstance(a, str):
        assert a == b, f"{path}: {a!r} != {b!r}"
    else:
        tol = RELATIVE * max(abs(a), abs(b), scale or 0.0) + 1e-300
        assert math.isfinite(a) and abs(a - b) <= tol, f"{path}: {a!r} != {b!r}"


@pytest.mark.parametrize("name", example_scenes())
def test_example_matches_the_cli(name, tmp_path):
    scene = EXAMPLES / f"{name}.yaml"
    assert run_cli(scene, tmp_path / "cli") == 0
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())

    sim = fascia.Simulation(scene)
    if cli["solver"]["kind"] == "static":
        status = sim.solve_static()
    else:
        status = sim.step(cli["solver"]["steps"])
    assert status == "converged"
    numbers_match(cli, sim.summary(), name)
