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
// Every case prints its maxima, relative to its bounds. The still-water pressure bound holds from
// the second step; the first projection from rest is checked on its own, against the same bound.
// Measured with the virtual-marker walls (1 rank): alpha 0 / 0.01 / 0.1 at 0.15 / 0.016 / 0.057
// of the speed bound, first step at 0.94 rho g H (1.89 before the wall velocity in div u* was
// mirrored about the predicted reference, docs/method.md step 6); CFL 0.25 at 0.64 of the speed and
// 0.55 of the pressure bound; zero viscosity likewise. Known instabilities (`long` tier, fail):
// alpha 1 blows up within 20 steps (2900 m/s, 7.3 MPa; the domain guard stops it); CFL 0.05
// reaches 2.2 of the pressure bound (125 kPa at the upstream corner at t = 0.17 s) and 1.37 of the
// speed bound (a particle at the front on the floor), CFL 0.1 1.13 of the pressure bound: near-wall
// pressure spikes that grow as 1 / dt (with the foundation's walls they were 0.98 and 0.52); CFL
// 0.5 reaches 5.5 rho g H; the impact ejects a particle at 20 m/s = 4 U.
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
  double first_pressure = 0.0;  ///< the largest fluid pressure after the first step
  std::string stop;             ///< the RunError's message, if the run stopped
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
      // The first projection from rest (p = 0) is a startup transient, bounded on its own.
      if (sim.steps() == 1)
        m.first_pressure = all_max(MPI_COMM_WORLD, pr);
      else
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
  for (const std::string alpha : {"0", "0.01", "0.1"}) {
    const Maxima m = run_and_track(hydrostatic(alpha));
    expect_bounded("hydrostatic alpha " + alpha, m, 0.1 * std::sqrt(kG * H), 1.5 * kRho * kG * H);
    // The first step projects the water from rest with p = 0. Before the wall velocity in div u*
    // was mirrored about the predicted reference, the mirrored gravity kick counted the floor's
    // impermeability in the divergence while the wall's pressure rows held it too, and the bottom
    // layer got up to twice rho g H for that one step (measured 1.89); now 0.94.
    std::printf("  first step: max pressure %.1f Pa (%.3f rho g H)\n", m.first_pressure,
                m.first_pressure / (kRho * kG * H));
    EXPECT_LT(m.first_pressure, 1.5 * kRho * kG * H) << "alpha " << alpha;
  }
}

TEST(Extremes, DamBreakCfl) {
  const double H = 2.0;
  expect_bounded("dam break cfl 0.25", run_and_track(dambreak({"time.cfl=0.25"})),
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

// Small steps: near-wall pressure spikes that grow as 1 / dt (docs/reliability.md).
TEST(Extremes, KnownInstabilityDamBreakSmallCfl) {
  const double H = 2.0;
  for (const std::string cfl : {"0.05", "0.1"})
    expect_bounded("dam break cfl " + cfl, run_and_track(dambreak({"time.cfl=" + cfl})),
                   1.5 * std::sqrt(2 * kG * H), 3 * kRho * kG * H);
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
