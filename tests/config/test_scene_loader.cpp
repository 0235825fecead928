// The scene loader on valid input: the reference's full example, defaults, exact round trips
// through scene_to_yaml, --set overrides, and the shipped scenes in inputs/. Malformed input is
// covered by the corpus in test_malformed_scenes.cpp; the error tests here are the ones a file
// cannot express (override attribution, missing files).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "scene_compare.hpp"
#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"

namespace sisph {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = SISPH_SOURCE_DIR;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The ```yaml block under "## Full example" in docs/scene-reference.md: testing the reference's
/// own example keeps it from drifting out of date.
std::string docs_full_example() {
  std::istringstream in(read_text(kRoot / "docs" / "scene-reference.md"));
  std::string line;
  std::string block;
  bool in_section = false;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Full example";
    if (!in_section) continue;
    if (!in_block && line == "```yaml") {
      in_block = true;
    } else if (in_block && line == "```") {
      return block;
    } else if (in_block) {
      block += line + "\n";
    }
  }
  ADD_FAILURE() << "no ```yaml block under '## Full example' in docs/scene-reference.md";
  return {};
}

const char* const kMinimal2D = R"(
dimension: 2
domain: {min: [0, 0], max: [1, 1]}
particles: {spacing: 0.01}
time: {end: 1.0}
geometry:
  fluid:
    - {min: [0, 0], max: [0.5, 0.5]}
)";

const char* const kMinimal3D = R"(
dimension: 3
domain: {min: [0, 0, 0], max: [1, 2, 3]}
particles: {spacing: 0.05}
time: {end: 2.0}
geometry:
  fluid:
    - {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}
)";

/// The message of the InputError `f` throws ("" and a test failure if it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

