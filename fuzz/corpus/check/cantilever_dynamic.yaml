# The paper's figures 6-7 cantilever (16 x 0.5 x 0.5 m steel beam, 31200 kg, E = 200 GPa,
# nu = 0.3) released from rest under its own weight and integrated in time with implicit
# (backward) Euler, Newton at every step. Rayleigh mass damping (alpha = 10/s: amplitudes decay
# like exp(-5 t)) and the integrator's own damping make it settle onto the static deflection of
# the same grid: tip -0.1442 m on these 13 x 3 x 3 frames (-0.1480 m on the 25 x 5 x 5 frames of
# examples/cantilever.yaml; the coarser grid is a little stiffer). The first bending period is
# about 0.6 s; 150 steps of 0.01 s cover 1.5 s. Output every 5 steps.
gravity: [0, 0, -9.81]
bodies:
  - name: beam
    geometry: {box: {min: [0, -0.25, -0.25], max: [16, 0.25, 0.25]}}
    frames: {grid: [13, 3, 3]}
    integration: {per_cell: 2}
    shape_function: trilinear
    material: {law: stvk, young: 200.0e9, poisson: 0.3}
    mass: 31200
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
solver:
  kind: implicit_euler
  dt: 0.01
  steps: 150
  max_iterations: 20
  tolerance: 1.0e-8
  rayleigh_mass: 10
  output_every: 5
probes:
  - {name: tip, body: beam, point: [16, 0, 0]}
  - {name: end, body: beam, frame_near: [16, 0, 0]}
