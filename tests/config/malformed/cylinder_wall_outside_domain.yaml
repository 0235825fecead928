# expect: geometry.walls.0.radius: the cylinder reaches x = 1.05 (centre +- radius), outside the domain, whose x range is [0, 1]
dimension: 2
domain: {min: [0, 0], max: [1, 1]}
particles: {spacing: 0.05}
time: {end: 0.1}
geometry:
  fluid:
    - {min: [0, 0], max: [1, 0.5]}
  walls:
    - type: cylinder
      centre: [0.9, 0.3]
      radius: 0.15  # <- error
