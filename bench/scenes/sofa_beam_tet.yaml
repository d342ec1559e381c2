# Issue 13's last target: the size of SOFA's corotational tetrahedral benchmark beam (8 x 26 x 8
# nodes, 7 x 25 x 7 cells of 6 tetrahedra: 1,664 nodes, 7,350 tetrahedra; SOFA pull request 2842
# times it at 5.8 ms a step with FastTetrahedralCorotationalForceField). The geometry and material
# are ours (SOFA's page gives only the node count): 0.35 x 1.25 x 0.35 m, 5 cm node spacing,
# E = 1 MPa, nu = 0.45, 1000 kg/m^3, clamped at y = 0, sagging under gravity. As SOFA steps it:
# implicit Euler, one linear solve a step (max_iterations: 1) by 25 CG iterations on the assembled
# matrix, the corotational stiffness R K R^T without geometric terms (geometric_stiffness: off).
# Timed by scripts/time_examples.sh --bench (docs/performance.md, "What a user gets").
gravity: [0, 0, -9.81]
bodies:
  - name: beam
    model: fem_tet
    formulation: corotational
    geometry: {box: {min: [0, 0, 0], max: [0.35, 1.25, 0.35]}}
    mesh: {grid: [7, 25, 7]}
    material: {young: 1.0e6, poisson: 0.45}
    density: 1000
constraints:
  - {body: beam, region: {box: {min: [-1, -0.001, -1], max: [1, 0.001, 1]}}, fix: all}
solver:
  kind: implicit_euler
  dt: 0.01
  steps: 50
  max_iterations: 1
  geometric_stiffness: off
  linear_solver: cg_assembled
  linear_max_iterations: 25
  output_every: 10
probes:
  - {name: tip, body: beam, point: [0.175, 1.25, 0.175]}
