# Transient Poiseuille flow (Morris, Fox & Zhu 1997; ../shared/validation/analytic.md): plates at
# y = 0 and y = L = 1 mm, periodic along x, body force F = 1e-4 m/s^2 along the plates, no slip.
# Centreline speed 2.233e-6, 4.235e-6, 8.250e-6, 1.110e-5, 1.25e-5 m/s at t = 0.0225, 0.045, 0.1125,
# 0.225 s and at steady state. 30 particles across (d0 = L / 30).
name: poiseuille_2d
dimension: 2
domain:
  min: [0, -0.0001666666667]
  max: [0.0005333333333, 0.001166666667]
  periodic: [true, false]
fluid:
  density: 1000
  viscosity: 1.0e-6
  gravity: [1.0e-4, 0]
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
    - {type: box, min: [0, 0.001], max: [0.0005333333333, 0.0011], slip: 0}
probes:
  - {name: u_centre, type: velocity, at: [0.0002666666667, 0.0005], component: x}
