// The method at its limits, each run small (seconds on one core) and checked for bounded velocity
// and pressure of every fluid particle at every step, and for the fluid's mechanical energy
// (kinetic plus potential), which a dissipative flow never gains and an instability feeds. The
// bounds are a few times what the flow can reach physically, so they catch an instability (which
// grows without bound within a few steps) rather than measure accuracy:
// - still water (hydrostatic tank, H = 0.4 m, d0 = 2 cm, 1 s = 5 sqrt(H/g)) at alpha 0, 0.01, 0.1
//   and 0.6: speed < 0.1 sqrt(g H) (the water is at rest; a wave of that speed would be a visible
//   slosh), pressure < 1.5 rho g H (hydrostatic at the bottom is rho g H); alpha 1 is above the
//   scheme's stability limit 2/3, which the scene loader refuses (the test below);
// - dam break (H = 2 m, d0 = 4 cm, to 0.3 s, before the front reaches the far wall) at CFL 0.05,
//   0.1, 0.25 and 0.5 and at zero viscosity: speed < 1.5 sqrt(2 g H) (free fall from the column's
//   top gives sqrt(2 g H)), pressure < 3 rho g H (the column's weight at its base is rho g H);
// - a 0.2 m x 0.2 m block hitting a wall at U = 5 m/s (d0 = 1 cm, to 0.15 s): its own criteria
//   (the test below);
// - energy at most 1.02 of the start's in every case (kEnergyBound).
// Every case prints its maxima, relative to its bounds. The still-water pressure bound holds from
// the second step; the first projection from rest is checked on its own, against the same bound.
// Measured with the virtual-marker walls (1 rank): alpha 0 / 0.01 / 0.1 / 0.6 at 0.15 / 0.016 /
// 0.057 / 0.29 of the speed bound, first step at 0.89-0.94 rho g H (1.89 before the wall velocity
// in div u* was mirrored about the predicted reference, docs/method.md step 6), energy 1.002 /
// 1.0002 / 1.0006 / 1.002. Dam break (shift C = 0.2, wall repulsion at x + dt u, rtol 1e-6): CFL
// 0.05 / 0.1 / 0.25 / 0.5 at 0.67 / 0.53 / 0.60 / 0.68 of the speed and 0.56 / 0.27 / 0.64 / 0.56
// of the pressure bound, energy at most 1.008. With the shift's former 0.5, CFL 0.05 reached 2.2 of
// the pressure bound and 1.37 of the speed bound: a particle at the upstream corner jumped the
// shift's clamp back and forth every step (docs/reliability.md). Zero viscosity like CFL 0.25.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

/// A dissipative flow never gains mechanical energy; particle shifting moves particles without
/// changing their velocity, which changes their potential energy (the dam break at CFL 0.25 gained
/// 1.01 with the shift at C = 0.5, 1.0004 without; at CFL 0.5 it gains 1.008), so 2 % is allowed.
constexpr double kEnergyBound = 1.02;

struct Maxima {
  double speed = 0.0, pressure = 0.0;
  double first_pressure = 0.0;  ///< the largest fluid pressure after the first step
  /// The largest mechanical energy of the fluid (kinetic plus potential above the lowest fluid
  /// particle at the start) over the run, relative to its value at the start: a dissipative flow
  /// never exceeds 1, an instability feeds energy in.
  double energy = 0.0;
  /// The most fluid particles faster than run_and_track's `fast` in any step.
  std::int64_t fast_count = 0;
  std::int64_t fluid = 0;  ///< fluid particles
  std::string stop;        ///< the RunError's message, if the run stopped
  std::int64_t steps = 0;  ///< the steps that completed
};

