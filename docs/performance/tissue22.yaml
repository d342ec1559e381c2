# The figure 12 tissue alone (docs/performance.md): a 6 x 4 x 3 cm gap of connective tissue
# (E = 6000 Pa, nu = 0.3, 72 g), 23 Poisson-disk frames and 832 integration points, MLS weights,
# hanging from its top face under gravity, implicit Euler.
gravity: [0, 0, -9.81]
bodies:
  - name: tissue
    model: tissue
    region: {box: {min: [0, 0, 0], max: [0.06, 0.04, 0.03]}}
    frames: {poisson_radius: 0.015, seed: 7}
    integration: {poisson_radius: 0.0040, seed: 8}
    shape_function: mls
    material: {young: 6000, poisson: 0.3}
    mass: 0.072
constraints:
  - {body: tissue, region: {box: {min: [-1, -1, 0.02], max: [1, 1, 1]}}, fix: all}
solver:
  kind: implicit_euler
  dt: 0.001
  steps: 100
  max_iterations: 10
  tolerance: 1.0e-6
  linear_solver: ldlt
  output_every: 1000000
