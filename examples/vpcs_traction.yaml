# The AFNOR VPCS traction test (paper table 1, figure 9): a steel cylinder along x, 6 m long,
# radius 1 m, nu = 0.3. The face x = 0 is held along x only, the face x = 6 is pulled 3 mm along
# x and is free across: a uniform uniaxial stress with axial strain 0.003 / 6 = 5e-4, so every
# point of the lateral surface moves inwards by nu * strain * radius = 0.3 * 5e-4 * 1 m
# = 1.5e-4 m (the paper's table gives 0.015 expected, 0.0151 obtained).
# "Held along x" concerns the face's material points. A frame's tilt (ry, rz) moves the points
# around it along x, so the face frames hold x, ry and rz (the pulled face: x prescribed, ry, rz
# fixed); y, z and rx stay free. Holding x alone lets the boundary frames tilt (the stair-cased
# section makes their share of the face traction eccentric), the faces warp, and the lateral
# displacement comes out 1.4 % low.
# Rigid motions left by the face conditions are removed, and nothing else: y and z of the frame
# on the axis at the fixed face (0, 0, 0) (translations across), and z of the frame at
# (0, 1, 0) on the fixed face (rotation about the axis). Their reactions are zero.
# Probes, on the lateral surface at mid-length x = 3 m (the paper's A, B, C on the y axis):
#   A = (3, 1, 0): uy = -1.5e-4;  B = (3, -1, 0): uy = +1.5e-4;  C = (3, 0, 1): uz = -1.5e-4.
# Frames: trilinear on a 13 x 7 x 7 grid over the cylinder's box (frames whose cells hold no
# integration point are left out: 49 per section). The cells that the surface cuts take exact
# rules of their part inside the cylinder (docs/validation.md, "Curved frame bodies"), so any
# point of the surface, not only A, B and C, moves by nu * strain * r to 1e-10.
bodies:
  - name: cylinder
    geometry: {cylinder: {axis: x, radius: 1, length: 6, origin: [0, 0, 0]}}
    frames: {grid: [13, 7, 7]}
    integration: {per_cell: 2}
    shape_function: trilinear
    material: {law: stvk, young: 2.1e11, poisson: 0.3}
    density: 7800
constraints:
  - {body: cylinder, region: {box: {min: [-0.001, -2, -2], max: [0.001, 2, 2]}}, fix: [x, ry, rz]}
  - {body: cylinder, region: {sphere: {center: [0, 0, 0], radius: 0.01}}, fix: [y, z]}
  - {body: cylinder, region: {sphere: {center: [0, 1, 0], radius: 0.01}}, fix: [z]}
  - body: cylinder
    region: {box: {min: [5.999, -2, -2], max: [6.001, 2, 2]}}
    translate: [0.003, 0, 0]
    dofs: [x]
  - {body: cylinder, region: {box: {min: [5.999, -2, -2], max: [6.001, 2, 2]}}, fix: [ry, rz]}
solver: {kind: static, load_steps: 1, tolerance: 1.0e-10}
probes:
  - {name: A, body: cylinder, point: [3, 1, 0]}
  - {name: B, body: cylinder, point: [3, -1, 0]}
  - {name: C, body: cylinder, point: [3, 0, 1]}
  - {name: axis_end, body: cylinder, point: [6, 0, 0]}
