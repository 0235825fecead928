// Virtual-marker walls keep the fluid out (docs/validation.md): in a 3D dam break (the column of
// inputs/dambreak_3d.yaml in a shorter tank, d0 = 5 cm, to t = 0.25 s, past the impact on the far
// wall) no fluid particle is ever behind a wall surface (inside a wall's solid by its exact
// geometry) or outside the domain, counted after every step, and none is lost; at 1 and 4 ranks.
// The 2D dam break asserts the same in test_dambreak (1 rank) and test_rank_invariance (1, 2, 4);
// here also a 2D dam break past a cylinder wall standing on the floor (a post).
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

// The 2D dam break (inputs/dambreak_2d.yaml at d0 = 4 cm) past a cylinder wall of radius 0.1 m
// standing on the floor at x = 2.5 m, to t = 0.6 s (the front runs over it and on to x = 3.6 m,
// short of the far wall): no fluid particle is ever inside the cylinder (by its exact circle) or
// any other wall, or outside the domain, and none is lost (docs/validation.md).
TEST(WallPenetration, DamBreakPastACylinder2D) {
  const Scene scene =
      load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/dambreak_2d.yaml",
                 {"particles.spacing=0.04", "time.end=0.6",
                  "geometry.walls.1={type: cylinder, centre: [2.5, 0.1], radius: 0.1}"});
  ASSERT_EQ(scene.walls.size(), 2U);
  const Vec<2> centre(scene.walls[1].centre[0], scene.walls[1].centre[1]);
  const double R = scene.walls[1].radius;
  RunOptions opts;
  opts.progress = false;
  Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
  const auto n_fluid = sim.counts().fluid;
  double front = 0.0, in_cylinder = 0.0, near_cylinder = 0.0, cylinder_particles = 0.0;
  {
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Wall && p.tag[i] == 1 && (p.x[i] - centre).norm() <= R)
        cylinder_particles += 1.0;
    cylinder_particles = all_sum(MPI_COMM_WORLD, cylinder_particles);
  }
  while (sim.time() < scene.time.end - 1e-9) {
    sim.step();
    front = sim.probe_values()[0];
    const auto& p = sim.particles();
    double in = 0.0, near = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.kind[i] != Kind::Fluid) continue;
      const double r = (p.x[i] - centre).norm();
      if (r < R) in += 1.0;
      if (r < R + 2.0 * scene.particles.spacing) near += 1.0;
    }
    in_cylinder = std::max(in_cylinder, all_sum(MPI_COMM_WORLD, in));
    near_cylinder = std::max(near_cylinder, all_sum(MPI_COMM_WORLD, near));
  }
  const auto& c = sim.boundary_counts();
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "2D dam break past a cylinder to %.3f s (%ld steps): %.0f cylinder particles; front %.3f "
        "m; fluid within 2 d0 of the cylinder (max) %.0f, in it %.0f; fluid in walls (max) %ld, "
        "outside the domain %ld\n",
        sim.time(), sim.steps(), cylinder_particles, front, near_cylinder, in_cylinder,
        c.fluid_in_walls_max, c.fluid_outside_domain_max);
  EXPECT_GT(cylinder_particles, 0.0);
  EXPECT_GT(near_cylinder, 0.0) << "the flow reaches the cylinder";
  EXPECT_GT(front, 3.0) << "the front has passed the cylinder (x = 2.5 m)";
  EXPECT_EQ(in_cylinder, 0.0);
  EXPECT_EQ(c.fluid_in_walls_max, 0);
  EXPECT_EQ(c.fluid_outside_domain_max, 0);
  EXPECT_EQ(sim.counts().fluid, n_fluid);
}
