# The paper's figure 5: a line of 10 frames and collinear integration points, the left frame
# fixed, the right frame turned half a turn about the line: every frame twists, by a share of
# the half turn that grows along the rod (the frame probes record each frame's rotation).
# The rod is 1 m long with a 1 cm^2 section; 9 cells x per_cell 6 Gauss points = 54 collinear
# points (per_cell 5 would give 45; the paper has 50). Points on the axis only: the torsional
# stiffness comes from the frame spacing, not the section (SPEC section 6, "Thin structures"),
# so this shows stability and the spread of the twist, not a torsion modulus.
# Static, the half turn applied in 10 load steps of 18 degrees.
bodies:
  - name: rod
    geometry: {rod: {from: [0, 0, 0], to: [1, 0, 0], area: 1.0e-4}}
    frames: {grid: [10]}
    integration: {per_cell: 6}
    shape_function: trilinear
    material: {law: stvk, young: 1.0e6, poisson: 0.3}
    density: 1000
constraints:
  - {body: rod, region: {sphere: {center: [0, 0, 0], radius: 0.01}}, fix: all}
  - body: rod
    region: {sphere: {center: [1, 0, 0], radius: 0.01}}
    rotate: {axis: [1, 0, 0], angle_deg: 180, center: [1, 0, 0]}
solver: {kind: static, load_steps: 10, max_iterations: 50, tolerance: 1.0e-10}
probes:
  - {name: frame0, body: rod, frame_near: [0, 0, 0]}
  - {name: frame1, body: rod, frame_near: [0.111111, 0, 0]}
  - {name: frame2, body: rod, frame_near: [0.222222, 0, 0]}
  - {name: frame3, body: rod, frame_near: [0.333333, 0, 0]}
  - {name: frame4, body: rod, frame_near: [0.444444, 0, 0]}
  - {name: frame5, body: rod, frame_near: [0.555556, 0, 0]}
  - {name: frame6, body: rod, frame_near: [0.666667, 0, 0]}
  - {name: frame7, body: rod, frame_near: [0.777778, 0, 0]}
  - {name: frame8, body: rod, frame_near: [0.888889, 0, 0]}
  - {name: frame9, body: rod, frame_near: [1, 0, 0]}