TEST(SceneLoader, FullExampleHasEveryValueItGives) {
  const Scene s = parse_scene(docs_full_example(), "docs/full.yaml");
  EXPECT_EQ(s.name, "dambreak_full");
  EXPECT_EQ(s.source_file, "docs/full.yaml");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.domain.lo, (Vec3{-0.1, -0.1, 0.0}));
  EXPECT_EQ(s.domain.hi, (Vec3{4.1, 3.0, 0.0}));
  EXPECT_EQ(s.domain.periodic, (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(s.domain.imbalance_tolerance, 1.2);
  EXPECT_EQ(s.fluid.density, 998.2);
  EXPECT_EQ(s.fluid.viscosity, 1.0e-6);
  EXPECT_EQ(s.fluid.gravity, (Vec3{0.0, -9.81, 0.0}));
  EXPECT_EQ(s.fluid.turbulence, Turbulence::Smagorinsky);
  EXPECT_EQ(s.fluid.smagorinsky_coefficient, 0.1);
  EXPECT_EQ(s.particles.spacing, 0.02);
  EXPECT_EQ(s.particles.h_factor, 1.5);
  EXPECT_EQ(s.particles.kernel, KernelType::CubicSpline);
  EXPECT_EQ(s.time.end, 0.8);
  EXPECT_EQ(s.time.dt, 1.0e-4);
  EXPECT_EQ(s.time.cfl, 0.2);
  EXPECT_EQ(s.time.dt_max, 2.0e-3);
  EXPECT_EQ(s.time.dt_min, 1.0e-7);
  EXPECT_EQ(s.pressure.alpha, 0.05);
  EXPECT_EQ(s.pressure.free_surface_threshold, 0.9);
  EXPECT_EQ(s.pressure.free_surface_divergence, 1.5);
  EXPECT_FALSE(s.pressure.no_tension);
  EXPECT_TRUE(s.pressure.gradient_correction);
  EXPECT_EQ(s.pressure.solver.rtol, 1.0e-9);
  EXPECT_EQ(s.pressure.solver.atol, 1.0e-12);
  EXPECT_EQ(s.pressure.solver.max_iterations, 500);
  EXPECT_EQ(s.pressure.solver.ksp_type, "cg");
  EXPECT_EQ(s.pressure.solver.pc_type, "gamg");
  EXPECT_EQ(s.pressure.solver.amg_reuse_steps, 5);
  EXPECT_EQ(s.pressure.solver.smoother, "forward_backward");
  EXPECT_TRUE(s.shifting.enabled);
  EXPECT_EQ(s.shifting.scaling, ShiftingParams::Scaling::Velocity);
  EXPECT_EQ(s.shifting.coefficient, 0.4);
  EXPECT_EQ(s.output.interval, 0.02);
  EXPECT_FALSE(s.output.particles);
  EXPECT_EQ(s.output.progress_interval, 10.0);
  ASSERT_EQ(s.fluid_blocks.size(), 1U);
  EXPECT_EQ(s.fluid_blocks[0].min, (Vec3{0, 0, 0}));
  EXPECT_EQ(s.fluid_blocks[0].max, (Vec3{1, 2, 0}));
  EXPECT_EQ(s.fluid_blocks[0].velocity, (Vec3{0.5, 0, 0}));
  ASSERT_EQ(s.walls.size(), 5U);
  EXPECT_EQ(s.walls[0].type, WallSpec::Type::Tank);
  EXPECT_EQ(s.walls[0].min, (Vec3{0, 0, 0}));
  EXPECT_EQ(s.walls[0].max, (Vec3{4, 2.8, 0}));
  EXPECT_EQ(s.walls[0].layers, 4);
  EXPECT_FALSE(s.walls[0].open_top);
  EXPECT_EQ(s.walls[1].type, WallSpec::Type::Box);
  EXPECT_EQ(s.walls[1].max, (Vec3{2.1, 0.2, 0}));
  EXPECT_EQ(s.walls[0].slip, 0.65);
  EXPECT_EQ(s.walls[0].motion.type, WallMotion::Type::Fixed);
  EXPECT_EQ(s.walls[0].material, "concrete");
  EXPECT_EQ(s.walls[1].material, "");
  EXPECT_TRUE(s.contact.enabled);
  ASSERT_EQ(s.contact.materials.size(), 2U);
  EXPECT_EQ(s.contact.materials[1].youngs_modulus, 3.0e10);
  ASSERT_EQ(s.contact.pairs.size(), 1U);
  EXPECT_EQ(s.contact.pairs[0].restitution, 0.8);
  EXPECT_EQ(s.contact.default_material, "pla");
  EXPECT_EQ(s.contact.friction, 0.1);
  EXPECT_EQ(s.contact.penetration_limit, 0.4);
  EXPECT_EQ(s.walls[1].slip, 1.0);
  EXPECT_EQ(s.walls[1].motion.type, WallMotion::Type::Table);
  ASSERT_EQ(s.walls[1].motion.table.size(), 2U);
  EXPECT_EQ(s.walls[1].motion.table[1], (std::array<double, 4>{0.5, 0.1, 0.0, 0.0}));
  EXPECT_EQ(s.walls[2].slip, 0.0);
  EXPECT_EQ(s.walls[2].motion.type, WallMotion::Type::FreeFall);
  EXPECT_EQ(s.walls[2].motion.start, 0.05);
  EXPECT_EQ(s.walls[2].motion.direction, (std::array<double, 3>{0, 1, 0}));
  EXPECT_EQ(s.walls[2].motion.acceleration, 9.81);
  EXPECT_EQ(s.walls[3].motion.type, WallMotion::Type::Velocity);
  EXPECT_EQ(s.walls[3].motion.velocity, (std::array<double, 3>{-0.1, 0, 0}));
  EXPECT_EQ(s.walls[4].type, WallSpec::Type::Cylinder);
  EXPECT_EQ(s.walls[4].centre, (Vec3{2.5, 0.3, 0}));
  EXPECT_EQ(s.walls[4].radius, 0.1);
  EXPECT_EQ(s.walls[4].slip, 0.5);
  EXPECT_EQ(s.walls[4].motion.type, WallMotion::Type::Fixed);
  EXPECT_EQ(s.boundary.interpolation, MarkerInterpolation::Shepard);
  EXPECT_FALSE(s.boundary.repulsion);
  ASSERT_EQ(s.probes.size(), 4U);
  EXPECT_EQ(s.probes[3].type, ProbeSpec::Type::Velocity);
  EXPECT_EQ(s.probes[3].component, 0);
  EXPECT_EQ(s.probes[0].name, "front");
  EXPECT_EQ(s.probes[0].type, ProbeSpec::Type::Front);
  EXPECT_EQ(s.probes[0].origin, 0.0);
  EXPECT_EQ(s.probes[1].name, "column_height");
  EXPECT_EQ(s.probes[1].type, ProbeSpec::Type::Height);
  EXPECT_EQ(s.probes[1].x, 0.02);
  EXPECT_EQ(s.probes[2].name, "p_right_wall");
  EXPECT_EQ(s.probes[2].type, ProbeSpec::Type::Pressure);
  EXPECT_EQ(s.probes[2].at, (Vec3{3.98, 0.1, 0}));
}

TEST(SceneLoader, FullExampleRoundTrips) {
  expect_round_trip(parse_scene(docs_full_example(), "docs/full.yaml"));
}

TEST(SceneLoader, DefaultsAreFilledIn2D) {
  const Scene s = parse_scene(kMinimal2D, "cases/still_water.yaml");
  EXPECT_EQ(s.name, "still_water");  // the stem of the source
  EXPECT_EQ(s.source_file, "cases/still_water.yaml");
  EXPECT_EQ(s.domain.periodic, (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(s.domain.imbalance_tolerance, 1.1);
  EXPECT_EQ(s.fluid.density, 1000.0);
  EXPECT_EQ(s.fluid.viscosity, 1.0e-6);
  EXPECT_EQ(s.fluid.gravity, (Vec3{0.0, -9.81, 0.0}));
  EXPECT_EQ(s.fluid.turbulence, Turbulence::None);
  EXPECT_EQ(s.fluid.smagorinsky_coefficient, 0.12);
  EXPECT_EQ(s.particles.h_factor, 1.3);
  EXPECT_EQ(s.particles.kernel, KernelType::WendlandC2);
  EXPECT_EQ(s.time.dt, 0.0);  // adaptive
  EXPECT_EQ(s.time.cfl, 0.25);
  EXPECT_EQ(s.time.dt_max, 1.0e-3);
  EXPECT_EQ(s.time.dt_min, 1.0e-8);
  EXPECT_EQ(s.pressure.alpha, 0.01);
  EXPECT_EQ(s.pressure.free_surface_threshold, 0.95);
  EXPECT_EQ(s.pressure.free_surface_divergence, 0.0);
  EXPECT_TRUE(s.pressure.no_tension);
  EXPECT_FALSE(s.pressure.gradient_correction);
  EXPECT_EQ(s.pressure.solver.rtol, 1.0e-8);
  EXPECT_EQ(s.pressure.solver.atol, 1.0e-50);
  EXPECT_EQ(s.pressure.solver.max_iterations, 1000);
  EXPECT_EQ(s.pressure.solver.ksp_type, "");
  EXPECT_EQ(s.pressure.solver.pc_type, "hypre");
  EXPECT_EQ(s.pressure.solver.amg_reuse_steps, 1);
  EXPECT_EQ(s.pressure.solver.smoother, "symmetric");
  EXPECT_FALSE(s.shifting.enabled);
  EXPECT_EQ(s.shifting.scaling, ShiftingParams::Scaling::Fixed);
  EXPECT_EQ(s.shifting.coefficient, 0.1);
  EXPECT_EQ(s.output.interval, 0.05);
  EXPECT_TRUE(s.output.particles);
  EXPECT_EQ(s.output.progress_interval, 5.0);
  ASSERT_EQ(s.fluid_blocks.size(), 1U);
  EXPECT_EQ(s.fluid_blocks[0].velocity, (Vec3{0, 0, 0}));
  EXPECT_TRUE(s.walls.empty());
  EXPECT_FALSE(s.contact.enabled);
  EXPECT_TRUE(s.probes.empty());
  expect_round_trip(s);
}

TEST(SceneLoader, DefaultsAreFilledIn3D) {
  const Scene s = parse_scene(kMinimal3D, "box3d.yaml");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.domain.hi, (Vec3{1, 2, 3}));
  EXPECT_EQ(s.fluid.gravity, (Vec3{0.0, 0.0, -9.81}));  // down is the last axis
  expect_round_trip(s);
}

TEST(SceneLoader, TwoDimensionalVectorsHaveAZeroThirdComponent) {
  const Scene s = parse_scene(kMinimal2D, "a.yaml", {"fluid.gravity=[1, -2]"});
  EXPECT_EQ(s.domain.lo[2], 0.0);
  EXPECT_EQ(s.domain.hi[2], 0.0);
  EXPECT_EQ(s.fluid.gravity, (Vec3{1, -2, 0}));
  EXPECT_EQ(s.fluid_blocks[0].max[2], 0.0);
}

TEST(SceneLoader, RoundTripIsExactForAwkwardValues) {
  Scene s = parse_scene(kMinimal3D, "awkward.yaml");
  s.name = R"(odd "name": with # and \ and ünïcödé)";
  s.domain.lo = {-1.0 / 3.0, -0.1, -1e-300};
  s.domain.hi = {std::nextafter(1.0, 2.0), 2.0, 3.0};
  s.domain.periodic = {true, false, true};
  s.fluid.viscosity = 0.0;
  s.fluid.gravity = {0.1, 0.2, -9.80665};
  s.particles.spacing = 1.0 / 7.0 * 1e-3;
  s.time.end = 12345.678901234567;
  // The double just above 0.01 (the smallest normal double, as before, is now refused: 5e311
  // steps to time.end).
  s.time.dt = std::nextafter(0.01, 1.0);
  s.time.dt_max = 1.7976931348623157e308;
  s.pressure.solver.ksp_type = "gmres";
  s.pressure.solver.pc_type = "none";
  s.fluid_blocks[0].velocity = {-0.0, 5e-324, 1e22};
  WallMotion fall;
  fall.type = WallMotion::Type::FreeFall;
  fall.start = 0.125;
  fall.direction = {0.0, 0.6, 0.8};
  fall.acceleration = 9.80665;
  WallMotion table;
  table.type = WallMotion::Type::Table;
  table.table = {{0.0, 0.0, 0.0, 0.0}, {0.5, 0.1, -0.2, 1e-7}};
  WallSpec tank;
  tank.type = WallSpec::Type::Tank;
  tank.min = {0.01, 0.01, 0.01};
  tank.max = {0.9, 0.9, 0.9};
  tank.layers = 7;
  tank.open_top = false;
  tank.slip = 0.65;
  tank.motion = fall;
  s.walls.push_back(tank);
  s.fluid_blocks[0].min = tank.min;  // in the tank: a block reaching into its layers is refused
  WallSpec box;
  box.type = WallSpec::Type::Box;
  box.min = {0.2, 0.2, 0.2};
  box.max = {0.3, 0.3, 0.3};
  box.slip = 1.0;
  box.motion = table;
  s.walls.push_back(box);
  WallSpec post;
  post.type = WallSpec::Type::Cylinder;
  post.centre = {0.4, 1.0 / 3.0, 0.5};
  post.radius = 0.1 + 1e-17;
  post.cylinder_axis = 1;
  post.extent = {-1e-300, 1.5};
  post.slip = 0.25;
  s.walls.push_back(post);
  s.boundary.interpolation = MarkerInterpolation::Shepard;
  s.boundary.repulsion = false;
  BodySpec girder;
  girder.name = "girder";
  girder.shape = BodySpec::Shape::Union;
  girder.parts = {{Vec3{-0.1, 0.0, -0.05}, Vec3{0.1, 0.02, 0.05}},
                  {Vec3{-0.08, -0.03, -0.05}, Vec3{-0.06, 0.0, 0.05}}};
  girder.density = 1161;
  girder.position = {0.5, 0.4, 0.3};
  girder.angle = 0.1;
  girder.axis = {0.0, 0.6, 0.8};
  girder.velocity = {0.1, 0, 0};
  girder.angular_velocity = {0, 0.2, 0};
  girder.motion = BodySpec::Motion::Planar;
  girder.slip = 0.65;
  s.bodies.push_back(girder);
  BodySpec pier;
  pier.name = "pier";
  pier.shape = BodySpec::Shape::Cylinder;
  pier.radius = 0.05;
  pier.length = 0.4;
  pier.cylinder_axis = 1;
  pier.mass = 3.5;
  pier.position = {0.7, 0.2, 0.2};
  pier.motion = BodySpec::Motion::Fixed;
  pier.layers = 2;
  s.bodies.push_back(pier);
  s.probes.push_back({"p.1", ProbeSpec::Type::Pressure, {0.1, 0.2, 0.3}, 0.0, 0.0, 0});
  s.probes.push_back({"front-x", ProbeSpec::Type::Front, {0, 0, 0}, -0.25, 0.0, 0});
  s.probes.push_back({"h_2", ProbeSpec::Type::Height, {0, 0, 0}, 0.0, 0.75, 0});
  s.probes.push_back({"u_z", ProbeSpec::Type::Velocity, {0.4, 0.5, 0.6}, 0.0, 0.0, 2});
  expect_round_trip(s);
}

TEST(SceneLoader, ShippedInputsLoad) {
  const fs::path inputs = kRoot / "inputs";
  if (!fs::is_directory(inputs)) GTEST_SKIP() << "no inputs/ directory";
  int n = 0;
  for (const auto& e : fs::directory_iterator(inputs)) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    try {
      const Scene s = load_scene(e.path());
      EXPECT_EQ(s.source_file, e.path().string());
      expect_round_trip(s);
    } catch (const InputError& err) {
      ADD_FAILURE() << err.what();
    }
  }
  EXPECT_GT(n, 0);
}

TEST(SceneLoader, LoadsFromAFileAndNamesItByItsStem) {
  const fs::path file = fs::path(::testing::TempDir()) / "sisph_config_stem_test.yaml";
  {
    std::ofstream out(file);
    out << kMinimal2D;
  }
  const Scene s = load_scene(file);
  EXPECT_EQ(s.name, "sisph_config_stem_test");
  EXPECT_EQ(s.source_file, file.string());
  fs::remove(file);
}

TEST(SceneLoader, MissingFileIsAnInputError) {
  const std::string msg = error_of([] { (void)load_scene("/nonexistent/dir/scene.yaml"); });
  EXPECT_EQ(msg, "/nonexistent/dir/scene.yaml: cannot read the scene file: no such file");
}

TEST(SceneLoader, ExplicitNameWins) {
  const Scene s = parse_scene(std::string("name: my_run\n") + kMinimal2D, "file.yaml");
  EXPECT_EQ(s.name, "my_run");
}

TEST(SceneLoader, ErrorMessagesNameFileLineAndKey) {
  EXPECT_EQ(error_of([] {
              (void)parse_scene(std::string(kMinimal2D) + "fluid:\n  density: -5\n", "s.yaml");
            }),
            "s.yaml:10: fluid.density: must be > 0, got -5");
  EXPECT_EQ(error_of([] {
              (void)parse_scene(std::string(kMinimal2D) + "particle:\n  h_factor: 1.2\n", "s.yaml");
            }),
            "s.yaml:9: particle: unknown key (did you mean 'particles'?)");
}

TEST(SceneLoader, NumberAndBooleanSpellings) {
  const Scene s = parse_scene(kMinimal2D, "s.yaml",
                              {"time.end=1e3", "particles.spacing=.5e-2", "fluid.density=+997",
                               "fluid.viscosity=-0.0", "time.dt=1E-4", "shifting.enabled=Yes",
                               "output.particles=off", "pressure.max_iterations=+20"});
  EXPECT_EQ(s.time.end, 1000.0);
  EXPECT_EQ(s.particles.spacing, 0.005);
  EXPECT_EQ(s.fluid.density, 997.0);
  EXPECT_EQ(s.fluid.viscosity, 0.0);  // -0 is >= 0
  EXPECT_EQ(s.time.dt, 1e-4);
  EXPECT_TRUE(s.shifting.enabled);
  EXPECT_FALSE(s.output.particles);
  EXPECT_EQ(s.pressure.solver.max_iterations, 20);
}

TEST(SceneLoader, TypeSpecificKeysAreAcceptedForTheirType) {
  const Scene s = parse_scene(std::string(kMinimal2D) + R"(
  walls:
    - {type: tank, min: [0.55, 0.55], max: [0.9, 0.9], layers: 2, open_top: no}
probes:
  - {name: f, type: front}
  - {name: h, type: height, x: 0.5}
)",
                              "s.yaml");
  EXPECT_EQ(s.walls[0].layers, 2);
  EXPECT_FALSE(s.walls[0].open_top);
  EXPECT_EQ(s.probes[0].origin, 0.0);  // front origin defaults to 0
  EXPECT_EQ(s.probes[1].x, 0.5);
}

