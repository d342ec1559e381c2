bodies:
  - name: b
    geometry: {box: {min: [0, 0, 0], max: [1, 1, 1]}}
    frames: {grid: [2000, 2000, 2000]}
    shape_function: shepard
    material: {law: stvk, young: 1000, poisson: 0.3}
    mass: 1
