// Dam break 2D behind a gate lifted at free-fall speed (inputs/dambreak_gate_2d.yaml, at d0 = 4 cm
// here) against the instant release (inputs/dambreak_2d.yaml): the bulk front (the farthest x
// where the water is at least 3 d0 deep) is delayed by the gate at t = 0.2, 0.3 and 0.4 s, while a
// thin jet escapes under the rising gate at about sqrt(2 g H) (docs/validation.md). The gate's
// particles rise by g t^2 / 2, and no fluid is found inside the tank's walls.
#include <gtest/gtest.h>

#include <cmath>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

/// Farthest x (from the upstream wall at 0) of a bin of width d0 holding at least 3 fluid
/// particles within 3 d0 of the floor.
double bulk_front(const Simulation<2>& sim, double d0, double length) {
  const auto nbin = static_cast<std::size_t>(std::ceil(length / d0));
  std::vector<long> count(nbin, 0), total(nbin, 0);
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.kind[i] != Kind::Fluid || p.x[i][1] > 3 * d0) continue;
    const auto b = static_cast<std::size_t>(std::clamp(p.x[i][0] / d0, 0.0, nbin - 1.0));
    ++count[b];
  }
  MPI_Allreduce(count.data(), total.data(), static_cast<int>(nbin), MPI_LONG, MPI_SUM,
                MPI_COMM_WORLD);
  double front = 0.0;
  for (std::size_t b = 0; b < nbin; ++b)
    if (total[b] >= 3) front = (static_cast<double>(b) + 1) * d0;
  return front;
}

struct Fronts {
  std::vector<double> bulk, tip;
  long fluid_in_walls = 0;
};

Fronts run(const std::string& file, const std::vector<double>& times, double* gate_rise) {
  const Scene scene = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/" + file,
                                 {"particles.spacing=0.04", "time.end=0.4"});
  RunOptions opts;
  opts.progress = false;
  Simulation<2> sim(MPI_COMM_WORLD, scene, opts);
  Fronts f;
  for (double t : times) {
    while (sim.time() < t - 1e-9) sim.step();
    f.bulk.push_back(bulk_front(sim, 0.04, 4.0));
    f.tip.push_back(sim.probe_values()[0]);
  }
  f.fluid_in_walls = sim.boundary_counts().fluid_in_walls_max;
  if (gate_rise && scene.walls.size() > 1) {
    double lowest = 1e300;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Wall && p.tag[i] == 1) lowest = std::min(lowest, p.x[i][1]);
    *gate_rise = all_min(MPI_COMM_WORLD, lowest) - 0.02 - 0.5 * 9.81 * sim.time() * sim.time();
  }
  return f;
}

}  // namespace

TEST(DamBreakGate, GateDelaysTheBulkFront) {
  const std::vector<double> times{0.2, 0.3, 0.4};
  double gate_error = 1.0;
  const Fronts gate = run("dambreak_gate_2d.yaml", times, &gate_error);
  const Fronts instant = run("dambreak_2d.yaml", times, nullptr);
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (comm_rank(MPI_COMM_WORLD) == 0)
      std::printf(
          "t = %.1f s: bulk front gate %.2f m, instant %.2f m; tip gate %.2f m, instant "
          "%.2f m\n",
          times[k], gate.bulk[k], instant.bulk[k], gate.tip[k], instant.tip[k]);
    EXPECT_LT(gate.bulk[k], instant.bulk[k]) << "t = " << times[k];
  }
  // The gate's lowest particle layer (at d0 / 2 = 0.02 m at t = 0) rose by g t^2 / 2.
  EXPECT_NEAR(gate_error, 0.0, 1e-9);
  EXPECT_EQ(instant.fluid_in_walls, 0);
}
