# Still water 0.1 m deep (40 particles at d0 = 2.5 mm) over a floor, periodic along x and y: a
# horizontally unbounded layer, the 3D hydrostatic column without side walls (their edges and
# corners are in hydrostatic_3d). 8 x 8 x 40 fluid particles: the halo (3 support radii with
# walls) must be shorter than the period.
name: hydrostatic_layer_3d
dimension: 3
domain:
  min: [0, 0, -0.02]
  max: [0.02, 0.02, 0.2]
  periodic: [true, true, false]
fluid:
  density: 1000
  viscosity: 1.0e-6
  gravity: [0, 0, -9.81]
particles:
  spacing: 0.0025
  h_factor: 1.3
time:
  end: 1.1
  dt: 5.0e-4
pressure:
  alpha: 0.01
  # Still water: tension kept and the corrected gradient (exact for the linear hydrostatic field).
  no_tension: false
  gradient_correction: true
  rtol: 1.0e-8
output:
  interval: 0.25
geometry:
  fluid:
    - {min: [0, 0, 0], max: [0.02, 0.02, 0.1]}
  walls:
    - {type: box, min: [0, 0, -0.0075], max: [0.02, 0.02, 0]}
probes:
  - {name: p_z0.005, type: pressure, at: [0.01, 0.01, 0.005]}
  - {name: p_z0.025, type: pressure, at: [0.01, 0.01, 0.025]}
  - {name: p_z0.050, type: pressure, at: [0.01, 0.01, 0.05]}
  - {name: p_z0.075, type: pressure, at: [0.01, 0.01, 0.075]}
  - {name: p_z0.090, type: pressure, at: [0.01, 0.01, 0.09]}
  - {name: surface, type: height, x: 0.01}
