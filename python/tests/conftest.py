"""Shared helpers of the Python module's tests: where the sources, examples and CLI are."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("FASCIA_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE_DIR / "examples"
CLI = os.environ.get("FASCIA_CLI", "fascia")


def run_cli(scene, out_dir):
    """`fascia run scene -o out_dir`; returns the exit code."""
    return subprocess.run([CLI, "run", str(scene), "-o", str(out_dir)], capture_output=True, text=True).returncode


def example_scenes():
    return sorted(p.stem for p in EXAMPLES.glob("*.yaml"))


def beam_scene(**overrides):
    """A steel beam 2 x 0.2 x 0.2 m clamped at x = 0, 9 x 3 x 3 trilinear frames, no gravity."""
    scene = {
        "bodies": [{
            "name": "beam",
            "geometry": {"box": {"min": [0, -0.1, -0.1], "max": [2, 0.1, 0.1]}},
            "frames": {"grid": [9, 3, 3]},
            "integration": {"per_cell": 2},
            "shape_function": "trilinear",
            "material": {"law": "stvk", "young": 1.0e7, "poisson": 0.3},
            "mass": 80.0,
        }],
        "constraints": [{"body": "beam", "region": {"box": {"min": [-0.001, -1, -1], "max": [0.001, 1, 1]}}, "fix": "all"}],
        "solver": {"kind": "static", "tolerance": 1.0e-11},
        "probes": [{"name": "tip", "body": "beam", "point": [2, 0, 0]}],
    }
    scene.update(overrides)
    return scene


@pytest.fixture
def beam():
    return beam_scene()
