# The paper's figures 6-7 cantilever: 16 x 0.5 x 0.5 m steel beam, 31200 kg, under its own weight.
gravity: [0, 0, -9.81]
bodies:
  - name: beam
    model: frames
    geometry: {box: {min: [0, -0.25, -0.25], max: [16, 0.25, 0.25]}}
    frames: {grid: [25, 5, 5]}
    integration: {per_cell: 2}
    shape_function: trilinear
    material: {law: stvk, young: 200.0e9, poisson: 0.3}
    mass: 31200
constraints:
  - {body: beam, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
loads: []
solver: {kind: static, load_steps: 1, tolerance: 1.0e-10}
probes:
  - {name: tip, body: beam, point: [16, 0, 0]}
  - {name: end, body: beam, frame_near: [16, 0, 0]}