TEST(SceneLoader, CylinderWalls) {
  // 2D: a disc; 3D: a pier along z by default, or along another axis, spanning its extent.
  const Scene s2 = parse_scene(std::string(kMinimal2D) + R"(
  walls:
    - {type: cylinder, centre: [0.7, 0.2], radius: 0.05, slip: 0.5}
)",
                               "s.yaml");
  ASSERT_EQ(s2.walls.size(), 1U);
  EXPECT_EQ(s2.walls[0].type, WallSpec::Type::Cylinder);
  EXPECT_EQ(s2.walls[0].centre, (Vec3{0.7, 0.2, 0}));
  EXPECT_EQ(s2.walls[0].radius, 0.05);
  EXPECT_EQ(s2.walls[0].slip, 0.5);
  const Scene s3 = parse_scene(std::string(kMinimal3D) + R"(
  walls:
    - {type: cylinder, centre: [0.7, 1.0, 0], radius: 0.1, extent: [0, 2.5]}
    - {type: cylinder, centre: [0.5, 1.0, 1.0], radius: 0.2, axis: x, extent: [0.1, 0.9],
       motion: {type: velocity, velocity: [0, 0.1, 0]}}
)",
                               "s.yaml");
  ASSERT_EQ(s3.walls.size(), 2U);
  EXPECT_EQ(s3.walls[0].cylinder_axis, 2);
  EXPECT_EQ(s3.walls[0].extent, (std::array<double, 2>{0, 2.5}));
  EXPECT_EQ(s3.walls[1].cylinder_axis, 0);
  EXPECT_EQ(s3.walls[1].extent, (std::array<double, 2>{0.1, 0.9}));
  EXPECT_EQ(s3.walls[1].motion.type, WallMotion::Type::Velocity);
  expect_round_trip(s2);
  expect_round_trip(s3);
  // The centre is a point on the axis, within the extent.
  EXPECT_EQ(error_of([] {
              (void)parse_scene(std::string(kMinimal3D) + R"(
  walls:
    - {type: cylinder, centre: [0.7, 1.0, 2.8], radius: 0.1, extent: [0, 2.5]}
)",
                                "s.yaml");
            }),
            "s.yaml:11: geometry.walls.0.centre: z = 2.8 lies outside the cylinder's extent [0, "
            "2.5] (the centre is a point on its axis)");
  // The radius is checked against the spacing as overridden.
  EXPECT_NE(error_of([] {
              (void)parse_scene(std::string(kMinimal2D) + R"(
  walls:
    - {type: cylinder, centre: [0.7, 0.2], radius: 0.05}
)",
                                "s.yaml", {"particles.spacing=0.06"});
            }).find("at least the particle spacing 0.06"),
            std::string::npos);
}

