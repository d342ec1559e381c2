# Issue 13's interactive target: examples/liver_ligament.yaml (its comments say what it models) in
# the real-time configuration: solver mode: interactive, one linearised implicit Euler step with
# the material stiffness, its system solved by CG preconditioned with a reused factorisation.
# Same bodies, loads and dt. Timed by scripts/time_examples.sh --bench (docs/performance.md,
# "What a user gets").
units: mm
gravity: [0, 0, -9.81]
bodies:
  - name: liver
    model: fem_tet
    formulation: corotational
    mesh: {file: ../../examples/meshes/liver_organ.msh}
    material: {young: 4000, poisson: 0.45}
    density: 1060
  - name: diaphragm
    model: shell
    thickness: 4
    mesh: {file: ../../examples/meshes/diaphragm_dome.msh}
    material: {young: 5.0e6, poisson: 0.45}
    density: 1060
  - name: ligament
    model: tissue
    region: {cylinder: {axis: z, radius: 30, length: 46.5, origin: [20, 0, 24]}}
    frames: {poisson_radius: 10, seed: 7}
    support_radius: 16
    integration: {poisson_radius: 5, seed: 8}
    material: {young: 1.0e5, poisson: 0.3}
    density: 1100
constraints:
  - {body: diaphragm, region: {box: {min: [-200, -200, 20], max: [200, 200, 24]}}, fix: all}
probes:
  - {name: liver_bottom, body: liver, point: [0, 0, -35]}
  - {name: liver_centre, body: liver, point: [20, 0, 0]}
  - {name: liver_top, body: liver, frame_near: [20, 0, 38]}
  - {name: left_lobe_tip, body: liver, point: [110, 10, 8]}
  - {name: dome_apex, body: diaphragm, frame_near: [20, 0, 70]}
solver:
  kind: implicit_euler
  dt: 0.02
  steps: 50
  mode: interactive
  rayleigh_mass: 10.0
  output_every: 5