/// Runs the scene to its end time and returns the largest fluid speed and pressure over every step;
/// `after_step` (if given) sees the simulation after every step that completed.
Maxima run_and_track(const Scene& scene, double fast = 1e300,
                     const std::function<void(const Simulation<2>&)>& after_step = {}) {
  Simulation<2> sim(MPI_COMM_WORLD, scene, {{}, {}, false});
  Maxima m;
  const Vec<2> g = to_vec<2>(scene.fluid.gravity);
  auto energy = [&](double y0) {
    const auto& p = sim.particles();
    double e = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.kind[i] == Kind::Fluid) e += 0.5 * p.v[i].squaredNorm() - g.dot(p.x[i]) + g[1] * y0;
    return all_sum(MPI_COMM_WORLD, e);
  };
  double y0 = 1e300;
  for (std::size_t i = 0; i < sim.particles().n_owned; ++i)
    if (sim.particles().kind[i] == Kind::Fluid) y0 = std::min(y0, sim.particles().x[i][1]);
  y0 = all_min(MPI_COMM_WORLD, y0);
  const double e0 = energy(y0);
  try {
    while (sim.time() < scene.time.end - 1e-9) {
      sim.step();
      const auto& p = sim.particles();
      double s = 0.0, pr = 0.0;
      std::int64_t nfast = 0, nfluid = 0;
      for (std::size_t i = 0; i < p.n_owned; ++i) {
        if (p.kind[i] != Kind::Fluid) continue;
        ++nfluid;
        nfast += p.v[i].norm() > fast;
        s = std::max(s, p.v[i].norm());
        pr = std::max(pr, p.p[i]);
      }
      m.speed = std::max(m.speed, all_max(MPI_COMM_WORLD, s));
      m.energy = std::max(m.energy, energy(y0) / e0);
      m.fast_count = std::max(m.fast_count, all_sum(MPI_COMM_WORLD, nfast));
      m.fluid = all_sum(MPI_COMM_WORLD, nfluid);
      // The first projection from rest (p = 0) is a startup transient, bounded on its own.
      if (sim.steps() == 1)
        m.first_pressure = all_max(MPI_COMM_WORLD, pr);
      else
        m.pressure = std::max(m.pressure, all_max(MPI_COMM_WORLD, pr));
      if (after_step) after_step(sim);
    }
  } catch (const RunError& e) {
    m.stop = e.what();
  }
  m.steps = sim.steps();
  return m;
}

void expect_bounded(const std::string& name, const Maxima& m, double speed_bound,
                    double pressure_bound) {
  std::printf(
      "%-28s max speed %8.4f m/s (%.3f of bound), max pressure %10.1f Pa (%.3f of bound), "
      "energy at most %.4f of the start's%s\n",
      name.c_str(), m.speed, m.speed / speed_bound, m.pressure, m.pressure / pressure_bound,
      m.energy, m.stop.empty() ? "" : (" STOPPED: " + m.stop).c_str());
  EXPECT_EQ(m.stop, "") << name;
  EXPECT_LT(m.speed, speed_bound) << name;
  EXPECT_LT(m.pressure, pressure_bound) << name;
  EXPECT_LT(m.energy, kEnergyBound) << name;
}

