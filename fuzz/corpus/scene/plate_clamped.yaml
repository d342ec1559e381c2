# A clamped square steel plate under its own weight, with integration points through its
# thickness (SPEC section 6, "Thin structures"; beyond the paper, which never validated sheets).
# a = 1 m, h = 0.01 m, E = 200 GPa, nu = 0.3, rho = 7800 kg/m^3: the weight is a uniform load
# q = rho h g = 765.2 Pa. Kirchhoff: w = 0.0012653 q a^4 / D, D = E h^3 / (12 (1 - nu^2)),
# i.e. 5.286e-5 m at the centre (w / h = 5e-3: small deflection). Frames stay on the mid-surface
# (31 x 31); each cell has 1 in-plane point (per_cell 1: 2 x 2 points lock in transverse shear,
# see docs/scene-format.md) times 2 Gauss points through the thickness, and the sheet gets the
# plane-stress law. Measured: 5.239e-5 m, 0.9 % under Kirchhoff (-12.7 % at 11 x 11 frames,
# -2.6 % at 21 x 21, -0.4 % at 41 x 41). With mid-surface points only the same plate sags 28
# times as far at 11 x 11 frames. Under 2 s.
gravity: [0, 0, -9.81]
bodies:
  - name: plate
    geometry: {sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.01}}
    frames: {grid: [31, 31]}
    integration: {per_cell: 1, through_thickness: 2}
    shape_function: trilinear
    material: {law: stvk, young: 200.0e9, poisson: 0.3}
    density: 7800
constraints:
  - {body: plate, region: {box: {min: [-0.001, -1, -1], max: [0.001, 2, 1]}}, fix: all}
  - {body: plate, region: {box: {min: [0.999, -1, -1], max: [1.001, 2, 1]}}, fix: all}
  # the edges y = 0 and y = 1 without the corners, so that each frame is held once
  - {body: plate, region: {box: {min: [0.001, -0.001, -1], max: [0.999, 0.001, 1]}}, fix: all}
  - {body: plate, region: {box: {min: [0.001, 0.999, -1], max: [0.999, 1.001, 1]}}, fix: all}
solver: {kind: static, tolerance: 1.0e-10}
probes:
  - {name: centre, body: plate, point: [0.5, 0.5, 0]}
