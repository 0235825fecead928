// Particle generation of cylinder walls (solver/setup.cpp): the cylinder's particles are the
// points of the fluid's lattice inside its circle or on it, the fluid keeps the others, so fluid
// and cylinder partition the lattice; a pier reaching into a tank's floor leaves the floor's
// layers to the tank (no two particles coincide); its exact geometry (wall_set) is the finite
// cylinder with its centre in the middle of its extent.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sisph/config/scene_loader.hpp"
#include "sisph/solver/setup.hpp"

using namespace sisph;

namespace {

const char* const kDisc = R"(
dimension: 2
domain: {min: [-0.1, -0.1], max: [0.5, 0.6]}
particles: {spacing: 0.02}
time: {end: 1.0}
geometry:
  fluid:
    - {min: [0, 0], max: [0.4, 0.4]}
  walls:
    - {type: tank, min: [0, 0], max: [0.4, 0.5], layers: 3}
    - {type: cylinder, centre: [0.2, 0.2], radius: 0.05}
)";

const char* const kPier = R"(
dimension: 3
domain: {min: [-0.2, -0.2, -0.2], max: [0.6, 0.6, 0.6]}
particles: {spacing: 0.05}
time: {end: 1.0}
geometry:
  fluid:
    - {min: [0, 0, 0], max: [0.4, 0.4, 0.2]}
  walls:
    - {type: tank, min: [0, 0, 0], max: [0.4, 0.4, 0.5], layers: 2}
    - {type: cylinder, centre: [0.2, 0.2, 0], radius: 0.1, extent: [-0.1, 0.35]}
)";

/// Every fluid and cylinder particle sits on the fluid block's lattice, cylinder particles inside
/// the circle (or on it), fluid ones outside it, and together they fill the block's lattice.
void expect_partition(const Scene& s, const Vec<2>& c, double R) {
  const auto p = generate_particles<2>(MPI_COMM_WORLD, s);
  const double d0 = s.particles.spacing;
  long fluid = 0, cylinder = 0, expect_cylinder = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = (p.x[i] - c).norm();
    if (p.kind[i] == Kind::Fluid) {
      ++fluid;
      EXPECT_GT(r, R * (1.0 + 1e-12)) << "fluid at (" << p.x[i][0] << ", " << p.x[i][1] << ")";
    } else if (p.tag[i] == 1) {
      ++cylinder;
      EXPECT_LE(r, R * (1.0 + 1e-12));
      for (int k = 0; k < 2; ++k) {
        const double cell = p.x[i][k] / d0 - 0.5;  // the block's lattice: (j + 1/2) d0
        EXPECT_NEAR(cell, std::round(cell), 1e-9);
      }
    }
  }
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      if ((Vec<2>((i + 0.5) * d0, (j + 0.5) * d0) - c).norm() <= R * (1.0 + 1e-12))
        ++expect_cylinder;
  EXPECT_GT(cylinder, 0);
  EXPECT_EQ(cylinder, expect_cylinder);
  EXPECT_EQ(fluid + cylinder, 400);
}

}  // namespace

TEST(Setup, CylinderWallPartitionsTheFluidLattice2D) {
  const Scene s = parse_scene(kDisc, "disc.yaml");
  expect_partition(s, Vec<2>(0.2, 0.2), 0.05);  // centre on a cell corner: 16 points
  // Centre on a lattice point, radius 3 d0: the points (c +- 3 d0, c) and (c, c +- 3 d0) lie on
  // the circle exactly; they belong to the cylinder, no fluid particle starts on its surface.
  const Scene on = parse_scene(
      kDisc, "disc.yaml", {"geometry.walls.1.centre=[0.21, 0.21]", "geometry.walls.1.radius=0.06"});
  expect_partition(on, Vec<2>(0.21, 0.21), 0.06);
}

TEST(Setup, PierIntoATankFloorIsNotEmittedTwice) {
  const Scene s = parse_scene(kPier, "pier.yaml");
  const auto p = generate_particles<3>(MPI_COMM_WORLD, s);
  const double d0 = s.particles.spacing;
  long pier = 0, pier_in_floor = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::Fluid) {
      const Vec<2> r(p.x[i][0] - 0.2, p.x[i][1] - 0.2);
      EXPECT_GT(r.norm(), 0.1) << "fluid inside the pier";
    }
    if (p.tag[i] == 1) {
      ++pier;
      if (p.x[i][2] < 0.0) ++pier_in_floor;
      EXPECT_LT(p.x[i][2], 0.35);
    }
    for (std::size_t j = i + 1; j < p.size(); ++j)
      ASSERT_GT((p.x[i] - p.x[j]).norm(), 0.5 * d0)
          << "particles " << i << " (kind " << static_cast<int>(p.kind[i]) << ", tag " << p.tag[i]
          << ") and " << j << " (kind " << static_cast<int>(p.kind[j]) << ", tag " << p.tag[j]
          << ") coincide";
  }
  EXPECT_GT(pier, 0);
  EXPECT_EQ(pier_in_floor, 0) << "the floor's layers are the tank's";

  const auto walls = wall_set<3>(s);
  ASSERT_EQ(walls.shapes.size(), 2U);
  const auto& c = walls.shapes[1];
  EXPECT_EQ(c.type, WallShape<3>::Type::Cylinder);
  EXPECT_NEAR((c.centre - Vec<3>(0.2, 0.2, 0.125)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((c.axis - Vec<3>::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(c.half_length, 0.225);
  EXPECT_DOUBLE_EQ(c.radius, 0.1);
  // Above the pier's top is water (or air), not solid.
  EXPECT_EQ(walls.solid_at(Vec<3>(0.2, 0.2, 0.4)), -1);
  EXPECT_EQ(walls.solid_at(Vec<3>(0.2, 0.2, 0.3)), 1);
}
