# A fixed box (0.1 m x 0.06 m, faces on the particle lattice's mid-lines) submerged in the 2D
# still-water tank: its hydrodynamic force is the buoyancy rho g V = 58.86 N/m upwards and its
# torque zero (tests/validation/test_bodies.cpp; docs/validation.md, "Fixed submerged box").
name: fixed_box_2d
dimension: 2
domain: {min: [-0.05, -0.05], max: [0.45, 0.6]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 0.5, dt: 5.0e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
output: {interval: 0.1}
geometry:
  fluid:
    - {min: [0, 0], max: [0.4, 0.4]}
  walls:
    - {type: tank, min: [0, 0], max: [0.4, 0.5], layers: 3}
bodies:
  - name: box
    shape: {type: box, size: [0.1, 0.06]}
    density: 2000
    position: [0.2, 0.2]
    motion: fixed
