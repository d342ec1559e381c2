# The browser test's organ (test_viewer.mjs): a soft block 0.1 m wide and 0.2 m tall, fixed at its
# base, in implicit dynamics with mass damping, light enough to step in milliseconds so that a
# grab moves it within a second of dragging.
gravity: [0, 0, 0]
bodies:
  - name: organ
    geometry: {box: {min: [-0.05, -0.05, 0], max: [0.05, 0.05, 0.2]}}
    frames: {grid: [3, 3, 5]}
    integration: {per_cell: 2}
    material: {young: 5000, poisson: 0.4}
    density: 1000
constraints:
  - {body: organ, region: {box: {min: [-1, -1, -0.001], max: [1, 1, 0.001]}}, fix: all}
solver:
  kind: implicit_euler
  dt: 0.01
  steps: 100
  rayleigh_mass: 10
