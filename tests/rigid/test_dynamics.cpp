#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "sisph/core/error.hpp"
#include "sisph/rigid/angle.hpp"
#include "sisph/rigid/body.hpp"

using namespace sisph;
using namespace sisph::rigid;

namespace {

constexpr double pi = std::numbers::pi;

/// Body-frame angular velocity I^-1 L of a 3D body.
Vec<3> body_omega(const RigidBody<3>& b) {
  return b.inertia_body().inverse() * b.state().angular_momentum;
}

/// An asymmetric body whose body axes are not principal: an L-shaped union of two boxes.
RigidBody<3> l_body() {
  return RigidBody<3>(make_box_union<3>({{Vec<3>(0.0, 0.0, 0.0), Vec<3>(0.4, 0.1, 0.05)},
                                         {Vec<3>(0.3, 0.25, 0.0), Vec<3>(0.1, 0.15, 0.05)}}),
                      Density{700.0}, Dofs<3>::all_free());
}

/// Sides 1.0 x 0.6 x 0.2: I_x < I_y < I_z (0.10 : 0.26 : 0.34 times m / 3).
RigidBody<3> brick(const Dofs<3>& dofs = Dofs<3>::all_free()) {
  return RigidBody<3>(BoxShape<3>{Vec<3>(0.5, 0.3, 0.1)}, Density{1000.0}, dofs);
}

}  // namespace

TEST(RigidDynamics, TorqueFreeAsymmetricBodyConservesMomentumAndEnergy) {
  // |omega| = 1.5 rad/s, dt = 0.005 s (|omega| dt = 0.0075), 10^4 steps = 50 s, about 12 turns.
  RigidBody<3> b = l_body();
  b.set_pose(Vec<3>(1.0, 2.0, 3.0),
             Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vec<3>(1, 2, 3).normalized())));
  b.set_velocity(Vec<3>(0.1, -0.2, 0.3), Vec<3>(0.5, 1.2, -0.7));
  const Vec<3> L0 = b.angular_momentum_world();
  const double E0 = b.kinetic_energy();
  const double dt = 0.005;
  const Vec<3> Lb0 = b.state().angular_momentum;
  double errL = 0.0, errE = 0.0, errq = 0.0, tumble = 0.0;
  for (int n = 0; n < 10000; ++n) {
    b.step(Vec<3>::Zero(), Vec<3>::Zero(), dt);
    errL = std::max(errL, (b.angular_momentum_world() - L0).norm() / L0.norm());
    errE = std::max(errE, std::abs(b.kinetic_energy() - E0) / E0);
    errq = std::max(errq, std::abs(b.state().orientation.norm() - 1.0));
    tumble = std::max(tumble, (b.state().angular_momentum - Lb0).norm());
  }
  std::cout << "torque-free, dt = " << dt << ", 1e4 steps: max relative |dL| = " << errL
            << ", |dE| = " << errE << ", | |q| - 1 | = " << errq << "\n";
  EXPECT_LT(errL, 1e-8);
  EXPECT_LT(errE, 1e-8);
  EXPECT_LT(errq, 1e-14);
  // The body really tumbled: the body-frame momentum went round a large orbit.
  EXPECT_GT(tumble, 0.5 * L0.norm());
}

TEST(RigidDynamics, RotationIsSecondOrderInTime) {
  // Orientation at t = 1 against a dt = 1e-4 reference: halving dt divides the error by ~4.
  auto run = [](double dt) {
    RigidBody<3> b = l_body();
    b.set_velocity(Vec<3>::Zero(), Vec<3>(0.5, 1.2, -0.7));
    const int n = static_cast<int>(std::lround(1.0 / dt));
    for (int i = 0; i < n; ++i) b.step(Vec<3>::Zero(), Vec<3>(0.0, 0.0, 0.0), dt);
    return b.rotation();
  };
  const Mat<3> ref = run(1e-4);
  const double e1 = (run(0.02) - ref).norm(), e2 = (run(0.01) - ref).norm();
  std::cout << "rotation error at t = 1: dt 0.02 -> " << e1 << ", dt 0.01 -> " << e2 << "\n";
  EXPECT_NEAR(e1 / e2, 4.0, 0.3);
}

