# expect: geometry.walls.0.slip: must be in [0, 1], got 1.5
dimension: 2
domain:
  min: [-0.2, -0.2]
  max: [1.2, 1.2]
particles:
  spacing: 0.05
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
  walls:
    - type: tank
      min: [0, 0]
      max: [1, 1]
      slip: 1.5  # <- error
