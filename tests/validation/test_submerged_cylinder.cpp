// Still water around a submerged fixed cylinder wall (inputs/submerged_cylinder_2d.yaml at
// d0 = 2 cm; docs/validation.md): a disc of radius 0.05 m, its wall particles the lattice points
// inside the circle, its virtual markers mirrored across the exact circle. Asserted:
// - the cylinder has wall particles, all of them inside its circle (or on it);
// - the fluid stays at rest: after the first 0.1 s the largest fluid speed below 3 % and the RMS
//   fluid speed below 0.5 % of sqrt(g H) at every step;
// - no fluid particle inside the cylinder (or any wall) or outside the domain at any step, none
//   lost;
// - the pressure averaged over 1-2 s at the probes under, beside and above the cylinder and near
//   the floor within 2 % of rho g H of rho g (H_s - z), H_s the mean height of the free-surface
//   particles (where the method puts p = 0);
// - the pressure of the fluid ring touching the cylinder (closer than d0 to its circle),
//   p_i - rho g (H_s - z_i) averaged over the ring and 1-2 s, within 1 % of rho g H.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

TEST(SubmergedCylinder, StillWaterAroundACylinder2D) {
  const double t_end = 2.0, t_settle = 0.1, t_average = 1.0;
  const Scene scene =
      load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/submerged_cylinder_2d.yaml",
                 {"particles.spacing=0.02", "time.end=2.0"});
  const double H = scene.fluid_blocks[0].max[1] - scene.fluid_blocks[0].min[1];
  const double g = std::abs(scene.fluid.gravity[1]);
  const double rho = scene.fluid.density;
  const double x_lo = scene.walls[0].min[0], x_hi = scene.walls[0].max[0];
  const auto& cyl = scene.walls[1];
  ASSERT_EQ(cyl.type, WallSpec::Type::Cylinder);
  const Vec<2> centre(cyl.centre[0], cyl.centre[1]);
  const double R = cyl.radius;
  RunOptions opts;
  opts.progress = false;
  Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
  const auto n_fluid = sim.counts().fluid;
  const int rank = comm_rank(MPI_COMM_WORLD);

  // The cylinder's particles: inside its circle (or on it), and there are some.
  {
    const auto& p = sim.particles();
    double in = 0.0, out = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Wall && p.tag[i] == 1)
        ((p.x[i] - centre).norm() <= R * (1.0 + 1e-12) ? in : out) += 1.0;
    in = all_sum(MPI_COMM_WORLD, in);
    out = all_sum(MPI_COMM_WORLD, out);
    if (rank == 0) std::printf("cylinder wall particles: %.0f inside its circle\n", in);
    EXPECT_GT(in, 0.0);
    EXPECT_EQ(out, 0.0) << "cylinder particles outside its circle";
  }

  const std::size_t np = scene.probes.size();
  std::vector<double> sum(np, 0.0);
  double hs_sum = 0.0, vmax = 0.0, t_vmax = 0.0, rms_max = 0.0, t_rms = 0.0;
  double fluid_in_cylinder = 0.0, ring_dev = 0.0, ring_n = 0.0;
  const double d0 = scene.particles.spacing;
  int samples = 0;
  while (sim.time() < t_end - 1e-9) {
    sim.step();
    const auto& p = sim.particles();
    double v = 0.0, v2 = 0.0, nf = 0.0, inside = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.kind[i] != Kind::Fluid) continue;
      v = std::max(v, p.v[i].norm());
      v2 += p.v[i].squaredNorm();
      nf += 1.0;
      if ((p.x[i] - centre).norm() < R) inside += 1.0;
    }
    v = all_max(MPI_COMM_WORLD, v);
    const double rms = std::sqrt(all_sum(MPI_COMM_WORLD, v2) / all_sum(MPI_COMM_WORLD, nf));
    fluid_in_cylinder = std::max(fluid_in_cylinder, all_sum(MPI_COMM_WORLD, inside));
    if (sim.time() > t_settle) {
      if (v > vmax) {
        vmax = v;
        t_vmax = sim.time();
      }
      if (rms > rms_max) {
        rms_max = rms;
        t_rms = sim.time();
      }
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
    const double hs_now = all_sum(MPI_COMM_WORLD, zs) / all_sum(MPI_COMM_WORLD, ns);
    hs_sum += hs_now;
    double dev = 0.0, nring = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Fluid && (p.x[i] - centre).norm() < R + d0) {
        dev += p.p[i] - rho * g * (hs_now - p.x[i][1]);
        nring += 1.0;
      }
    ring_dev += all_sum(MPI_COMM_WORLD, dev) / all_sum(MPI_COMM_WORLD, nring);
    ring_n = all_sum(MPI_COMM_WORLD, nring);
    ++samples;
  }
  ASSERT_GT(samples, 10);
  const double hs = hs_sum / samples;
  const double c = std::sqrt(g * H);
  const auto& bc = sim.boundary_counts();
  if (rank == 0)
    std::printf(
        "submerged cylinder to %.2f s: after %.1f s max fluid speed %.2e m/s (%.3f %% of "
        "sqrt(g H)) at t = %.3f s, RMS %.2e m/s (%.3f %%) at t = %.3f s; free-surface particles "
        "at %.4f m; fluid in the cylinder (max) %.0f, in walls %ld, outside %ld\n",
        sim.time(), t_settle, vmax, 100.0 * vmax / c, t_vmax, rms_max, 100.0 * rms_max / c, t_rms,
        hs, fluid_in_cylinder, bc.fluid_in_walls_max, bc.fluid_outside_domain_max);
  EXPECT_LT(vmax, 0.03 * c) << "max fluid speed, at t = " << t_vmax << " s";
  EXPECT_LT(rms_max, 0.005 * c) << "RMS fluid speed, at t = " << t_rms << " s";
  EXPECT_EQ(fluid_in_cylinder, 0.0);
  EXPECT_EQ(bc.fluid_in_walls_max, 0);
  EXPECT_EQ(bc.fluid_outside_domain_max, 0);
  EXPECT_EQ(sim.counts().fluid, n_fluid);
  EXPECT_NEAR(hs, H - 0.5 * scene.particles.spacing, 0.05 * H) << "free surface drifted";
  if (rank == 0)
    std::printf(
        "  fluid ring touching the cylinder (%.0f particles): p - rho g (H_s - z) = %+.2f Pa (1 %% "
        "of rho g H = %.1f)\n",
        ring_n, ring_dev / samples, 0.01 * rho * g * H);
  EXPECT_LT(std::abs(ring_dev / samples), 0.01 * rho * g * H) << "fluid ring at the cylinder";
  const double tolerance = 0.02 * rho * g * H;
  for (std::size_t k = 0; k < np; ++k) {
    if (scene.probes[k].type != ProbeSpec::Type::Pressure) continue;
    const double z = scene.probes[k].at[1];
    const double expect = rho * g * (hs - z);
    if (rank == 0)
      std::printf(
          "  %-20s z = %.3f m: %8.2f Pa, rho g (H_s - z) = %8.2f Pa (%+.2f %% of rho g H)\n",
          scene.probes[k].name.c_str(), z, sum[k] / samples, expect,
          100.0 * (sum[k] / samples - expect) / (rho * g * H));
    EXPECT_NEAR(sum[k] / samples, expect, tolerance) << scene.probes[k].name;
  }
}
