# A pressure on a region and a body force (docs/scene-format.md, "Load"): a soft block of tissue
# (100 x 100 x 50 mm, E = 10 kPa, nu = 0.45, corotational hexahedra) resting on a rigid table
# (its base held), pressed on a disc of radius 20 mm at the centre of its top by 500 Pa (the faces
# of the top whose centroid lies in the sphere), and pulled down by its own weight given as a body
# force of -1000 kg/m^3 x 9.81 m/s^2 over its volume. Static, 5 load steps.
# The base carries the pressure times the loaded faces' area (the 12 top faces of 10 x 10 mm
# whose centroid is within 20 mm of the centre: 1.2e-3 m^2, 0.6 N) plus the weight
# 0.5 kg x 9.81 = 4.905 N, i.e. 5.505 N (summary.json: constraints[0]); the top centre sinks by
# 1.94 mm, the top corners by 0.85 mm.
units: mm
bodies:
  - name: block
    model: fem_hex
    geometry: {box: {min: [-50, -50, 0], max: [50, 50, 50]}}
    mesh: {grid: [10, 10, 5]}
    material: {law: stvk, young: 1.0e4, poisson: 0.45}
    density: 1000
constraints:
  - {body: block, region: {box: {min: [-50, -50, 0], max: [50, 50, 0]}}, fix: [x, y, z]}
loads:
  - {body: block, region: {sphere: {center: [0, 0, 50], radius: 20}}, pressure: 500}
  - {body: block, force_density: [0, 0, -9810]}
solver: {kind: static, load_steps: 5, tolerance: 1.0e-10}
probes:
  - {name: top_centre, body: block, point: [0, 0, 50]}
  - {name: top_corner, body: block, point: [50, 50, 50]}
