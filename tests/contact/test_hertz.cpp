#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "contact_fixture.hpp"
#include "sisph/contact/law.hpp"
#include "sisph/core/error.hpp"

using namespace sisph;
using namespace sisph::contact;
using namespace sisph::contact::testing;

namespace {

/// analytic.md: Al-alloy sphere R = 0.1 m, E = 70 GPa, nu = 0.3, rho = 2699 on a rigid wall.
constexpr double kR = 0.1, kE = 70e9, kNu = 0.3, kRho = 2699.0;

struct Impact {
  double peak, duration, restitution;
  double lowest = 0.0;  ///< smallest normal force in contact
  int clipped = 0;      ///< evaluations in contact with the force clipped to zero
};

/// A sphere (3D) or disc (2D) dropped at speed v on a floor (the solid z < 0), no gravity.
template <int D>
Impact normal_impact(double v, double e, int steps_per_contact) {
  ContactParams p;
  p.materials = {Material{"al", kE, kNu}, rigid_material()};
  p.pairs = {PairProperties{"al", "rigid", 0.0, e}};
  p.body_material = {"al"};
  p.wall_material = {"rigid"};
  p.steps_per_contact = steps_per_contact;
  WallShape<D> floor;
  floor.lo = Vec<D>::Constant(-1.0);
  floor.hi = Vec<D>::Constant(1.0);
  floor.hi[D - 1] = 0.0;
  std::vector<rigid::RigidBody<D>> bodies;
  bodies.emplace_back(rigid::SphereShape<D>{kR}, rigid::Density{kRho}, rigid::Dofs<D>::all_free());
  Vec<D> x = Vec<D>::Zero(), u = Vec<D>::Zero();
  x[D - 1] = kR + 1e-6;
  u[D - 1] = -v;
  bodies[0].set_pose(x, rigid::identity_orientation<D>());
  bodies[0].set_velocity(u, rigid::zero_angular<D>());
  ContactLoad<D> contact(p, {floor}, bodies);
  Recorder<D> rec(contact);
  rec.gap = [](std::span<const rigid::RigidBody<D>> b) {
    return b[0].state().position[D - 1] - kR;
  };
  const std::vector<double> held(bodies.size() * rigid::StateLoad<D>::nq, 0.0);
  // Steps of 1 ms, longer than the contact: the sub-steps are the contact load's own.
  run<D>(bodies, rec, held, 1e-3, 0.05,
         [&](double) { return rec.last > 0.0 && contact.active_points(0) == 0; });
  return Impact{rec.peak, rec.leave - rec.touch, bodies[0].state().velocity[D - 1] / v, rec.lowest,
                rec.clipped};
}

/// Hertz: delta_max = (15 m v^2 / (16 E* sqrt(R)))^(2/5), F_max = 4/3 E* sqrt(R) delta^1.5,
/// t_c = 2.94392 delta_max / v.
template <int D>
Impact hertz(double v) {
  const double es = kE / (1.0 - kNu * kNu);
  const double m =
      kRho * (D == 3 ? 4.0 / 3.0 * std::numbers::pi * kR * kR * kR : std::numbers::pi * kR * kR);
  const double dmax = std::pow(15.0 * m * v * v / (16.0 * es * std::sqrt(kR)), 0.4);
  return Impact{4.0 / 3.0 * es * std::sqrt(kR) * std::pow(dmax, 1.5), 2.94392 * dmax / v, 1.0};
}

}  // namespace

TEST(ContactHertz, DampingCalibrationReproducesTheRestitution) {
  EXPECT_EQ(hertz_damping_alpha(1.0), 0.0);
  EXPECT_NEAR(hertz_restitution(0.0), 1.0, 1e-6);
  double previous = 0.0;
  for (double e : {0.9, 0.8, 0.5, 0.3}) {
    const double a = hertz_damping_alpha(e);
    EXPECT_NEAR(hertz_restitution(a), e, 1e-8);
    EXPECT_GT(a, previous);  // more damping, less restitution
    previous = a;
    std::cout << "e = " << e << ": alpha = " << a << "\n";
  }
  EXPECT_THROW(hertz_damping_alpha(0.0), InputError);
  EXPECT_THROW(hertz_damping_alpha(1.1), InputError);
}

TEST(ContactHertz, SphereOnPlateMatchesHertzPeakForceAndContactTime) {
  const Impact ref = hertz<3>(0.2);
  EXPECT_NEAR(ref.peak, 11.37e3, 0.01e3);  // analytic.md
  EXPECT_NEAR(ref.duration, 0.732e-3, 0.001e-3);
  // Elastic, and the default sub-step; then 4 times finer: within 3 %, and converging.
  for (int steps : {50, 200}) {
    const Impact got = normal_impact<3>(0.2, 1.0, steps);
    std::cout << steps << " sub-steps per contact: F_max = " << got.peak << " N (Hertz " << ref.peak
              << "), t_c = " << got.duration * 1e3 << " ms (Hertz " << ref.duration * 1e3
              << "), e = " << got.restitution << "\n";
    const double tol = steps == 50 ? 0.03 : 0.01;
    EXPECT_NEAR(got.peak / ref.peak, 1.0, tol);
    EXPECT_NEAR(got.duration / ref.duration, 1.0, tol);
    EXPECT_NEAR(got.restitution, 1.0, 0.01);
  }
}

TEST(ContactHertz, DiscOnPlateMatchesTheSameLawPerUnitDepth) {
  const Impact ref = hertz<2>(0.2);
  const Impact got = normal_impact<2>(0.2, 1.0, 50);
  EXPECT_NEAR(got.peak / ref.peak, 1.0, 0.03);
  EXPECT_NEAR(got.duration / ref.duration, 1.0, 0.03);
}

TEST(ContactHertz, RestitutionWithinTwoPercentAtEverySpeed) {
  for (double e : {0.3, 0.8, 1.0})
    for (double v : {0.1, 1.0, 3.0}) {
      const Impact got = normal_impact<3>(v, e, 50);
      std::cout << "target e = " << e << ", v = " << v << " m/s: e = " << got.restitution
                << ", F_max = " << got.peak << " N\n";
      EXPECT_NEAR(got.restitution / e, 1.0, 0.02) << "e = " << e << ", v = " << v;
      EXPECT_LE(got.restitution, 1.0 + 1e-3);
      EXPECT_GE(got.lowest, 0.0);  // never attracting
      // Damped, the force vanishes before the overlap does: the clip acts at the end.
      if (e < 1.0) {
        EXPECT_GT(got.clipped, 0);
      }
    }
  const Impact disc = normal_impact<2>(1.0, 0.8, 50);
  EXPECT_NEAR(disc.restitution / 0.8, 1.0, 0.02);
}
