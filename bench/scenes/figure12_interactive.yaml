# Issue 13's interactive target: examples/figure12_uterus_bladder.yaml (its comments say what it models) in
# the real-time configuration: solver mode: interactive, one linearised implicit Euler step with
# the material stiffness, its system solved by CG preconditioned with a reused factorisation.
# Same bodies, loads and dt. Timed by scripts/time_examples.sh --bench (docs/performance.md,
# "What a user gets").
units: mm
gravity: [0, 0, -9.81]
bodies:
  - name: uterus
    model: shell
    thickness: 4
    mesh: {file: ../../examples/meshes/figure12_uterus.msh}
    material: {young: 8.0e4, poisson: 0.45}
    density: 1050
  - name: bladder
    model: shell
    thickness: 3
    mesh: {file: ../../examples/meshes/figure12_bladder.msh}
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
  mode: interactive
  output_every: 5
