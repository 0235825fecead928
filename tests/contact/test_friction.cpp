#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <numbers>

#include "contact_fixture.hpp"

using namespace sisph;
using namespace sisph::contact;
using namespace sisph::contact::testing;

namespace {

constexpr double kG = 9.81;

struct Slide {
  double acceleration;  ///< fitted along the incline over [0.3, 1.3] s
  double creep;         ///< |x(2.5) - x(0.5)|
};

/// A block on a floor (the solid y < 0, z < 0 in 3D) under gravity tilted by theta: the floor is
/// an incline of angle theta. The paper's PLA (E = 5 GPa, nu = 0.28), e = 0.5.
template <int D>
Slide incline(double theta_deg, double mu, double t_end) {
  const double th = theta_deg * std::numbers::pi / 180.0;
  ContactParams p;
  p.materials = {Material{"pla", 5e9, 0.28}};
  p.default_friction = mu;
  p.default_restitution = 0.5;
  p.body_material = {"pla"};
  p.wall_material = {"pla"};
  p.probe_spacing = D == 2 ? 0.02 : 0.05;  // 34 and 112 probes
  WallShape<D> floor;
  floor.lo = Vec<D>::Constant(-100.0);
  floor.hi = Vec<D>::Constant(100.0);
  floor.hi[D - 1] = 0.0;
  Vec<D> half = Vec<D>::Constant(0.08);
  half[0] = 0.1;
  half[D - 1] = 0.05;
  std::vector<rigid::RigidBody<D>> bodies;
  bodies.emplace_back(rigid::BoxShape<D>{half}, rigid::Density{1250.0}, rigid::Dofs<D>::all_free());
  Vec<D> x = Vec<D>::Zero();
  x[D - 1] = half[D - 1];
  bodies[0].set_pose(x, rigid::identity_orientation<D>());
  Vec<D> g = Vec<D>::Zero();
  g[0] = kG * std::sin(th);
  g[D - 1] = -kG * std::cos(th);
  ContactLoad<D> contact(p, {floor}, bodies);
  const auto held = held_gravity<D>(bodies, g);
  // Least squares of x(t) = c0 + c1 t + c2 t^2 over [0.3, 1.3] s; creep from 0.5 s on.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double x_half = 0.0;
  run<D>(bodies, contact, held, 1e-3, t_end, [&](double t) {
    const double xt = bodies[0].state().position[0];
    if (t > 0.3 - 1e-9 && t < 1.3 + 1e-9) {
      const Eigen::Vector3d row(1.0, t, t * t);
      ata += row * row.transpose();
      atb += row * xt;
    }
    if (std::abs(t - 0.5) < 1e-9) x_half = xt;
    return false;
  });
  const Eigen::Vector3d c = ata.ldlt().solve(atb);
  return Slide{2.0 * c[2], std::abs(bodies[0].state().position[0] - x_half)};
}

}  // namespace

TEST(ContactFriction, BlockSlidesDownAnInclineAtCoulombAcceleration) {
  for (double mu : {0.05, 0.3}) {
    const double theta = 25.0, th = theta * std::numbers::pi / 180.0;
    const double expect = kG * (std::sin(th) - mu * std::cos(th));
    const Slide s2 = incline<2>(theta, mu, 1.3);
    std::cout << "2D, mu = " << mu << ": a = " << s2.acceleration << " (Coulomb " << expect
              << ", relative difference " << s2.acceleration / expect - 1.0 << ")\n";
    EXPECT_NEAR(s2.acceleration / expect, 1.0, 0.01);
  }
  const Slide s3 = incline<3>(25.0, 0.3, 1.3);
  const double th = 25.0 * std::numbers::pi / 180.0;
  const double expect = kG * (std::sin(th) - 0.3 * std::cos(th));
  std::cout << "3D, mu = 0.3: a = " << s3.acceleration << " (Coulomb " << expect
            << ", relative difference " << s3.acceleration / expect - 1.0 << ")\n";
  EXPECT_NEAR(s3.acceleration / expect, 1.0, 0.01);
}

TEST(ContactFriction, FreeSlidingWithoutFriction) {
  const Slide s = incline<2>(20.0, 0.0, 1.3);
  const double free_fall = kG * std::sin(20.0 * std::numbers::pi / 180.0);
  std::cout << "2D, mu = 0, theta = 20: a = " << s.acceleration << " (g sin theta " << free_fall
            << ", relative difference " << s.acceleration / free_fall - 1.0 << ")\n";
  EXPECT_NEAR(s.acceleration / (kG * std::sin(20.0 * std::numbers::pi / 180.0)), 1.0, 1e-3);
}

TEST(ContactFriction, BlockStaysAtRestWithoutCreepBelowTheFrictionAngle) {
  // tan(10 deg) = 0.18 < 0.3, tan(16 deg) = 0.29 < 0.3: held by the static spring, not creeping.
  for (double theta : {10.0, 16.0}) {
    const Slide s2 = incline<2>(theta, 0.3, 2.5);
    std::cout << "2D, theta = " << theta << ": moved " << s2.creep << " m from 0.5 to 2.5 s\n";
    EXPECT_LT(s2.creep, 1e-6);
  }
  const Slide s3 = incline<3>(10.0, 0.3, 2.5);
  std::cout << "3D, theta = 10: moved " << s3.creep << " m from 0.5 to 2.5 s\n";
  EXPECT_LT(s3.creep, 1e-6);
}
