#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "sisph/core/error.hpp"
#include "sisph/rigid/shape.hpp"

using namespace sisph;
using namespace sisph::rigid;

namespace {

constexpr double pi = std::numbers::pi;

/// Mass, centre and inertia of a solid fill on a lattice of spacing d0 (each particle a cube of
/// side d0 with its own inertia), an independent check of the exact formulas.
template <int D>
MassProperties<D> lattice_sum(const Shape<D>& s, double rho, double d0) {
  const auto pts = body_particles<D>(s, d0, 0);
  const double mp = rho * std::pow(d0, D);
  MassProperties<D> out;
  for (const auto& p : pts) out.com += p;
  out.com /= static_cast<double>(pts.size());
  out.mass = mp * static_cast<double>(pts.size());
  const double own = mp * d0 * d0 / 12.0;  // per axis pair, cube of side d0
  if constexpr (D == 2) {
    out.inertia = 0.0;
    for (const auto& p : pts) out.inertia += mp * (p - out.com).squaredNorm() + 2.0 * own;
  } else {
    out.inertia = Mat<3>::Zero();
    for (const auto& p : pts) {
      const Vec<3> d = p - out.com;
      out.inertia += mp * (d.squaredNorm() * Mat<3>::Identity() - d * d.transpose()) +
                     2.0 * own * Mat<3>::Identity();
    }
  }
  return out;
}

/// A 2D girder section: deck 1.0 x 0.1 on top of two webs 0.1 x 0.2.
BoxUnion<2> girder_2d() {
  return make_box_union<2>({{Vec<2>(0.0, 0.25), Vec<2>(0.5, 0.05)},
                            {Vec<2>(-0.35, 0.1), Vec<2>(0.05, 0.1)},
                            {Vec<2>(0.35, 0.1), Vec<2>(0.05, 0.1)}});
}

/// A 3D L-shaped union whose body axes are not principal (non-zero products of inertia).
BoxUnion<3> l_shape_3d() {
  return make_box_union<3>({{Vec<3>(0.0, 0.0, 0.0), Vec<3>(0.4, 0.1, 0.05)},
                            {Vec<3>(0.3, 0.25, 0.0), Vec<3>(0.1, 0.15, 0.05)}});
}

}  // namespace

TEST(RigidShapes, BoxMassAndInertiaMatchHandFormulas) {
  // Sides 1.0 x 0.4 x 0.2, density 1000: m = 80 kg, I_xx = m (0.4^2 + 0.2^2) / 12 etc.
  const Shape<3> box = BoxShape<3>{Vec<3>(0.5, 0.2, 0.1)};
  const auto mp = mass_properties<3>(box, Density{1000.0});
  EXPECT_NEAR(mp.mass, 80.0, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 0), 80.0 * (0.16 + 0.04) / 12.0, 1e-12);
  EXPECT_NEAR(mp.inertia(1, 1), 80.0 * (1.0 + 0.04) / 12.0, 1e-12);
  EXPECT_NEAR(mp.inertia(2, 2), 80.0 * (1.0 + 0.16) / 12.0, 1e-12);
  EXPECT_NEAR((mp.inertia - mp.inertia.diagonal().asDiagonal().toDenseMatrix()).norm(), 0.0, 0);
  EXPECT_NEAR(mp.com.norm(), 0.0, 0.0);

  const Shape<2> rect = BoxShape<2>{Vec<2>(0.3, 0.1)};
  const auto m2 = mass_properties<2>(rect, Density{500.0});
  EXPECT_NEAR(m2.mass, 500.0 * 0.6 * 0.2, 1e-12);
  EXPECT_NEAR(m2.inertia, m2.mass * (0.36 + 0.04) / 12.0, 1e-13);

  // A total mass gives the same inertia per unit mass.
  const auto m3 = mass_properties<3>(box, TotalMass{2.0});
  EXPECT_NEAR(m3.mass, 2.0, 1e-14);
  EXPECT_NEAR(m3.inertia(2, 2), 2.0 * (1.0 + 0.16) / 12.0, 1e-14);
}

