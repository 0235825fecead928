// Private to the solver module: where the walls and bodies are and how they move, for the stages.
#pragma once

#include "sisph/boundary/wall_pressure.hpp"
#include "step_state.hpp"

namespace sisph {

/// Wall geometry at time tt (each wall displaced by its motion), the bodies at their current
/// pose (tt is the time of the bodies' state).
template <int D>
WallSet<D> walls_at(const StepState<D>& s, double tt) {
  WallSet<D> w = s.walls0;
  for (std::size_t i = 0; i < w.shapes.size(); ++i)
    w.shapes[i] = w.shapes[i].translated(to_vec<D>(s.scene.walls[i].motion.at(tt).displacement));
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    w.bodies[b].centre = s.coupling.body(b).state().position;
    w.bodies[b].rotation = s.coupling.body(b).rotation();
  }
  return w;
}

/// Velocity, acceleration and slip of every wall and body particle among x: walls by their
/// motion at time tt, bodies at the start of the step (`next` false) or at its end on trial.
template <int D>
SurfaceMotion<D> surface_motion(const StepState<D>& s, double tt, std::span<const Vec<D>> x,
                                bool next) {
  SurfaceMotion<D> m;
  m.resize(x.size());
  std::vector<WallMotion::State> wall;
  for (const auto& w : s.scene.walls) wall.push_back(w.motion.at(tt));
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (s.P.kind[i] != Kind::Wall) continue;
    const auto w = static_cast<std::size_t>(s.P.tag[i]);
    m.velocity[i] = to_vec<D>(wall[w].velocity);
    m.acceleration[i] = to_vec<D>(wall[w].acceleration);
    m.slip[i] = s.scene.walls[w].slip;
  }
  s.coupling.fill_motion(m, std::span<const Kind>(s.P.kind), std::span<const std::int32_t>(s.P.tag),
                         x, next);
  return m;
}

/// The extrapolated wall-pressure rows of the PPE at x* with the motion s.next (walls at t + dt,
/// bodies on trial): WallPressureRows, and again after each update of the bodies' trial motion.
template <int D>
void update_wall_rows(StepState<D>& s) {
  with_kernel<D>(s.kernel, [&](const auto& k) {
    s.walls = extrapolated_pressure_rows<D>(s.nl, std::span<const Vec<D>>(s.xs), k,
                                            std::span<const Kind>(s.P.kind), s.next, s.c.gravity,
                                            s.c.rho0, s.scene.pressure.no_tension);
  });
}

/// Field u with the owned wall entries from their markers, then refreshed on the ghosts.
template <int D>
void marker_velocity(StepState<D>& s, std::vector<Vec<D>>& u, const SurfaceMotion<D>& motion,
                     double kick = 0.0) {
  apply_marker_velocity<D>(s.markers, std::span<const Kind>(s.P.kind), motion, std::span<Vec<D>>(u),
                           s.c.gravity, kick);
  s.halo.gather(u);
}

}  // namespace sisph
