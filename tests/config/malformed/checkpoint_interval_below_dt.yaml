# expect: output.checkpoint_interval: must be 0 (none) or at least the smallest time step, time.dt = 0.001, got 1e-15
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
particles:
  spacing: 0.05
time:
  end: 0.1
  dt: 0.001
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
output:
  checkpoint_interval: 1e-15  # <- error
