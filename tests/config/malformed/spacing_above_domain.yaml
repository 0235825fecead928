# expect: particles.spacing: must be at most the domain's extent along x, 1.25, got 1e+308
# set: particles.spacing=1e308
dimension: 2
domain:
  min: [0, 0]
  max: [1.25, 1.5]
particles:
  spacing: 0.05
time:
  end: 0.1
geometry:
  fluid:
    - min: [0.2, 0.2]
      max: [0.5, 0.5]
  walls:
    - type: tank
      min: [0.2, 0.2]
      max: [1, 1]
