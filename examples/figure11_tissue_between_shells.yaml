# The paper's figure 11: two shell surfaces (0.2 m x 0.2 m, 2 mm thick, soft membranes) bound by
# two layers of connective-tissue frames. The upper surface is fixed on two opposite edges, the
# lower one is free: it hangs from the tissue (1 kg, E = 6000 Pa, nu = 0.3), which is tied to
# both shells (the default coupling, a penalty on the gap): the lower centre hangs at -5.19 mm,
# the upper's at -5.14 mm (184 Newton iterations). The figures below are those of
# `coupling: shared_frames` (the paper's, which lets the tissue slide between the shared nodes):
# static, 2 load steps, 17 Newton iterations, the
# lower centre hangs at -20.9 mm, the upper centre at -22.8 mm (128 tissue frames of its own, 2238
# points). The tissue's gauge_stabilization is 1e-5 (default 1e-7): with the default, the
# prestressed tissue's gauge modes made the equilibrium Newton found a saddle point (2 directions
# of negative stiffness, 60 Newton iterations); with 1e-5 it is a minimum of lower energy, the
# sags within 0.3 % of the saddle's.
gravity: [0, 0, -9.81]
bodies:
  - name: upper
    model: shell
    thickness: 0.002
    geometry: {sheet: {min: [0, 0, 0.04], max: [0.2, 0.2, 0.04], thickness: 0.002}}
    mesh: {grid: [8, 8]}
    material: {young: 1.0e5, poisson: 0.3}
    density: 1000
  - name: lower
    model: shell
    thickness: 0.002
    geometry: {sheet: {min: [0, 0, 0], max: [0.2, 0.2, 0], thickness: 0.002}}
    mesh: {grid: [8, 8]}
    material: {young: 1.0e5, poisson: 0.3}
    density: 1000
  - name: tissue
    model: tissue
    region: {box: {min: [0, 0, 0], max: [0.2, 0.2, 0.04]}}
    frames: {poisson_radius: 0.02, seed: 7}
    integration: {poisson_radius: 0.008, seed: 8}
    material: {young: 6000, poisson: 0.3}
    mass: 1.0
    gauge_stabilization: 1.0e-5
constraints:
  - {body: upper, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
  - {body: upper, region: {box: {min: [0.199, -1, -1], max: [0.201, 1, 1]}}, fix: all}
probes:
  - {name: lower_centre, body: lower, frame_near: [0.1, 0.1, 0]}
  - {name: upper_centre, body: upper, frame_near: [0.1, 0.1, 0.04]}
solver: {kind: static, load_steps: 2, tolerance: 1.0e-8}
