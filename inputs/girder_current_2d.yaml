# A flat girder-like box (0.12 m x 0.03 m: 4 times as wide as high, density 1160 kg/m^3 = 1.16
# rho_w, the source paper's PLA girder) released at rest in the middle of a current of 0.2 m/s in
# water 0.16 m deep, periodic along the flow over a free-slip floor. The current carries and turns
# it while it sinks slowly: the coupling must stay stable (tests/validation/test_body_flow.cpp;
# docs/validation.md, "Girder in a current"). Particle shifting keeps the particle distribution
# regular in the flow around the box's corners; without it the flow past a box breaks up within
# 0.1-0.3 s (docs/rigid-bodies.md).
name: girder_current_2d
dimension: 2
domain:
  min: [0, -0.04]
  max: [0.4, 0.3]
  periodic: [true, false]
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 0.4, dt: 5.0e-4}  # by 0.6 s its lower corner is within 1 d0 of the floor (no contact model yet)
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
shifting: {enabled: true}
output: {interval: 0.05}
geometry:
  fluid:
    - {min: [0, 0], max: [0.4, 0.16], velocity: [0.2, 0]}
  walls:
    - {type: box, min: [0, -0.03], max: [0.4, 0], slip: 1}
bodies:
  - name: girder
    shape: {type: box, size: [0.12, 0.03]}
    density: 1160
    position: [0.15, 0.08]
    motion: free
probes:
  - {name: u_upstream, type: velocity, at: [0.05, 0.1], component: x}
