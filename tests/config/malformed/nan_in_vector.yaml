# expect: geometry.fluid.0.max.0: expected a finite number, got '.nan'
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [.nan, 0.5]  # <- error
particles:
  spacing: 0.05
