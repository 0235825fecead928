# expect: geometry.fluid.1: the block is 0.02 wide along y, less than half of particles.spacing = 0.05: it would hold no particle
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
particles:
  spacing: 0.05
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
    - min: [0.6, 0.6]  # <- error
      max: [0.8, 0.62]
