// Wall-bounded channel flows with virtual-marker walls (docs/validation.md), periodic along x,
// plates at y = 0 and y = L = 1 mm, nu = 1e-6 m^2/s:
// - transient Poiseuille flow (F = 1e-4 m/s^2, no slip): centreline speed within 3 % of the series
//   at t = 0.045, 0.1125, 0.225 s and at t = 1 s (30 particles across); the profile error at
//   t = 0.225 s falls at an order of at least 1 over 10, 20 and 40 particles across;
// - transient Couette flow (upper plate at V0 = 1.25e-5 m/s): u(L/2) within 10 % at t = 0.0225 s,
//   within 3 % at 0.1125 s and 1 s;
// - a uniform stream along free-slip plates stays uniform (speed of the fluid next to the wall
//   within 1 % of the stream); slip 0.65 gives a wall speed between no slip and free slip.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

constexpr double kL = 1e-3, kNu = 1e-6, kF = 1e-4, kV0 = 1.25e-5;
const double kPi = std::numbers::pi;

double poiseuille(double y, double t) {
  double u = kF * y * (kL - y) / (2 * kNu);
  for (int n = 0; n < 200; ++n) {
    const double m = 2 * n + 1;
    u -= 4 * kF * kL * kL / (kNu * kPi * kPi * kPi * m * m * m) * std::sin(m * kPi * y / kL) *
         std::exp(-m * m * kPi * kPi * kNu * t / (kL * kL));
  }
  return u;
}

double couette(double y, double t) {
  double u = kV0 * y / kL;
  for (int n = 1; n < 400; ++n)
    u += 2 * kV0 / (n * kPi) * ((n % 2) ? -1.0 : 1.0) * std::sin(n * kPi * y / kL) *
         std::exp(-n * n * kPi * kPi * kNu * t / (kL * kL));
  return u;
}

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// A shipped channel scene at n particles across (the periodic length 16 d0).
Scene channel(const std::string& file, int n, std::vector<std::string> extra = {}) {
  const double d0 = kL / n, lx = 16 * d0, t = 3 * d0;
  std::vector<std::string> o{"particles.spacing=" + num(d0),
                             "domain.min=[0," + num(-t - 2 * d0) + "]",
                             "domain.max=[" + num(lx) + "," + num(kL + t + 2 * d0) + "]",
                             "geometry.fluid.0.max=[" + num(lx) + "," + num(kL) + "]",
                             "geometry.walls.0.min=[0," + num(-t) + "]",
                             "geometry.walls.0.max=[" + num(lx) + ",0]",
                             "geometry.walls.1.max=[" + num(lx) + "," + num(kL + t) + "]"};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/" + file, o);
}

/// Steps to time t (the last step shortened to land on it).
void advance_to(Simulation<2>& sim, Scene& scene, double t) {
  (void)scene;
  while (sim.time() < t - 1e-12) sim.step();
}

/// RMS over the fluid of u_x - exact(y) (all ranks).
template <class F>
double profile_error(const Simulation<2>& sim, F&& exact) {
  const auto& p = sim.particles();
  double e2 = 0.0;
  long n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const double d = p.v[i][0] - exact(p.x[i][1]);
    e2 += d * d;
    ++n;
  }
  return std::sqrt(all_sum(MPI_COMM_WORLD, e2) / static_cast<double>(all_sum(MPI_COMM_WORLD, n)));
}

/// Mean u_x of the fluid within d0 of either plate, and of all fluid.
std::array<double, 2> wall_and_mean_speed(const Simulation<2>& sim, double d0) {
  const auto& p = sim.particles();
  std::array<double, 4> loc{0, 0, 0, 0}, glob{0, 0, 0, 0};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const double y = p.x[i][1];
    if (y < d0 || y > kL - d0) {
      loc[0] += p.v[i][0];
      loc[1] += 1;
    }
    loc[2] += p.v[i][0];
    loc[3] += 1;
  }
  MPI_Allreduce(loc.data(), glob.data(), 4, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return {glob[0] / glob[1], glob[2] / glob[3]};
}

}  // namespace

TEST(Channel, PoiseuilleCentrelineSpeed) {
  Scene scene = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/poiseuille_2d.yaml");
  RunOptions opts;
  opts.progress = false;
  Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
  for (double t : {0.045, 0.1125, 0.225, 1.0}) {
    advance_to(sim, scene, t);
    const double u = sim.probe_values()[0], exact = poiseuille(kL / 2, sim.time());
    if (comm_rank(MPI_COMM_WORLD) == 0)
      std::printf("Poiseuille t = %.4f s: u(L/2) = %.4e, series %.4e (%.2f %%)\n", sim.time(), u,
                  exact, 100 * (u - exact) / exact);
    EXPECT_NEAR(u, exact, 0.03 * exact) << "t = " << sim.time();
  }
  EXPECT_EQ(sim.boundary_counts().fluid_in_walls_max, 0);
}

TEST(Channel, PoiseuilleConvergence) {
  std::vector<double> err;
  const std::vector<int> ns{10, 20, 40};
  for (int n : ns) {
    Scene scene = channel("poiseuille_2d.yaml", n);
    RunOptions opts;
    opts.progress = false;
    Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
    advance_to(sim, scene, 0.225);
    const double t = sim.time();
    err.push_back(profile_error(sim, [&](double y) { return poiseuille(y, t); }) /
                  poiseuille(kL / 2, t));
  }
  const double order = std::log(err[0] / err[2]) / std::log(4.0);
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "Poiseuille profile RMS error at t = 0.225 s: %.3e, %.3e, %.3e (n = 10, 20, 40), "
        "order %.2f\n",
        err[0], err[1], err[2], order);
  EXPECT_LT(err[1], err[0]);
  EXPECT_LT(err[2], err[1]);
  EXPECT_GE(order, 1.0);
}

