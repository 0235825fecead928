# expect: geometry.walls.0.min: x = -0.15 lies outside the domain, whose x range is [-0.1, 1.2] (the tank's outer face, its layers * spacing outside min/max)
dimension: 2
domain:
  min: [-0.1, -0.2]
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
      min: [0, 0]  # <- error: three layers of 0.05 m reach x = -0.15
      max: [1, 1]
      layers: 3
