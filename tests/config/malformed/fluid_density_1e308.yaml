# expect: fluid.density: must be at most 1e+06 kg/m^3 (denser than any material), got 1e+308
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
fluid:
  density: 1.0e+308  # <- error
particles:
  spacing: 0.05
time:
  end: 0.02
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
