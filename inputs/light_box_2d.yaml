# A light box (density 0.1 rho_w, 0.2 m x 0.1 m) released at rest fully submerged, its top 0.05 m
# (half its height) under the surface of still water 0.2 m deep in a 0.6 m wide tank (three box
# widths), d0 = 5 mm: its floating draft (rho_b / rho_w) h = 0.01 m is two spacings. Buoyancy
# lifts it; it breaches the surface at about 0.5 m/s and ends floating near its floating height
# (the level the water falls to once the box is out, 0.17 m, plus h/2 minus the draft: 0.21 m).
# The tank's walls (1 m) and the domain (1.1 m) are tall for the splash of the breach.
# The breach leaves about 7 J/m of kinetic energy in the water: waves of some 5 cm in a tank
# 0.17 m deep that break. Without a turbulence model the run dissipates almost none of it (the
# total energy stays within 1.5 J/m to 1.4 s) and the breaking waves throw spray to the top of
# the walls; the Smagorinsky eddy viscosity with Cs d0 = 0.3 d0 (the common Cs = 0.12 with the
# kernel support 2h = 2.6 d0 as the filter width) takes the energy out where the waves break and
# leaves the rise as it was (docs/validation.md, "Light box rising").
# tests/validation/test_light_box.cpp; docs/validation.md, "Light box rising"; known
# limitations in docs/rigid-bodies.md.
name: light_box_2d
dimension: 2
domain: {min: [-0.05, -0.05], max: [0.65, 1.1]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81], turbulence: smagorinsky,
        smagorinsky_coefficient: 0.3}
particles: {spacing: 0.005}
time: {end: 2.0, dt: 2.5e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
shifting: {enabled: true, scaling: velocity}
output: {interval: 0.05}
geometry:
  fluid:
    - {min: [0, 0], max: [0.6, 0.2]}
  walls:
    - {type: tank, min: [0, 0], max: [0.6, 1.0], layers: 3}
bodies:
  - name: box
    shape: {type: box, size: [0.2, 0.1]}
    density: 100
    position: [0.3, 0.1]
    motion: free
probes:
  - {name: surface_left, type: height, x: 0.04}
  - {name: surface_right, type: height, x: 0.56}
