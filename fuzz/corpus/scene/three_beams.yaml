# The paper's figure 3: three beams of E = 18000, 9000 and 3000 Pa (nu = 0.3, 0.3 kg each),
# clamped at x = 0 side by side and bent by their own weight: the softer, the lower.
# Each cross-section carries 9 frames (3 x 3) and 36 integration points (2 x 2 cells, per_cell 3:
# 6 x 6 Gauss points). The geometry is ours (the paper does not give it): 0.8 x 0.2 x 0.2 m,
# 9 frames along (cubic cells of 0.1 m), so a density of 9.4 kg/m^3 (a foam). The load parameter
# m g L^2 / (E I) is then 0.8, 1.6 and 4.7, and the clamp's bending strain (linear estimate)
# 5 %, 10 % and 29 %: from small to large deflection. A slenderer beam of 0.3 kg at these moduli
# strains beyond what Saint Venant-Kirchhoff can carry in compression (its stress peaks at a
# stretch of 1/sqrt(3)): with 0.3 x 0.1 x 0.1 m beams the 3 kPa one has no equilibrium near the
# full load and the static Newton stops.
# Static, gravity applied in 10 load steps.
gravity: [0, 0, -9.81]
bodies:
  - name: beam_18kPa
    geometry: {box: {min: [0, -0.1, -0.1], max: [0.8, 0.1, 0.1]}}
    frames: {grid: [9, 3, 3]}
    integration: {per_cell: 3}
    material: {law: stvk, young: 18000, poisson: 0.3}
    mass: 0.3
  - name: beam_9kPa
    geometry: {box: {min: [0, 0.3, -0.1], max: [0.8, 0.5, 0.1]}}
    frames: {grid: [9, 3, 3]}
    integration: {per_cell: 3}
    material: {law: stvk, young: 9000, poisson: 0.3}
    mass: 0.3
  - name: beam_3kPa
    geometry: {box: {min: [0, 0.7, -0.1], max: [0.8, 0.9, 0.1]}}
    frames: {grid: [9, 3, 3]}
    integration: {per_cell: 3}
    material: {law: stvk, young: 3000, poisson: 0.3}
    mass: 0.3
constraints:
  - {body: beam_18kPa, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
  - {body: beam_9kPa, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
  - {body: beam_3kPa, region: {box: {min: [-0.001, -1, -1], max: [0.001, 1, 1]}}, fix: all}
solver: {kind: static, load_steps: 10, max_iterations: 50, tolerance: 1.0e-10}
probes:
  - {name: tip_18kPa, body: beam_18kPa, point: [0.8, 0, 0]}
  - {name: tip_9kPa, body: beam_9kPa, point: [0.8, 0.4, 0]}
  - {name: tip_3kPa, body: beam_3kPa, point: [0.8, 0.8, 0]}