TEST(RigidDynamics, IntermediateAxisSpinFlipsOthersStayStable) {
  const double spin = 2.0, eps = 1e-3, dt = 1e-3;
  auto extremes = [&](int axis) {
    RigidBody<3> b = brick();
    Vec<3> w = Vec<3>::Constant(eps);
    w[axis] = spin;
    b.set_velocity(Vec<3>::Zero(), w);
    double lo = spin, hi = -spin;
    for (int n = 0; n < 20000; ++n) {  // 20 s; the flip comes after about 6 s
      b.step(Vec<3>::Zero(), Vec<3>::Zero(), dt);
      lo = std::min(lo, body_omega(b)[axis]);
      hi = std::max(hi, body_omega(b)[axis]);
    }
    return std::pair{lo, hi};
  };
  const auto [lo1, hi1] = extremes(1);  // intermediate: the spin reverses
  EXPECT_LT(lo1, -0.9 * spin);
  EXPECT_GT(hi1, 0.9 * spin);
  const auto [lo0, hi0] = extremes(0);  // smallest moment: stays
  EXPECT_GT(lo0, 0.999 * spin);
  const auto [lo2, hi2] = extremes(2);  // largest moment: stays
  std::cout << "spin 2 rad/s, dt = " << dt << ", 20 s: body omega about y in [" << lo1 << ", "
            << hi1 << "], about x min " << lo0 << ", about z min " << lo2 << "\n";
  EXPECT_GT(lo2, 0.999 * spin);
  EXPECT_LT(std::max(hi0, hi2), 1.001 * spin);
}

TEST(RigidDynamics, ConstantForceGivesExactUniformAcceleration) {
  RigidBody<3> b = brick();
  const Vec<3> X0(0.5, -1.0, 2.0), V0(1.0, 0.3, -0.2);
  b.set_pose(X0, Eigen::Quaterniond::Identity());
  b.set_velocity(V0, Vec<3>::Zero());
  const Vec<3> F = b.mass() * Vec<3>(0.7, -0.4, -9.81);
  const double dt = 0.013;
  for (int n = 0; n < 500; ++n) b.step(F, Vec<3>::Zero(), dt);
  const double t = 500 * dt;
  const Vec<3> a = F / b.mass();
  EXPECT_NEAR((b.state().position - (X0 + V0 * t + 0.5 * a * t * t)).norm(), 0.0, 1e-10);
  EXPECT_NEAR((b.state().velocity - (V0 + a * t)).norm(), 0.0, 1e-11);

  RigidBody<2> r(BoxShape<2>{Vec<2>(0.3, 0.1)}, TotalMass{3.0}, Dofs<2>::all_free());
  r.set_velocity(Vec<2>(0.2, 1.0), 0.0);
  for (int n = 0; n < 100; ++n) r.step(Vec<2>(0.0, -3.0 * 9.81), 0.0, 0.01);
  EXPECT_NEAR(r.state().position[1], 1.0 - 0.5 * 9.81, 1e-12);
  EXPECT_NEAR(r.state().position[0], 0.2, 1e-14);
  EXPECT_NEAR(r.state().velocity[1], 1.0 - 9.81, 1e-12);
}

TEST(RigidDynamics, ConstrainedDegreesOfFreedomStayZero) {
  // Planar motion in x-z of the L-shaped body (its y axis is not principal), arbitrary loads.
  RigidBody<3> b(make_box_union<3>({{Vec<3>(0.0, 0.0, 0.0), Vec<3>(0.4, 0.1, 0.05)},
                                    {Vec<3>(0.3, 0.0, 0.15), Vec<3>(0.1, 0.1, 0.1)}}),
                 Density{500.0}, planar_xz());
  // Start tilted about x, so that the world y axis is not a body axis.
  const Vec<3> X0(0.0, 0.25, 1.0);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Vec<3>::UnitX()));
  b.set_pose(X0, q0);
  b.set_velocity(Vec<3>(1.0, 2.0, -0.5), Vec<3>(0.3, 0.8, -0.4));
  EXPECT_EQ(b.state().velocity[1], 0.0);
  const double w0 = b.angular_velocity()[1];
  EXPECT_NEAR(w0, 0.8, 1e-14);
  const double Iyy = b.inertia_world()(1, 1);
  const double dt = 1e-3;
  double maxoff = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const double t = n * dt;
    const Vec<3> F(std::sin(3 * t), 5.0 * std::cos(t), -2.0 + t);
    const Vec<3> tau(2.0 * std::cos(5 * t), 0.5, 3.0 * std::sin(2 * t));
    b.step(F, tau, dt);
    const Vec<3> w = b.angular_velocity();
    maxoff = std::max({maxoff, std::abs(w[0]), std::abs(w[2])});
    EXPECT_EQ(b.state().velocity[1], 0.0);
    EXPECT_EQ(b.state().position[1], X0[1]);
  }
  EXPECT_LT(maxoff, 1e-13);
  // Only rotations about y were added: R R0^T leaves the y axis alone.
  const Mat<3> added = b.rotation() * q0.toRotationMatrix().transpose();
  EXPECT_NEAR((added * Vec<3>::UnitY() - Vec<3>::UnitY()).norm(), 0.0, 1e-13);
  EXPECT_GT(std::abs(Iyy - b.inertia_body()(1, 1)), 1e-3 * Iyy);
  // About the fixed axis: I_yy domega/dt = tau_y, exactly.
  EXPECT_NEAR(b.angular_velocity()[1], w0 + 0.5 * 2.0 / Iyy, 1e-11);
  EXPECT_NEAR(b.inertia_world()(1, 1), Iyy, 1e-13 * Iyy);

  RigidBody<3> fixed = brick(Dofs<3>::all_fixed());
  fixed.set_velocity(Vec<3>(1, 1, 1), Vec<3>(1, 1, 1));
  for (int n = 0; n < 10; ++n) fixed.step(Vec<3>(5, 6, 7), Vec<3>(1, 2, 3), 0.1);
  EXPECT_EQ(fixed.state().position.norm(), 0.0);
  EXPECT_EQ(fixed.state().velocity.norm(), 0.0);
  EXPECT_EQ(fixed.angular_velocity().norm(), 0.0);
  EXPECT_EQ(fixed.state().orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());

  Dofs<3> two = Dofs<3>::all_free();
  two.rotate[0] = false;
  EXPECT_THROW(brick(two), InputError);
}

