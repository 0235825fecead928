# A flat girder-like box (0.12 m x 0.03 m, 4:1, density 1.16 rho_w) dropped into the path of a
# dam-break surge: it falls freely for 0.13 s, the surge from a 0.4 m x 0.4 m column catches it
# 0.1 m above the floor, stops its fall (the upward load peaks at about 17 times its weight) and
# carries it downstream at up to 2 m/s, turning it nose-up (docs/validation.md, "Girder caught by
# a surge"; tests/validation/test_body_flow.cpp). No contact model yet: the run ends before the
# girder nears the floor or the far wall.
name: girder_surge_2d
dimension: 2
domain: {min: [-0.05, -0.05], max: [1.65, 0.8]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01, h_factor: 1.3}
time: {end: 0.3, cfl: 0.25, dt_max: 1.0e-3}
pressure: {alpha: 0.01, rtol: 1.0e-8}
# The dam-break settings (inputs/dambreak_2d.yaml) but the shift's 0.5, with which this case was
# validated: at 0.2 the girder turned by up to 0.57 degrees in a step (test_body_flow's bound 0.5).
shifting: {enabled: true, coefficient: 0.5}
output: {interval: 0.025}
geometry:
  fluid:
    - {min: [0, 0], max: [0.4, 0.4]}
  walls:
    - {type: tank, min: [0, 0], max: [1.6, 0.75], layers: 3}
bodies:
  - name: girder
    shape: {type: box, size: [0.12, 0.03]}
    density: 1160
    position: [0.55, 0.2]
    motion: free
probes:
  - {name: front, type: front, origin: 0.0}
