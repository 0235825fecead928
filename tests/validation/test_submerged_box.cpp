// Still water around a submerged fixed box (inputs/submerged_box_2d.yaml at d0 = 2 cm, to t = 2 s;
// docs/validation.md): the fluid under the box's bottom face (a downward-facing wall) used to
// drift into pairs of rows and blow up (the fluid speed passed 1 % of sqrt(g H) at t = 1.05 s and
// a particle left the domain at t = 2.47 s at this resolution). Asserted:
// - the fluid stays at rest: max speed over every step below 1 % of sqrt(g H);
// - no fluid particle inside a wall or outside the domain at any step, none lost;
// - the pressure averaged over the last 0.5 s at the probes (under, beside and above the box, near
//   the floor) within 2 % of rho g (H_p - z), H_p the mean height of the free-surface particles
//   (where the method puts p = 0; the height probe is d0 / 2 higher);
// - the pressure of the fluid rows touching the box's bottom and top faces, p_i - rho g (H_p - z_i)
//   averaged over the row and the last 0.5 s, within 1 % of rho g H.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

TEST(SubmergedBox, StillWaterAroundABox2D) {
  const double t_end = 2.0, t_average = 1.5;
  const Scene scene = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/submerged_box_2d.yaml",
                                 {"particles.spacing=0.02", "time.end=2.0"});
  const double H = scene.fluid_blocks[0].max[1] - scene.fluid_blocks[0].min[1];
  const double g = std::abs(scene.fluid.gravity[1]);
  const double rho = scene.fluid.density;
  const double x_lo = scene.walls[0].min[0], x_hi = scene.walls[0].max[0];
  RunOptions opts;
  opts.progress = false;
  Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
  const auto n_fluid = sim.counts().fluid;
  const std::size_t np = scene.probes.size();
  std::vector<double> sum(np, 0.0);
  const auto& box = scene.walls[1];
  const double d0 = scene.particles.spacing;
  double hp_sum = 0.0, vmax = 0.0, t_vmax = 0.0;
  std::array<double, 2> row_dev{0.0, 0.0};  // the rows under and above the box
  int samples = 0;
  while (sim.time() < t_end - 1e-9) {
    sim.step();
    const auto& p = sim.particles();
    double v = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Fluid) v = std::max(v, p.v[i].norm());
    v = all_max(MPI_COMM_WORLD, v);
    if (v > vmax) {
      vmax = v;
      t_vmax = sim.time();
    }
    if (sim.time() < t_average) continue;
    const auto values = sim.probe_values();
    for (std::size_t k = 0; k < np; ++k) sum[k] += values[k];
    const auto& fs = sim.free_surface();
    double zs = 0.0, ns = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Fluid && fs[i] && p.x[i][0] > x_lo + 0.1 * (x_hi - x_lo) &&
          p.x[i][0] < x_hi - 0.1 * (x_hi - x_lo)) {
        zs += p.x[i][1];
        ns += 1;
      }
    const double hp = all_sum(MPI_COMM_WORLD, zs) / all_sum(MPI_COMM_WORLD, ns);
    hp_sum += hp;
    std::array<double, 2> dev{0.0, 0.0}, nrow{0.0, 0.0};
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.kind[i] != Kind::Fluid || p.x[i][0] < box.min[0] || p.x[i][0] > box.max[0]) continue;
      const double z = p.x[i][1];
      const int side = std::abs(z - (box.min[1] - 0.5 * d0)) < 0.5 * d0   ? 0
                       : std::abs(z - (box.max[1] + 0.5 * d0)) < 0.5 * d0 ? 1
                                                                          : -1;
      if (side < 0) continue;
      dev[side] += p.p[i] - rho * g * (hp - z);
      nrow[side] += 1;
    }
    for (int s = 0; s < 2; ++s)
      row_dev[s] += all_sum(MPI_COMM_WORLD, dev[s]) / all_sum(MPI_COMM_WORLD, nrow[s]);
    ++samples;
  }
  ASSERT_GT(samples, 10);
  const double hp = hp_sum / samples;
  const double c = std::sqrt(g * H);
  const auto& bc = sim.boundary_counts();
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "submerged box to %.2f s: max fluid speed %.2e m/s (%.3f %% of sqrt(g H)) at t = %.3f s; "
        "free-surface particles at %.4f m; fluid in walls (max) %ld, outside %ld\n",
        sim.time(), vmax, 100.0 * vmax / c, t_vmax, hp, bc.fluid_in_walls_max,
        bc.fluid_outside_domain_max);
  EXPECT_LT(vmax, 0.01 * c) << "max fluid speed, at t = " << t_vmax << " s";
  EXPECT_EQ(bc.fluid_in_walls_max, 0);
  EXPECT_EQ(bc.fluid_outside_domain_max, 0);
  EXPECT_EQ(sim.counts().fluid, n_fluid);
  EXPECT_NEAR(hp, H - 0.5 * scene.particles.spacing, 0.05 * H) << "free surface drifted";
  const char* row_name[2] = {"under", "above"};
  for (int s = 0; s < 2; ++s) {
    if (comm_rank(MPI_COMM_WORLD) == 0)
      std::printf(
          "  fluid row %s the box: p - rho g (H_p - z) = %+.2f Pa (1 %% of rho g H = %.1f)\n",
          row_name[s], row_dev[s] / samples, 0.01 * rho * g * H);
    EXPECT_LT(std::abs(row_dev[s] / samples), 0.01 * rho * g * H) << "fluid row " << row_name[s];
  }
  for (std::size_t k = 0; k < np; ++k) {
    if (scene.probes[k].type != ProbeSpec::Type::Pressure) continue;
    const double z = scene.probes[k].at[1];
    const double expect = rho * g * (hp - z);
    if (comm_rank(MPI_COMM_WORLD) == 0)
      std::printf("  %-14s z = %.3f m: %8.2f Pa, rho g (H_p - z) = %8.2f Pa\n",
                  scene.probes[k].name.c_str(), z, sum[k] / samples, expect);
    EXPECT_NEAR(sum[k] / samples, expect, 0.02 * expect) << scene.probes[k].name;
  }
}
