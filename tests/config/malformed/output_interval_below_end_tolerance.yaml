# expect: output.interval: must be 0 (none) or at least 1e-9 time.end = 0.001, got 1e-06
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
particles:
  spacing: 0.05
time:
  end: 1000000
  dt_min: 1e-7
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
output:
  interval: 1e-6  # <- error