TEST(SceneLoader, FixedBodyNeedsNoDensityOrMass) {
  // A pier: motion fixed, neither density nor mass; its mass properties take the fluid's density.
  const std::string bodies = R"(
bodies:
  - {name: pier, shape: {type: box, size: [0.1, 0.3]}, position: [0.7, 0.15], motion: fixed}
  - {name: heavy, shape: {type: box, size: [0.1, 0.1]}, position: [0.7, 0.6], motion: fixed,
     mass: 4}
)";
  const Scene s = parse_scene(std::string(kMinimal2D) + bodies, "s.yaml", {"fluid.density=998"});
  ASSERT_EQ(s.bodies.size(), 2U);
  EXPECT_EQ(s.bodies[0].motion, BodySpec::Motion::Fixed);
  EXPECT_EQ(s.bodies[0].density, 998.0);
  EXPECT_EQ(s.bodies[0].mass, 0.0);
  // One that is given keeps it.
  EXPECT_EQ(s.bodies[1].density, 0.0);
  EXPECT_EQ(s.bodies[1].mass, 4.0);
  expect_round_trip(s);
  // A free body (the default motion) still needs one.
  EXPECT_EQ(error_of([] {
              (void)parse_scene(std::string(kMinimal2D) + R"(
bodies:
  - {name: box, shape: {type: box, size: [0.1, 0.1]}, position: [0.7, 0.6]}
)",
                                "s.yaml");
            }),
            "s.yaml:11: bodies.0: body 'box' needs a density or a mass (a 'fixed' body does not)");
}

