# A liver-like organ hung from a diaphragm-like dome by a ligament of connective tissue, under
# gravity, in implicit dynamics (issue 4). Three models of different resolution, the ligament
# tied to the liver's top and the dome's underside by the default coupling (a penalty on the gap
# over the organs' surfaces inside its cylinder: summary.json bodies.ligament.interface). The
# figures below are those of `coupling: shared_frames` (the paper's); with the tie, after 1 s:
# the liver's bottom 19.1 mm lower and 16.7 mm to +x, its top 3.6 mm lower, the left lobe's tip
# 20.3 mm lower, the dome's apex 3.3 mm lower, the rim carries 11.53 N (221 Newton iterations,
# 9.8 s). With shared frames (figures of 14 December, with the shells' then
# small-strain membrane; now the bottom is 18.33 mm lower):
#   - liver: tetrahedral FEM (corotational), 787 tets on 229 nodes from
#     examples/meshes/liver_organ.msh, two flattened ellipsoidal lobes 195 mm wide, E = 4 kPa,
#     1060 kg/m^3 (0.83 kg); its nodes are 3-DOF, except those inside the ligament, which get a
#     rotation (6 DOF);
#   - diaphragm: a shell dome (spherical cap of radius 160 mm, 4 mm thick, 226 triangles from
#     examples/meshes/diaphragm_dome.msh), E = 5 MPa like a tendinous sheet, fixed on its rim;
#   - ligament: connective tissue (E = 100 kPa) in a vertical cylinder of radius 30 mm from
#     z = 24 mm, inside the top of the liver, up to the dome's apex (70 mm): it shares the 28
#     liver nodes and the 12 dome nodes inside it (summary.json: bodies.ligament.shared_frames)
#     and adds 90 Poisson-disk frames of its own (712 integration points).
# The liver starts at rest, drops onto the ligament and settles (mass-proportional damping),
# turning so that its centre of mass (at x = 7.8 mm, drawn by the left lobe) comes under the
# ligament (x = 20 mm). Measured after 1 s (50 steps of 20 ms): the liver's top
# node hangs 4.4 mm lower, its bottom 18.3 mm lower and 15 mm to +x, the left lobe's tip 22 mm
# lower, the dome's apex 4.2 mm lower; kinetic energy 4e-6 of the elastic; the rim carries
# 11.53 N, the weight of all three bodies (1.175 kg). The liver nodes' mean drop: 15.9 mm at
# 0.1 s, 18.5 mm at 0.2 s (overshoot), 15.5 mm from 0.4 s on; the farthest node (the right
# lobe's tip, swung by the turn) moves 44 mm. Meshes:
# scripts/mesh_liver.sh; time per step: docs/performance.md.
units: mm
gravity: [0, 0, -9.81]
bodies:
  - name: liver
    model: fem_tet
    formulation: corotational
    mesh: {file: meshes/liver_organ.msh}
    material: {young: 4000, poisson: 0.45}
    density: 1060
  - name: diaphragm
    model: shell
    thickness: 4
    mesh: {file: meshes/diaphragm_dome.msh}
    material: {young: 5.0e6, poisson: 0.45}
    density: 1060
  - name: ligament
    model: tissue
    region: {cylinder: {axis: z, radius: 30, length: 46.5, origin: [20, 0, 24]}}
    frames: {poisson_radius: 10, seed: 7}
    support_radius: 16
    integration: {poisson_radius: 5, seed: 8}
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
  tolerance: 1.0e-6
  max_iterations: 20
  rayleigh_mass: 10.0
  output_every: 5
