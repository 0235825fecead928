#pragma once
/// Helpers for the dry contact tests: a StateLoad that forwards to a ContactLoad and records what
/// it sees at every sub-step, and a run loop over advance_bodies.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "sisph/contact/contact_load.hpp"
#include "sisph/rigid/state_load.hpp"

namespace sisph::contact::testing {

/// Forwards to `inner` and records, at every evaluation, the largest contact force on body 0, the
/// first and last time it had an active contact point and, when `gap` is set (the gap of body 0
/// from the solid it hits, from the bodies), the times the gap crosses zero (interpolated linearly
/// between evaluations).
template <int D>
class Recorder final : public rigid::StateLoad<D> {
 public:
  explicit Recorder(ContactLoad<D>& inner) : inner_(inner) {}
  void begin_trial(double t, double dt) override { inner_.begin_trial(t, dt); }
  double substep(std::span<const rigid::RigidBody<D>> b, double t, double remaining) override {
    return inner_.substep(b, t, remaining);
  }
  void add(std::span<const rigid::RigidBody<D>> b, double t, double h,
           std::span<double> load) override {
    inner_.add(b, t, h, load);
    ++evaluations;
    if (gap) {
      const double g = gap(b);
      if (evaluations > 1 && (g < 0.0) != (last_gap_ < 0.0)) {
        const double tc = last_t_ + (t - last_t_) * last_gap_ / (last_gap_ - g);
        (g < 0.0 ? touch : leave) = tc;
      }
      last_gap_ = g;
      last_t_ = t;
    }
    if (inner_.active_points(0) > 0) {
      if (first < 0.0) first = t;
      last = t;
      peak = std::max(peak, inner_.force(0).norm());
      lowest = std::min(lowest, inner_.force(0)[D - 1]);
      clipped += inner_.force(0)[D - 1] == 0.0 ? 1 : 0;
    }
  }
  void commit() override { inner_.commit(); }
  std::vector<double> pack() const override { return inner_.pack(); }
  void unpack(std::span<const double> s) override { inner_.unpack(s); }

  double peak = 0.0, first = -1.0, last = -1.0, touch = -1.0, leave = -1.0;
  double lowest = 1e300;  ///< smallest force on body 0 along the last axis while in contact
  int clipped = 0;        ///< evaluations in contact with that force exactly zero
  long evaluations = 0;
  std::function<double(std::span<const rigid::RigidBody<D>>)> gap;

 private:
  ContactLoad<D>& inner_;
  double last_gap_ = 0.0, last_t_ = 0.0;
};

/// Gravity (or any constant acceleration) as the held load of each body.
template <int D>
std::vector<double> held_gravity(const std::vector<rigid::RigidBody<D>>& bodies, const Vec<D>& g) {
  constexpr int nq = rigid::StateLoad<D>::nq;
  std::vector<double> held(bodies.size() * nq, 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (int k = 0; k < D; ++k)
      held[b * nq + static_cast<std::size_t>(k)] = bodies[b].mass() * g[k];
  return held;
}

/// Advances the bodies in steps of dt, committing each, until `stop(t)` or t_end.
template <int D, class Stop>
double run(std::vector<rigid::RigidBody<D>>& bodies, rigid::StateLoad<D>& load,
           const std::vector<double>& held, double dt, double t_end, Stop stop) {
  double t = 0.0;
  while (t < t_end - 1e-12 * dt) {
    rigid::advance_bodies<D>(std::span<rigid::RigidBody<D>>(bodies), held, &load, t, dt);
    load.commit();
    t += dt;
    if (stop(t)) break;
  }
  return t;
}

inline Material rigid_material() { return Material{"rigid", 1e40, 0.0}; }

}  // namespace sisph::contact::testing
