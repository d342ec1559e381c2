#!/usr/bin/env python3
"""Runs scenes many times on more threads than cores, two runs at a time, against one run on one
thread: a crash, a changed exit status or a summary.json that differs is a race in threaded code.

Usage: scripts/stress_threads.py [--rounds N] FASCIA [SCENE.yaml ...]
       (default: every example and bench scene, 3 rounds)

Each round runs every scene twice at once, with OMP_NUM_THREADS from THREADS in turn, so the runs
compete for the cores and their threads are preempted. Every summary.json is compared with the
one-thread run as scripts/compare_runs.py does (timings left out); the threaded kernels add in
the same order whatever the thread count, so the bits must agree. Exits 1 on any crash or
difference.

What it can show: a race that changes results or crashes often. A rare one it can miss: the race
of the FEM elements' block table (a crash of examples/liver_ligament.yaml in 5 of 24 and 1 of 16 runs
under load) did not show in 36 of its runs. ThreadSanitizer finds that kind at once
(docs/reliability.md, "Threads").
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

from compare_runs import TOLERANCE, compare

THREADS = [2, 3, 5, 8]


def start(fascia, scene, out, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    return subprocess.Popen([fascia, "run", str(scene), "-o", str(out), "--no-vtk"], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def summary(out):
    path = out / "summary.json"
    return json.loads(path.read_text()) if path.exists() else None


def check(scene, reference, rc_ref, out, rc, threads):
    """Whether one run agrees with the one-thread reference; prints why when it does not."""
    if rc != rc_ref:
        print(f"  {scene.stem}: {threads} threads exit {rc} against {rc_ref} on one thread"
              + (" (killed by a signal: a crash)" if rc < 0 else ""))
        return False
    s = summary(out)
    if reference is None or s is None:
        return reference is None and s is None
    worst, missing, added = [0.0, ""], [], []
    compare(reference, s, "", worst, missing, added)
    if missing or added or worst[0] > TOLERANCE:
        print(f"  {scene.stem}: {threads} threads differ: {worst[0]:.2e} at {worst[1]} {missing} {added}")
        return False
    return True


def main():
    args = sys.argv[1:]
    rounds = 3
    if len(args) > 1 and args[0] == "--rounds":
        rounds = int(args[1])
        args = args[2:]
    if not args:
        print(__doc__)
        return 2
    fascia = args[0]
    root = pathlib.Path(__file__).resolve().parent.parent
    scenes = [pathlib.Path(s) for s in args[1:]] or (sorted((root / "examples").glob("*.yaml"))
                                                      + sorted((root / "bench" / "scenes").glob("*.yaml")))
    failures = runs = 0
    with tempfile.TemporaryDirectory() as tmp:
        for scene in scenes:
            ref_out = pathlib.Path(tmp) / f"{scene.stem}_1"
            ref = start(fascia, scene, ref_out, 1)
            ref.communicate()
            reference = summary(ref_out)
            bad = 0
            for r in range(rounds):
                pair = [THREADS[(2 * r + k) % len(THREADS)] for k in range(2)]
                outs = [pathlib.Path(tmp) / f"{scene.stem}_{r}_{k}" for k in range(2)]
                procs = [start(fascia, scene, o, n) for o, n in zip(outs, pair)]
                for p, o, n in zip(procs, outs, pair):
                    p.communicate()
                    runs += 1
                    bad += 0 if check(scene, reference, ref.returncode, o, p.returncode, n) else 1
            failures += bad
            print(f"{scene.stem:34s} exit {ref.returncode}  {2 * rounds - bad} of {2 * rounds} threaded runs agree")
    print(f"{runs - failures} of {runs} runs agree with one thread")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
