# Water thrown up at 2 m/s out of an open tank whose top is near the domain's: its upper rows
# leave through the top of the domain (domain.outflow).
name: outflow_2d
dimension: 2
domain:
  min: [-0.07, -0.07]
  max: [0.27, 0.25]
fluid:
  density: 1000
  gravity: [0, -9.81]
particles:
  spacing: 0.02
time:
  end: 0.05
  dt: 1.0e-3
output:
  interval: 0
geometry:
  fluid:
    - {min: [0, 0], max: [0.2, 0.2], velocity: [0, 2]}
  walls:
    - {type: tank, min: [0, 0], max: [0.2, 0.24], layers: 3}