TEST(RigidShapes, CylinderMassAndInertiaMatchHandFormulas) {
  const double R = 0.1, L = 0.5, rho = 800.0;
  const Shape<3> cyl = CylinderShape<3>{R, L, 0};
  const auto mp = mass_properties<3>(cyl, Density{rho});
  const double m = rho * pi * R * R * L;
  EXPECT_NEAR(mp.mass, m, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 0), 0.5 * m * R * R, 1e-13);
  EXPECT_NEAR(mp.inertia(1, 1), m * (3 * R * R + L * L) / 12.0, 1e-13);
  EXPECT_NEAR(mp.inertia(2, 2), m * (3 * R * R + L * L) / 12.0, 1e-13);
  EXPECT_EQ(mp.inertia(0, 1), 0.0);

  const Shape<2> disc = CylinderShape<2>{R, 0.0, 2};
  const auto m2 = mass_properties<2>(disc, Density{rho});
  EXPECT_NEAR(m2.mass, rho * pi * R * R, 1e-12);
  EXPECT_NEAR(m2.inertia, 0.5 * rho * pi * R * R * R * R, 1e-14);
}

TEST(RigidShapes, UnionByParallelAxisMatchesHandFormulas) {
  // Girder: deck area 0.1 at y = 0.25, webs 0.02 each at (+-0.35, 0.1); density 1.
  const Shape<2> g = girder_2d();
  const auto mp = mass_properties<2>(g, Density{1.0});
  const double yc = (0.1 * 0.25 + 2 * 0.02 * 0.1) / 0.14;
  EXPECT_NEAR(mp.mass, 0.14, 1e-14);
  EXPECT_NEAR(mp.com[0], 0.0, 1e-15);
  EXPECT_NEAR(mp.com[1], yc, 1e-14);
  const double deck = 0.1 * (1.0 * 1.0 + 0.1 * 0.1) / 12.0 + 0.1 * (0.25 - yc) * (0.25 - yc);
  const double web =
      0.02 * (0.1 * 0.1 + 0.2 * 0.2) / 12.0 + 0.02 * (0.35 * 0.35 + (0.1 - yc) * (0.1 - yc));
  EXPECT_NEAR(mp.inertia, deck + 2 * web, 1e-14);
  EXPECT_NEAR(volume<2>(g), 0.14, 1e-15);

  // L shape: the product of inertia I_xy = -sum m_i dx_i dy_i.
  const Shape<3> l = l_shape_3d();
  const auto ml = mass_properties<3>(l, Density{1.0});
  const double m1 = 0.8 * 0.2 * 0.1, m2 = 0.2 * 0.3 * 0.1;
  const Vec<3> c = (m1 * Vec<3>(0, 0, 0) + m2 * Vec<3>(0.3, 0.25, 0.0)) / (m1 + m2);
  const Vec<3> d1 = Vec<3>(0, 0, 0) - c, d2 = Vec<3>(0.3, 0.25, 0.0) - c;
  EXPECT_NEAR(ml.mass, m1 + m2, 1e-15);
  EXPECT_NEAR((ml.com - c).norm(), 0.0, 1e-15);
  EXPECT_NEAR(ml.inertia(0, 1), -(m1 * d1[0] * d1[1] + m2 * d2[0] * d2[1]), 1e-15);
  EXPECT_NEAR(ml.inertia(0, 1), ml.inertia(1, 0), 0.0);
  EXPECT_LT(ml.inertia(0, 1), -1e-5);  // really not principal
  const double izz = m1 * (0.64 + 0.04) / 12.0 + m1 * (d1[0] * d1[0] + d1[1] * d1[1]) +
                     m2 * (0.04 + 0.09) / 12.0 + m2 * (d2[0] * d2[0] + d2[1] * d2[1]);
  EXPECT_NEAR(ml.inertia(2, 2), izz, 1e-15);
}

