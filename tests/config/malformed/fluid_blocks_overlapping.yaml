# expect: geometry.fluid.2: overlaps geometry.fluid.0 ([0, 0] to [0.5, 0.5]): both would put particles at the same places
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
particles:
  spacing: 0.05
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
    - min: [0.5, 0]
      max: [1, 0.5]
    - min: [0.25, 0.25]  # <- error
      max: [0.4, 0.75]
