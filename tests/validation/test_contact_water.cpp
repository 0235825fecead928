// Contact in water (docs/validation.md, "Contact in water"):
// - a girder of the source paper's PLA resting on a fixed pier in still water, half submerged
//   (inputs/girder_on_pier_2d.yaml, dt = 0.0005 s): it stays put for 2 s, its penetration into
//   the pier below 1 % of d0, and its rocking does not grow (the largest angle and angular
//   velocity of the last half second no larger than those of the first);
// - the dense block of inputs/falling_block_2d.yaml lands on the tank's floor and rests there:
//   the fluid bounded through the landing (speed below 3 times the block's largest speed, no
//   fluid inside a wall or the block), the block still 1 s later;
// both the same at 1 and at this test's ranks where the suite runs them at several.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

const RunOptions kQuiet{{}, {}, false};

Scene scene(const std::string& file, std::vector<std::string> overrides = {}) {
  return load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/" + file, overrides);
}

double max_fluid_speed(const Particles<2>& P) {
  double v = 0.0;
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if (P.kind[i] == Kind::Fluid) v = std::max(v, P.v[i].norm());
  return all_max(MPI_COMM_WORLD, v);
}

bool root() { return comm_rank(MPI_COMM_WORLD) == 0; }

}  // namespace

TEST(ContactWater, GirderRestsOnItsPier) {
  const Scene s = scene("girder_on_pier_2d.yaml");
  Simulation<2> sim(MPI_COMM_WORLD, s, kQuiet);
  const std::size_t g = 1;  // the girder
  const double d0 = s.particles.spacing;
  const double y0 = s.bodies[g].position[1], x0 = s.bodies[g].position[0];
  double early_angle = 0.0, early_spin = 0.0, late_angle = 0.0, late_spin = 0.0, moved = 0.0;
  double fluid_speed = 0.0;
  while (sim.time() < s.time.end - 1e-9) {
    sim.step();
    const auto& b = sim.bodies().body(g);
    const double angle = std::abs(sim.bodies().flume_angle(g)) * 180.0 / std::numbers::pi;
    const double spin = std::abs(b.angular_velocity());
    if (sim.time() <= 0.5) {
      early_angle = std::max(early_angle, angle);
      early_spin = std::max(early_spin, spin);
    }
    if (sim.time() >= s.time.end - 0.5) {
      late_angle = std::max(late_angle, angle);
      late_spin = std::max(late_spin, spin);
    }
    moved = std::max(moved, std::hypot(b.state().position[0] - x0, b.state().position[1] - y0));
    fluid_speed = std::max(fluid_speed, max_fluid_speed(sim.particles()));
  }
  const auto& cc = sim.contact_counters();
  if (root())
    std::printf(
        "girder on its pier: penetration %.3g m (%.3f %% of d0), moved %.3g m, angle %.3g / %.3g "
        "deg and spin %.3g / %.3g 1/s (first / last 0.5 s), sub-steps %.2f a step (max %ld), "
        "fastest fluid %.3g m/s\n",
        cc.max_penetration, 100.0 * cc.max_penetration / d0, moved, early_angle, late_angle,
        early_spin, late_spin,
        cc.steps > 0 ? static_cast<double>(cc.substeps) / static_cast<double>(cc.steps) : 0.0,
        cc.substeps_max, fluid_speed);
  EXPECT_GT(cc.max_penetration, 0.0);  // it rests on the pier through the contact
  EXPECT_LT(cc.max_penetration, 0.01 * d0);
  EXPECT_LT(moved, 0.01 * d0);
  EXPECT_LE(late_angle, std::max(early_angle, 0.01));
  EXPECT_LE(late_spin, std::max(early_spin, 1e-3));
  EXPECT_LT(fluid_speed, 0.05);  // still water stays still
  EXPECT_EQ(sim.boundary_counts().fluid_in_walls_max, 0);
}

TEST(ContactWater, FallingBlockLandsAndRests) {
  const Scene s = scene("falling_block_2d.yaml");
  Simulation<2> sim(MPI_COMM_WORLD, s, kQuiet);
  const double d0 = s.particles.spacing, half = 0.5 * s.bodies[0].size[1];
  double block_speed = 0.0, fluid_speed = 0.0, landed_at = -1.0, late_speed = 0.0;
  double late_fluid = 0.0, lowest = 1e30;
  while (sim.time() < s.time.end - 1e-9) {
    sim.step();
    const auto& st = sim.bodies().body(0).state();
    block_speed = std::max(block_speed, st.velocity.norm());
    fluid_speed = std::max(fluid_speed, max_fluid_speed(sim.particles()));
    lowest = std::min(lowest, st.position[1] - half);
    if (landed_at < 0.0 && st.position[1] - half < 0.1 * d0) landed_at = sim.time();
    if (landed_at >= 0.0 && sim.time() > s.time.end - 0.5) {
      late_speed = std::max(late_speed, st.velocity.norm());
      late_fluid = std::max(late_fluid, max_fluid_speed(sim.particles()));
    }
  }
  const auto& cc = sim.contact_counters();
  if (root())
    std::printf(
        "falling block: landed at %.3f s, its lowest point %.3g m (%.2f d0 into the floor), "
        "fastest block %.3g m/s, fluid %.3g m/s; in the last 0.5 s block %.3g m/s, fluid %.3g "
        "m/s; penetration %.3g m, sub-steps %.2f a step (max %ld)\n",
        landed_at, lowest, -lowest / d0, block_speed, fluid_speed, late_speed, late_fluid,
        cc.max_penetration,
        cc.steps > 0 ? static_cast<double>(cc.substeps) / static_cast<double>(cc.steps) : 0.0,
        cc.substeps_max);
  ASSERT_GE(landed_at, 0.0);
  EXPECT_LT(landed_at, s.time.end - 1.0);  // and then a second at rest
  EXPECT_LT(cc.max_penetration, 0.1 * d0);
  EXPECT_LT(fluid_speed, 3.0 * block_speed);
  EXPECT_LT(late_speed, 0.01);
  EXPECT_LT(late_fluid, 0.05);
  EXPECT_EQ(sim.boundary_counts().fluid_in_walls_max, 0);
}