Scene hydrostatic(const std::string& alpha, const std::string& dt = "1e-3") {
  return load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/hydrostatic_2d.yaml",
                    {"particles.spacing=0.02", "domain.min=[-0.1,-0.1]", "domain.max=[0.5,0.6]",
                     "time.dt=" + dt, "time.end=1", "pressure.alpha=" + alpha});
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
  for (const std::string alpha : {"0", "0.01", "0.1", "0.6"}) {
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

// alpha above 2/3: the density term's correction overshoots (docs/method.md, step 5). Linear
// analysis of one density mode with consistent operators: the step maps (e, d) = (n/n0 - 1,
// dt div u) to ((1 - alpha) e + alpha d, alpha (e - d)), whose eigenvalue
// ((1 - 2 alpha) - sqrt(1 + 4 alpha^2)) / 2 passes -1 at alpha = 2/3 whatever dt. The loader
// refuses such a scene with that reason; a scene edited past the loader shows the limit is real:
// at alpha 0.8 a density mode grows by a factor a step, so the run blows up (a particle leaves the
// domain) after about the same number of steps at dt = 0.5 ms and 2 ms (measured: in steps 56 and
// 53; before the wall repulsion moved ahead, 55 at both, 0.75 at 103 and 111, 0.9 at 29 and 28;
// 0.7 holds to 1 s, as 0.6 does above).
TEST(Extremes, HydrostaticAlphaAboveTwoThirdsIsRefused) {
  try {
    (void)hydrostatic("1");
    ADD_FAILURE() << "alpha 1 was accepted";
  } catch (const InputError& e) {
    std::printf("alpha 1: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("pressure.alpha: must be at most 2/3, got 1"),
              std::string::npos)
        << e.what();
  }
  std::int64_t steps[2] = {0, 0};
  const std::string dts[2] = {"5e-4", "2e-3"};
  for (int i = 0; i < 2; ++i) {
    Scene s = hydrostatic("0.01", dts[i]);
    s.pressure.alpha = 0.8;  // past the loader's limit
    // The stop: the first particle that leaves (by default it would be removed and the run go on).
    s.domain.outflow = DomainParams::Outflow::Stop;
    const Maxima m = run_and_track(s);
    std::printf("alpha 0.8 past the loader, dt %s: stopped after %lld steps: %s\n", dts[i].c_str(),
                static_cast<long long>(m.steps), m.stop.c_str());
    EXPECT_NE(m.stop, "") << "dt " << dts[i];
    steps[i] = m.steps;
  }
  // Growth per step, not per second: the same step count at four times the step.
  EXPECT_NEAR(
      static_cast<double>(steps[1]) / static_cast<double>(std::max<std::int64_t>(steps[0], 1)), 1.0,
      0.2);
}

// With the default solver (a BoomerAMG setup every step); the shipped scene's kept hierarchy
// at the largest CFL number is the next test.
TEST(Extremes, DamBreakCfl) {
  const double H = 2.0;
  for (const std::string cfl : {"0.05", "0.1", "0.25", "0.5"})
    expect_bounded("dam break cfl " + cfl,
                   run_and_track(dambreak({"time.cfl=" + cfl, "pressure.ksp_type=default",
                                           "pressure.smoother=symmetric",
                                           "pressure.amg_reuse_steps=1", "pressure.rtol=1e-6"})),
                   1.5 * std::sqrt(2 * kG * H), 3 * kRho * kG * H);
}

// The AMG hierarchy kept over 5 steps (GMRES, the forward-backward smoother: the shipped dam
// breaks' settings, set here as well so that the case stays) at the largest CFL number: in the
// third step (dt = 15 ms) the kept hierarchy was too stale and GMRES broke down; that solve now
// sets the hierarchy up anew and solves again.
TEST(Extremes, DamBreakKeptPreconditionerAtCflHalf) {
  const double H = 2.0;
  long stale = 0, setups = 0, steps = 0;
  const auto m =
      run_and_track(dambreak({"time.cfl=0.5", "pressure.ksp_type=gmres",
                              "pressure.smoother=forward_backward", "pressure.amg_reuse_steps=5"}),
                    1e300, [&](const Simulation<2>& sim) {
                      stale = sim.ppe_stale_preconditioners();
                      setups = sim.ppe_setups();
                      steps = sim.steps();
                    });
  expect_bounded("dam break cfl 0.5, AMG kept", m, 1.5 * std::sqrt(2 * kG * H), 3 * kRho * kG * H);
  std::printf("  %ld setups in %ld steps, %ld of them after a kept hierarchy failed\n", setups,
              steps, stale);
  EXPECT_GE(stale, 1) << "the case no longer exercises the recovery";
  EXPECT_LT(setups, steps / 2) << "the hierarchy is kept";
}

TEST(Extremes, DamBreakZeroViscosity) {
  const double H = 2.0;
  expect_bounded("dam break viscosity 0", run_and_track(dambreak({"fluid.viscosity=0"})),
                 1.5 * std::sqrt(2 * kG * H), 3 * kRho * kG * H);
}

// A block hitting a wall: the corner of the impact throws a jet up the wall. In the incompressible
// limit the velocity after an impact is singular where the impact face meets the free surface
// (pressure-impulse theory), so the jet's tip has no bound in U; a blow-up would feed energy into
// the flow and speed up the bulk. So: no energy gained, the impact pressure bounded, and at most a
// jet tip (0.5 % of the particles) above 3 U, nothing above 6 U. Measured: one particle of 400
// at 17.9 m/s (3.6 U), energy at most 1.0002 of the start's, pressure 0.41 of 50 rho U^2.
TEST(Extremes, ImpactAtFiveMetresPerSecond) {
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
  const Maxima m = run_and_track(scene, 3 * U);
  EXPECT_EQ(m.stop, "");
  EXPECT_LT(m.energy, kEnergyBound);
  EXPECT_LT(m.pressure, 50 * kRho * U * U);
  // The jet: at most 0.5 % of the particles (2 of 400) above 3 U in any step, none above 6 U.
  EXPECT_LE(m.fast_count, m.fluid / 200);
  EXPECT_LT(m.speed, 6 * U);
  std::printf(
      "impact at 5 m/s: max speed %.2f m/s (%.2f U), at most %lld of %lld fluid particles above 3 "
      "U, max pressure %.0f Pa (%.3f of 50 rho U^2), energy at most %.4f of the start's%s\n",
      m.speed, m.speed / U, static_cast<long long>(m.fast_count), static_cast<long long>(m.fluid),
      m.pressure, m.pressure / (50 * kRho * U * U), m.energy,
      m.stop.empty() ? "" : (" STOPPED: " + m.stop).c_str());
}

// Films running down the walls with tension allowed (inputs/wall_films_2d.yaml): one and two
// particles thick, from 0.1 m to 0.3 m on the two walls of a tank, falling freely for 0.09 s above
// a pool 0.04 m deep (before they land). Free fall gains no energy and reaches g t = 0.88 m/s;
// a film's pressure is the atmosphere's, the pool's at most rho g 0.04 m = 392 Pa. Bounds: energy
// kEnergyBound, speed 1.5 g t, pressure 3 rho g 0.04 m. Before the films' rows kept p >= 0
// (boundary/wall_film.hpp) their pressure swung between suction onto the wall and repulsion
// from 0.06 s on: 8.5 kPa, fluid at 2.3 m/s and energy 1.029 of the start's. Measured now (1, 2
// and 4 ranks alike): fluid at most 0.97 m/s (the right film's lowest particle, 10 % above free
// fall), pressure 671 Pa, energy 1.0000.
TEST(Extremes, FilmsRunDownTheWalls) {
  const Scene scene = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/wall_films_2d.yaml",
                                 {"output.interval=0"});
  const double speed_bound = 1.5 * kG * scene.time.end;
  expect_bounded("films on walls", run_and_track(scene), speed_bound, 3 * kRho * kG * 0.04);
}

