# expect: geometry.walls.0.extent: the cylinder reaches z = 1.2 (extent), outside the domain, whose z range is [0, 1]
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
      extent: [0, 1.2]  # <- error
