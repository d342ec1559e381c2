#!/usr/bin/env python3
"""Runs every example scene with two builds of the fascia CLI and compares their summary.json.

Usage: scripts/compare_runs.py [--ignore KEY,KEY] OLD_FASCIA NEW_FASCIA [SCENE.yaml ...]
       scripts/compare_runs.py --files OLD.json NEW.json   (e.g. two `fascia validate` results.json)

--ignore leaves out more keys than the timings, e.g. the residuals that sit at round-off
(`--ignore residuals,worst_linear_residual,linear_iterations`) when a change moves the last bits.

For a change that must leave behaviour unchanged (a refactoring): every number of every
summary.json (probes, reactions, energies, residuals, histories), less the timings, is compared;
the script prints the largest relative difference per scene (each number relative to the largest
magnitude of the vector or history it belongs to, or to itself when alone) and exits 1 if any
exceeds 1e-9 or if a field exists in one summary only. Fields added by the new build (a new report) are listed,
not counted as differences.
"""
import json
import pathlib
import subprocess
import sys
import tempfile

TOLERANCE = 1e-9
SKIPPED = {"timing"}


def run(fascia, scene, out):
    r = subprocess.run([fascia, "run", str(scene), "-o", str(out), "--no-vtk"], capture_output=True, text=True)
    return r.returncode, json.loads((out / "summary.json").read_text())


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def compare(old, new, path, worst, missing, added, scale=None):
    """Largest difference of the numbers, each relative to `scale`: the largest magnitude of the
    list of numbers it belongs to (a vector, a history of scalars), or its own for a lone number,
    so that a component that is zero up to round-off in a large vector does not count as 100 %."""
    if isinstance(old, dict) and isinstance(new, dict):
        for k in old:
            if k in SKIPPED:
                continue
            if k not in new:
                missing.append(path + "/" + k)
            else:
                compare(old[k], new[k], path + "/" + k, worst, missing, added)
        added.extend(path + "/" + k for k in new if k not in old)
    elif isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            missing.append(f"{path} (length {len(old)} vs {len(new)})")
        numbers = [abs(x) for x in old + new if is_number(x)]
        list_scale = max(numbers) if numbers and len(numbers) == len(old) + len(new) else None
        for i, (a, b) in enumerate(zip(old, new)):
            compare(a, b, f"{path}[{i}]", worst, missing, added, list_scale)
    elif is_number(old) and is_number(new):
        d = abs(old - new) / (scale or max(abs(old), abs(new))) if old != new else 0.0
        if d > worst[0]:
            worst[0], worst[1] = d, path
    elif old != new:
        missing.append(f"{path} ({old!r} vs {new!r})")


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--ignore":
        SKIPPED.update(sys.argv[2].split(","))
        del sys.argv[1:3]
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    if sys.argv[1] == "--files":
        old, new = (json.loads(pathlib.Path(f).read_text()) for f in sys.argv[2:4])
        worst, missing, added = [0.0, ""], [], []
        compare(old, new, "", worst, missing, added)
        print(f"largest relative difference {worst[0]:.2e} {worst[1]}" + (f"  differs: {missing}" if missing else "")
              + (f"  new fields: {added}" if added else ""))
        return 1 if missing or worst[0] > TOLERANCE else 0
    old_cli, new_cli = sys.argv[1], sys.argv[2]
    root = pathlib.Path(__file__).resolve().parent.parent
    scenes = [pathlib.Path(s) for s in sys.argv[3:]] or sorted((root / "examples").glob("*.yaml"))
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for scene in scenes:
            a, b = pathlib.Path(tmp) / (scene.stem + "_old"), pathlib.Path(tmp) / (scene.stem + "_new")
            rc_old, s_old = run(old_cli, scene, a)
            rc_new, s_new = run(new_cli, scene, b)
            worst, missing, added = [0.0, ""], [], []
            compare(s_old, s_new, "", worst, missing, added)
            bad = rc_old != rc_new or missing or worst[0] > TOLERANCE
            failed |= bool(bad)
            print(f"{scene.stem:32s} exit {rc_old}/{rc_new}  largest relative difference {worst[0]:.2e} {worst[1]}"
                  + (f"  differs: {missing}" if missing else "") + (f"  new fields: {added}" if added else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
