# A girder of the source paper's PLA (1161 kg/m^3; E = 5.0e5 N/cm^2 = 5e9 Pa, nu = 0.28) resting
# on a fixed pier in still water, half submerged: its weight less its buoyancy rests on the pier
# through the contact model (Hertz–Mindlin, restitution 0.8, friction 0.05 girder–pier and 0.0
# girder–glass, docs/rigid-bodies.md "Contact"). It must stay put for 2 s at the paper's
# dt = 0.0005 s: penetration below 1 % of d0, no rocking or jitter that grows
# (tests/validation/test_contact_water.cpp).
name: girder_on_pier_2d
dimension: 2
domain: {min: [-0.05, -0.05], max: [0.65, 0.45]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 2.0, dt: 5.0e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
output: {interval: 0.1}
contact:
  materials:
    - {name: pla, youngs_modulus: 5.0e9, poisson_ratio: 0.28}
    - {name: glass, youngs_modulus: 7.0e10, poisson_ratio: 0.22}
  pairs:
    - {materials: [pla, pla], friction: 0.05, restitution: 0.8}
    - {materials: [pla, glass], friction: 0.0, restitution: 0.8}
geometry:
  fluid:
    - {min: [0, 0], max: [0.6, 0.14]}
  walls:
    - {type: tank, min: [0, 0], max: [0.6, 0.4], layers: 3, material: glass}
bodies:
  - name: pier
    shape: {type: box, size: [0.06, 0.12]}
    density: 2400
    position: [0.3, 0.06]
    motion: fixed
    material: pla
  - name: girder
    shape: {type: box, size: [0.16, 0.04]}
    density: 1161
    position: [0.3, 0.14]
    motion: free
    material: pla
probes:
  - {name: surface_left, type: height, x: 0.05}
  - {name: surface_right, type: height, x: 0.55}
