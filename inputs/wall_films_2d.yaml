# Films of water running down the walls of a tank towards a shallow pool, with tension allowed
# (as still water needs it): a film two particles thick on the right wall and one particle thick
# on the left, from 0.1 m to 0.3 m, fall freely above water 0.04 m deep. A film is bounded by air,
# so its pressure is the atmosphere's; without the no-pull rows of boundary/wall_film.hpp its
# solved pressure swung between suction onto the wall and repulsion from 0.06 s on, and the fluid
# gained 3 % of its mechanical energy by 0.09 s (27 % by 0.2 s). The run ends at 0.09 s, before
# the films land at 0.1 s (tests/validation/test_extremes, FilmsRunDownTheWalls; docs/method.md,
# step 8).
name: wall_films_2d
dimension: 2
domain: {min: [-0.05, -0.05], max: [0.25, 0.4]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.005}
time: {end: 0.09, dt: 2.5e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
shifting: {enabled: true, scaling: velocity}
output: {interval: 0.01}
geometry:
  fluid:
    - {min: [0, 0], max: [0.2, 0.04]}
    - {min: [0.19, 0.1], max: [0.2, 0.3]}
    - {min: [0, 0.1], max: [0.005, 0.3]}
  walls:
    - {type: tank, min: [0, 0], max: [0.2, 0.35], layers: 3}
