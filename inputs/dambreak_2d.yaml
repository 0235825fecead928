# Dam break: a water column a = 1 m wide and H = 2a high released in a 4 m tank (Martin & Moyce
# 1952, H = 2a; the geometry of DualSPHysics' CaseDambreakVal2D).
name: dambreak_2d
dimension: 2
domain:
  min: [-0.2, -0.2]
  max: [4.2, 6.0]   # tall enough for the run-up on the far wall
fluid:
  density: 1000
  viscosity: 1.0e-6
  gravity: [0, -9.81]
particles:
  spacing: 0.02
  h_factor: 1.3
time:
  end: 0.8
  cfl: 0.25
  dt_max: 2.0e-3
pressure:
  alpha: 0.01
  # The peer scene's solver settings (inputs/dambreak_peer_2d.yaml is this scene at 1 cm): rtol
  # 1e-5, GMRES (one V-cycle an iteration), one smoothing sweep each way of the V-cycle, and the
  # AMG hierarchy kept over up to 5 steps (the rows stay the same particles meanwhile). At 2 cm
  # the front is 2.79 % from Martin & Moyce against 2.34 % with the default solver at rtol 1e-6,
  # within the toe's round-off spread, and the run is a fifth faster (docs/performance.md,
  # "Speed against accuracy").
  rtol: 1.0e-5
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
  interval: 0.05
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
