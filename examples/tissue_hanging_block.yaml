# Connective tissue binding two organs (SPEC section 7, figure 10): an upper FEM block, fixed,
# holds a lower FEM block of 500 kg through a 0.5 m layer of connective tissue. The tissue's
# frames are a Poisson-disk sampling of the gap (r = 0.2 m), its integration points a denser one
# (0.08 m), its weights moving least squares; it is tied to the blocks' faces by the default
# coupling (a penalty on the gap). Without the tissue the lower block would fall. Measured: the
# lower block sags 2.278 mm; CalculiX on one conforming mesh of the column: 2.476 mm (8 % stiff
# at this tissue radius, 1.1 % at r = 0.08); with `coupling: shared_frames` (the paper's)
# 5.37 mm, 2.2 times too soft (docs/validation.md, "Coupling").
gravity: [0, 0, -9.81]
bodies:
  - name: upper
    model: fem_hex
    geometry: {box: {min: [0, 0, 1.0], max: [1, 1, 1.5]}}
    mesh: {grid: [4, 4, 2]}
    material: {young: 1.0e7, poisson: 0.3}
    density: 1000
  - name: lower
    model: fem_hex
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 0.5]}}
    mesh: {grid: [4, 4, 2]}
    material: {young: 1.0e7, poisson: 0.3}
    density: 1000
  - name: tissue
    model: tissue
    region: {box: {min: [0, 0, 0.5], max: [1, 1, 1.0]}}
    frames: {poisson_radius: 0.2, seed: 7}
    integration: {poisson_radius: 0.08, seed: 8}
    shape_function: mls
    material: {young: 1.0e6, poisson: 0.3}
    density: 100
constraints:
  - {body: upper, region: all, fix: all}
probes:
  - {name: bottom, body: lower, point: [0.5, 0.5, 0.0]}
  - {name: tissue_middle, body: tissue, point: [0.5, 0.5, 0.75]}
solver: {kind: static, tolerance: 1.0e-10}
