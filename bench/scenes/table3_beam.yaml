# Issue 13's first target: the beam of the paper's Table 3 as a user writes it, with the default
# frame model (Poisson modes and gauge stabilisation on). 16 x 1 x 1 m, 8 x 3 x 3 = 72 frames,
# linear weights, per_cell: 6, E = 40 kPa, 5 kg, clamped at x = 0 under gravity; one linearised
# implicit Euler step a step (max_iterations: 1) with 60 CG iterations on the assembled matrix.
# Timed by scripts/time_examples.sh --bench (docs/performance.md, "What a user gets").
gravity: [0, 0, -9.81]
bodies:
  - name: beam
    geometry: {box: {min: [0, -0.5, -0.5], max: [16, 0.5, 0.5]}}
    frames: {grid: [8, 3, 3]}
    shape_function: linear
    integration: {per_cell: 6}
    material: {law: stvk, young: 4.0e4, poisson: 0.3}
    mass: 5
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
solver:
  kind: implicit_euler
  dt: 0.01
  steps: 50
  max_iterations: 1
  linear_solver: cg_assembled
  linear_max_iterations: 60
  output_every: 10
probes:
  - {name: tip, body: beam, point: [16, 0, 0]}
