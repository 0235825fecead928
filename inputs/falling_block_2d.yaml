# A dense block falling through still water (Qiu 2017, 2D set-up as commonly reproduced): tank
# 0.15 m wide, water 0.131 m deep, a 0.02 m x 0.02 m block of density 2120 kg/m^3 released at
# rest with its centre at the surface. The data (tests/validation/data/qiu_2017_falling_block.csv)
# give the centre's height to t = 0.32 s, before the block reaches the bottom. Particle shifting
# keeps the flow past the block's corners together. Plot: postprocess/plot_falling_block.py;
# what sisph measures against the data: docs/validation.md, "Falling block".
name: falling_block_2d
dimension: 2
domain: {min: [-0.02, -0.02], max: [0.17, 0.25]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.0025}
# It reaches the floor at 0.334 s; the data go to 0.32 s, where this run ends. With its contact
# block (plastic on the tank's glass, below) it lands and rests on the floor when run on
# (--set time.end=...): tests/validation/test_contact_water.cpp.
time: {end: 0.325, dt: 2.5e-4}
# Without tension (the default): with it, the pressure at the block's top corners swung from
# +300 to -600 Pa from step to step as the water closed over it, drew a fluid particle there to
# 0.73 d0 of the block, where the body repulsion flung it off at 4 m/s (docs/validation.md).
pressure: {alpha: 0.01, gradient_correction: true, rtol: 1.0e-8}
shifting: {enabled: true}
output: {interval: 0.02}
geometry:
  fluid:
    - {min: [0, 0], max: [0.15, 0.131]}
  walls:
    - {type: tank, min: [0, 0], max: [0.15, 0.22], layers: 3, material: glass}
bodies:
  - name: block
    shape: {type: box, size: [0.02, 0.02]}
    density: 2120
    position: [0.075, 0.131]
    motion: free
    material: plastic
contact:
  materials:
    - {name: plastic, youngs_modulus: 2.0e9, poisson_ratio: 0.35}
    - {name: glass, youngs_modulus: 7.0e10, poisson_ratio: 0.22}
  pairs:
    - {materials: [plastic, glass], friction: 0.3, restitution: 0.5}