// ---------------------------------------------------------------------------------------------
// --set overrides

TEST(SceneOverrides, Scalars) {
  const Scene s = parse_scene(kMinimal2D, "s.yaml",
                              {"particles.spacing=0.02", "time.end=0.5", "pressure.ksp_type=bcgs",
                               "shifting.enabled=true", "name=renamed"});
  EXPECT_EQ(s.particles.spacing, 0.02);
  EXPECT_EQ(s.time.end, 0.5);
  EXPECT_EQ(s.pressure.solver.ksp_type, "bcgs");
  EXPECT_TRUE(s.shifting.enabled);  // the section did not exist in the file
  EXPECT_EQ(s.name, "renamed");
}

TEST(SceneOverrides, VectorsAndTheirComponents) {
  const Scene s =
      parse_scene(kMinimal2D, "s.yaml",
                  {"domain.max=[2, 3]", "domain.min.1=-1", "domain.periodic=[true, false]"});
  EXPECT_EQ(s.domain.hi, (Vec3{2, 3, 0}));
  EXPECT_EQ(s.domain.lo, (Vec3{0, -1, 0}));
  EXPECT_EQ(s.domain.periodic, (std::array<bool, 3>{true, false, false}));
}

TEST(SceneOverrides, ListElements) {
  const Scene s = parse_scene(
      kMinimal2D, "s.yaml",
      {"geometry.fluid.0.max=[0.25, 0.75]", "geometry.fluid.1={min: [0.5, 0.5], max: [1, 1]}",
       "geometry.fluid.1.velocity=[1, 0]", "probes.0={name: p, type: pressure, at: [0.5, 0.5]}"});
  ASSERT_EQ(s.fluid_blocks.size(), 2U);
  EXPECT_EQ(s.fluid_blocks[0].max, (Vec3{0.25, 0.75, 0}));
  EXPECT_EQ(s.fluid_blocks[1].min, (Vec3{0.5, 0.5, 0}));
  EXPECT_EQ(s.fluid_blocks[1].velocity, (Vec3{1, 0, 0}));
  ASSERT_EQ(s.probes.size(), 1U);
  EXPECT_EQ(s.probes[0].at, (Vec3{0.5, 0.5, 0}));
}

