# expect: geometry.walls.0.type: unknown value 'sphere' (expected one of: box, tank, cylinder)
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
  walls:
    - type: sphere  # <- error
      min: [0, 0]
      max: [1, 1]
