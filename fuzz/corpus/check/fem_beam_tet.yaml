# A finite-element baseline on a cylinder: a 4 m rod of radius 0.25 m (E = 50 MPa), clamped at
# x = 0, bent by its own weight (7.5 kN) and a 1 kN tip load, meshed with tetrahedra (model: fem_tet,
# 16 x 4 x 4 grid cells, 6 conforming tetrahedra each, the square section mapped onto the disk)
# in the total-Lagrangian Saint Venant-Kirchhoff formulation, the law of the frames, so that a
# comparison with a frame body of the same material shows the discretisation alone. Linear
# tetrahedra are stiff in bending (they lock; tests/fem measures it on the steel cantilever).
gravity: [0, 0, -9.81]
bodies:
  - name: rod
    model: fem_tet
    formulation: stvk
    geometry: {cylinder: {axis: x, radius: 0.25, length: 4, origin: [0, 0, 0]}}
    mesh: {grid: [16, 4, 4]}
    material: {law: stvk, young: 5.0e7, poisson: 0.3}
    density: 1000
constraints:
  - {body: rod, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
loads:
  - {body: rod, point: [4, 0, 0], force: [0, 0, -1000]}
solver: {kind: static, load_steps: 2, tolerance: 1.0e-10}
probes:
  - {name: tip, body: rod, point: [4, 0, 0]}
  - {name: middle, body: rod, point: [2, 0, 0]}
  - {name: tip_node, body: rod, frame_near: [4, 0, 0]}
