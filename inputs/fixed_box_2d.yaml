# WIP (branch bodies-coupling): a fixed box (0.1 m x 0.05 m) submerged in the 2D still-water tank;
# buoyancy rho g V = 49.05 N/m. Measured: the vertical force is 48.8-49.3 N/m from 0.2 to 0.8 s,
# but the tank breaks up after about 1.2 s (a particle leaves through the floor at 1.6 s). The same
# tank without the box holds to 2 s at 2 ranks: the motion starts under the box's bottom-left
# corner (0.16-0.18, 0.15-0.17) from 0.4 s and grows (0.08 m/s at 0.6 s, 0.46 m/s at 1.4 s).
# Variants at 1 rank, time of the stop: body slip 1: 1.84 s; Shepard markers: 1.89 s; no wall
# repulsion: 1.24 s (PPE diverges); no gradient correction: 0.23 s. None cures it.
name: fixed_box_2d
dimension: 2
domain: {min: [-0.05, -0.05], max: [0.45, 0.6]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 2.0, dt: 5.0e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
output: {interval: 0.5, progress_every: 1000}
geometry:
  fluid:
    - {min: [0, 0], max: [0.4, 0.4]}
  walls:
    - {type: tank, min: [0, 0], max: [0.4, 0.5], layers: 3}
bodies:
  - name: box
    shape: {type: box, size: [0.1, 0.05]}
    density: 2000
    position: [0.2, 0.2]
    motion: fixed
