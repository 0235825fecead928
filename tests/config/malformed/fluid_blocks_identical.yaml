# expect: geometry.fluid.1: overlaps geometry.fluid.0 ([0, 0] to [0.5, 0.5]): both would put particles at the same places; let the blocks touch instead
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
    - min: [0, 0]  # <- error
      max: [0.5, 0.5]
