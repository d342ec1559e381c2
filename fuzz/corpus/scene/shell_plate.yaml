# A clamped square steel plate (1 m x 1 m, 1 cm thick, E = 200 GPa, nu = 0.3) under a uniform
# pressure of 1 kPa, as corotational DKT/CST shell triangles on 6-DOF frames (model: shell).
# Kirchhoff's centre deflection: w = 0.00126532 q a^4 / D = 0.0691 mm with D = E t^3 / (12 (1 - nu^2))
# (w / t = 0.007: the linear regime of the reference).
bodies:
  - name: plate
    model: shell
    thickness: 0.01
    geometry: {sheet: {min: [0, 0, 0], max: [1, 1, 0], thickness: 0.01}}
    mesh: {grid: [16, 16]}
    material: {law: stvk, young: 2.0e11, poisson: 0.3}
    density: 7800
constraints:
  - {body: plate, region: {box: {min: [0, 0, 0], max: [0, 1, 0]}}, fix: all}
  - {body: plate, region: {box: {min: [1, 0, 0], max: [1, 1, 0]}}, fix: all}
  - {body: plate, region: {box: {min: [0, 0, 0], max: [1, 0, 0]}}, fix: all}
  - {body: plate, region: {box: {min: [0, 1, 0], max: [1, 1, 0]}}, fix: all}
loads:
  - {body: plate, pressure: 1000}
probes:
  - {name: center, body: plate, frame_near: [0.5, 0.5, 0]}
solver: {kind: static, load_steps: 1, tolerance: 1.0e-8}
