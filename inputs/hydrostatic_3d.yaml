# Still water 0.4 m deep (40 particles) in a 0.12 m x 0.12 m column tank.
name: hydrostatic_3d
dimension: 3
domain:
  min: [-0.1, -0.1, -0.1]
  max: [0.22, 0.22, 0.6]
fluid:
  density: 1000
  viscosity: 1.0e-6
  gravity: [0, 0, -9.81]
particles:
  spacing: 0.01
  h_factor: 1.3
time:
  end: 3.0
  dt: 5.0e-4
pressure:
  alpha: 0.01
  # Still water: tension kept and the corrected gradient (exact for the linear hydrostatic field).
  no_tension: false
  gradient_correction: true
  rtol: 1.0e-8
output:
  interval: 0.5
geometry:
  fluid:
    - {min: [0, 0, 0], max: [0.12, 0.12, 0.4]}
  walls:
    - {type: tank, min: [0, 0, 0], max: [0.12, 0.12, 0.5], layers: 3}
probes:
  - {name: p_z0.02, type: pressure, at: [0.06, 0.06, 0.02]}
  - {name: p_z0.10, type: pressure, at: [0.06, 0.06, 0.10]}
  - {name: p_z0.20, type: pressure, at: [0.06, 0.06, 0.20]}
  - {name: p_z0.30, type: pressure, at: [0.06, 0.06, 0.30]}
  - {name: p_z0.36, type: pressure, at: [0.06, 0.06, 0.36]}
  - {name: surface, type: height, x: 0.06}
