# expect: particles.spacing: expected a finite number, got '.nan'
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
  spacing: .nan  # <- error
