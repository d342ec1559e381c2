# Issue 13's finer liver: bench/scenes/liver_interactive.yaml with every part about four times
# finer: the liver's tetrahedra (2,756 against 787; element sizes 7.6 to 15.2 mm), the diaphragm's
# triangles (853 against 226; 8 to 14 mm) and the tissue's integration points (poisson_radius
# 3.2 mm against 5). The tissue's frames keep their 10 mm spacing: they set the ligament's
# resolution of its displacement field, and its system block is dense (every frame couples the
# frames within its support). Meshes: bench/scenes/meshes/*_fine.geo (gmsh, scripts/mesh_liver.sh
# --fine). Same materials, loads and dt; timed by scripts/time_user_path.sh (docs/performance.md,
# "What a user gets").
units: mm
gravity: [0, 0, -9.81]
bodies:
  - name: liver
    model: fem_tet
    formulation: corotational
    mesh: {file: meshes/liver_organ_fine.msh}
    material: {young: 4000, poisson: 0.45}
    density: 1060
  - name: diaphragm
    model: shell
    thickness: 4
    mesh: {file: meshes/diaphragm_dome_fine.msh}
    material: {young: 5.0e6, poisson: 0.45}
    density: 1060
  - name: ligament
    model: tissue
    region: {cylinder: {axis: z, radius: 30, length: 46.5, origin: [20, 0, 24]}}
    frames: {poisson_radius: 10, seed: 7}
    support_radius: 16
    integration: {poisson_radius: 3.2, seed: 8}
    material: {young: 1.0e5, poisson: 0.3}
    density: 1100
constraints:
  - {body: diaphragm, region: {box: {min: [-200, -200, 20], max: [200, 200, 24]}}, fix: all}
probes:
  - {name: liver_bottom, body: liver, point: [0, 0, -35]}
  - {name: liver_centre, body: liver, point: [20, 0, 0]}
  - {name: liver_top, body: liver, frame_near: [20, 0, 38]}
  - {name: left_lobe_tip, body: liver, point: [110, 10, 8]}
  - {name: dome_apex, body: diaphragm, frame_near: [20, 0, 70]}
solver:
  kind: implicit_euler
  dt: 0.02
  steps: 50
  mode: interactive
  rayleigh_mass: 10.0
  output_every: 5