TEST(Channel, Couette) {
  Scene scene = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/couette_2d.yaml");
  RunOptions opts;
  opts.progress = false;
  Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
  for (auto [t, tol] : {std::pair{0.0225, 0.10}, {0.1125, 0.03}, {1.0, 0.03}}) {
    advance_to(sim, scene, t);
    const double u = sim.probe_values()[0], exact = couette(kL / 2, sim.time());
    if (comm_rank(MPI_COMM_WORLD) == 0)
      std::printf("Couette t = %.4f s: u(L/2) = %.4e, series %.4e (%.2f %%)\n", sim.time(), u,
                  exact, 100 * (u - exact) / exact);
    EXPECT_NEAR(u, exact, tol * exact) << "t = " << sim.time();
  }
}

TEST(Channel, SlipRatio) {
  // A stream U along fixed plates, no body force, for a viscous time of 0.1 L^2 / nu.
  const double U = 1e-5, d0 = kL / 20;
  std::array<double, 3> wall{};
  const std::array<double, 3> slip{1.0, 0.65, 0.0};
  for (std::size_t k = 0; k < 3; ++k) {
    Scene scene = channel(
        "couette_2d.yaml", 20,
        {"geometry.fluid.0.velocity=[" + num(U) + ",0]", "geometry.walls.0.slip=" + num(slip[k]),
         "geometry.walls.1.slip=" + num(slip[k]), "geometry.walls.1.motion.velocity=[0,0]"});
    RunOptions opts;
    opts.progress = false;
    Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
    advance_to(sim, scene, 0.1);
    const auto s = wall_and_mean_speed(sim, d0);
    wall[k] = s[0];
    if (comm_rank(MPI_COMM_WORLD) == 0)
      std::printf("slip %.2f: speed next to the walls %.4e, mean %.4e (stream %.1e)\n", slip[k],
                  s[0], s[1], U);
    if (k == 0) {
      EXPECT_NEAR(s[0], U, 0.01 * U) << "free slip: no boundary layer";
      EXPECT_NEAR(s[1], U, 0.01 * U) << "free slip: the stream keeps its speed";
    }
  }
  EXPECT_LT(wall[2], wall[1]);
  EXPECT_LT(wall[1], wall[0]);
  EXPECT_LT(wall[2], 0.9 * U) << "no slip slows the fluid at the wall";
}

// A closed domain (periodic channel, free-slip plates, no free surface) with the density term and
// the gradient correction on: the PPE is singular and nonsymmetric, and its right-hand side need
// not be compatible (the left null vector is not the constant). Before the pinned solve of
// PpeSolver it stopped at the first step with KSP's DIVERGED_BREAKDOWN. A uniform stream must
// stay uniform, and the pressure stays at its zero mean.
TEST(Channel, ClosedStreamWithDensityTermAndGradientCorrection) {
  const double U = 0.1, H = 0.2;
  const std::string yaml = R"(name: closed_stream_2d
dimension: 2
domain: {min: [0, -0.05], max: [0.16, 0.25], periodic: [true, false]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 0.5, dt: 2.0e-3}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true}
geometry:
  fluid:
    - {min: [0, 0], max: [0.16, 0.2], velocity: [0.1, 0]}
  walls:
    - {type: box, min: [0, -0.04], max: [0.16, 0], slip: 1}
    - {type: box, min: [0, 0.2], max: [0.16, 0.24], slip: 1}
)";
  Scene scene = parse_scene(yaml, "closed_stream_2d.yaml");
  RunOptions opts;
  opts.progress = false;
  Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
  double worst = 0.0, worst_p = 0.0;
  while (sim.time() < 0.5 - 1e-12) {
    sim.step();
    const auto& p = sim.particles();
    double dev = 0.0, mean_p = 0.0, pmax = 0.0;
    long nf = 0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.kind[i] != Kind::Fluid) continue;
      dev = std::max(dev, (p.v[i] - Vec<2>{U, 0.0}).norm());
      mean_p += p.p[i];
      ++nf;
    }
    dev = all_max(MPI_COMM_WORLD, dev);
    mean_p = all_sum(MPI_COMM_WORLD, mean_p) / static_cast<double>(all_sum(MPI_COMM_WORLD, nf));
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Fluid) pmax = std::max(pmax, std::abs(p.p[i] - mean_p));
    worst = std::max(worst, dev);
    worst_p = std::max(worst_p, all_max(MPI_COMM_WORLD, pmax));
  }
  const double rho_g_h = 1000 * 9.81 * H;
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "closed stream: largest |u - U| %.3e m/s (U = %.1f), largest |p - mean| %.1f Pa "
        "(rho g H = %.0f Pa)\n",
        worst, U, worst_p, rho_g_h);
  // The fluid slides over the plates' lattice: the density term sees the number density next to
  // them change, and the stream picks up 1 % of U by 0.5 s (none at alpha 0).
  EXPECT_LT(worst, 0.02 * U) << "the stream stays uniform";
  // With gravity across the channel the pressure is hydrostatic about its mean: at most rho g H/2.
  EXPECT_LT(worst_p, 0.55 * rho_g_h);
  EXPECT_GT(worst_p, 0.45 * rho_g_h) << "the hydrostatic pressure across the channel is there";
}
