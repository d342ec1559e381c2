# Organ / tissue / organ of one material (E = 1e4 Pa, nu = 0.3), pulled 1.5 mm along z with free
# sides: the exact answer is a homogeneous uniaxial state, strain 1e-3 everywhere, a force of
# E A strain = 10.0 N on the pulled face and no lateral reaction. The tissue is tied to the
# blocks' faces by the default coupling (a penalty on the gap, docs/scene-format.md): 10.0024 N.
# With `coupling: shared_frames` (the paper's) it carries 5.50 N (docs/validation.md, "Coupling").
bodies:
  - name: lower
    model: fem_hex
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 0.5]}}
    mesh: {grid: [4, 4, 2]}
    material: {young: 1.0e4, poisson: 0.3}
    density: 1000
  - name: upper
    model: fem_hex
    geometry: {box: {min: [0, 0, 1.0], max: [1, 1, 1.5]}}
    mesh: {grid: [4, 4, 2]}
    material: {young: 1.0e4, poisson: 0.3}
    density: 1000
  - name: tissue
    model: tissue
    region: {box: {min: [0, 0, 0.5], max: [1, 1, 1.0]}}
    frames: {poisson_radius: 0.2, seed: 7}
    material: {young: 1.0e4, poisson: 0.3}
    density: 1000
constraints:
  - {body: lower, region: {box: {min: [-1, -1, -0.001], max: [2, 2, 0.001]}}, fix: [z]}
  - {body: lower, region: {box: {min: [-0.001, -1, -1], max: [0.001, 2, 2]}}, fix: [x]}
  - {body: upper, region: {box: {min: [-0.001, -1, -1], max: [0.001, 2, 2]}}, fix: [x]}
  - {body: lower, region: {box: {min: [-1, -0.001, -1], max: [2, 0.001, 2]}}, fix: [y]}
  - {body: upper, region: {box: {min: [-1, -0.001, -1], max: [2, 0.001, 2]}}, fix: [y]}
  - {body: upper, region: {box: {min: [-1, -1, 1.499], max: [2, 2, 1.501]}}, translate: [0, 0, 0.0015], dofs: [z]}
probes:
  - {name: upper_face_corner, body: upper, point: [1.0, 1.0, 1.0]}
  - {name: upper_face_centre, body: upper, point: [0.5, 0.5, 1.0]}
  - {name: tissue_near_upper, body: tissue, point: [0.5, 0.5, 0.95]}
solver: {kind: static}
