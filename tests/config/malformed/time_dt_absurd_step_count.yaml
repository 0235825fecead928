# expect: time.dt: the fixed step 1e-300 s makes 2e+298 steps to time.end = 0.02 s, more than 1e+09
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
particles:
  spacing: 0.05
time:
  end: 0.02
  dt: 1.0e-300  # <- error
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
