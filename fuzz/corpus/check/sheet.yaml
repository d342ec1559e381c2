# The paper's figure 4: a sheet of 91 frames (13 x 7) with coplanar integration points, its
# left and right edges fixed, pushed down by 300 N on the marked frames (here the 3 x 3 frames
# around the centre), E = 25000 Pa, nu = 0.3. It shows that frames keep a sheet of coplanar
# points stable (moving least squares would be singular there).
# The sheet is 12 x 6 m, 0.1 m thick, in the plane z = 0; 12 x 6 cells x per_cell 4 x 4 Gauss
# points = 1152 coplanar points (the paper has 1024). Points lie on the mid-plane only, so the
# bending stiffness comes from the frame spacing, not the thickness (SPEC section 6, "Thin
# structures"): this shows stability, not a plate-theory deflection.
# Static, the load applied in 20 load steps.
bodies:
  - name: sheet
    geometry: {sheet: {min: [0, 0, 0], max: [12, 6, 0], thickness: 0.1}}
    frames: {grid: [13, 7]}
    integration: {per_cell: 4}
    shape_function: trilinear
    material: {law: stvk, young: 25000, poisson: 0.3}
    mass: 1
constraints:
  - {body: sheet, region: {box: {min: [-0.001, -1, -1], max: [0.001, 7, 1]}}, fix: all}
  - {body: sheet, region: {box: {min: [11.999, -1, -1], max: [12.001, 7, 1]}}, fix: all}
loads:
  - {body: sheet, region: {box: {min: [4.999, 1.999, -1], max: [7.001, 4.001, 1]}}, force: [0, 0, -300]}
solver: {kind: static, load_steps: 20, max_iterations: 50, tolerance: 1.0e-10}
probes:
  - {name: centre, body: sheet, point: [6, 3, 0]}
  - {name: quarter, body: sheet, point: [3, 3, 0]}
  - {name: centre_frame, body: sheet, frame_near: [6, 3, 0]}
