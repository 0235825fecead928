#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "contact_fixture.hpp"
#include "sisph/contact/probes.hpp"
#include "sisph/contact/wall_distance.hpp"
#include "sisph/core/error.hpp"

using namespace sisph;
using namespace sisph::contact;
using namespace sisph::contact::testing;

namespace {

/// Distance from x to the nearest of a fine sampling of the segments (2D), the brute-force check.
double sampled_distance(const std::vector<std::array<Vec<2>, 2>>& segments, const Vec<2>& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segments)
    for (int i = 0; i <= 20000; ++i) {
      const Vec<2> p = s[0] + (s[1] - s[0]) * (i / 20000.0);
      best = std::min(best, (x - p).norm());
    }
  return best;
}

/// Checks wall_distance against the sampled boundary and the wall's own inside test.
void check_against_samples(const WallShape<2>& w, const std::vector<std::array<Vec<2>, 2>>& segs,
                           double box) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-box, box);
  for (int i = 0; i < 300; ++i) {
    const Vec<2> x(u(rng), u(rng));
    const auto d = wall_distance<2>(w, x);
    EXPECT_NEAR(std::abs(d.distance), sampled_distance(segs, x), 2e-4) << x.transpose();
    if (std::abs(d.distance) > 1e-9) {
      EXPECT_EQ(d.distance < 0.0, w.inside_solid(x)) << x.transpose();
    }
    // The nearest point is at that distance, against the normal.
    EXPECT_NEAR((x - d.point - d.distance * d.normal).norm(), 0.0, 1e-12);
    EXPECT_NEAR(d.normal.norm(), 1.0, 1e-12);
  }
}

}  // namespace

TEST(ContactGeometry, BoxWallSignedDistanceIsExact) {
  WallShape<2> w;
  w.lo = Vec<2>(-0.5, -0.3);
  w.hi = Vec<2>(0.5, 0.2);
  const Vec<2> a(-0.5, -0.3), b(0.5, -0.3), c(0.5, 0.2), d(-0.5, 0.2);
  check_against_samples(w, {{a, b}, {b, c}, {c, d}, {d, a}}, 1.0);

  WallShape<3> w3;
  w3.lo = Vec<3>(0, 0, 0);
  w3.hi = Vec<3>(1, 1, 1);
  auto s = wall_distance<3>(w3, Vec<3>(1.3, 1.4, 0.5));  // outside an edge
  EXPECT_NEAR(s.distance, 0.5, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(0.6, 0.8, 0.0)).norm(), 0.0, 1e-15);
  s = wall_distance<3>(w3, Vec<3>(0.5, 0.5, 0.9));  // inside, under the top face
  EXPECT_NEAR(s.distance, -0.1, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(0, 0, 1)).norm(), 0.0, 0.0);
  EXPECT_EQ(s.radius, std::numeric_limits<double>::infinity());
}

TEST(ContactGeometry, TankWallSignedDistanceIsExact) {
  WallShape<2> t;
  t.type = WallShape<2>::Type::Tank;
  t.lo = Vec<2>(0.0, 0.0);
  t.hi = Vec<2>(1.0, 0.6);
  t.thickness = 0.1;
  // Open top: the shell is the floor and the two side walls, infinitely tall.
  const double top = 50.0;
  const std::vector<std::array<Vec<2>, 2>> inner = {
      {Vec<2>(0, top), Vec<2>(0, 0)},          {Vec<2>(0, 0), Vec<2>(1, 0)},
      {Vec<2>(1, 0), Vec<2>(1, top)},          {Vec<2>(-0.1, top), Vec<2>(-0.1, -0.1)},
      {Vec<2>(-0.1, -0.1), Vec<2>(1.1, -0.1)}, {Vec<2>(1.1, -0.1), Vec<2>(1.1, top)}};
  check_against_samples(t, inner, 1.3);
  auto s = wall_distance<2>(t, Vec<2>(0.3, 0.05));  // in the water, above the floor
  EXPECT_NEAR(s.distance, 0.05, 1e-15);
  EXPECT_NEAR((s.normal - Vec<2>(0, 1)).norm(), 0.0, 0.0);
  s = wall_distance<2>(t, Vec<2>(0.5, 3.0));  // above the open top: the side walls
  EXPECT_NEAR(s.distance, 0.5, 1e-15);

  t.open_top = false;  // closed: a lid at 0.6
  s = wall_distance<2>(t, Vec<2>(0.5, 0.55));
  EXPECT_NEAR(s.distance, 0.05, 1e-15);
  EXPECT_NEAR((s.normal - Vec<2>(0, -1)).norm(), 0.0, 0.0);
}

