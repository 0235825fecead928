# expect: geometry.walls.0.extent: required key missing
dimension: 3
domain: {min: [0, 0, 0], max: [1, 1, 1]}
particles: {spacing: 0.05}
time: {end: 0.1}
geometry:
  fluid:
    - {min: [0, 0, 0], max: [1, 1, 0.5]}
  walls:
    - type: cylinder  # <- error
      centre: [0.5, 0.5, 0]
      radius: 0.1