TEST(SceneOverrides, SwitchFixedTimeStepOnAndOff) {
  EXPECT_EQ(parse_scene(kMinimal2D, "s.yaml").time.dt, 0.0);
  const Scene on = parse_scene(kMinimal2D, "s.yaml", {"time.dt=1e-4"});
  EXPECT_EQ(on.time.dt, 1e-4);
  const Scene off = parse_scene(scene_to_yaml(on), "s.yaml", {"time.dt=~"});
  EXPECT_EQ(off.time.dt, 0.0);
  const Scene empty = parse_scene(scene_to_yaml(on), "s.yaml", {"time.dt="});
  EXPECT_EQ(empty.time.dt, 0.0);
}

TEST(SceneOverrides, LaterOverridesWin) {
  const Scene s = parse_scene(kMinimal2D, "s.yaml", {"time.end=2", "time.end=3"});
  EXPECT_EQ(s.time.end, 3.0);
}

TEST(SceneOverrides, OverrideReplacesAValueOfTheWrongShape) {
  // The file's `fluid` is a scalar; the override states what the section holds.
  const Scene s =
      parse_scene(std::string(kMinimal2D) + "fluid: 5\n", "s.yaml", {"fluid={density: 997}"});
  EXPECT_EQ(s.fluid.density, 997.0);
}