TEST(ContactGeometry, CylinderWallSignedDistanceIsExact) {
  WallShape<2> c;
  c.type = WallShape<2>::Type::Cylinder;
  c.centre = Vec<2>(0.2, 0.1);
  c.radius = 0.3;
  auto s = wall_distance<2>(c, Vec<2>(0.2, 0.6));
  EXPECT_NEAR(s.distance, 0.2, 1e-15);
  EXPECT_NEAR(s.radius, 0.3, 0.0);
  s = wall_distance<2>(c, Vec<2>(0.3, 0.1));
  EXPECT_NEAR(s.distance, -0.2, 1e-15);
  EXPECT_NEAR((s.normal - Vec<2>(1, 0)).norm(), 0.0, 1e-15);

  WallShape<3> c3;
  c3.type = WallShape<3>::Type::Cylinder;
  c3.axis = Vec<3>(0, 0, 1);
  c3.radius = 0.1;
  c3.half_length = 0.5;
  auto t = wall_distance<3>(c3, Vec<3>(0.3, 0.4, 0.2));  // beside the curved side
  EXPECT_NEAR(t.distance, 0.4, 1e-15);
  EXPECT_NEAR((t.normal - Vec<3>(0.6, 0.8, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(t.radius, 0.1, 0.0);
  t = wall_distance<3>(c3, Vec<3>(0.05, 0.0, 0.7));  // above the end cap
  EXPECT_NEAR(t.distance, 0.2, 1e-15);
  EXPECT_EQ(t.radius, std::numeric_limits<double>::infinity());
  t = wall_distance<3>(c3, Vec<3>(0.4, 0.0, 0.9));  // beyond the rim: the distance to the circle
  EXPECT_NEAR(t.distance, 0.5, 1e-15);
  t = wall_distance<3>(c3, Vec<3>(0.0, 0.02, 0.45));  // inside, nearest the cap
  EXPECT_NEAR(t.distance, -0.05, 1e-15);
}

TEST(ContactGeometry, ProbeWeightsMakeEachFeatureOneContact) {
  for (double spacing : {0.3, 0.07, 0.013}) {
    const auto probes = make_probes<3>(rigid::BoxShape<3>{Vec<3>(0.5, 0.2, 0.1)}, spacing, 0.01);
    double faces = 0.0, edges = 0.0;
    int corners = 0;
    for (const auto& p : probes) {
      EXPECT_EQ(p.rho, 0.0);
      const int on = static_cast<int>(std::abs(std::abs(p.r[0]) - 0.5) < 1e-12) +
                     static_cast<int>(std::abs(std::abs(p.r[1]) - 0.2) < 1e-12) +
                     static_cast<int>(std::abs(std::abs(p.r[2]) - 0.1) < 1e-12);
      ASSERT_GE(on, 1);
      if (on == 1) faces += p.weight;
      if (on == 2) edges += p.weight;
      if (on == 3) {
        ++corners;
        EXPECT_EQ(p.weight, 1.0);
      }
      if (on > 1) {
        EXPECT_EQ(p.radius, 0.01);
      }
    }
    EXPECT_NEAR(faces, 6.0, 1e-11);
    EXPECT_NEAR(edges, 12.0, 1e-11);
    EXPECT_EQ(corners, 8);
  }
  // A 2D girder (deck on two webs): the webs' feet are one face of two pieces, corners at the
  // eight convex and two concave corners of the outline.
  const auto g = rigid::make_box_union<2>({{Vec<2>(0.0, 0.25), Vec<2>(0.5, 0.05)},
                                           {Vec<2>(-0.35, 0.1), Vec<2>(0.05, 0.1)},
                                           {Vec<2>(0.35, 0.1), Vec<2>(0.05, 0.1)}});
  const auto pg = make_probes<2>(g, 0.02, 0.005);
  double feet = 0.0;
  int corners = 0;
  for (const auto& p : pg) {
    if (std::abs(p.r[1]) < 1e-12 && p.radius != 0.005) {
      feet += p.weight;
      EXPECT_NEAR(p.radius, 0.1, 1e-15);  // half the feet's total length 0.2
    }
    if (p.radius == 0.005) ++corners;
  }
  EXPECT_NEAR(feet, 1.0, 1e-12);
  EXPECT_EQ(corners, 12);
  EXPECT_THROW(make_probes<3>(rigid::CylinderShape<3>{0.1, 0.2, 2}, 0.0, 0.0), InputError);
  // A 3D cylinder: its spine, two end discs and two rims each sum to one.
  const auto pc = make_probes<3>(rigid::CylinderShape<3>{0.1, 0.3, 1}, 0.02, 0.0);
  double spine = 0.0, discs = 0.0, rims = 0.0;
  for (const auto& p : pc) {
    if (p.axis.squaredNorm() > 0.0) {
      spine += p.weight;
      EXPECT_EQ(p.rho, 0.1);
    } else if (p.radius == 0.1) {
      discs += p.weight;
      EXPECT_LE(std::hypot(p.r[0], p.r[2]), 0.1);
    } else {
      rims += p.weight;
      EXPECT_NEAR(std::hypot(p.r[0], p.r[2]), 0.1, 1e-15);
      EXPECT_NEAR(p.radius, 0.01, 1e-15);
    }
  }
  EXPECT_NEAR(spine, 1.0, 1e-12);
  EXPECT_NEAR(discs, 2.0, 1e-12);
  EXPECT_NEAR(rims, 2.0, 1e-12);
}

TEST(ContactGeometry, FlatFaceForceDoesNotDependOnTheProbeSpacing) {
  // A 3D box pressed 10 um flat into a floor: the force is the face's Hertz force plus its four
  // bottom edges and corners, whatever the spacing.
  std::vector<double> force;
  for (double spacing : {0.2, 0.05, 0.011}) {
    ContactParams p;
    p.materials = {Material{"steel", 200e9, 0.3}};
    p.body_material = {"steel"};
    p.wall_material = {"steel"};
    p.probe_spacing = spacing;
    p.edge_radius = 0.005;
    WallShape<3> floor;
    floor.lo = Vec<3>(-5, -5, -1);
    floor.hi = Vec<3>(5, 5, 0);
    std::vector<rigid::RigidBody<3>> bodies;
    bodies.emplace_back(rigid::BoxShape<3>{Vec<3>(0.4, 0.3, 0.1)}, rigid::Density{7800.0},
                        rigid::Dofs<3>::all_free());
    bodies[0].set_pose(Vec<3>(0.0, 0.0, 0.1 - 1e-5), Eigen::Quaterniond::Identity());
    ContactLoad<3> c(p, {floor}, bodies);
    std::vector<double> load(6, 0.0);
    c.add(bodies, 0.0, 0.0, load);
    force.push_back(load[2]);
    EXPECT_NEAR(std::hypot(load[0], load[1]), 0.0, 1e-9 * load[2]);
    EXPECT_NEAR(std::abs(load[3]) + std::abs(load[4]) + std::abs(load[5]), 0.0, 1e-9 * load[2]);
  }
  const double es = 200e9 / (2.0 * (1.0 - 0.09));
  const double face = 4.0 / 3.0 * es * std::sqrt(std::sqrt(0.8 * 0.6 / std::numbers::pi));
  const double edges = 8.0 * 4.0 / 3.0 * es * std::sqrt(0.005);  // 4 edges + 4 corners
  const double expect = (face + edges) * std::pow(1e-5, 1.5);
  for (double f : force) EXPECT_NEAR(f / expect, 1.0, 1e-12);
}

TEST(ContactGeometry, CylinderBodyRestsOnItsSideAndOnItsEnd) {
  // A 3D cylinder (axis y) on a floor, lying and standing: it settles with the contact carrying its
  // weight; lying, it is one Hertz contact of its radius along its length.
  for (const bool lying : {true, false}) {
    ContactParams p;
    p.materials = {Material{"pla", 5e9, 0.28}};
    p.default_restitution = 0.5;
    p.default_friction = 0.3;
    p.body_material = {"pla"};
    p.wall_material = {"pla"};
    p.probe_spacing = 0.03;
    WallShape<3> floor;
    floor.lo = Vec<3>(-5, -5, -1);
    floor.hi = Vec<3>(5, 5, 0);
    std::vector<rigid::RigidBody<3>> bodies;
    bodies.emplace_back(rigid::CylinderShape<3>{0.05, 0.2, lying ? 1 : 2}, rigid::Density{1250.0},
                        rigid::Dofs<3>::all_free());
    bodies[0].set_pose(Vec<3>(0, 0, lying ? 0.05 : 0.1), Eigen::Quaterniond::Identity());
    ContactLoad<3> c(p, {floor}, bodies);
    const auto held = held_gravity<3>(bodies, Vec<3>(0, 0, -9.81));
    run<3>(bodies, c, held, 1e-3, 0.3, [](double) { return false; });
    const double weight = bodies[0].mass() * 9.81;
    EXPECT_NEAR(c.force(0)[2] / weight, 1.0, 1e-6) << (lying ? "lying" : "standing");
    EXPECT_LT(bodies[0].angular_velocity().norm(), 1e-9);
    if (lying) {
      // The spine (4/3 E* sqrt(R) delta^1.5 = weight alone) and the lowest rim points at the two
      // ends: a little less deep than the spine alone.
      const double es = 5e9 / (2.0 * (1.0 - 0.28 * 0.28));
      const double delta = std::pow(weight / (4.0 / 3.0 * es * std::sqrt(0.05)), 2.0 / 3.0);
      const double depth = 0.05 - bodies[0].state().position[2];
      EXPECT_GT(depth / delta, 0.9);
      EXPECT_LE(depth / delta, 1.0);
      EXPECT_EQ(c.active_points(0), 7 + 2);  // 7 spine points (0.2 / 0.03), a rim point per end
    }
  }
}
