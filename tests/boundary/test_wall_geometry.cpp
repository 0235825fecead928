// Exact wall geometry and virtual markers (boundary/wall_geometry.hpp, virtual_markers.hpp):
// solids, nearest surface points and normals of boxes, tanks and cylinders (finite ones with their
// ends); a marker behind a tank corner is the point reflection through the corner; a box face or
// a pier's end whose mirror falls in another wall is skipped; linear (MLS) marker weights
// reproduce a linear field exactly on a truncated stencil; the slip-ratio velocity of a wall
// particle.
#include <gtest/gtest.h>

#include <cmath>

#include "sisph/boundary/virtual_markers.hpp"
#include "sisph/boundary/wall_geometry.hpp"
#include "sisph/sph/kernel.hpp"

using namespace sisph;

namespace {

WallShape<2> box(Vec<2> lo, Vec<2> hi) {
  WallShape<2> s;
  s.type = WallShape<2>::Type::Box;
  s.lo = lo;
  s.hi = hi;
  return s;
}

WallShape<2> tank(Vec<2> lo, Vec<2> hi, double thickness) {
  WallShape<2> s;
  s.type = WallShape<2>::Type::Tank;
  s.lo = lo;
  s.hi = hi;
  s.thickness = thickness;
  return s;
}

}  // namespace

