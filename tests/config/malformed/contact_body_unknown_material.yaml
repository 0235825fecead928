# expect: bodies.0.material: unknown contact material 'steel' (expected one of: pla, concrete)
dimension: 2
domain:
  min: [-0.2, -0.2]
  max: [1.2, 1.2]
particles:
  spacing: 0.05
time:
  end: 0.1
contact:
  materials:
    - {name: pla, youngs_modulus: 5.0e9, poisson_ratio: 0.28}
    - {name: concrete, youngs_modulus: 3.0e10, poisson_ratio: 0.2}
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
bodies:
  - name: b
    shape: {type: box, size: [0.1, 0.1]}
    density: 500
    position: [0.8, 0.8]
    material: steel  # <- error
