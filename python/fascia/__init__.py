"""Fascia: frame-based meshless simulation of soft and connective tissue.

    import fascia
    sim = fascia.Simulation("examples/liver_ligament.yaml")   # or a dict with a scene's keys
    sim.step(10)
    print(sim.time, sim.summary()["probes"])

The tutorial is docs/python.md. Every array returned is a copy that the caller owns.
"""

import json
import os
import re

from ._fascia import SceneError, _Simulation

__all__ = ["Simulation", "SceneError"]

_DICT_NAME = "<scene dict>"


def _scene_text(scene):
    # JSON is YAML: a dict becomes a scene text the loader checks like a file.
    return json.dumps(scene, indent=1, allow_nan=False)


class Simulation:
    """A scene loaded, built and ready to run.

    scene: a path to a scene file (YAML), or a dict with the keys of one. A dict's relative
    paths (meshes) are relative to `base_dir` (default: the current directory). A bad scene
    raises SceneError (a ValueError) naming the file, line and key, or for a dict the key path.
    """

    def __init__(self, scene, base_dir=None):
        if isinstance(scene, dict):
            try:
                text = _scene_text(scene)
            except (TypeError, ValueError) as e:
                raise SceneError(f"{_DICT_NAME}: {e}") from None
            name = os.path.join(base_dir or os.getcwd(), _DICT_NAME)
            try:
                self._sim = _Simulation("", text, name)
            except SceneError as e:
                # Lines refer to the generated text, not to the caller's code: keep the key path.
                raise SceneError(re.sub(r"^.*" + re.escape(_DICT_NAME) + r":\d+:", _DICT_NAME + ":", str(e))) from None
        elif isinstance(scene, (str, os.PathLike)):
            self._sim = _Simulation(os.fspath(scene), "", "")
        else:
            raise TypeError("scene must be a path or a dict, got " + type(scene).__name__)

    # ---- Running --------------------------------------------------------------------------
    def step(self, n=1):
        """n implicit Euler steps (dynamic scenes); returns the status: 'converged', 'diverged'
        (the state is then the last good one) or 'interrupted'. Releases the GIL; Ctrl-C stops it."""
        return self._sim.step(n)

    def solve_static(self):
        """Static equilibrium under the loads as they are now, through the scene's load steps.
        Returns the status; Ctrl-C stops it (KeyboardInterrupt)."""
        return self._sim.solve_static()

    def reset(self):
        """Back to the rest state, the scene's loads, constraints and gravity, and no grab."""
        self._sim.reset()

    @property
    def time(self):
        """Simulated time (s)."""
        return self._sim.time

    @property
    def steps_done(self):
        return self._sim.step_count

    @property
    def status(self):
        return self._sim.status

    @property
    def dynamic(self):
        """True for a scene stepped in time (solver.kind: implicit_euler): step() runs it;
        False for a static one: solve_static() does."""
        return self._sim.dynamic

    @property
    def dt(self):
        """The time step (s) of a dynamic scene."""
        return self._sim.dt

    @property
    def bodies(self):
        """The bodies' names, in the scene's order."""
        return self._sim.bodies

    def summary(self):
        """What summary.json would hold now: bodies, probes, constraints (reactions), solver,
        energy, timing, status."""
        return json.loads(self._sim.summary_json())

    # ---- State (copies) -------------------------------------------------------------------
    def positions(self, body):
        """(n, 3) positions of the body's frames (FEM and shell bodies: their nodes)."""
        return self._sim.positions(body)

    def rotations(self, body):
        """(n, 3, 3) rotation matrices of the body's frames."""
        return self._sim.rotations(body)

    def surface(self, body):
        """The body's skinned surface: dict of 'points' (n, 3), 'rest_points' (n, 3),
        'triangles' (m, 3) int32, 'displacement' (n, 3), 'von_mises' (n,) in Pa (not for
        shells: their surface is the mid-surface, with no strain of its own)."""
        return self._sim.surface(body)

    def integration_points(self, body):
        """Per integration point (FEM bodies: per element centre): 'points' (n, 3),
        'displacement' (n, 3), 'green_strain' and 'pk2_stress' (n, 3, 3), 'von_mises' (n,),
        'volume' (n,)."""
        return self._sim.integration_points(body)

    # ---- Steering -------------------------------------------------------------------------
    def set_load(self, load, force):
        """The total force (N) of the scene's load number `load` (a region or point force)."""
        self._sim.set_load(load, force)

    def scale_load(self, load, factor):
        """Scene load `load` (any kind: force, pressure, body force) times `factor`."""
        self._sim.scale_load(load, factor)

    def set_gravity(self, gravity):
        self._sim.set_gravity(gravity)

    def move_constraint(self, constraint, translation):
        """The prescribed DOF of scene constraint `constraint` (fix or translate) at rest +
        translation from the next step on."""
        self._sim.move_constraint(constraint, translation)

    def grab(self, body, point, target=None, stiffness=None):
        """A spring from the material point at rest position `point` of `body` to `target`
        (default: the point itself); stiffness in N/m (default: a tenth of the body's P-wave
        modulus times its size). Returns the grab's id."""
        return self._sim.grab(body, point, target, stiffness)

    def move_grab(self, grab_id, target):
        self._sim.move_grab(grab_id, target)

    def release(self, grab_id):
        self._sim.release(grab_id)
