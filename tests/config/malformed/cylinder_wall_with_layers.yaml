# expect: geometry.walls.0.layers: not a key of a 'cylinder' wall in 2D (it takes: type, centre, radius, slip, material, motion)
dimension: 2
domain: {min: [0, 0], max: [1, 1]}
particles: {spacing: 0.05}
time: {end: 0.1}
geometry:
  fluid:
    - {min: [0, 0], max: [1, 0.5]}
  walls:
    - type: cylinder
      centre: [0.5, 0.3]
      radius: 0.1
      layers: 2  # <- error
