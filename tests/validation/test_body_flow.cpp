// A flat girder-like box (4 times as wide as high, density 1.16 rho_w) released in a current of
// U = 0.2 m/s (inputs/girder_current_2d.yaml, particle shifting on) is carried and turned by it
// without the coupling or the flow breaking up (docs/validation.md, "Girder in a current"):
// - every step's coupling converges, no fluid enters the girder or the floor;
// - the fluid stays a current: its RMS speed within 10 % of U, its largest speed below 5 U;
// - the girder is carried downstream (its centre moves with a mean speed between 0.1 U and U),
//   sinks more slowly than it would in air, and turns smoothly: its angle changes by less than
//   0.5 degrees a step and its angular speed stays below 10 rad/s.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

TEST(BodyFlow, GirderInACurrentIsCarriedAndTurnedStably) {
  const Scene s = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/girder_current_2d.yaml");
  const double U = s.fluid_blocks[0].velocity[0];
  const double g = std::abs(s.fluid.gravity[1]);
  Simulation<2> sim(MPI_COMM_WORLD, s, {{}, {}, false});
  const auto& start = sim.bodies().body(0).state().position;
  const double x0 = start[0], y0 = start[1];
  double worst_rms = 0.0, fastest = 0.0, worst_turn = 0.0, fastest_spin = 0.0;
  double angle = sim.bodies().flume_angle(0) * 180.0 / std::numbers::pi;
  while (sim.time() < s.time.end - 1e-9) {
    sim.step();
    double sum = 0.0, vmax = 0.0, count = 0.0;
    const auto& P = sim.particles();
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      if (P.kind[i] != Kind::Fluid) continue;
      const double v2 = P.v[i].squaredNorm();
      sum += v2;
      vmax = std::max(vmax, std::sqrt(v2));
      count += 1.0;
    }
    sum = all_sum(MPI_COMM_WORLD, sum);
    count = all_sum(MPI_COMM_WORLD, count);
    vmax = all_max(MPI_COMM_WORLD, vmax);
    worst_rms = std::max(worst_rms, std::abs(std::sqrt(sum / count) - U));
    fastest = std::max(fastest, vmax);
    const double a = sim.bodies().flume_angle(0) * 180.0 / std::numbers::pi;
    worst_turn = std::max(worst_turn, std::abs(a - angle));
    angle = a;
    fastest_spin = std::max(fastest_spin, std::abs(sim.bodies().body(0).angular_velocity()));
  }
  const auto& end = sim.bodies().body(0).state().position;
  const double drift = (end[0] - x0) / sim.time();
  const double sink = y0 - end[1];
  const double free_fall = 0.5 * g * sim.time() * sim.time();
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "girder in a current of %.2f m/s over %.2f s: carried at %.4f m/s, sank %.4f m (free "
        "fall %.3f m), turned to %.2f deg (at most %.3f deg a step, %.2f rad/s); fluid RMS speed "
        "within %.4f m/s of U, fastest %.3f m/s\n",
        U, sim.time(), drift, sink, free_fall, angle, worst_turn, fastest_spin, worst_rms, fastest);
  EXPECT_EQ(sim.bodies().unconverged_steps(), 0);
  EXPECT_EQ(sim.boundary_counts().fluid_in_walls_max, 0);
  EXPECT_LT(worst_rms, 0.1 * U);
  EXPECT_LT(fastest, 5.0 * U);
  EXPECT_GT(drift, 0.1 * U);
  EXPECT_LT(drift, U);
  EXPECT_GT(sink, 0.0);
  EXPECT_LT(sink, 0.1 * free_fall);
  EXPECT_LT(worst_turn, 0.5);
  EXPECT_LT(fastest_spin, 10.0);
}

// The girder of inputs/girder_surge_2d.yaml, dropped into the path of a dam-break surge: it falls
// freely until the surge catches it, which lifts it (the upward load exceeds its weight and
// stops its fall) and carries it downstream, turning it smoothly, with every step's coupling
// converged, no fluid inside it or a wall, and its lowest point above the floor.
TEST(BodyFlow, GirderCaughtByASurgeIsLiftedAndCarriedStably) {
  const Scene s = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/girder_surge_2d.yaml");
  const double g = std::abs(s.fluid.gravity[1]);
  const double w = s.bodies[0].size[0], h = s.bodies[0].size[1];
  const double weight = s.bodies[0].density * w * h * g;
  Simulation<2> sim(MPI_COMM_WORLD, s, {{}, {}, false});
  const double x0 = sim.bodies().body(0).state().position[0];
  double angle = 0.0, worst_turn = 0.0, fastest_spin = 0.0, fastest_fall = 0.0, lift = 0.0;
  double lowest = 1e9;
  while (sim.time() < s.time.end - 1e-9) {
    sim.step();
    const auto& b = sim.bodies().body(0);
    const double a = sim.bodies().flume_angle(0);
    worst_turn = std::max(worst_turn, std::abs(a - angle) * 180.0 / std::numbers::pi);
    angle = a;
    fastest_spin = std::max(fastest_spin, std::abs(b.angular_velocity()));
    fastest_fall = std::max(fastest_fall, -b.state().velocity[1]);
    lift = std::max(lift, sim.bodies().hydrodynamic_load(0)[1] / weight);
    lowest = std::min(lowest, b.state().position[1] - 0.5 * h * std::abs(std::cos(a)) -
                                  0.5 * w * std::abs(std::sin(a)));
  }
  const auto& b = sim.bodies().body(0);
  const double carried = b.state().position[0] - x0;
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::printf(
        "girder caught by a surge, to %.2f s: fell at up to %.3f m/s, then %.3f m/s at the end; "
        "largest upward load %.1f times its weight; carried %.3f m at %.3f m/s at the end; turned "
        "to %.2f deg (at most %.3f deg a step, %.2f rad/s); lowest point %.4f m above the floor\n",
        sim.time(), fastest_fall, -b.state().velocity[1], lift, carried, b.state().velocity[0],
        angle * 180.0 / std::numbers::pi, worst_turn, fastest_spin, lowest);
  EXPECT_EQ(sim.bodies().unconverged_steps(), 0);
  EXPECT_EQ(sim.boundary_counts().fluid_in_walls_max, 0);
  EXPECT_GT(fastest_fall, 1.0) << "it falls freely before the surge arrives";
  EXPECT_GT(lift, 2.0) << "the surge pushes it up harder than its weight";
  EXPECT_LT(-b.state().velocity[1], 0.1 * fastest_fall) << "the surge stopped its fall";
  EXPECT_GT(carried, 0.15);
  EXPECT_GT(b.state().velocity[0], 1.0) << "it is carried along by the surge";
  EXPECT_GT(lowest, 0.01) << "it stays clear of the floor";
  EXPECT_LT(worst_turn, 0.5);
  EXPECT_LT(fastest_spin, 10.0);
}