// A body ten times as dense as the fluid (a 6 cm square of 10 000 kg/m^3, d0 = 1 cm) released at
// rest at mid-depth in water 0.5 m deep sinks to the floor; without a contact model the body guard
// must stop the run with its message before it lands (docs/reliability.md, "Guards at run time").
// Until then: bounded fluid speed (3 times the free-fall speed over the drop), the coupling
// converged every step, the box level within 5 degrees, and the pressure below 10 times the
// pressure scale P = rho g H + (rho_b - rho) g a (the hydrostatic pressure at the floor plus the
// box's excess weight over its width). The fluid cases above allow 3 times their scale; here
// single particles next to the moving box reach 5.5 P for a step (the near-wall pressure spikes
// of docs/reliability.md; the box's force swings by 2-4 times its weight from step to step, which
// its mass filters), so 10 P bounds a blow-up, not that noise. Measured (1 rank): it sinks at up
// to 1.76 m/s, tilts to 2.9 degrees, fluid at most 5.07 m/s (0.67 of the bound), pressure at most
// 55.7 kPa (5.5 P, at t = 0.218 s with the box 0.14 m above the floor), and the guard stops it at
// t = 0.297 s.
TEST(Extremes, BodyTenTimesAsDenseSinksUntilTheGuardStopsIt) {
  const Scene scene = parse_scene(R"(name: dense_box
dimension: 2
domain: {min: [-0.05, -0.05], max: [0.65, 0.85]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.01}
time: {end: 0.5, dt: 5.0e-4}
pressure: {alpha: 0.01, no_tension: false, gradient_correction: true, rtol: 1.0e-8}
shifting: {enabled: true, scaling: velocity}
output: {interval: 0}
geometry:
  fluid:
    - {min: [0, 0], max: [0.6, 0.5]}
  walls:
    - {type: tank, min: [0, 0], max: [0.6, 0.8], layers: 3}
bodies:
  - {name: box, shape: {type: box, size: [0.06, 0.06]}, density: 10000, position: [0.3, 0.35]}
)",
                                  "dense_box.yaml");
  const double depth = 0.5, a = 0.06, rho_b = 10000.0, y0 = 0.35;
  const double drop = y0 - 0.5 * a;
  const double speed_bound = 3.0 * std::sqrt(2.0 * kG * drop);
  const double scale = kRho * kG * depth + (rho_b - kRho) * kG * a;
  const double pressure_bound = 10.0 * scale;
  double tilt = 0.0, sink = 0.0, bottom = 0.0, t = 0.0;
  long unconverged = 0;
  const Maxima m = run_and_track(scene, 1e300, [&](const Simulation<2>& sim) {
    const auto& body = sim.bodies().body(0).state();
    tilt = std::max(tilt, std::abs(sim.bodies().flume_angle(0)) * 180.0 / std::numbers::pi);
    sink = std::max(sink, -body.velocity[1]);
    bottom = body.position[1] - 0.5 * a;
    t = sim.time();
    unconverged = sim.bodies().unconverged_steps();
  });
  std::printf(
      "dense box: last step at t = %.4f s with its bottom %.4f m above the floor; sank at up to "
      "%.3f m/s, tilt at most %.2f deg; fluid speed %.3f m/s (%.3f of bound), pressure %.0f Pa "
      "(%.2f times the scale P, bound 10)\n  stop: %s\n",
      t, bottom, sink, tilt, m.speed, m.speed / speed_bound, m.pressure, m.pressure / scale,
      m.stop.c_str());
  EXPECT_NE(m.stop.find("body 'box' came within a particle spacing of wall 0"), std::string::npos)
      << m.stop;
  EXPECT_LT(bottom, 0.03) << "it sank most of the way";
  EXPECT_LT(m.speed, speed_bound);
  EXPECT_LT(m.pressure, pressure_bound);
  EXPECT_LT(tilt, 5.0);
  EXPECT_EQ(unconverged, 0);
}
