# expect: fluid.gravity: its magnitude must be at most 981000 m/s^2 (1e5 g), got 1e+308
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
fluid:
  gravity: [0, -1.0e+308]  # <- error
particles:
  spacing: 0.05
time:
  end: 0.02
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
