// The scene's contact block (materials, pairs, the contact stage's parameters), the `material` of
// bodies and walls, and sphere bodies: values, defaults, round trips, --set and the messages the
// malformed corpus cannot express.
#include <gtest/gtest.h>

#include <string>

#include "scene_compare.hpp"
#include "sisph/config/scene_keys.hpp"
#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"

namespace sisph {
namespace {

const char* const kBase2D = R"(
dimension: 2
domain: {min: [-0.2, -0.2], max: [1.2, 1.2]}
particles: {spacing: 0.02}
time: {end: 1.0}
)";

const char* const kFluid = R"(
geometry:
  fluid:
    - {min: [0, 0], max: [0.5, 0.5]}
  walls:
    - {type: tank, min: [0, 0], max: [1, 1], material: concrete}
    - {type: box, min: [0.6, 0], max: [0.7, 0.1]}
    - {type: cylinder, centre: [0.9, 0.2], radius: 0.05, material: pla}
bodies:
  - name: girder
    material: pla
    shape: {type: box, size: [0.2, 0.05]}
    density: 1240
    position: [0.3, 0.7]
  - name: ball
    shape: {type: sphere, radius: 0.05}
    density: 500
    position: [0.7, 0.7]
)";

const char* const kContact = R"(
contact:
  materials:
    - {name: pla, youngs_modulus: 5.0e9, poisson_ratio: 0.28}
    - {name: concrete, youngs_modulus: 3.0e10, poisson_ratio: 0.2}
  pairs:
    - {materials: [pla, concrete], friction: 0.05, restitution: 0.8}
    - {materials: [pla, pla]}
  default_material: concrete
  friction: 0.3
  restitution: 0.9
  probe_spacing: 0.005
  edge_radius: 0.002
  substep_fraction: 0.2
  penetration_limit: 0.25
)";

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

TEST(SceneContact, FullBlockHasEveryValueItGives) {
  const Scene s = parse_scene(std::string(kBase2D) + kContact + kFluid, "c.yaml");
  const ContactSpec& c = s.contact;
  EXPECT_TRUE(c.enabled);
  ASSERT_EQ(c.materials.size(), 2U);
  EXPECT_EQ(c.materials[0].name, "pla");
  EXPECT_EQ(c.materials[0].youngs_modulus, 5.0e9);
  EXPECT_EQ(c.materials[0].poisson_ratio, 0.28);
  EXPECT_EQ(c.materials[1].name, "concrete");
  EXPECT_EQ(c.materials[1].youngs_modulus, 3.0e10);
  EXPECT_EQ(c.materials[1].poisson_ratio, 0.2);
  ASSERT_EQ(c.pairs.size(), 2U);
  EXPECT_EQ(c.pairs[0].materials, (std::array<std::string, 2>{"pla", "concrete"}));
  EXPECT_EQ(c.pairs[0].friction, 0.05);
  EXPECT_EQ(c.pairs[0].restitution, 0.8);
  // A pair without friction or restitution takes the block's.
  EXPECT_EQ(c.pairs[1].materials, (std::array<std::string, 2>{"pla", "pla"}));
  EXPECT_EQ(c.pairs[1].friction, 0.3);
  EXPECT_EQ(c.pairs[1].restitution, 0.9);
  EXPECT_EQ(c.default_material, "concrete");
  EXPECT_EQ(c.friction, 0.3);
  EXPECT_EQ(c.restitution, 0.9);
  EXPECT_EQ(c.probe_spacing, 0.005);
  EXPECT_EQ(c.edge_radius, 0.002);
  EXPECT_EQ(c.substep_fraction, 0.2);
  EXPECT_EQ(c.penetration_limit, 0.25);
  ASSERT_EQ(s.walls.size(), 3U);
  EXPECT_EQ(s.walls[0].material, "concrete");
  EXPECT_EQ(s.walls[1].material, "");
  EXPECT_EQ(s.walls[2].material, "pla");
  ASSERT_EQ(s.bodies.size(), 2U);
  EXPECT_EQ(s.bodies[0].material, "pla");
  EXPECT_EQ(s.bodies[1].material, "");
  expect_round_trip(s);
}

TEST(SceneContact, DefaultsAreTheStructsAndTheFirstMaterial) {
  const Scene s = parse_scene(std::string(kBase2D) + R"(
contact:
  materials:
    - {name: steel, youngs_modulus: 2.1e11, poisson_ratio: 0.3}
    - {name: pla, youngs_modulus: 5.0e9, poisson_ratio: 0.28}
geometry:
  fluid:
    - {min: [0, 0], max: [0.5, 0.5]}
)",
                              "c.yaml");
  const ContactSpec def;
  const ContactSpec& c = s.contact;
  EXPECT_TRUE(c.enabled);
  EXPECT_TRUE(c.pairs.empty());
  EXPECT_EQ(c.default_material, "steel");
  EXPECT_EQ(c.friction, def.friction);
  EXPECT_EQ(c.restitution, def.restitution);
  EXPECT_EQ(c.probe_spacing, def.probe_spacing);
  EXPECT_EQ(c.edge_radius, def.edge_radius);
  EXPECT_EQ(c.substep_fraction, def.substep_fraction);
  EXPECT_EQ(c.penetration_limit, def.penetration_limit);
  const std::string text = scene_to_yaml(s);
  EXPECT_NE(text.find("contact:\n  materials:\n    - name: \"steel\"\n      youngs_modulus: "
                      "2.1e+11\n      poisson_ratio: 0.3\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  pairs: []\n  default_material: \"steel\"\n  friction: 0\n"),
            std::string::npos)
      << text;
  expect_round_trip(s);
}

