// Private to the solver module: the wall repulsion of the predictor (docs/method.md, step 3).
#pragma once

#include "../step_state.hpp"

namespace sisph::stages {

/// Baseline impermeability of walls (Monaghan 1994): a fluid particle closer than d0 to a wall
/// particle is pushed away with the acceleration D ((d0/r)^4 - (d0/r)^2) r_iw / r^2, D = 2 |g| H
/// (H the tallest fluid block: the squared speed of a fall from it). It vanishes at the lattice
/// distance d0, so fluid at rest on a wall feels nothing; the pressure cannot stop particles on
/// the free surface (p = 0) from sliding into a wall, this does. Body particles repel only the
/// fluid with a free-surface number density (n_i < beta n0 at x^n): a body accelerating into
/// the fluid brings its particles within d0 of the first fluid row before the pressure can part
/// them, and the stiff force flung that row at 2.9 m/s off the top of a light box rising at
/// 0.4 m/s; the water closing over a sinking block needs it (docs/rigid-bodies.md).
template <int D, class K>
std::vector<Vec<D>> wall_repulsion(const StepState<D>& s, const K& k) {
  const auto& P = s.P;
  const auto& nl = s.nl;
  const auto x = std::span<const Vec<D>>(P.x);
  std::vector<Vec<D>> a(nl.n_rows(), Vec<D>::Zero());
  if (!s.scene.boundary.repulsion) return a;
  // Walls repel at the positions the step heads for, x + dt u (the wall with its own velocity):
  // taken where the step starts, the stiff force let a free-surface particle arriving at
  // 5.7 m/s (0.3 d0 a step) cross its range in two steps and end behind the far wall at the 2D
  // dam break's impact (docs/method.md, step 3). Fluid at rest feels the same force.
  auto ahead = [&](std::size_t i) -> Vec<D> { return x[i] + s.dt * P.v[i]; };
  const double surface_n = s.scene.pressure.free_surface_threshold * s.c.n0;
  const double d0 = s.c.d0, d02 = d0 * d0, reach = k.support();
  // n_i (as number_density sums it) only for the rows a body particle could repel.
  auto near_a_body = [&](std::size_t i) {
    for (std::uint32_t j : nl.row(i)) {
      const double r2 = (x[i] - x[j]).squaredNorm();
      if (P.kind[j] == Kind::Body && r2 < d02 && r2 > 0.0) return true;
    }
    return false;
  };
  auto surface_like = [&](std::size_t i) {
    double n = k.w(0.0);
    for (std::uint32_t j : nl.row(i)) {
      const double r = (x[i] - x[j]).norm();
      if (r < reach && r > 0.0) n += k.w(r);
    }
    return n < surface_n;
  };
  const bool bodies = s.coupling.size() > 0;
  for (std::size_t i = 0; i < nl.n_rows(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const bool from_bodies = bodies && near_a_body(i) && surface_like(i);
    Vec<D> sum = a[i];  // in a register over the row (pair_loop.hpp, RowSum)
    for (std::uint32_t j : nl.row(i)) {
      if (P.kind[j] == Kind::Fluid || (P.kind[j] == Kind::Body && !from_bodies)) continue;
      const Vec<D> r = P.kind[j] == Kind::Wall ? Vec<D>(ahead(i) - ahead(j)) : Vec<D>(x[i] - x[j]);
      const double r2 = r.squaredNorm();
      if (r2 >= d02 || r2 == 0.0) continue;
      const double q2 = d02 / r2;
      sum += s.c.repulsion_strength * (q2 * q2 - q2) / r2 * r;
    }
    a[i] = sum;
  }
  return a;
}

}  // namespace sisph::stages
