# expect: fluid.viscosity: must be >= 0, got -1e-06
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
particles:
  spacing: 0.05
fluid:
  viscosity: -1e-6  # <- error
