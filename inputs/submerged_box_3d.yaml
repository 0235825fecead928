# A fixed box (0.08 m x 0.08 m x 0.04 m, faces on the particle lattice's mid-lines at d0 = 1 and
# 2 cm, off the tank's centre along x) submerged in still water 0.24 m deep in a 0.24 m x 0.24 m
# tank: its hydrodynamic force is the buoyancy rho g V = 2.511 N upwards and its torque about its
# centre zero (tests/validation/test_bodies.cpp runs it at d0 = 2 cm; docs/validation.md, "Fixed
# submerged box").
name: submerged_box_3d
dimension: 3
domain: {min: [-0.08, -0.08, -0.08], max: [0.32, 0.32, 0.4]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, 0, -9.81]}
particles: {spacing: 0.01, h_factor: 1.3}
time: {end: 0.5, dt: 5.0e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
output: {interval: 0.1}
geometry:
  fluid:
    - {min: [0, 0, 0], max: [0.24, 0.24, 0.24]}
  walls:
    - {type: tank, min: [0, 0, 0], max: [0.24, 0.24, 0.3], layers: 3}
bodies:
  - name: box
    shape: {type: box, size: [0.08, 0.08, 0.04]}
    density: 2000
    position: [0.1, 0.12, 0.12]
    motion: fixed
probes:
  - {name: p_under_box, type: pressure, at: [0.1, 0.12, 0.09]}
  - {name: surface, type: height, x: 0.2}
