# The peer comparison of issue 5 / docs/performance.md: inputs/dambreak_2d.yaml (column 1 m x 2 m
# in a 4 m tank, the geometry of DualSPHysics' CaseDambreakVal2D) at the peers' spacing 0.01 m,
# to t = 0.3 s (before the impact on the far wall).
name: dambreak_peer_2d
dimension: 2
domain:
  min: [-0.2, -0.2]
  max: [4.2, 6.0]   # tall enough for the run-up on the far wall
fluid:
  density: 1000
  viscosity: 1.0e-6
  gravity: [0, -9.81]
particles:
  spacing: 0.01
  h_factor: 1.3
time:
  end: 0.3
  cfl: 0.25
  dt_max: 2.0e-3
pressure:
  alpha: 0.01
  # 1e-5: the front at 0.1-0.3 s within 1.4 cm of 1e-6's, 27 % fewer iterations (docs/performance.md,
  # "Against the peers"; the 2D dam break at 2 cm: 1.80 % against Martin & Moyce).
  rtol: 1.0e-5
  # The fastest solver settings measured on this scene (docs/performance.md, "Speed against
  # accuracy": on the 2D dam break's front at 2 cm, with rtol 1e-5, 2.79 % against the defaults'
  # 2.34 %, within the toe's round-off spread): GMRES (one V-cycle an iteration), one smoothing
  # sweep each way of the V-cycle, and the AMG hierarchy kept over up to 5 steps (the rows stay
  # the same particles meanwhile).
  ksp_type: gmres
  smoother: forward_backward
  amg_reuse_steps: 5
shifting:
  enabled: true   # keeps the particle distribution regular through the impact on the far wall
  # 0.2, below the shift's own limit of about 0.25 (docs/method.md, step 10): 0.5 overshot, and
  # the clamp of 0.1 d0 a step made a particle at the upstream corner jump back and forth every
  # step, which at small CFL numbers drove pressure spikes that grew as 1 / dt (docs/reliability.md).
  coefficient: 0.2
output:
  interval: 0.1
geometry:
  fluid:
    - {min: [0, 0], max: [1, 2]}
  walls:
    - {type: tank, min: [0, 0], max: [4, 5.8], layers: 3}
probes:
  - {name: front, type: front, origin: 0.0}
  - {name: column_height, type: height, x: 0.02}
  - {name: p_right_wall, type: pressure, at: [3.98, 0.1]}
  - {name: p_base, type: pressure, at: [0.1, 0.1]}
