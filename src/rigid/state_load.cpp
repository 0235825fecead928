#include "sisph/rigid/state_load.hpp"

#include <algorithm>

namespace sisph::rigid {
namespace {

template <int D>
void split(std::span<const double> q, Vec<D>& f, AngularVec<D>& tq) {
  for (int c = 0; c < D; ++c) f[c] = q[static_cast<std::size_t>(c)];
  if constexpr (D == 2) {
    tq = q[2];
  } else {
    tq = Vec<3>(q[3], q[4], q[5]);
  }
}

}  // namespace

template <int D>
int advance_bodies(std::span<RigidBody<D>> bodies, std::span<const double> held,
                   StateLoad<D>* extra, double t, double dt) {
  constexpr auto nq = static_cast<std::size_t>(StateLoad<D>::nq);
  Vec<D> f;
  AngularVec<D> tq;
  if (extra == nullptr) {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      split<D>(held.subspan(b * nq, nq), f, tq);
      bodies[b].step(f, tq, dt);
    }
    return 1;
  }
  extra->begin_trial(t, dt);
  std::vector<double> load(held.begin(), held.end());
  extra->add(std::span<const RigidBody<D>>(bodies.data(), bodies.size()), t, 0.0,
             std::span<double>(load));
  double done = 0.0;
  int steps = 0;
  while (done < dt) {
    const double left = dt - done;
    double h =
        extra->substep(std::span<const RigidBody<D>>(bodies.data(), bodies.size()), t + done, left);
    h = std::clamp(h, 0.0, left);
    // The last sub-step takes what is left once it is within a part in 1e9 of the step.
    if (h <= 0.0 || left - h < 1e-9 * dt) h = left;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      split<D>(std::span<const double>(load).subspan(b * nq, nq), f, tq);
      bodies[b].kick(f, tq, 0.5 * h);
      bodies[b].drift(h);
    }
    done = h == left ? dt : done + h;
    std::copy(held.begin(), held.end(), load.begin());
    extra->add(std::span<const RigidBody<D>>(bodies.data(), bodies.size()), t + done, h,
               std::span<double>(load));
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      split<D>(std::span<const double>(load).subspan(b * nq, nq), f, tq);
      bodies[b].kick(f, tq, 0.5 * h);
    }
    ++steps;
  }
  return steps;
}

template int advance_bodies<2>(std::span<RigidBody<2>>, std::span<const double>, StateLoad<2>*,
                               double, double);
template int advance_bodies<3>(std::span<RigidBody<3>>, std::span<const double>, StateLoad<3>*,
                               double, double);

}  // namespace sisph::rigid