TEST(RigidDynamics, TwoDimensionalRotationUnderConstantTorque) {
  RigidBody<2> b(BoxShape<2>{Vec<2>(0.4, 0.1)}, Density{600.0}, Dofs<2>::all_free());
  const double I = 600.0 * 0.8 * 0.2 * (0.64 + 0.04) / 12.0;
  EXPECT_NEAR(b.inertia_body(), I, 1e-13);
  b.set_pose(Vec<2>(1.0, 0.5), 0.3);
  b.set_velocity(Vec<2>::Zero(), -0.5);
  const double tau = 0.8, dt = 0.01;
  for (int n = 0; n < 300; ++n) b.step(Vec<2>::Zero(), tau, dt);
  const double t = 3.0;
  EXPECT_NEAR(b.state().orientation, 0.3 - 0.5 * t + 0.5 * tau / I * t * t, 1e-11);
  EXPECT_NEAR(b.angular_velocity(), -0.5 + tau / I * t, 1e-12);
  EXPECT_NEAR(b.angular_momentum_world(), I * b.angular_velocity(), 1e-14);
  // Rotation matrix and particle velocity omega x (R r) in the plane.
  const double th = b.state().orientation;
  const Vec<2> r(0.4, 0.1);
  const Vec<2> Rr(std::cos(th) * 0.4 - std::sin(th) * 0.1, std::sin(th) * 0.4 + std::cos(th) * 0.1);
  EXPECT_NEAR((b.position_of(r) - (Vec<2>(1.0, 0.5) + Rr)).norm(), 0.0, 1e-14);
  const double w = b.angular_velocity();
  EXPECT_NEAR((b.velocity_of(r) - w * Vec<2>(-Rr[1], Rr[0])).norm(), 0.0, 1e-14);

  RigidBody<2> locked(BoxShape<2>{Vec<2>(0.4, 0.1)}, Density{600.0},
                      Dofs<2>{{true, true}, {false}});
  locked.set_velocity(Vec<2>::Zero(), 1.0);
  locked.step(Vec<2>::Zero(), 5.0, 0.1);
  EXPECT_EQ(locked.state().orientation, 0.0);
}

TEST(RigidDynamics, PlacedParticlesMoveRigidly) {
  RigidBody<3> b = l_body();
  b.set_pose(Vec<3>(0.3, -0.2, 1.0),
             Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Vec<3>(-1, 0.5, 2).normalized())));
  b.set_velocity(Vec<3>(0.4, 0.0, -0.1), Vec<3>(0.9, -0.4, 1.3));
  for (int n = 0; n < 700; ++n) b.step(Vec<3>(1, 2, 3), Vec<3>(0.1, -0.2, 0.05), 0.004);
  const auto r = body_particles<3>(b.shape(), 0.05, 1);
  ASSERT_GT(r.size(), 50u);
  std::vector<Vec<3>> x, v;
  b.place(r, x, v);
  double err = 0.0, verr = 0.0;
  const Vec<3> w = b.angular_velocity();
  for (std::size_t i = 0; i < r.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      err = std::max(err, std::abs((x[i] - x[j]).norm() - (r[i] - r[j]).norm()));
    // Relative velocities of a rigid motion: (v_i - v_j) = omega x (x_i - x_j).
    verr = std::max(verr, (v[i] - v[0] - w.cross(x[i] - x[0])).norm());
    EXPECT_NEAR((x[i] - b.position_of(r[i])).norm(), 0.0, 1e-15);
    EXPECT_NEAR((v[i] - b.velocity_of(r[i])).norm(), 0.0, 1e-15);
  }
  EXPECT_LT(err, 1e-12);
  EXPECT_LT(verr, 1e-12);
  // The particle velocity is the time derivative of its position (central difference).
  RigidBody<3> a = b, c = b;
  const double h = 1e-5;
  a.drift(-h);
  c.drift(h);
  EXPECT_NEAR(((c.position_of(r[3]) - a.position_of(r[3])) / (2 * h) - b.velocity_of(r[3])).norm(),
              0.0, 1e-8);
}

