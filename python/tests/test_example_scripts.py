"""The scripts of examples/python run, and the sweep's answer is beam theory's for slender beams."""

import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR

SCRIPTS = SOURCE_DIR / "examples" / "python"


def run(script, *args):
    result = subprocess.run([sys.executable, str(SCRIPTS / script), *args], capture_output=True, text=True,
                            env=dict(os.environ, MPLBACKEND="Agg"), timeout=900)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_the_cantilever_sweep_meets_euler_bernoulli_for_slender_beams(tmp_path):
    out = run("cantilever_sweep.py", str(tmp_path / "sweep.png"))
    assert (tmp_path / "sweep.png").stat().st_size > 10000
    rows = [line.split() for line in out.splitlines() if re.match(r"^\s*\d+\.\d\s", line)]
    ratios = {float(r[1]): float(r[4]) for r in rows}
    assert len(ratios) == 7
    # Shear, which Euler-Bernoulli leaves out, softens the short beams (Timoshenko adds
    # 3 E I / (kappa G A L^2) = 0.78 (h / L)^2, 4.9 % at L / h = 4, of which the frames' own
    # stiffness takes some); the slender ones meet beam theory within 1 % (measured: 0.4 to 0.5 %
    # stiff).
    assert ratios[4.0] > ratios[8.0] + 0.01, ratios
    for slenderness in (8.0, 12.0, 16.0, 20.0, 24.0):
        assert abs(ratios[slenderness] - 1.0) < 0.01, ratios


def test_the_liver_grab_pulls_the_point_and_lets_go():
    out = run("liver_grab.py")
    rows = [line.split() for line in out.splitlines() if re.match(r"^\s*\d+\.\d\d\s", line)]
    assert len(rows) == 20
    peak = max(float(r[2]) for r in rows)
    assert peak > 5.0, out  # mm: the point followed the target part of the way
    released = float(re.search(r"released: the point is (-?[\d.]+) mm", out).group(1))
    assert released < 0.5 * peak, out