TEST(WallGeometry, SolidsOfBoxTankAndCylinder) {
  const auto b = box({0, 0}, {1, 1});
  EXPECT_TRUE(b.inside_solid({0.5, 0.5}));
  EXPECT_FALSE(b.inside_solid({1.5, 0.5}));
  const auto t = tank({0, 0}, {1, 1}, 0.1);
  EXPECT_FALSE(t.inside_solid({0.5, 0.5}));   // the fluid side
  EXPECT_TRUE(t.inside_solid({-0.05, 0.5}));  // the left wall
  EXPECT_TRUE(t.inside_solid({0.5, -0.05}));  // the floor
  EXPECT_FALSE(t.inside_solid({0.5, 1.5}));   // above the open top
  EXPECT_FALSE(t.inside_solid({-0.5, 0.5}));  // outside the shell
  WallShape<3> c;
  c.type = WallShape<3>::Type::Cylinder;
  c.centre = Vec<3>(1, 1, 0);
  c.axis = Vec<3>::UnitZ();
  c.radius = 0.5;
  EXPECT_TRUE(c.inside_solid(Vec<3>(1.2, 1.2, 7.0)));
  EXPECT_FALSE(c.inside_solid(Vec<3>(1.5, 1.5, 0.0)));
  const auto cs = c.surface_candidates(Vec<3>(1.3, 1.0, 2.0));
  ASSERT_EQ(cs.size(), 1U);
  EXPECT_NEAR((cs[0].point - Vec<3>(1.5, 1.0, 2.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cs[0].normal - Vec<3>::UnitX()).norm(), 0.0, 1e-15);
}

TEST(WallGeometry, FiniteCylinderHasItsEndsAsSurface) {
  // A pier: radius 0.5 about (1, 1), z in [0, 1] (centre the middle of the solid).
  WallShape<3> c;
  c.type = WallShape<3>::Type::Cylinder;
  c.centre = Vec<3>(1, 1, 0.5);
  c.axis = Vec<3>::UnitZ();
  c.radius = 0.5;
  c.half_length = 0.5;
  EXPECT_TRUE(c.inside_solid(Vec<3>(1.2, 1.2, 0.5)));
  EXPECT_TRUE(c.inside_solid(Vec<3>(1.2, 1.2, 0.99)));
  EXPECT_FALSE(c.inside_solid(Vec<3>(1.2, 1.2, 1.01)));        // above the top
  EXPECT_FALSE(c.inside_solid(Vec<3>(1.2, 1.2, -0.01)));       // below the bottom
  EXPECT_FALSE(c.inside_solid(Vec<3>(1.2, 1.2, 0.98), 0.05));  // within eps of the top
  // Nearest first: the top (0.1 away), the side (0.2), the bottom (0.9).
  const auto cs = c.surface_candidates(Vec<3>(1.3, 1.0, 0.9));
  ASSERT_EQ(cs.size(), 3U);
  EXPECT_NEAR((cs[0].point - Vec<3>(1.3, 1.0, 1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cs[0].normal - Vec<3>::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cs[1].point - Vec<3>(1.5, 1.0, 0.9)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cs[1].normal - Vec<3>::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cs[2].point - Vec<3>(1.3, 1.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cs[2].normal + Vec<3>::UnitZ()).norm(), 0.0, 1e-15);
  // The ends move with the cylinder.
  const auto up = c.translated(Vec<3>(0, 0, 1));
  EXPECT_TRUE(up.inside_solid(Vec<3>(1, 1, 1.5)));
  EXPECT_FALSE(up.inside_solid(Vec<3>(1, 1, 0.5)));
  // A point on the axis has no side candidate: the ends only.
  EXPECT_EQ(c.surface_candidates(Vec<3>(1, 1, 0.3)).size(), 2U);
  // A disc (2D): one candidate, none at its centre.
  WallShape<2> d;
  d.type = WallShape<2>::Type::Cylinder;
  d.centre = Vec<2>(0.2, 0.2);
  d.radius = 0.05;
  EXPECT_TRUE(d.inside_solid(Vec<2>(0.2, 0.24)));
  EXPECT_FALSE(d.inside_solid(Vec<2>(0.2, 0.26)));
  const auto ds = d.surface_candidates(Vec<2>(0.23, 0.2));
  ASSERT_EQ(ds.size(), 1U);
  EXPECT_NEAR((ds[0].point - Vec<2>(0.25, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(d.surface_candidates(Vec<2>(0.2, 0.2)).empty());
}

TEST(WallGeometry, PierOnAFloorMirrorsIntoTheWater) {
  // A tank (floor at z = 0, 0.1 thick) and a pier standing on the floor, rising above the water
  // to z = 1.
  WallSet<3> set;
  WallShape<3> t;
  t.type = WallShape<3>::Type::Tank;
  t.lo = Vec<3>(0, 0, 0);
  t.hi = Vec<3>(2, 2, 2);
  t.thickness = 0.1;
  set.shapes.push_back(t);
  WallShape<3> c;
  c.type = WallShape<3>::Type::Cylinder;
  c.centre = Vec<3>(1, 1, 0.5);
  c.axis = Vec<3>::UnitZ();
  c.radius = 0.3;
  c.half_length = 0.5;
  set.shapes.push_back(c);
  // A pier particle next to the floor: its bottom end is nearest, but the mirror across it lies
  // in the floor, so the side (towards the water) is taken.
  const Vec<3> w(1.25, 1.0, 0.02);
  const auto cs = set.surface_candidates(1, w, 1e-12);
  ASSERT_FALSE(cs.empty());
  EXPECT_NEAR((cs[0].normal - Vec<3>::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_EQ(set.solid_at(2.0 * cs[0].point - w), -1);
  // Water above the pier's top is not in a solid; the pier is, the floor under it is the tank's.
  EXPECT_EQ(set.solid_at(Vec<3>(1, 1, 1.2)), -1);
  EXPECT_EQ(set.solid_at(Vec<3>(1, 1, 0.5)), 1);
  EXPECT_EQ(set.solid_at(Vec<3>(1, 1, -0.05)), 0);
  // A particle under the pier's top takes the top (its mirror is in the air or water above).
  const Vec<3> top(1.05, 1.0, 0.97);
  const auto ct = set.surface_candidates(1, top, 1e-12);
  ASSERT_FALSE(ct.empty());
  EXPECT_NEAR((ct[0].normal - Vec<3>::UnitZ()).norm(), 0.0, 1e-15);
}

TEST(WallGeometry, TankCornerMarkerIsThePointReflection) {
  WallSet<2> set;
  set.shapes.push_back(tank({0, 0}, {1, 1}, 0.1));
  const Vec<2> w(-0.03, -0.02);  // behind the bottom-left corner
  const auto c = set.surface_candidates(0, w, 1e-12);
  ASSERT_EQ(c.size(), 1U);
  const Vec<2> m = 2.0 * c[0].point - w;
  EXPECT_NEAR((m - Vec<2>(0.03, 0.02)).norm(), 0.0, 1e-15);
  EXPECT_EQ(set.solid_at(m), -1);
  // Behind the floor, away from corners: the mirror across the floor, normal up.
  const auto f = set.surface_candidates(0, Vec<2>(0.5, -0.015), 1e-12);
  EXPECT_NEAR((f[0].normal - Vec<2>(0, 1)).norm(), 0.0, 1e-15);
}

TEST(WallGeometry, GateOnAFloorMirrorsIntoTheWater) {
  WallSet<2> set;
  set.shapes.push_back(tank({0, 0}, {4, 3}, 0.06));
  set.shapes.push_back(box({1.0, 0.0}, {1.06, 2.2}));  // a gate standing on the floor
  // A gate particle in its lower-left corner: the bottom face is as near as the left one, but its
  // mirror lies inside the floor, so the left face (towards the water) is taken.
  const Vec<2> w(1.01, 0.01);
  const auto c = set.surface_candidates(1, w, 1e-12);
  ASSERT_FALSE(c.empty());
  const Vec<2> m = 2.0 * c[0].point - w;
  EXPECT_NEAR((c[0].normal - Vec<2>(-1, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(set.solid_at(m), -1);
}

TEST(VirtualMarkers, LinearWeightsAndSlipVelocity) {
  // Fluid on a lattice above a floor (y > 0), a row of wall particles below it.
  const double d0 = 0.01;
  const auto kernel = make_kernel<2>(KernelType::WendlandC2, 1.3 * d0);
  const auto& k = std::get<WendlandC2<2>>(kernel);
  std::vector<Vec<2>> x;
  std::vector<Kind> kind;
  std::vector<std::int32_t> tag;
  x.emplace_back(0.2, -0.5 * d0);  // the wall particle, owned: index 0
  kind.push_back(Kind::Wall);
  tag.push_back(0);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 10; ++j) {
      x.emplace_back((i + 0.5) * d0, (j + 0.5) * d0);
      kind.push_back(Kind::Fluid);
      tag.push_back(-1);
    }
  WallSet<2> set;
  set.shapes.push_back(tank({0, 0}, {0.4, 1}, 3 * d0));
  const auto st = build_marker_stencil<2>(x, kind, tag, 1, set, k, std::pow(d0, 2), k.support(),
                                          MarkerInterpolation::Linear);
  ASSERT_EQ(st.active[0], 1);
  EXPECT_NEAR((st.marker[0] - Vec<2>(0.2, 0.5 * d0)).norm(), 0.0, 1e-15);
  // A linear field is reproduced at the marker although its stencil is cut by the floor.
  std::vector<double> f(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) f[i] = 3.0 + 2.0 * x[i][0] - 5.0 * x[i][1];
  EXPECT_NEAR(st.interpolate(0, std::span<const double>(f)), 3.0 + 0.4 - 5.0 * 0.5 * d0, 1e-12);
  // Uniform stream (1, 0.2): no slip mirrors it, free slip keeps the tangential part, 0.65 blends;
  // the normal part is always mirrored.
  for (double s : {0.0, 0.65, 1.0}) {
    std::vector<Vec<2>> u(x.size(), Vec<2>(1.0, 0.2));
    SurfaceMotion<2> motion;
    motion.resize(x.size());
    motion.slip.assign(x.size(), s);
    apply_marker_velocity<2>(st, kind, motion, std::span<Vec<2>>(u));
    EXPECT_NEAR(u[0][0], 2 * s - 1, 1e-12) << "slip " << s;
    EXPECT_NEAR(u[0][1], -0.2, 1e-12) << "slip " << s;
  }
  // The predicted field of water at rest, u* = dt g everywhere: mirrored about the reference
  // V_w + dt ((g - A_w) . n) n the wall takes the normal part of dt g (no normal jump at the wall,
  // so no divergence from it), the tangential part mirrored as without the reference (no slip:
  // the body force along a wall is not held by it).
  const Vec<2> g(0.3, -9.81);
  const double dt = 1e-3;
  for (double s : {0.0, 0.65, 1.0}) {
    std::vector<Vec<2>> u(x.size(), dt * g);
    SurfaceMotion<2> state;
    state.resize(x.size());
    state.slip.assign(x.size(), s);
    apply_marker_velocity<2>(st, kind, state, std::span<Vec<2>>(u), g, dt);
    EXPECT_NEAR(u[0][1], dt * g[1], 1e-14) << "slip " << s;
    EXPECT_NEAR(u[0][0], (2 * s - 1) * dt * g[0], 1e-14) << "slip " << s;
    // Without the reference (the viscous term's wall velocity) the normal part is mirrored.
    std::vector<Vec<2>> v(x.size(), dt * g);
    apply_marker_velocity<2>(st, kind, state, std::span<Vec<2>>(v));
    EXPECT_NEAR(v[0][1], -dt * g[1], 1e-14) << "slip " << s;
  }
  {
    // A floor accelerating upwards at a: the reference is dt (g - a) . n n, the normal difference
    // of u* from it is mirrored.
    const Vec<2> a(0.0, 2.0);
    std::vector<Vec<2>> u(x.size(), dt * g);
    SurfaceMotion<2> state;
    state.resize(x.size());
    state.acceleration.assign(x.size(), a);
    state.slip.assign(x.size(), 1.0);
    apply_marker_velocity<2>(st, kind, state, std::span<Vec<2>>(u), g, dt);
    const double ref = dt * (g[1] - a[1]);
    EXPECT_NEAR(u[0][0], dt * g[0], 1e-14);
    EXPECT_NEAR(u[0][1], ref - (dt * g[1] - ref), 1e-14);
  }
}
