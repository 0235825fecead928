// The predictor of the step (docs/method.md, step 3) and the walls' motion it starts from.
#include "../surfaces.hpp"
#include "sisph/sph/operators.hpp"
#include "stages.hpp"
#include "wall_repulsion.hpp"

namespace sisph::stages {

template <int D>
void WallMotionAtStart<D>::run(StepState<D>& s) {
  s.now = surface_motion(s, s.t, std::span<const Vec<D>>(s.P.x), false);
  s.wall_step.clear();
  for (const auto& w : s.scene.walls)
    s.wall_step.push_back(to_vec<D>(w.motion.at(s.t + s.dt).displacement) -
                          to_vec<D>(w.motion.at(s.t).displacement));
}

template <int D>
void EddyViscosity<D>::run(StepState<D>& s) {
  const auto& P = s.P;
  with_kernel<D>(s.kernel, [&](const auto& k) {
    const auto grad = velocity_gradient<D>(s.nl, std::span<const Vec<D>>(P.x), k, s.c.grad_volume,
                                           std::span<const Vec<D>>(P.v));
    const double nu = s.scene.fluid.viscosity;
    s.mu.assign(P.size(), nu);
    const double cs_d = s.scene.fluid.smagorinsky_coefficient * s.c.d0;
    for (std::size_t i = 0; i < P.n_owned; ++i)
      if (P.kind[i] == Kind::Fluid) s.mu[i] = nu + smagorinsky_viscosity<D>(grad[i], cs_d);
  });
  s.halo.gather(s.mu);
}

template <int D>
void Predictor<D>::run(StepState<D>& s) {
  const auto& P = s.P;
  const auto x = std::span<const Vec<D>>(P.x);
  const double nu = s.scene.fluid.viscosity, dt = s.dt;
  with_kernel<D>(s.kernel, [&](const auto& k) {
    using K = std::decay_t<decltype(k)>;
    // Wall velocities from the markers: the no-slip / slip condition of the viscous term.
    std::vector<Vec<D>> vm(P.v);
    marker_velocity(s, vm, s.now);
    const auto lap = laplacian<D, K, Vec<D>>(
        s.nl, x, k, s.c.lap_volume, std::span<const Vec<D>>(vm), std::span<const double>(s.mu));
    const auto repulsion = wall_repulsion(s, k);
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      if (P.kind[i] == Kind::Fluid) {
        const Vec<D> visc = s.mu.empty() ? Vec<D>(nu * lap[i]) : Vec<D>(lap[i]);
        s.us[i] = P.v[i] + dt * (visc + s.c.gravity + repulsion[i]);
        s.xs[i] = P.x[i] + dt * s.us[i];
      } else {
        // Walls keep their velocity and move rigidly; bodies are on trial (BodyTrial).
        s.us[i] = P.v[i];
        if (P.kind[i] == Kind::Wall) s.xs[i] = P.x[i] + s.wall_shift(i);
      }
    }
  });
  s.halo.gather(s.us);
  s.halo.gather_positions(s.xs);
}

template struct WallMotionAtStart<2>;
template struct WallMotionAtStart<3>;
template struct EddyViscosity<2>;
template struct EddyViscosity<3>;
template struct Predictor<2>;
template struct Predictor<3>;

}  // namespace sisph::stages
