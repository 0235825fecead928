# expect: output.checkpoint_interval: expected a finite number, got '.inf'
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
  spacing: 0.05
output:
  checkpoint_interval: .inf  # <- error
