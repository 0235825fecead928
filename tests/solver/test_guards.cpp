// Run-time guards: each stop is a RunError whose message says what, where (step, time, particle)
// and why, with the failing state in failed_state.h5 (checkpoint format) and no checkpoint.h5
// written over; a fixed dt above the CFL limit is counted. Scenes: a 4 x 4 block of fluid
// (d0 = 5 cm) in a 1 m box without walls or gravity, moving at 20 m/s, or one lone particle.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../io/temp_dir.hpp"
#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/io/checkpoint.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

constexpr const char* kScene = R"(name: guard
dimension: 2
domain:
  min: [0, 0]
  max: [1, 1]
fluid:
  gravity: [0, 0]
particles:
  spacing: 0.05
time:
  end: 0.1
output:
  interval: 0
geometry:
  fluid:
    - {min: [0.4, 0.4], max: [0.6, 0.6], velocity: [20, 0]}
)";

/// Runs the guard scene with `overrides` in `dir` and returns the message of the RunError it
/// stops with (empty if it ran to the end).
/// The guard scene (or `scene_file`) has no fixed dt unless the overrides give one.
std::string run_until_stop(const test::SharedTempDir& dir,
                           const std::vector<std::string>& overrides,
                           long* cfl_violations = nullptr, std::string scene_file = {}) {
  if (scene_file.empty()) {
    scene_file = (dir.path() / "guard.yaml").string();
    if (comm_rank(MPI_COMM_WORLD) == 0) std::ofstream(scene_file) << kScene;
    MPI_Barrier(MPI_COMM_WORLD);
  }
  const Scene scene = load_scene(scene_file, overrides);
  Simulation<2> sim(MPI_COMM_WORLD, scene, {dir.path(), {}, false});
  try {
    sim.run();
  } catch (const RunError& e) {
    if (cfl_violations) *cfl_violations = sim.cfl_violations();
    return e.what();
  }
  if (cfl_violations) *cfl_violations = sim.cfl_violations();
  return {};
}

void expect_failed_state(const test::SharedTempDir& dir, const std::string& message,
                         long particles) {
  const auto file = dir.path() / "failed_state.h5";
  ASSERT_TRUE(std::filesystem::exists(file));
  const CheckpointHeader h = read_checkpoint_header(file);
  EXPECT_EQ(h.reason, "failure: " + message);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "checkpoint.h5"));
  // The failing state reads back as a checkpoint would, with every particle.
  const auto st = read_checkpoint<2>(MPI_COMM_WORLD, file);
  const long n = all_sum(MPI_COMM_WORLD, static_cast<long>(st.particles.n_owned));
  if (particles >= 0) {
    EXPECT_EQ(n, particles);
  } else {
    EXPECT_GT(n, 0);
  }
}

}  // namespace

TEST(Guards, ParticleLeavingTheDomainStopsTheRun) {
  test::SharedTempDir dir(MPI_COMM_WORLD);
  // domain.outflow: stop (the default removes fluid that leaves: app_outflow).
  const std::string msg = run_until_stop(dir, {"time.dt=0.001", "domain.outflow=stop"});
  // The block's leading column starts at x = 0.575 m and crosses x = 1 m after 0.425 / 20 s.
  EXPECT_NE(msg.find("is outside the domain box"), std::string::npos) << msg;
  EXPECT_NE(msg.find("particle gid"), std::string::npos) << msg;
  EXPECT_NE(msg.find("in step 23 (t = 0.022 s"), std::string::npos) << msg;
  expect_failed_state(dir, msg, 16);
}