TEST(RigidDynamics, UnwrappedFlumeAngleIsContinuousOverSeveralTurns) {
  // Sign: a rotation about +y by a small positive angle lifts the upstream (-x) edge.
  RigidBody<3> b = brick(planar_xz());
  b.set_pose(Vec<3>::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Vec<3>::UnitY())));
  EXPECT_GT(b.position_of(Vec<3>(-0.5, 0, 0))[2], 0.0);
  EXPECT_NEAR(flume_angle(b.state().orientation), 0.1, 1e-15);

  // Spin at 2 rad/s about y for 10 s (3.2 turns): the unwrapped angle is 2 t.
  b.set_pose(Vec<3>::Zero(), Eigen::Quaterniond::Identity());
  b.set_velocity(Vec<3>::Zero(), Vec<3>(0.0, 2.0, 0.0));
  AngleUnwrapper unwrap;
  EXPECT_EQ(unwrap(flume_angle(b.state().orientation)), 0.0);
  double err = 0.0;
  for (int n = 1; n <= 1000; ++n) {
    b.step(Vec<3>::Zero(), Vec<3>::Zero(), 0.01);
    err = std::max(err, std::abs(unwrap(flume_angle(b.state().orientation)) - 0.02 * n));
  }
  EXPECT_LT(err, 1e-11);
  EXPECT_NEAR(unwrap.value(), 20.0, 1e-11);

  // 2D: clockwise rotation (theta < 0) lifts the upstream edge; three turns backwards and forwards.
  RigidBody<2> r(BoxShape<2>{Vec<2>(0.5, 0.1)}, Density{500.0}, Dofs<2>::all_free());
  r.set_pose(Vec<2>::Zero(), -0.1);
  EXPECT_GT(r.position_of(Vec<2>(-0.5, 0.0))[1], 0.0);
  EXPECT_NEAR(flume_angle(r.state().orientation), 0.1, 1e-15);
  AngleUnwrapper u2;
  r.set_pose(Vec<2>::Zero(), 0.0);
  r.set_velocity(Vec<2>::Zero(), -3.0);
  u2(flume_angle(r.state().orientation));
  for (int n = 1; n <= 2000; ++n) {
    r.step(Vec<2>::Zero(), 0.0, 0.01);
    if (n == 1000) r.set_velocity(Vec<2>::Zero(), 3.0);
    const double expected = n <= 1000 ? 0.03 * n : 30.0 - 0.03 * (n - 1000);
    EXPECT_NEAR(u2(flume_angle(r.state().orientation)), expected, 1e-10) << n;
  }
  EXPECT_NEAR(wrap_angle(3 * pi), pi, 1e-15);
  EXPECT_NEAR(wrap_angle(-pi), pi, 1e-15);
}

TEST(RigidDynamics, SavedStateRestoresTheMotion) {
  // A coupling sub-iteration restores the state and steps again: the result is identical.
  RigidBody<3> b = l_body();
  b.set_velocity(Vec<3>(0.1, 0.2, 0.3), Vec<3>(0.5, 1.2, -0.7));
  const RigidState<3> saved = b.state();
  b.step(Vec<3>(1, 2, 3), Vec<3>(0.3, -0.1, 0.2), 0.01);
  const RigidState<3> first = b.state();
  b.set_state(saved);
  b.step(Vec<3>(1, 2, 3), Vec<3>(0.3, -0.1, 0.2), 0.01);
  EXPECT_EQ(b.state().position, first.position);
  EXPECT_EQ(b.state().velocity, first.velocity);
  EXPECT_EQ(b.state().angular_momentum, first.angular_momentum);
  EXPECT_EQ(b.state().orientation.coeffs(), first.orientation.coeffs());
  EXPECT_NE(first.orientation.coeffs(), saved.orientation.coeffs());
  // A default state is at rest at the origin with the identity orientation.
  const RigidState<3> zero;
  EXPECT_EQ(zero.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(zero.angular_momentum.norm(), 0.0);
  // Restoring into a constrained body drops the constrained velocity components.
  RigidBody<3> p = brick(planar_xz());
  RigidState<3> s = saved;
  p.set_state(s);
  EXPECT_EQ(p.state().velocity[1], 0.0);
  EXPECT_NEAR(p.angular_velocity()[0], 0.0, 1e-15);
  EXPECT_NEAR(p.angular_velocity()[2], 0.0, 1e-15);
}
