# A free box of density 0.5 rho_w (0.12 m x 0.06 m: twice as wide as high, so it floats upright)
# released at rest at its draft (rho_b / rho_w) h = 0.03 m on still water 0.15 m deep: it must
# stay there, level (tests/validation/test_bodies.cpp; docs/validation.md, "Floating box").
# Known limitation: released 1 cm above its draft it sinks at 0.07 m/s and a rocking mode grows
# from 0.2 s (docs/rigid-bodies.md).
name: floating_box_2d
dimension: 2
domain: {min: [-0.05, -0.05], max: [0.45, 0.45]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 2.0, dt: 5.0e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
output: {interval: 0.1}
geometry:
  fluid:
    - {min: [0, 0], max: [0.4, 0.15]}
  walls:
    - {type: tank, min: [0, 0], max: [0.4, 0.3], layers: 3}
bodies:
  - name: box
    shape: {type: box, size: [0.12, 0.06]}
    density: 500
    position: [0.2, 0.15]
    motion: free
probes:
  - {name: surface_left, type: height, x: 0.04}
  - {name: surface_right, type: height, x: 0.36}
