# expect: domain.wibble: unknown key (expected one of: min, max, periodic, imbalance_tolerance, outflow)
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
  wibble: 3  # <- error
particles:
  spacing: 0.05
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
