#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "contact_fixture.hpp"
#include "sisph/core/error.hpp"

using namespace sisph;
using namespace sisph::contact;
using namespace sisph::contact::testing;

namespace {

/// A 3D box resting (tilt 10 degrees, mu = 0.3: held by the tangential springs) or sliding (tilt
/// 25 degrees) on a floor.
struct Incline {
  ContactParams params;
  WallShape<3> floor;
  std::vector<rigid::RigidBody<3>> bodies;
  std::vector<double> held;

  explicit Incline(double theta_deg) {
    params.materials = {Material{"pla", 5e9, 0.28}};
    params.default_friction = 0.3;
    params.default_restitution = 0.5;
    params.body_material = {"pla"};
    params.wall_material = {"pla"};
    params.probe_spacing = 0.05;
    floor.lo = Vec<3>(-100, -100, -1);
    floor.hi = Vec<3>(100, 100, 0);
    bodies.emplace_back(rigid::BoxShape<3>{Vec<3>(0.1, 0.08, 0.05)}, rigid::Density{1250.0},
                        rigid::Dofs<3>::all_free());
    bodies[0].set_pose(Vec<3>(0, 0, 0.05), Eigen::Quaterniond::Identity());
    const double th = theta_deg * std::numbers::pi / 180.0;
    held = held_gravity<3>(bodies, Vec<3>(9.81 * std::sin(th), 0.0, -9.81 * std::cos(th)));
  }
};

bool same_state(const rigid::RigidState<3>& a, const rigid::RigidState<3>& b) {
  return a.position == b.position && a.velocity == b.velocity &&
         a.orientation.coeffs() == b.orientation.coeffs() &&
         a.angular_momentum == b.angular_momentum;
}

}  // namespace

TEST(ContactHistory, RestartMidContactIsBitwise) {
  for (double theta : {10.0, 25.0}) {
    Incline a(theta);
    ContactLoad<3> ca(a.params, {a.floor}, a.bodies);
    const auto never = [](double) { return false; };
    run<3>(a.bodies, ca, a.held, 1e-3, 0.2, never);
    ASSERT_GT(ca.active_points(0), 0);
    const std::vector<double> saved = ca.pack();
    const rigid::RigidState<3> state = a.bodies[0].state();
    EXPECT_GT(saved.size(), 1U);
    run<3>(a.bodies, ca, a.held, 1e-3, 0.05, never);

    Incline b(theta);  // a new run from the checkpoint
    ContactLoad<3> cb(b.params, {b.floor}, b.bodies);
    cb.unpack(saved);
    EXPECT_EQ(cb.pack(), saved);
    b.bodies[0].set_state(state);
    run<3>(b.bodies, cb, b.held, 1e-3, 0.05, never);
    EXPECT_TRUE(same_state(a.bodies[0].state(), b.bodies[0].state())) << "theta " << theta;
    EXPECT_EQ(ca.pack(), cb.pack());
    EXPECT_EQ(ca.max_penetration(0), cb.max_penetration(0));
  }
}

TEST(ContactHistory, RepeatedTrialsStartFromTheCommittedHistory) {
  Incline a(10.0);
  ContactLoad<3> c(a.params, {a.floor}, a.bodies);
  run<3>(a.bodies, c, a.held, 1e-3, 0.1, [](double) { return false; });
  const auto committed = c.pack();
  const rigid::RigidState<3> start = a.bodies[0].state();
  auto trial = [&](double push) {
    a.bodies[0].set_state(start);
    std::vector<double> held = a.held;
    held[0] += push;  // a different fluid load in each coupling iteration
    rigid::advance_bodies<3>(std::span<rigid::RigidBody<3>>(a.bodies), held, &c, 0.1, 1e-3);
    return a.bodies[0].state();
  };
  const auto first = trial(0.0);
  trial(50.0);  // another iteration, not committed
  EXPECT_EQ(c.pack(), committed);
  const auto again = trial(0.0);
  EXPECT_TRUE(same_state(first, again));
  c.commit();
  EXPECT_NE(c.pack(), committed);
  EXPECT_THROW(c.unpack(std::vector<double>{3.0, 1.0}), InputError);
}