TEST(RigidShapes, ExactMassPropertiesAgreeWithFineLatticeSums) {
  {
    const Shape<3> cyl = CylinderShape<3>{0.1, 0.3, 1};
    const auto exact = mass_properties<3>(cyl, Density{1.0});
    const auto sum = lattice_sum<3>(cyl, 1.0, 0.0025);
    std::cout << "cylinder, lattice d0 = R/40: mass ratio " << sum.mass / exact.mass
              << ", relative inertia difference "
              << (sum.inertia - exact.inertia).norm() / exact.inertia.norm() << "\n";
    EXPECT_NEAR(sum.mass / exact.mass, 1.0, 2e-3);
    EXPECT_NEAR((sum.inertia - exact.inertia).norm() / exact.inertia.norm(), 0.0, 2e-3);
  }
  {
    const Shape<2> disc = CylinderShape<2>{0.2, 0.0, 2};
    const auto exact = mass_properties<2>(disc, Density{1.0});
    const auto sum = lattice_sum<2>(disc, 1.0, 0.001);
    EXPECT_NEAR(sum.mass / exact.mass, 1.0, 1e-3);
    EXPECT_NEAR(sum.inertia / exact.inertia, 1.0, 2e-3);
  }
  {
    const Shape<2> g = girder_2d();
    const auto exact = mass_properties<2>(g, Density{1.0});
    const auto sum = lattice_sum<2>(g, 1.0, 0.01);
    EXPECT_NEAR(sum.mass / exact.mass, 1.0, 1e-12);  // the parts are lattice multiples
    EXPECT_NEAR((sum.com - exact.com).norm(), 0.0, 1e-12);
    EXPECT_NEAR(sum.inertia / exact.inertia, 1.0, 1e-12);
  }
  {
    const Shape<3> l = l_shape_3d();
    const auto exact = mass_properties<3>(l, Density{1.0});
    const auto sum = lattice_sum<3>(l, 1.0, 0.01);
    EXPECT_NEAR(sum.mass / exact.mass, 1.0, 1e-12);
    EXPECT_NEAR((sum.com - exact.com).norm(), 0.0, 1e-12);
    EXPECT_NEAR((sum.inertia - exact.inertia).norm() / exact.inertia.norm(), 0.0, 1e-12);
  }
}

