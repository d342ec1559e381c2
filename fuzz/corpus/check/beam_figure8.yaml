# The paper's figure 8 beam: 16 x 1 x 1 m, 5 kg, E = 40000 Pa, nu = 0.3, clamped at x = 0 and
# bent by its own weight. The beam is so soft (rho g L^3 / (E h^2) ~ 0.3) that it deflects far
# beyond small-strain theory, so the static solve applies gravity in 20 load steps and keeps the
# geometric stiffness (the paper leaves it out; SPEC section 4). Frames: trilinear, 21 x 3 x 3,
# the resolution the paper compares with 64 x 4 x 4 hexahedra (figure 13).
gravity: [0, 0, -9.81]
bodies:
  - name: beam
    geometry: {box: {min: [0, -0.5, -0.5], max: [16, 0.5, 0.5]}}
    frames: {grid: [21, 3, 3]}
    integration: {per_cell: 2}
    shape_function: trilinear
    material: {law: stvk, young: 40000, poisson: 0.3}
    mass: 5
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
solver: {kind: static, load_steps: 20, max_iterations: 50, tolerance: 1.0e-10}
probes:
  - {name: tip, body: beam, point: [16, 0, 0]}
  - {name: middle, body: beam, point: [8, 0, 0]}
  - {name: end, body: beam, frame_near: [16, 0, 0]}