TEST(ContactHistory, ReportsTheRestingLoadAndPenetration) {
  Incline a(0.0);
  ContactLoad<3> c(a.params, {a.floor}, a.bodies);
  run<3>(a.bodies, c, a.held, 1e-3, 0.3, [](double) { return false; });
  const double weight = a.bodies[0].mass() * 9.81;
  EXPECT_NEAR(c.force(0)[2] / weight, 1.0, 1e-6);
  EXPECT_NEAR(std::hypot(c.force(0)[0], c.force(0)[1]) / weight, 0.0, 1e-9);
  EXPECT_NEAR(c.torque(0).norm() / (weight * 0.1), 0.0, 1e-6);
  // The bottom face's 4 x 4 probes (spacing 0.05 on 0.2 x 0.16), 4 edges of 4 pieces each and 4
  // corners; the other faces are clear of the floor.
  EXPECT_EQ(c.active_points(0), 16 + 16 + 4);
  const double depth = 0.05 - a.bodies[0].state().position[2];
  EXPECT_GT(depth, 0.0);
  EXPECT_GE(c.max_penetration(0), depth * (1.0 - 1e-9));
  EXPECT_LT(c.max_penetration(0), 1e-4);
  std::cout << "resting depth " << depth << " m, largest seen " << c.max_penetration(0) << " m\n";
}

TEST(ContactHistory, FaceDownDropRestitution) {
  for (double e : {0.5, 0.8}) {
    Incline a(0.0);
    a.params.default_restitution = e;
    a.bodies[0].set_pose(Vec<3>(0, 0, 0.05 + 1e-5), Eigen::Quaterniond::Identity());
    a.bodies[0].set_velocity(Vec<3>(0, 0, -0.5), Vec<3>::Zero());
    const std::vector<double> held(6, 0.0);
    ContactLoad<3> c(a.params, {a.floor}, a.bodies);
    Recorder<3> rec(c);
    run<3>(a.bodies, rec, held, 1e-4, 0.05,
           [&](double) { return rec.last > 0.0 && c.active_points(0) == 0; });
    const double got = a.bodies[0].state().velocity[2] / 0.5;
    std::cout << "box face-down, target e = " << e << ": e = " << got << "\n";
    EXPECT_NEAR(got / e, 1.0, 0.02);
    EXPECT_LT(a.bodies[0].state().angular_momentum.norm(), 1e-9);
  }
}

TEST(ContactHistory, CornerDownDropRestitutionAtTheCorner) {
  // The box turned so that one corner is lowest: the restitution of that point's normal speed
  // comes from the effective mass at the corner (translation and rotation).
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vec<3>(1, 0, 0))) *
                               Eigen::AngleAxisd(0.4, Vec<3>(0, 1, 0));
  for (double e : {0.5, 0.8}) {
    Incline a(0.0);
    a.params.default_restitution = e;
    a.params.default_friction = 0.0;
    auto& b = a.bodies[0];
    b.set_pose(Vec<3>::Zero(), q);
    Vec<3> low = Vec<3>::Zero();
    for (int c = 0; c < 8; ++c) {
      const Vec<3> r((c & 1) ? 0.1 : -0.1, (c & 2) ? 0.08 : -0.08, (c & 4) ? 0.05 : -0.05);
      if ((q * r)[2] < (q * low)[2]) low = r;
    }
    b.set_pose(Vec<3>(0, 0, 1e-6 - (q * low)[2]), q);
    b.set_velocity(Vec<3>(0, 0, -0.5), Vec<3>::Zero());
    ContactLoad<3> c(a.params, {a.floor}, a.bodies);
    Recorder<3> rec(c);
    run<3>(a.bodies, rec, std::vector<double>(6, 0.0), 1e-4, 0.05,
           [&](double) { return rec.last > 0.0 && c.active_points(0) == 0; });
    const double got = b.velocity_of(low)[2] / 0.5;
    std::cout << "box corner-down, target e = " << e << ": e = " << got << "\n";
    EXPECT_NEAR(got / e, 1.0, 0.02);
  }
}
