# expect: geometry.walls.0.axis: unknown value 'up' (expected one of: x, y, z)
dimension: 3
domain: {min: [0, 0, 0], max: [1, 1, 1]}
particles: {spacing: 0.05}
time: {end: 0.1}
geometry:
  fluid:
    - {min: [0, 0, 0], max: [1, 1, 0.5]}
  walls:
    - type: cylinder
      centre: [0.5, 0.5, 0]
      radius: 0.1
      axis: up  # <- error
      extent: [0, 0.8]
