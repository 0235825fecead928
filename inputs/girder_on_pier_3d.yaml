# The girder of girder_on_pier_2d.yaml in a flume 0.2 m wide with glass side walls: a PLA girder
# (1161 kg/m^3, 0.16 m x 0.16 m x 0.04 m, 2 cm from each glass wall) resting on a fixed pier that
# spans the flume, above still water 0.1 m deep (the pier is 0.12 m high): the state before a
# surge arrives. Contact: E = 5e9 Pa, nu = 0.28,
# restitution 0.8, friction 0.05 girder–pier and 0.0 girder–glass (the source paper's values).
# It must stay put (tests/validation/test_contact_water.cpp runs it at 2 ranks for a short time;
# the long tier to its end).
name: girder_on_pier_3d
dimension: 3
domain: {min: [-0.05, -0.05, -0.05], max: [0.65, 0.25, 0.45]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, 0, -9.81]}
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
    - {min: [0, 0, 0], max: [0.6, 0.2, 0.1]}
  walls:
    - {type: tank, min: [0, 0, 0], max: [0.6, 0.2, 0.4], layers: 3, material: glass}
bodies:
  - name: pier
    shape: {type: box, size: [0.06, 0.2, 0.12]}
    density: 2400
    position: [0.3, 0.1, 0.06]
    motion: fixed
    material: pla
  - name: girder
    shape: {type: box, size: [0.16, 0.16, 0.04]}
    density: 1161
    position: [0.3, 0.1, 0.14]
    motion: free
    material: pla
probes:
  - {name: surface_upstream, type: height, x: 0.05}
