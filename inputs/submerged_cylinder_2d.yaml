# Still water 0.4 m deep in a 0.4 m wide tank with a fixed cylinder wall (a disc of radius 0.05 m
# in 2D) submerged in it: the fluid must stay at rest and the pressure settle to rho g (H - z)
# around the cylinder. The cylinder's wall particles are the lattice points inside its circle (a
# staircase), its virtual markers mirror across the exact circle (docs/method.md, step 6).
# tests/validation/test_submerged_cylinder.cpp runs it at d0 = 0.02.
name: submerged_cylinder_2d
dimension: 2
domain: {min: [-0.08, -0.08], max: [0.48, 0.6]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 2.0, dt: 5.0e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
output: {interval: 0.5}
geometry:
  fluid:
    - {min: [0, 0], max: [0.4, 0.4]}
  walls:
    - {type: tank, min: [0, 0], max: [0.4, 0.5], layers: 3}
    - {type: cylinder, centre: [0.2, 0.2], radius: 0.05}
probes:
  # A kernel support (at d0 = 0.02) away from the cylinder and the surface (see
  # submerged_box_2d.yaml).
  - {name: p_z0.04, type: pressure, at: [0.2, 0.04]}
  - {name: p_under_cylinder, type: pressure, at: [0.2, 0.09]}
  - {name: p_left_of_cylinder, type: pressure, at: [0.08, 0.2]}
  - {name: p_right_of_cylinder, type: pressure, at: [0.32, 0.2]}
  - {name: p_above_cylinder, type: pressure, at: [0.2, 0.31]}
  - {name: surface, type: height, x: 0.07}