TEST(RigidShapes, BoxInsideAndNearestSurface) {
  const Shape<3> box = BoxShape<3>{Vec<3>(0.5, 0.2, 0.1)};
  EXPECT_TRUE(inside<3>(box, Vec<3>(0.49, -0.19, 0.09)));
  EXPECT_TRUE(inside<3>(box, Vec<3>(0.5, 0.2, 0.1)));  // on the surface counts
  EXPECT_FALSE(inside<3>(box, Vec<3>(0.51, 0.0, 0.0)));

  auto s = nearest_surface<3>(box, Vec<3>(0.1, 0.05, 0.08));  // inside, nearest the top face
  EXPECT_NEAR((s.point - Vec<3>(0.1, 0.05, 0.1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(0, 0, 1)).norm(), 0.0, 0.0);
  EXPECT_NEAR(s.distance, -0.02, 1e-15);

  s = nearest_surface<3>(box, Vec<3>(-0.8, 0.0, 0.0));  // outside a face
  EXPECT_NEAR((s.point - Vec<3>(-0.5, 0.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(-1, 0, 0)).norm(), 0.0, 0.0);
  EXPECT_NEAR(s.distance, 0.3, 1e-15);

  s = nearest_surface<3>(box, Vec<3>(0.6, 0.3, 0.0));  // outside an edge: the diagonal
  EXPECT_NEAR((s.point - Vec<3>(0.5, 0.2, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(1, 1, 0).normalized()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.distance, std::sqrt(0.02), 1e-15);
}

TEST(RigidShapes, CylinderInsideAndNearestSurface) {
  const Shape<3> cyl = CylinderShape<3>{0.1, 0.4, 2};
  EXPECT_TRUE(inside<3>(cyl, Vec<3>(0.07, 0.07, 0.19)));
  EXPECT_FALSE(inside<3>(cyl, Vec<3>(0.08, 0.08, 0.0)));
  EXPECT_FALSE(inside<3>(cyl, Vec<3>(0.0, 0.0, 0.21)));

  auto s = nearest_surface<3>(cyl, Vec<3>(0.3, 0.4, 0.05));  // outside, radially
  EXPECT_NEAR((s.point - Vec<3>(0.06, 0.08, 0.05)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(0.6, 0.8, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.distance, 0.4, 1e-15);

  s = nearest_surface<3>(cyl, Vec<3>(0.03, 0.0, -0.18));  // inside, nearest the bottom cap
  EXPECT_NEAR((s.point - Vec<3>(0.03, 0.0, -0.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(0, 0, -1)).norm(), 0.0, 0.0);
  EXPECT_NEAR(s.distance, -0.02, 1e-15);

  const Shape<2> disc = CylinderShape<2>{0.5, 0.0, 2};
  auto d = nearest_surface<2>(disc, Vec<2>(0.0, -0.2));
  EXPECT_NEAR((d.point - Vec<2>(0.0, -0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((d.normal - Vec<2>(0.0, -1.0)).norm(), 0.0, 0.0);
  EXPECT_NEAR(d.distance, -0.3, 1e-15);
}

TEST(RigidShapes, UnionSurfaceSkipsInteriorFaces) {
  const BoxUnion<2> g = girder_2d();
  const Shape<2> s = g;
  // Every face is on the surface: just outside is outside, just inside is inside.
  for (const auto& f : g.faces) {
    const Vec<2> c = 0.5 * (f.lo + f.hi);
    Vec<2> n = Vec<2>::Zero();
    n[f.axis] = f.sign;
    EXPECT_FALSE(inside<2>(s, c + 1e-6 * n));
    EXPECT_TRUE(inside<2>(s, c - 1e-6 * n));
  }
  // Inside the deck right above a web: the deck's underside there is interior, so the nearest
  // surface is the re-entrant corner (-0.4, 0.2), not the underside 0.01 below.
  auto p = nearest_surface<2>(s, Vec<2>(-0.35, 0.21));
  EXPECT_NEAR((p.point - Vec<2>(-0.4, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(p.distance, -std::sqrt(0.05 * 0.05 + 0.01 * 0.01), 1e-15);
  // Inside a web near its outer side.
  p = nearest_surface<2>(s, Vec<2>(-0.39, 0.19));
  EXPECT_NEAR((p.point - Vec<2>(-0.4, 0.19)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.normal - Vec<2>(-1, 0)).norm(), 0.0, 0.0);
  EXPECT_NEAR(p.distance, -0.01, 1e-15);
  // Outside, between the webs under the deck.
  p = nearest_surface<2>(s, Vec<2>(0.0, 0.1));
  EXPECT_NEAR((p.point - Vec<2>(0.0, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.normal - Vec<2>(0, -1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(p.distance, 0.1, 1e-15);

  // A union of one box answers exactly like the box.
  const Vec<3> h(0.5, 0.2, 0.1), off(0.1, -0.2, 0.3);
  const Shape<3> one = make_box_union<3>({{off, h}});
  const Shape<3> box = BoxShape<3>{h};
  for (int i = 0; i < 200; ++i) {
    const Vec<3> q = 0.8 * Vec<3>::Random();
    const auto a = nearest_surface<3>(one, q + off), b = nearest_surface<3>(box, q);
    EXPECT_NEAR((a.point - off - b.point).norm(), 0.0, 1e-14);
    EXPECT_NEAR((a.normal - b.normal).norm(), 0.0, 1e-12);
    EXPECT_NEAR(a.distance, b.distance, 1e-14);
    EXPECT_EQ(inside<3>(one, q + off), inside<3>(box, q));
  }
}

TEST(RigidShapes, UnionRejectsOverlapsAndCentresOnMass) {
  EXPECT_THROW(
      make_box_union<2>({{Vec<2>(0, 0), Vec<2>(0.5, 0.1)}, {Vec<2>(0.2, 0.1), Vec<2>(0.1, 0.1)}}),
      InputError);
  EXPECT_THROW(make_box_union<2>({}), InputError);
  EXPECT_THROW(make_box_union<2>({{Vec<2>(0, 0), Vec<2>(0.5, 0.0)}}), InputError);
  const Shape<2> c = centred_on_mass<2>(girder_2d());
  const auto mp = mass_properties<2>(c, Density{1.0});
  EXPECT_NEAR(mp.com.norm(), 0.0, 1e-15);
  EXPECT_NEAR(mp.inertia, mass_properties<2>(girder_2d(), Density{1.0}).inertia, 1e-15);
  // The faces move with the parts.
  const Vec<2> com = mass_properties<2>(girder_2d(), Density{1.0}).com;
  const auto p = nearest_surface<2>(c, Vec<2>(0.0, 0.1) - com);
  EXPECT_NEAR(p.distance, 0.1, 1e-14);
  EXPECT_NEAR((p.point - (Vec<2>(0.0, 0.2) - com)).norm(), 0.0, 1e-14);
}

TEST(RigidShapes, BodyParticlesFillLayersInsideTheSurface) {
  const double d0 = 0.02;
  // 1.0 x 0.4 box: lattice 50 x 20, minus the inner 44 x 14 for three layers.
  const Shape<2> rect = BoxShape<2>{Vec<2>(0.5, 0.2)};
  const auto pts = body_particles<2>(rect, d0, 3);
  EXPECT_EQ(pts.size(), 50u * 20u - 44u * 14u);
  double dmin = 1e9, dmax = 0.0;
  for (const auto& p : pts) {
    const double depth = -nearest_surface<2>(rect, p).distance;
    dmin = std::min(dmin, depth);
    dmax = std::max(dmax, depth);
  }
  EXPECT_NEAR(dmin, 0.5 * d0, 1e-12);
  EXPECT_NEAR(dmax, 2.5 * d0, 1e-12);
  EXPECT_EQ(body_particles<2>(rect, d0, 0).size(), 1000u);

  const Shape<3> box = BoxShape<3>{Vec<3>(0.1, 0.06, 0.04)};
  EXPECT_EQ(body_particles<3>(box, d0, 1).size(), 10u * 6u * 4u - 8u * 4u * 2u);

  // Girder (centred on its mass): every particle inside, less than two layers deep.
  const Shape<2> g = centred_on_mass<2>(girder_2d());
  const auto gp = body_particles<2>(g, 0.01, 2);
  ASSERT_FALSE(gp.empty());
  for (const auto& p : gp) {
    EXPECT_TRUE(inside<2>(g, p));
    EXPECT_LT(-nearest_surface<2>(g, p).distance, 0.02);
  }
  // A solid fill has one particle per d0^2 of area (0.14 / 0.01^2).
  const auto all = body_particles<2>(g, 0.01, 0);
  EXPECT_EQ(all.size(), 1400u);
}

TEST(RigidShapes, InvalidShapesAreRejected) {
  EXPECT_THROW(mass_properties<3>(Shape<3>(BoxShape<3>{Vec<3>(0.1, 0.0, 0.1)}), Density{1.0}),
               InputError);
  EXPECT_THROW(mass_properties<3>(Shape<3>(CylinderShape<3>{0.1, 0.2, 3}), Density{1.0}),
               InputError);
  EXPECT_THROW(mass_properties<3>(Shape<3>(CylinderShape<3>{0.1, 0.0, 2}), Density{1.0}),
               InputError);
  EXPECT_THROW(mass_properties<2>(Shape<2>(CylinderShape<2>{-0.1, 0.0, 2}), Density{1.0}),
               InputError);
  EXPECT_THROW(mass_properties<2>(Shape<2>(BoxUnion<2>{}), Density{1.0}), InputError);
  EXPECT_THROW(mass_properties<2>(Shape<2>(BoxShape<2>{Vec<2>(0.1, 0.1)}), Density{0.0}),
               InputError);
  EXPECT_THROW(mass_properties<2>(Shape<2>(BoxShape<2>{Vec<2>(0.1, 0.1)}), TotalMass{-1.0}),
               InputError);
  // A 2D disc needs no length.
  EXPECT_NO_THROW(mass_properties<2>(Shape<2>(CylinderShape<2>{0.1, 0.0, 2}), Density{1.0}));
}

TEST(RigidShapes, SphereMassPropertiesSurfaceAndParticles) {
  const double R = 0.1, rho = 2699.0;
  const Shape<3> ball = SphereShape<3>{R};
  const auto mp = mass_properties<3>(ball, Density{rho});
  const double m = rho * 4.0 / 3.0 * pi * R * R * R;
  EXPECT_NEAR(mp.mass, m, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mp.inertia(k, k), 0.4 * m * R * R, 1e-15);
  EXPECT_EQ(mp.inertia(0, 2), 0.0);
  const auto sum = lattice_sum<3>(ball, rho, R / 40.0);
  EXPECT_NEAR(sum.mass / mp.mass, 1.0, 3e-3);
  EXPECT_NEAR((sum.inertia - mp.inertia).norm() / mp.inertia.norm(), 0.0, 5e-3);

  const auto [lo, hi] = bounds<3>(ball);
  EXPECT_NEAR((hi - Vec<3>::Constant(R)).norm() + (lo + Vec<3>::Constant(R)).norm(), 0.0, 0.0);
  EXPECT_TRUE(inside<3>(ball, Vec<3>(0.05, 0.05, 0.05)));
  EXPECT_FALSE(inside<3>(ball, Vec<3>(0.06, 0.06, 0.06)));
  auto s = nearest_surface<3>(ball, Vec<3>(0.0, 0.12, 0.16));  // outside: |p| = 0.2
  EXPECT_NEAR((s.point - Vec<3>(0.0, 0.06, 0.08)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.normal - Vec<3>(0.0, 0.6, 0.8)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.distance, 0.1, 1e-15);
  s = nearest_surface<3>(ball, Vec<3>(-0.03, 0.0, 0.0));  // inside
  EXPECT_NEAR((s.point - Vec<3>(-R, 0.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.distance, -0.07, 1e-15);
  for (const auto& p : body_particles<3>(ball, 0.02, 2)) {
    EXPECT_LE(p.norm(), R);
    EXPECT_GT(p.norm(), R - 2 * 0.02);
  }

  // In 2D the sphere is the disc: the same mass properties and surface as a 2D cylinder.
  const Shape<2> disc = SphereShape<2>{0.3}, cyl = CylinderShape<2>{0.3, 0.0, 2};
  const auto a = mass_properties<2>(disc, Density{5.0}), b = mass_properties<2>(cyl, Density{5.0});
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.inertia, b.inertia);
  const Vec<2> p(0.1, -0.4);
  EXPECT_NEAR((nearest_surface<2>(disc, p).point - nearest_surface<2>(cyl, p).point).norm(), 0.0,
              1e-16);
  EXPECT_EQ(body_particles<2>(disc, 0.05, 0).size(), body_particles<2>(cyl, 0.05, 0).size());
  EXPECT_THROW(mass_properties<3>(Shape<3>(SphereShape<3>{0.0}), Density{1.0}), InputError);
}
