# Still water 0.4 m deep in a 0.4 m wide tank with a fixed box wall (0.12 m x 0.08 m) submerged in
# it, fluid above and below the box: the fluid must stay at rest and the pressure settle to
# rho g (H - z) around the box. The fluid under the box's bottom face (a downward-facing wall, a
# "ceiling") is what used to break: until the wall velocity in div u* was mirrored about the
# predicted reference V_w + dt ((g - A_w) . n) n (docs/method.md, step 6) the rows under it
# drifted into pairs and the tank blew up (docs/validation.md). The box is aligned with the
# particle lattice at spacing 0.01 and 0.02 (tests/validation/test_submerged_box.cpp runs 0.02).
name: submerged_box_2d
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
    - {type: box, min: [0.14, 0.16], max: [0.26, 0.24]}
probes:
  # Shepard probes a kernel support (at d0 = 0.02) away from the box and the surface: closer, their
  # fluid neighbours lie on one side only and the estimate is biased by the hydrostatic gradient.
  - {name: p_z0.04, type: pressure, at: [0.2, 0.04]}
  - {name: p_under_box, type: pressure, at: [0.2, 0.10]}
  - {name: p_beside_box, type: pressure, at: [0.07, 0.2]}
  - {name: p_above_box, type: pressure, at: [0.2, 0.30]}
  - {name: surface, type: height, x: 0.07}
