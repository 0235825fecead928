// Hydrostatic tank in 2D (docs/validation.md; the 3D tank does not hold yet, see there): after t =
// 10 sqrt(H/g)
// - the time-averaged pressure at probes from the bottom to near the surface is within 2 % of
//   rho g H of rho g (H_s - z), H_s the measured free surface (height probe);
// - the time-averaged pressure of the wall particles next to the fluid (bottom, and side walls
//   between 0.1 H and 0.9 H) is within 1 % of rho g H of rho g (H_p - z), H_p the mean height of
//   the free-surface particles (where the method puts p = 0);
// - the fluid is at rest (speed RMS < 0.5 %, max < 3 % of sqrt(g H)).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

template <int D>
void run_hydrostatic(const std::string& file, double t_end) {
  Scene scene = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/" + file,
                           {"time.end=" + std::to_string(t_end)});
  const double H = scene.fluid_blocks[0].max[D - 1] - scene.fluid_blocks[0].min[D - 1];
  const double g = std::abs(scene.fluid.gravity[D - 1]);
  const double rho = scene.fluid.density;
  const double t_settle = 10.0 * std::sqrt(H / g);
  RunOptions opts;
  opts.progress = false;
  Simulation<D> sim(MPI_COMM_WORLD, scene, opts);
  const std::size_t np = scene.probes.size();
  std::vector<double> sum(np, 0.0);
  int samples = 0;
  const double d0 = scene.particles.spacing;
  const double x_lo = scene.walls[0].min[0], x_hi = scene.walls[0].max[0];
  // Wall particles of the first layer: p_w - rho g (H_p - z_w), summed over samples.
  std::array<double, 2> wall_dev{0.0, 0.0};  // bottom, side
  double hp_sum = 0.0;
  while (sim.time() < t_end - 1e-9) {
    sim.step();
    if (sim.time() < t_settle) continue;
    const auto v = sim.probe_values();
    for (std::size_t k = 0; k < np; ++k) sum[k] += v[k];
    ++samples;
    const auto& p = sim.particles();
    const auto& fs = sim.free_surface();
    double zs = 0.0, ns = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Fluid && fs[i] && p.x[i][0] > x_lo + 0.1 * (x_hi - x_lo) &&
          p.x[i][0] < x_hi - 0.1 * (x_hi - x_lo)) {
        zs += p.x[i][D - 1];
        ns += 1;
      }
    const double hp = all_sum(MPI_COMM_WORLD, zs) / all_sum(MPI_COMM_WORLD, ns);
    hp_sum += hp;
    double dev_bottom = 0.0, n_bottom = 0.0, dev_side = 0.0, n_side = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.kind[i] != Kind::Wall) continue;
      const double x = p.x[i][0], z = p.x[i][D - 1];
      const double dev = p.p[i] - rho * g * (hp - z);
      if (std::abs(z + 0.5 * d0) < 1e-6 && x > x_lo && x < x_hi) {
        dev_bottom += dev;
        n_bottom += 1;
      } else if ((std::abs(x - (x_lo - 0.5 * d0)) < 1e-6 ||
                  std::abs(x - (x_hi + 0.5 * d0)) < 1e-6) &&
                 z > 0.1 * H && z < 0.9 * H) {
        dev_side += dev;
        n_side += 1;
      }
    }
    wall_dev[0] += all_sum(MPI_COMM_WORLD, dev_bottom) / all_sum(MPI_COMM_WORLD, n_bottom);
    wall_dev[1] += all_sum(MPI_COMM_WORLD, dev_side) / all_sum(MPI_COMM_WORLD, n_side);
  }
  ASSERT_GT(samples, 10);
  double hs = 0.0;
  for (std::size_t k = 0; k < np; ++k)
    if (scene.probes[k].type == ProbeSpec::Type::Height) hs = sum[k] / samples;
  EXPECT_NEAR(hs, H, 0.05 * H) << "free surface drifted";
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "H_s %.4f m, free-surface particles at %.4f m; wall pressure - rho g (H_p - z): "
        "bottom %.2f Pa, side %.2f Pa (1 %% of rho g H = %.1f Pa)\n",
        hs, hp_sum / samples, wall_dev[0] / samples, wall_dev[1] / samples, 0.01 * rho * g * H);
  EXPECT_LT(std::abs(wall_dev[0] / samples), 0.01 * rho * g * H) << "bottom wall pressure";
  EXPECT_LT(std::abs(wall_dev[1] / samples), 0.01 * rho * g * H) << "side wall pressure";
  for (std::size_t k = 0; k < np; ++k) {
    if (scene.probes[k].type != ProbeSpec::Type::Pressure) continue;
    const double z = scene.probes[k].at[D - 1];
    const double expect = rho * g * (hs - z);
    EXPECT_NEAR(sum[k] / samples, expect, 0.02 * rho * g * H)
        << scene.probes[k].name << " (z = " << z << " m, H_s = " << hs << " m)";
  }
  const auto& p = sim.particles();
  double s2 = 0.0, smax = 0.0;
  long nf = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    s2 += p.v[i].squaredNorm();
    smax = std::max(smax, p.v[i].norm());
    ++nf;
  }
  s2 = all_sum(MPI_COMM_WORLD, s2);
  nf = all_sum(MPI_COMM_WORLD, nf);
  smax = all_max(MPI_COMM_WORLD, smax);
  const double c = std::sqrt(g * H);
  EXPECT_LT(std::sqrt(s2 / nf), 0.005 * c) << "speed RMS";
  EXPECT_LT(smax, 0.03 * c) << "max speed";
  EXPECT_EQ(sim.counts().fluid, static_cast<std::int64_t>(nf));
}

}  // namespace

TEST(Hydrostatic, Tank2D) { run_hydrostatic<2>("hydrostatic_2d.yaml", 3.0); }