TEST(SceneOverrides, UnknownKeysNameTheOverride) {
  EXPECT_EQ(error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"particles.spcing=0.02"}); }),
            "--set particles.spcing=0.02: particles.spcing: unknown key (did you mean 'spacing'?)");
  EXPECT_EQ(
      error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"geometry.fluid.0.maxx=[1, 1]"}); }),
      "--set geometry.fluid.0.maxx=[1, 1]: geometry.fluid.0.maxx: unknown key (did you mean "
      "'max'?)");
  EXPECT_EQ(
      error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"geometry.fluid.first=1"}); }),
      "--set geometry.fluid.first=1: geometry.fluid.first: expected a list index (0, 1, ...), "
      "got 'first'");
  EXPECT_EQ(error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"time.end.x=1"}); }),
            "--set time.end.x=1: time.end: is a single value, it has no entry 'x'");
  EXPECT_EQ(error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"time..end=1"}); }),
            "--set time..end=1: 'time..end' is not a valid key (empty part)");
  EXPECT_EQ(error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"=1"}); }),
            "--set =1: expected KEY=VALUE, the KEY is empty");
}

TEST(SceneOverrides, BadValuesNameTheOverride) {
  EXPECT_EQ(error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"time.end=abc"}); }),
            "--set time.end=abc: time.end: expected a number, got 'abc'");
  EXPECT_EQ(error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"domain.max=[1, x]"}); }),
            "--set domain.max=[1, x]: domain.max.1: expected a number, got 'x'");
  EXPECT_EQ(
      error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"geometry.fluid.1={min: [0, 0]}"}); }),
      "--set geometry.fluid.1={min: [0, 0]}: geometry.fluid.1.max: required key missing");
  const std::string syntax =
      error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"domain.max=[1, 2"}); });
  EXPECT_EQ(syntax.rfind("--set domain.max=[1, 2: the value '[1, 2' is not valid YAML: ", 0), 0U)
      << syntax;
  EXPECT_EQ(
      error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"geometry.fluid.2={}"}); }),
      "--set geometry.fluid.2={}: geometry.fluid.2: index 2 is past the end of geometry.fluid, "
      "which has 1 entry (index 1 appends one)");
}

TEST(SceneOverrides, AnOverrideOfPartOfAValueIsNamedWithTheFileLine) {
  EXPECT_EQ(error_of([] { (void)parse_scene(kMinimal2D, "s.yaml", {"domain.max.2=5"}); }),
            "s.yaml:3: domain.max: expected 2 numbers [x, y] (dimension 2), got 3 (after --set "
            "domain.max.2=5)");
}

TEST(SceneOverrides, FileErrorsStillPointIntoTheFile) {
  // An override elsewhere does not take over the blame for the file's own mistakes.
  EXPECT_EQ(error_of([] {
              (void)parse_scene(std::string(kMinimal2D) + "fluid:\n  density: 0\n", "s.yaml",
                                {"fluid.viscosity=0"});
            }),
            "s.yaml:10: fluid.density: must be > 0, got 0");
}

}  // namespace
}  // namespace sisph
