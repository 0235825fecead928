# expect: contact.materials.1.name: duplicate contact material name 'pla' (already used by contact.materials.0)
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
    - {name: pla, youngs_modulus: 3.0e10, poisson_ratio: 0.2}  # <- error
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
