# The figure 12 tissue alone, set up for interactive rates (docs/performance.md): the scene of
# tissue22.yaml with a smaller MLS support (1.6 r instead of the default 2.2 r: fewer neighbours a
# point), linearised implicit Euler (one Newton iteration a step, as the paper's Table 3) and the
# system matrix rebuilt every 20 steps only (refactor_every), 1000 steps.
gravity: [0, 0, -9.81]
bodies:
  - name: tissue
    model: tissue
    region: {box: {min: [0, 0, 0], max: [0.06, 0.04, 0.03]}}
    frames: {poisson_radius: 0.015, seed: 7}
    integration: {poisson_radius: 0.0040, seed: 8}
    shape_function: mls
    support_radius: 0.024
    material: {young: 6000, poisson: 0.3}
    mass: 0.072
constraints:
  - {body: tissue, region: {box: {min: [-1, -1, 0.02], max: [1, 1, 1]}}, fix: all}
probes:
  - {name: bottom, body: tissue, frame_near: [0.03, 0.02, 0.0]}
solver:
  kind: implicit_euler
  dt: 0.001
  steps: 1000
  max_iterations: 1
  tolerance: 1.0e-6
  linear_solver: ldlt
  refactor_every: 20
  output_every: 1000000
