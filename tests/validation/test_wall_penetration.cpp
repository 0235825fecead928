// Virtual-marker walls keep the fluid out (docs/validation.md): in a 3D dam break (the column of
// inputs/dambreak_3d.yaml in a shorter tank, d0 = 5 cm, to t = 0.25 s, past the impact on the far
// wall) no fluid particle is ever behind a wall surface (inside a wall's solid by its exact
// geometry) or outside the domain, counted after every step, and none is lost; at 1 and 4 ranks.
// The 2D dam break asserts the same in test_dambreak (1 rank) and test_rank_invariance (1, 2, 4).
#include <gtest/gtest.h>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

TEST(WallPenetration, DamBreak3D) {
  const Scene scene =
      load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/dambreak_3d.yaml",
                 {"particles.spacing=0.05", "time.end=0.25", "domain.max=[1.6,0.4,2.4]",
                  "geometry.walls.0.max=[1.4,0.2,2.2]", "probes.2.at=[1.36,0.1,0.1]"});
  RunOptions opts;
  opts.progress = false;
  Simulation<3> sim(MPI_COMM_WORLD, scene, opts);
  const auto n_fluid = sim.counts().fluid;
  double front = 0.0;
  while (sim.time() < scene.time.end - 1e-9) {
    sim.step();
    front = sim.probe_values()[0];
  }
  const auto& c = sim.boundary_counts();
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "3D dam break to %.3f s (%ld steps): front %.3f m; fluid in walls (max) %ld, "
        "outside the domain %ld\n",
        sim.time(), sim.steps(), front, c.fluid_in_walls_max, c.fluid_outside_domain_max);
  EXPECT_GT(front, 1.39) << "the front reaches the far wall (x = 1.4 m)";
  EXPECT_EQ(c.fluid_in_walls_max, 0);
  EXPECT_EQ(c.fluid_outside_domain_max, 0);
  EXPECT_EQ(sim.counts().fluid, n_fluid);
}
