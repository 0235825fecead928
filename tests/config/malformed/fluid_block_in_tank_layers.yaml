# expect: geometry.fluid.0: reaches into the layers of geometry.walls.0 (a tank with inner faces [0.1, 0.1] to [0.9, 0.9] and layers * particles.spacing = 0.15 outside them): its particles there would sit inside the wall
dimension: 2
domain:
  min: [-0.1, -0.1]
  max: [1.1, 1.1]
particles:
  spacing: 0.05
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0.1]  # <- error
      max: [0.5, 0.5]
  walls:
    - type: tank
      min: [0.1, 0.1]
      max: [0.9, 0.9]
      layers: 3
      open_top: true
