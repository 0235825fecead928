#include "keys.hpp"

#include <array>

#include "choices.hpp"
#include "text.hpp"

namespace sisph::config {
namespace {

constexpr auto kNone = SceneKey::Default::None;
constexpr auto kRequired = SceneKey::Default::Required;
constexpr auto kValue = SceneKey::Default::Value;
constexpr auto kDescribed = SceneKey::Default::Described;
constexpr auto kScalar = Shape::Scalar;
constexpr auto kVector = Shape::Vector;
constexpr auto kMap = Shape::Map;
constexpr auto kList = Shape::List;

// A section key's writer and a list entry key's default (KeyEntry::write, entry_default).
#define W(expr) [](const Scene& s) { return expr; }
#define D(expr) [] { return expr; }

const auto kKeys = std::to_array<KeyEntry>({
    {"", kMap},
    {"name", kScalar, kDescribed, W(quote(s.name))},
    {"dimension", kScalar, kRequired, W(std::to_string(s.dimension))},
    {"domain", kMap, kRequired},
    {"domain.min", kVector, kRequired, W(vec(s.domain.lo, s.dimension))},
    {"domain.max", kVector, kRequired, W(vec(s.domain.hi, s.dimension))},
    {"domain.periodic", kVector, kDescribed, W(bools(s.domain.periodic, s.dimension))},
    {"domain.imbalance_tolerance", kScalar, kValue, W(fmt(s.domain.imbalance_tolerance))},
    {"domain.outflow", kScalar, kValue, W(std::string(name_of(kOutflows, s.domain.outflow)))},
    {"fluid", kMap},
    {"fluid.density", kScalar, kValue, W(fmt(s.fluid.density))},
    {"fluid.viscosity", kScalar, kValue, W(fmt(s.fluid.viscosity))},
    {"fluid.gravity", kVector, kDescribed, W(vec(s.fluid.gravity, s.dimension))},
    {"fluid.turbulence", kScalar, kValue, W(std::string(name_of(kTurbulence, s.fluid.turbulence)))},
    {"fluid.smagorinsky_coefficient", kScalar, kValue, W(fmt(s.fluid.smagorinsky_coefficient))},
    {"particles", kMap, kRequired},
    {"particles.spacing", kScalar, kRequired, W(fmt(s.particles.spacing))},
    {"particles.h_factor", kScalar, kValue, W(fmt(s.particles.h_factor))},
    {"particles.kernel", kScalar, kValue, W(std::string(name_of(kKernels, s.particles.kernel)))},
    {"time", kMap, kRequired},
    {"time.end", kScalar, kRequired, W(fmt(s.time.end))},
    // An adaptive step (dt = 0) is written as a comment: `dt` is then absent.
    {"time.dt", kScalar, kDescribed,
     W(s.time.dt > 0.0 ? fmt(s.time.dt) : std::string("# dt absent: adaptive time step"))},
    {"time.cfl", kScalar, kValue, W(fmt(s.time.cfl))},
    {"time.dt_max", kScalar, kValue, W(fmt(s.time.dt_max))},
    {"time.dt_min", kScalar, kValue, W(fmt(s.time.dt_min))},
    {"pressure", kMap},
    {"pressure.alpha", kScalar, kValue, W(fmt(s.pressure.alpha))},
    {"pressure.free_surface_threshold", kScalar, kValue, W(fmt(s.pressure.free_surface_threshold))},
    {"pressure.free_surface_divergence", kScalar, kValue,
     W(fmt(s.pressure.free_surface_divergence))},
    {"pressure.no_tension", kScalar, kValue, W(std::string(yes_no(s.pressure.no_tension)))},
    {"pressure.gradient_correction", kScalar, kValue,
     W(std::string(yes_no(s.pressure.gradient_correction)))},
    {"pressure.rtol", kScalar, kValue, W(fmt(s.pressure.solver.rtol))},
    {"pressure.atol", kScalar, kValue, W(fmt(s.pressure.solver.atol))},
    {"pressure.max_iterations", kScalar, kValue,
     W(std::to_string(s.pressure.solver.max_iterations))},
    // `default` is stored as an empty ksp_type.
    {"pressure.ksp_type", kScalar, kValue,
     W(std::string(name_of(kKspTypes, std::string_view(s.pressure.solver.ksp_type))))},
    {"pressure.pc_type", kScalar, kValue, W(s.pressure.solver.pc_type)},
    {"pressure.amg_reuse_steps", kScalar, kValue,
     W(std::to_string(s.pressure.solver.amg_reuse_steps))},
    {"pressure.smoother", kScalar, kValue, W(s.pressure.solver.smoother)},
    {"shifting", kMap},
    {"shifting.enabled", kScalar, kValue, W(std::string(yes_no(s.shifting.enabled)))},
    {"shifting.scaling", kScalar, kValue,
     W(std::string(name_of(kShiftScalings, s.shifting.scaling)))},
    // Its default depends on the scaling.
    {"shifting.coefficient", kScalar, kDescribed, W(fmt(s.shifting.coefficient))},
    {"boundary", kMap},
    {"boundary.interpolation", kScalar, kValue,
     W(std::string(name_of(kInterpolations, s.boundary.interpolation)))},
    {"boundary.repulsion", kScalar, kValue, W(std::string(yes_no(s.boundary.repulsion)))},
    {"coupling", kMap},
    {"coupling.tolerance", kScalar, kValue, W(fmt(s.coupling.tolerance))},
    {"coupling.max_iterations", kScalar, kValue, W(std::to_string(s.coupling.max_iterations))},
    // Written by hand (write_contact), and only when enabled: a scene without the block echoes
    // none.
    {"contact", kMap, kNone, nullptr, nullptr, write_contact},
    {"contact.materials", kList, kRequired},
    {"contact.materials.#", kMap},
    {"contact.materials.#.name", kScalar, kRequired},
    {"contact.materials.#.youngs_modulus", kScalar, kRequired},
    {"contact.materials.#.poisson_ratio", kScalar, kRequired},
    {"contact.pairs", kList},
    {"contact.pairs.#", kMap},
    {"contact.pairs.#.materials", kVector, kRequired},
    // contact.friction and contact.restitution.
    {"contact.pairs.#.friction", kScalar, kDescribed},
    {"contact.pairs.#.restitution", kScalar, kDescribed},
    // The first material listed.
    {"contact.default_material", kScalar, kDescribed, W(quote(s.contact.default_material))},
    {"contact.friction", kScalar, kValue, W(fmt(s.contact.friction))},
    {"contact.restitution", kScalar, kValue, W(fmt(s.contact.restitution))},
    {"contact.probe_spacing", kScalar, kValue, W(fmt(s.contact.probe_spacing))},
    {"contact.edge_radius", kScalar, kValue, W(fmt(s.contact.edge_radius))},
    {"contact.substep_fraction", kScalar, kValue, W(fmt(s.contact.substep_fraction))},
    {"contact.penetration_limit", kScalar, kValue, W(fmt(s.contact.penetration_limit))},
    {"contact.gap_width", kScalar, kValue, W(fmt(s.contact.gap_width))},
    {"output", kMap},
    {"output.interval", kScalar, kValue, W(fmt(s.output.interval))},
    {"output.particles", kScalar, kValue, W(std::string(yes_no(s.output.particles)))},
    {"output.progress_interval", kScalar, kValue, W(fmt(s.output.progress_interval))},
    {"output.checkpoint_interval", kScalar, kValue, W(fmt(s.output.checkpoint_interval))},
    {"geometry", kMap, kRequired, nullptr, nullptr, write_geometry},
    {"geometry.fluid", kList, kRequired},
    {"geometry.fluid.#", kMap},
    {"geometry.fluid.#.min", kVector, kRequired},
    {"geometry.fluid.#.max", kVector, kRequired},
    {"geometry.fluid.#.velocity", kVector, kDescribed},
    {"geometry.walls", kList},
    {"geometry.walls.#", kMap},
    {"geometry.walls.#.type", kScalar, kRequired},
    {"geometry.walls.#.min", kVector, kRequired},
    {"geometry.walls.#.max", kVector, kRequired},
    {"geometry.walls.#.layers", kScalar, kValue, nullptr, D(std::to_string(WallSpec{}.layers))},
    {"geometry.walls.#.open_top", kScalar, kValue, nullptr,
     D(std::string(yes_no(WallSpec{}.open_top)))},
    {"geometry.walls.#.centre", kVector, kRequired},
    {"geometry.walls.#.radius", kScalar, kRequired},
    {"geometry.walls.#.axis", kScalar, kValue, nullptr,
     D(std::string(name_of(kComponents, WallSpec{}.cylinder_axis)))},
    {"geometry.walls.#.extent", kVector, kRequired},
    {"geometry.walls.#.slip", kScalar, kValue, nullptr, D(fmt(WallSpec{}.slip))},
    // contact.default_material.
    {"geometry.walls.#.material", kScalar, kDescribed},
    {"geometry.walls.#.motion", kMap, kValue, nullptr,
     D(std::string(name_of(kMotionTypes, WallMotion{}.type)))},
    {"geometry.walls.#.motion.type", kScalar, kRequired},
    {"geometry.walls.#.motion.velocity", kVector, kRequired},
    {"geometry.walls.#.motion.table", kList, kRequired},
    {"geometry.walls.#.motion.table.#", kVector},
    {"geometry.walls.#.motion.start", kScalar, kValue, nullptr, D(fmt(WallMotion{}.start))},
    // Against gravity, and |g|.
    {"geometry.walls.#.motion.direction", kVector, kDescribed},
    {"geometry.walls.#.motion.acceleration", kScalar, kDescribed},
    {"bodies", kList, kNone, nullptr, nullptr, write_bodies},
    {"bodies.#", kMap},
    {"bodies.#.name", kScalar, kRequired},
    {"bodies.#.shape", kMap, kRequired},
    {"bodies.#.shape.type", kScalar, kRequired},
    {"bodies.#.shape.size", kVector, kRequired},
    {"bodies.#.shape.radius", kScalar, kRequired},
    {"bodies.#.shape.length", kScalar, kRequired},
    {"bodies.#.shape.axis", kScalar, kValue, nullptr,
     D(std::string(name_of(kComponents, BodySpec{}.cylinder_axis)))},
    {"bodies.#.shape.parts", kList, kRequired},
    {"bodies.#.shape.parts.#", kMap},
    {"bodies.#.shape.parts.#.min", kVector, kRequired},
    {"bodies.#.shape.parts.#.max", kVector, kRequired},
    // Exactly one of density and mass.
    {"bodies.#.density", kScalar},
    {"bodies.#.mass", kScalar},
    {"bodies.#.position", kVector, kRequired},
    {"bodies.#.angle", kScalar, kValue, nullptr, D(fmt(BodySpec{}.angle))},
    {"bodies.#.axis", kVector, kValue, nullptr, D(vec(BodySpec{}.axis, 3))},
    {"bodies.#.velocity", kVector, kDescribed},
    {"bodies.#.angular_velocity", kVector, kDescribed},
    {"bodies.#.motion", kScalar, kValue, nullptr,
     D(std::string(name_of(kBodyMotions, BodySpec{}.motion)))},
    {"bodies.#.layers", kScalar, kValue, nullptr, D(std::to_string(BodySpec{}.layers))},
    {"bodies.#.slip", kScalar, kValue, nullptr, D(fmt(BodySpec{}.slip))},
    // contact.default_material.
    {"bodies.#.material", kScalar, kDescribed},
    {"probes", kList, kNone, nullptr, nullptr, write_probes},
    {"probes.#", kMap},
    {"probes.#.name", kScalar, kRequired},
    {"probes.#.type", kScalar, kRequired},
    {"probes.#.at", kVector, kRequired},
    {"probes.#.origin", kScalar, kValue, nullptr, D(fmt(ProbeSpec{}.origin))},
    {"probes.#.x", kScalar, kRequired},
    {"probes.#.component", kScalar, kRequired},
});

#undef W
#undef D

}  // namespace

std::span<const KeyEntry> keys() { return kKeys; }

std::optional<Shape> shape_of(std::string_view pattern) {
  for (const auto& e : kKeys)
    if (e.path == pattern) return e.shape;
  // Vector components are not listed one by one.
  if (last_of(pattern) == "#" && pattern != "#") {
    const auto parent = shape_of(parent_of(pattern));
    if (parent == Shape::Vector) return Shape::Scalar;
  }
  return std::nullopt;
}

std::vector<std::string_view> keys_of(std::string_view pattern) {
  std::vector<std::string_view> out;
  for (const auto& e : kKeys)
    if (!e.path.empty() && parent_of(e.path) == pattern && last_of(e.path) != "#")
      out.push_back(last_of(e.path));
  return out;
}

}  // namespace sisph::config

namespace sisph {

std::vector<SceneKey> scene_keys() {
  const Scene defaults;
  std::vector<SceneKey> out;
  for (const auto& e : config::keys()) {
    SceneKey k{std::string(e.path), e.def, {}};
    if (e.def == SceneKey::Default::Value)
      k.value = e.entry_default != nullptr ? e.entry_default() : e.write(defaults);
    out.push_back(std::move(k));
  }
  return out;
}

}  // namespace sisph