TEST(Guards, NonFinitePositionStopsTheRun) {
  test::SharedTempDir dir(MPI_COMM_WORLD);
  // One particle (on the free surface: no pressure unknown) moving at 1e307 m/s for 100 s.
  const std::string msg =
      run_until_stop(dir, {"geometry.fluid.0.min=[0.5,0.5]", "geometry.fluid.0.max=[0.55,0.55]",
                           "geometry.fluid.0.velocity=[1e307,0]", "time.dt=100", "time.end=1000"});
  EXPECT_NE(msg.find("non-finite position of fluid particle 0 (on rank"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at x = [inf, 0.525]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("in step 1 (t = 0 s"), std::string::npos) << msg;
  expect_failed_state(dir, msg, 1);
}

TEST(Guards, TimeStepBelowTheFloorStopsTheRun) {
  test::SharedTempDir dir(MPI_COMM_WORLD);
  // Adaptive dt: cfl h / |u| = 0.01 * 0.065 / 20 = 3.25e-5 s, below dt_min = 1e-4 s.
  const std::string msg =
      run_until_stop(dir, {"time.cfl=0.01", "time.dt_min=1e-4", "time.dt_max=1e-3"});
  EXPECT_NE(msg.find("fell below dt_min 0.0001 s in step 1 (t = 0 s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("max fluid speed 20 m/s"), std::string::npos) << msg;
  expect_failed_state(dir, msg, 16);
}

TEST(Guards, PpeNotConvergingStopsWithTheKspReason) {
  test::SharedTempDir dir(MPI_COMM_WORLD);
  // The coarse dam break (d0 = 5 cm, 800 fluid particles in a tank) allowed one iteration.
  const std::string msg =
      run_until_stop(dir, {"particles.spacing=0.05", "pressure.max_iterations=1", "time.end=0.01"},
                     nullptr, std::string(SISPH_SOURCE_DIR) + "/inputs/dambreak_2d.yaml");
  EXPECT_NE(msg.find("PPE did not converge: KSP reason -3 (DIVERGED_ITS) after 1 iterations"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("in step 1 (t = 0 s"), std::string::npos) << msg;
  expect_failed_state(dir, msg, -1);
}

TEST(Guards, FixedDtAboveTheCflLimitIsCounted) {
  test::SharedTempDir dir(MPI_COMM_WORLD);
  // cfl h / |u| = 0.25 * 0.065 / 20 = 8.1e-4 s < dt = 1e-3 s in each of the 10 steps.
  long violations = -1;
  const std::string msg = run_until_stop(dir, {"time.end=0.01", "time.dt=0.001"}, &violations);
  EXPECT_EQ(msg, "");
  EXPECT_EQ(violations, 10);
  if (comm_rank(MPI_COMM_WORLD) == 0) {
    std::ifstream in(dir.path() / "summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["cfl_violations"]["steps"], 10);
    EXPECT_NEAR(j["cfl_violations"]["worst_dt_over_limit"].get<double>(), 1e-3 / 8.125e-4, 0.01);
  }
  // Within the limit nothing is counted.
  const std::string ok = run_until_stop(dir, {"time.end=0.01", "time.dt=5e-4"}, &violations);
  EXPECT_EQ(ok, "");
  EXPECT_EQ(violations, 0);
}

// Without a contact block a free body must not reach a wall: a dense block (3 rho_w) sinking in a
// tank stops the run once its surface is within one spacing of the floor, before the film of
// fluid under it is squeezed out (which throws fluid out of the domain a few steps later).
TEST(Guards, BodyReachingAWallStopsTheRun) {
  test::SharedTempDir dir(MPI_COMM_WORLD);
  const auto file = (dir.path() / "sinking_block.yaml").string();
  if (comm_rank(MPI_COMM_WORLD) == 0)
    std::ofstream(file) << R"(name: sinking_block
dimension: 2
domain: {min: [-0.1, -0.1], max: [0.4, 0.4]}
fluid: {density: 1000, viscosity: 1.0e-6, gravity: [0, -9.81]}
particles: {spacing: 0.02}
time: {end: 1.0, dt: 5.0e-4}
pressure: {no_tension: false, gradient_correction: true}
output: {interval: 0}
geometry:
  fluid:
    - {min: [0, 0], max: [0.3, 0.2]}
  walls:
    - {type: tank, min: [0, 0], max: [0.3, 0.3]}
bodies:
  - {name: block, shape: {type: box, size: [0.08, 0.04]}, density: 3000, position: [0.15, 0.08]}
)";
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string msg = run_until_stop(dir, {}, nullptr, file);
  EXPECT_NE(msg.find("body 'block' came within a particle spacing of wall 0 (its particle"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("without a contact block (contact:) bodies must not touch walls"),
            std::string::npos)
      << msg;
  expect_failed_state(dir, msg, -1);
}
