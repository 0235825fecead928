# expect: geometry.walls.0.radius: required key missing
dimension: 2
domain: {min: [0, 0], max: [1, 1]}
particles: {spacing: 0.05}
time: {end: 0.1}
geometry:
  fluid:
    - {min: [0, 0], max: [1, 0.5]}
  walls:
    - type: cylinder  # <- error
      centre: [0.5, 0.3]
