# expect: geometry.walls.0.extent: hi = 0.2 is not greater than lo = 0.6 (a cylinder needs lo < hi)
dimension: 3
domain: {min: [0, 0, 0], max: [1, 1, 1]}
particles: {spacing: 0.05}
time: {end: 0.1}
geometry:
  fluid:
    - {min: [0, 0, 0], max: [1, 1, 0.5]}
  walls:
    - type: cylinder
      centre: [0.5, 0.5, 0.4]
      radius: 0.1
      extent: [0.6, 0.2]  # <- error
