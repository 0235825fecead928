# Transient Couette flow (../shared/validation/analytic.md): plates at y = 0 (at rest) and y = L =
# 1 mm (moving along x at V0 = 1.25e-5 m/s from t = 0), periodic along x, no slip, no body force.
# u(L/2) = 2.30e-7, 3.63e-6, 6.25e-6 m/s at t = 0.0225, 0.1125, 1 s. 30 particles across.
name: couette_2d
dimension: 2
domain:
  min: [0, -0.0001666666667]
  max: [0.0005333333333, 0.001166666667]
  periodic: [true, false]
fluid:
  density: 1000
  viscosity: 1.0e-6
  gravity: [0, 0]
particles:
  spacing: 3.333333333e-05
time:
  end: 1.0
pressure:
  no_tension: false
output:
  interval: 0.1
geometry:
  fluid:
    - {min: [0, 0], max: [0.0005333333333, 0.001]}
  walls:
    - {type: box, min: [0, -0.0001], max: [0.0005333333333, 0], slip: 0}
    - type: box
      min: [0, 0.001]
      max: [0.0005333333333, 0.0011]
      slip: 0
      motion: {type: velocity, velocity: [1.25e-5, 0]}
probes:
  - {name: u_centre, type: velocity, at: [0.0002666666667, 0.0005], component: x}
