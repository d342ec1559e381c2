# The finite-element baseline of figures 6-7: the 16 x 0.5 x 0.5 m steel cantilever (31200 kg,
# E = 200 GPa, nu = 0.3) clamped at x = 0 under its own weight, meshed with 48 x 3 x 3
# corotational hexahedra (model: fem_hex, 2 x 2 x 2 Gauss points, SOFA's
# HexahedronFEMForceField written as an energy with its exact Hessian). Fully integrated
# trilinear hexahedra lock in bending: this mesh (2352 DOF) deflects 16 % less than beam theory
# (tip -0.1259 m against -0.1506 m with shear; 64 x 4 x 4 hexes, 4875 DOF: -0.1354 m, 10 %),
# where 25 x 5 x 5 trilinear frames (3750 DOF, cantilever.yaml) come within 1.5 %.
gravity: [0, 0, -9.81]
bodies:
  - name: beam
    model: fem_hex
    formulation: corotational
    geometry: {box: {min: [0, -0.25, -0.25], max: [16, 0.25, 0.25]}}
    mesh: {grid: [48, 3, 3]}
    material: {law: stvk, young: 2.0e11, poisson: 0.3}
    mass: 31200
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
solver: {kind: static, load_steps: 1, tolerance: 1.0e-10}
probes:
  - {name: tip, body: beam, point: [16, 0, 0]}
  - {name: top_of_tip, body: beam, point: [16, 0, 0.25]}
