# A steel rod cantilever under a tip force, with integration points over its circular section
# (SPEC section 6, "Thin structures"; beyond the paper, which never validated rods).
# L = 1 m, area pi 1e-4 m^2 (radius 0.01 m), E = 200 GPa, nu = 0.3, P = 1 N down at the tip:
# Euler-Bernoulli P L^3 / (3 E I), I = pi r^4 / 4, i.e. 2.1221e-4 m (shear adds 2e-4 of it).
# 21 frames on the axis; 1 point per cell along the axis (per_cell 1: 2 points lock in shear)
# times 4 points on one ring at r / sqrt 2 (section_rings 1, section_angles 4: exact for the
# second moments), and the rod gets the uniaxial-stress law. Measured: 2.1212e-4 m, 0.04 % under
# (1 % at 6 frames, 0.23 % at 11). With axis points only there is no bending stiffness at rest
# and Newton finds no equilibrium. Under 0.1 s.
bodies:
  - name: rod
    geometry: {rod: {from: [0, 0, 0], to: [1, 0, 0], area: 3.14159265358979e-4}}
    frames: {grid: [21]}
    integration: {per_cell: 1, section_rings: 1, section_angles: 4}
    shape_function: trilinear
    material: {law: stvk, young: 200.0e9, poisson: 0.3}
    density: 7800
constraints:
  - {body: rod, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
loads:
  - {body: rod, point: [1, 0, 0], force: [0, 0, -1]}
solver: {kind: static, tolerance: 1.0e-10}
probes:
  - {name: tip, body: rod, point: [1, 0, 0]}
