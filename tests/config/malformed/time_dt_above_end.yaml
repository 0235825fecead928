# expect: time.dt: the fixed step must be at most time.end = 0.02, got 1
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
particles:
  spacing: 0.05
time:
  end: 0.02
  dt: 1  # <- error
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
