# expect: contact.materials.0.poisson_ratio: must be in (-1, 0.5], got 0.6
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
    - {name: pla, youngs_modulus: 5.0e9, poisson_ratio: 0.6}  # <- error
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
