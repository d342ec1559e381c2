# The paper's figure 12: a uterus-like and a bladder-like hollow organ bound by connective tissue.
# Both organs are closed shell surfaces meshed with gmsh from procedural shapes
# (examples/meshes/figure12_*.geo, scripts/mesh_figure12.sh): the uterus an inverted pear lying
# over the bladder, a flattened sphere 10 mm under it. The tissue fills the space outside both
# organs within 20 mm of both surfaces (`between`), Poisson-disk frames and 802 integration
# points (MLS), tied to the organs' facing sides by the default coupling (a penalty on the gap;
# `coupling: shared_frames`, the paper's, shares their nodes instead). The uterus is held at its cervix end (the
# cardinal and utero-sacral ligaments) and at its widest sides (the broad ligaments); the bladder
# has no support but the tissue: it hangs from it. Implicit Euler from rest under gravity, mass
# damping; 30 steps of 20 ms settle (kinetic energy ~1e-8 J, the static equilibrium's probes
# within 0.1 mm). Measured figures: README, "Examples".
units: mm
gravity: [0, 0, -9.81]
bodies:
  - name: uterus
    model: shell
    thickness: 4
    mesh: {file: meshes/figure12_uterus.msh}
    material: {young: 8.0e4, poisson: 0.45}
    density: 1050
  - name: bladder
    model: shell
    thickness: 3
    mesh: {file: meshes/figure12_bladder.msh}
    material: {young: 3.0e4, poisson: 0.45}
    density: 1030
  - name: tissue
    model: tissue
    region: {between: {bodies: [uterus, bladder], distance: 20}}
    frames: {poisson_radius: 13, seed: 9}
    integration: {poisson_radius: 3.8, seed: 8}
    material: {young: 4000, poisson: 0.3}
    density: 1000
constraints:
  - {body: uterus, region: {box: {min: [-51, -30, 30], max: [-42, 30, 75]}}, fix: all}   # cervix
  - {body: uterus, region: {box: {min: [-60, 20, 0], max: [60, 60, 100]}}, fix: all}     # broad ligaments, left
  - {body: uterus, region: {box: {min: [-60, -60, 0], max: [60, -20, 100]}}, fix: all}   # and right
probes:
  - {name: bladder_bottom, body: bladder, frame_near: [0, 0, -25]}
  - {name: bladder_top, body: bladder, frame_near: [0, 0, 25]}
  - {name: uterus_fundus, body: uterus, frame_near: [25, 0, 52.5]}
  - {name: uterus_underside, body: uterus, frame_near: [0, 0, 35]}
solver:
  kind: implicit_euler
  dt: 0.02
  steps: 30
  rayleigh_mass: 10
  tolerance: 1.0e-8
  max_iterations: 20
  output_every: 5
