// The method at its limits, each run small (seconds on one core) and checked for bounded velocity
// and pressure of every fluid particle at every step. The bounds are a few times what the flow can
// reach physically, so they catch an instability (which grows without bound within a few steps)
// rather than measure accuracy:
// - still water (hydrostatic tank, H = 0.4 m, d0 = 2 cm, 1 s = 5 sqrt(H/g)) at alpha 0, 0.01, 0.1
//   and 1: speed < 0.1 sqrt(g H) (the water is at rest; a wave of that speed would be a visible
//   slosh), pressure < 1.5 rho g H (hydrostatic at the bottom is rho g H);
// - dam break (H = 2 m, d0 = 4 cm, to 0.3 s, before the front reaches the far wall) at CFL 0.05,
//   0.1, 0.25 and 0.5 and at zero viscosity: speed < 1.5 sqrt(2 g H) (free fall from the column's
//   top gives sqrt(2 g H)), pressure < 3 rho g H (the column's weight at its base is rho g H);
// - a 0.2 m x 0.2 m block hitting a wall at U = 5 m/s (d0 = 1 cm, to 0.15 s): speed < 3 U (energy:
//   a particle jetting out of the impact at more than a few times U would be a blow-up), pressure
//   < 50 rho U^2 (the impact pressure coefficient p / (rho U^2) of a flat impact is of order 1-10).
// Every case prints its maxima, relative to its bounds. Measured (1 rank): alpha 0 / 0.01 / 0.1 at
// 0.16 / 0.05 / 0.04 of the speed and 0.95 of the pressure bound; CFL 0.05 / 0.1 / 0.25 at 0.70 /
// 0.60 / 0.59 of the speed and 0.98 / 0.52 / 0.47 of the pressure bound (the density-deviation
// source grows as 1 / dt^2); zero viscosity as CFL 0.25. Known instabilities (`long` tier, fail):
// alpha 1 blows up within 20 steps (2900 m/s, 7.3 MPa; the domain guard stops it), CFL 0.5 reaches
// 5.5 rho g H (1.85 of the bound), and the impact ejects a particle at 20 m/s = 4 U.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

struct Maxima {
  double speed = 0.0, pressure = 0.0;
  std::string stop;  ///< the RunError's message, if the run stopped
};

/// Runs the scene to its end time and returns the largest fluid speed and pressure over every step.
Maxima run_and_track(const Scene& scene) {
  Simulation<2> sim(MPI_COMM_WORLD, scene, {{}, {}, false});
  Maxima m;
  try {
    while (sim.time() < scene.time.end - 1e-9) {
      sim.step();
      const auto& p = sim.particles();
      double s = 0.0, pr = 0.0;
      for (std::size_t i = 0; i < p.n_owned; ++i) {
        if (p.kind[i] != Kind::Fluid) continue;
        s = std::max(s, p.v[i].norm());
        pr = std::max(pr, p.p[i]);
      }
      m.speed = std::max(m.speed, all_max(MPI_COMM_WORLD, s));
      m.pressure = std::max(m.pressure, all_max(MPI_COMM_WORLD, pr));
    }
  } catch (const RunError& e) {
    m.stop = e.what();
  }
  return m;
}

void expect_bounded(const std::string& name, const Maxima& m, double speed_bound,
                    double pressure_bound) {
  std::printf(
      "%-28s max speed %8.4f m/s (%.3f of bound), max pressure %10.1f Pa (%.3f of bound)%s\n",
      name.c_str(), m.speed, m.speed / speed_bound, m.pressure, m.pressure / pressure_bound,
      m.stop.empty() ? "" : (" STOPPED: " + m.stop).c_str());
  EXPECT_EQ(m.stop, "") << name;
  EXPECT_LT(m.speed, speed_bound) << name;
  EXPECT_LT(m.pressure, pressure_bound) << name;
}

Scene hydrostatic(const std::string& alpha) {
  return load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/hydrostatic_2d.yaml",
                    {"particles.spacing=0.02", "domain.min=[-0.1,-0.1]", "domain.max=[0.5,0.6]",
                     "time.dt=1e-3", "time.end=1", "pressure.alpha=" + alpha});
}

Scene dambreak(const std::vector<std::string>& more) {
  // dt_max well above the CFL steps, so that the CFL number sets dt.
  std::vector<std::string> o{"particles.spacing=0.04", "time.end=0.3", "time.dt_max=0.05"};
  o.insert(o.end(), more.begin(), more.end());
  return load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/dambreak_2d.yaml", o);
}

constexpr double kG = 9.81, kRho = 1000.0;

}  // namespace

TEST(Extremes, HydrostaticAlpha) {
  const double H = 0.4;
  for (const std::string alpha : {"0", "0.01", "0.1"})
    expect_bounded("hydrostatic alpha " + alpha, run_and_track(hydrostatic(alpha)),
                   0.1 * std::sqrt(kG * H), 1.5 * kRho * kG * H);
}

TEST(Extremes, DamBreakCfl) {
  const double H = 2.0;
  for (const std::string cfl : {"0.05", "0.1", "0.25"})
    expect_bounded("dam break cfl " + cfl, run_and_track(dambreak({"time.cfl=" + cfl})),
                   1.5 * std::sqrt(2 * kG * H), 3 * kRho * kG * H);
}

TEST(Extremes, DamBreakZeroViscosity) {
  const double H = 2.0;
  expect_bounded("dam break viscosity 0", run_and_track(dambreak({"fluid.viscosity=0"})),
                 1.5 * std::sqrt(2 * kG * H), 3 * kRho * kG * H);
}

// Known instabilities (docs/reliability.md): these fail today and run only in the `long` tier
// (test_extremes_known_instabilities), with the same bounds as the cases above.

TEST(Extremes, KnownInstabilityHydrostaticAlphaOne) {
  const double H = 0.4;
  expect_bounded("hydrostatic alpha 1", run_and_track(hydrostatic("1")), 0.1 * std::sqrt(kG * H),
                 1.5 * kRho * kG * H);
}

TEST(Extremes, KnownInstabilityDamBreakCflHalf) {
  const double H = 2.0;
  expect_bounded("dam break cfl 0.5", run_and_track(dambreak({"time.cfl=0.5"})),
                 1.5 * std::sqrt(2 * kG * H), 3 * kRho * kG * H);
}

TEST(Extremes, KnownInstabilityImpactAtFiveMetresPerSecond) {
  const double U = 5.0;
  // The tank is tall (2.9 m) so that the jet up the wall stays inside it to the end.
  const Scene scene = parse_scene(R"(name: impact
dimension: 2
domain: {min: [-0.05, -0.05], max: [1.05, 3.0]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 0.15, cfl: 0.25}
geometry:
  fluid:
    - {min: [0.5, 0.0], max: [0.7, 0.2], velocity: [5, 0]}
  walls:
    - {type: tank, min: [0, 0], max: [0.8, 2.9], layers: 3}
)",
                                  "impact.yaml");
  expect_bounded("impact at 5 m/s", run_and_track(scene), 3 * U, 50 * kRho * U * U);
}