TEST(SceneContact, AbsentBlockIsDisabledAndNotWritten) {
  Scene s = parse_scene(std::string(kBase2D) + R"(
geometry:
  fluid:
    - {min: [0, 0], max: [0.5, 0.5]}
)",
                        "c.yaml");
  EXPECT_FALSE(s.contact.enabled);
  EXPECT_TRUE(s.contact.materials.empty());
  EXPECT_TRUE(s.contact.default_material.empty());
  const std::string text = scene_to_yaml(s);
  EXPECT_EQ(text.find("contact"), std::string::npos) << text;
  EXPECT_EQ(text.find("material"), std::string::npos) << text;
}

TEST(SceneContact, SphereBodies) {
  const Scene s2 = parse_scene(std::string(kBase2D) + R"(
geometry:
  fluid:
    - {min: [0, 0], max: [0.5, 0.5]}
bodies:
  - {name: disc, shape: {type: sphere, radius: 0.04}, mass: 2.5, position: [0.8, 0.8]}
)",
                               "c.yaml");
  ASSERT_EQ(s2.bodies.size(), 1U);
  EXPECT_EQ(s2.bodies[0].shape, BodySpec::Shape::Sphere);
  EXPECT_EQ(s2.bodies[0].radius, 0.04);
  EXPECT_EQ(s2.bodies[0].mass, 2.5);
  EXPECT_NE(scene_to_yaml(s2).find("    shape:\n      type: sphere\n      radius: 0.04\n"),
            std::string::npos);
  expect_round_trip(s2);
  const Scene s3 = parse_scene(R"(
dimension: 3
domain: {min: [0, 0, 0], max: [1, 1, 1]}
particles: {spacing: 0.05}
time: {end: 1.0}
geometry:
  fluid:
    - {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}
bodies:
  - {name: ball, shape: {type: sphere, radius: 0.1}, density: 700, position: [0.7, 0.7, 0.7]}
)",
                               "c.yaml");
  EXPECT_EQ(s3.bodies[0].shape, BodySpec::Shape::Sphere);
  EXPECT_EQ(s3.bodies[0].radius, 0.1);
  expect_round_trip(s3);
}

TEST(SceneContact, Overrides) {
  const std::string text = std::string(kBase2D) + kContact + kFluid;
  const Scene s = parse_scene(text, "c.yaml",
                              {"contact.friction=0.1", "contact.pairs.0.materials.1=pla",
                               "contact.pairs.1.materials=[concrete, concrete]",
                               "bodies.1.material=concrete", "geometry.walls.1.material=pla",
                               "contact.materials.2={name: glass, youngs_modulus: 7e10, "
                               "poisson_ratio: 0.22}",
                               "contact.default_material=glass"});
  EXPECT_EQ(s.contact.friction, 0.1);
  EXPECT_EQ(s.contact.pairs[0].materials, (std::array<std::string, 2>{"pla", "pla"}));
  EXPECT_EQ(s.contact.pairs[1].friction, 0.1);  // the overridden default of pairs without one
  EXPECT_EQ(s.bodies[1].material, "concrete");
  EXPECT_EQ(s.walls[1].material, "pla");
  ASSERT_EQ(s.contact.materials.size(), 3U);
  EXPECT_EQ(s.contact.default_material, "glass");
  EXPECT_EQ(error_of([&] { (void)parse_scene(text, "c.yaml", {"contact.frction=0.1"}); }),
            "--set contact.frction=0.1: contact.frction: unknown key (did you mean 'friction'?)");
  EXPECT_EQ(error_of([&] { (void)parse_scene(text, "c.yaml", {"bodies.0.material=glass"}); }),
            "--set bodies.0.material=glass: bodies.0.material: unknown contact material 'glass' "
            "(expected one of: pla, concrete)");
}

TEST(SceneContact, MaterialErrorsNameTheKeyAndLine) {
  // Line 11 of kBase2D + kFluid is the first wall's `material`.
  const std::string no_contact = std::string(kBase2D) + kFluid;
  EXPECT_EQ(error_of([&] { (void)parse_scene(no_contact, "c.yaml"); }),
            "c.yaml:11: geometry.walls.0.material: contact is not enabled: a material needs a "
            "'contact' block listing it");
  EXPECT_EQ(error_of([&] {
              (void)parse_scene(std::string(kBase2D) + kContact + kFluid, "c.yaml",
                                {"contact.materials=[{name: pla, youngs_modulus: 1e9, "
                                 "poisson_ratio: 0.3}]",
                                 "contact.pairs=[]", "contact.default_material=pla"});
            }),
            "c.yaml:26: geometry.walls.0.material: unknown contact material 'concrete' (expected "
            "one of: pla)");
}

TEST(SceneContact, KeyTableHasTheDefaults) {
  std::map<std::string, SceneKey> table;
  for (const auto& k : scene_keys()) table.emplace(k.path, k);
  EXPECT_EQ(table.at("contact.friction").value, "0");
  EXPECT_EQ(table.at("contact.restitution").value, "1");
  EXPECT_EQ(table.at("contact.substep_fraction").value, "0.1");
  EXPECT_EQ(table.at("contact.penetration_limit").value, "0.5");
  EXPECT_EQ(table.at("contact.materials").def, SceneKey::Default::Required);
  EXPECT_EQ(table.at("contact.default_material").def, SceneKey::Default::Described);
  EXPECT_EQ(table.at("bodies.#.material").def, SceneKey::Default::Described);
  EXPECT_EQ(table.at("geometry.walls.#.material").def, SceneKey::Default::Described);
}

}  // namespace
}  // namespace sisph
