# expect: geometry.walls.0.radius: not a key of a 'tank' wall (it takes: type, min, max, layers, open_top, slip, material, motion)
dimension: 2
domain: {min: [0, 0], max: [1, 1]}
particles: {spacing: 0.05}
time: {end: 0.1}
geometry:
  fluid:
    - {min: [0, 0], max: [1, 0.5]}
  walls:
    - type: tank
      min: [0, 0]
      max: [1, 1]
      radius: 0.1  # <- error
