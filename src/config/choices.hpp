#pragma once
// The names of every enumerated scene value: one table per enum serves both reading and writing.
// Private to src/config.
#include <array>
#include <string_view>

#include "sisph/scene/scene.hpp"

namespace sisph::config {

template <class E>
struct Choice {
  std::string_view name;
  E value;
};

inline constexpr auto kKernels = std::to_array<Choice<KernelType>>({
    {"wendland_c2", KernelType::WendlandC2},
    {"cubic_spline", KernelType::CubicSpline},
});
inline constexpr auto kTurbulence = std::to_array<Choice<Turbulence>>({
    {"none", Turbulence::None},
    {"smagorinsky", Turbulence::Smagorinsky},
});
// `default` is stored as an empty ksp_type: the PPE picks cg or bcgs from the matrix's symmetry.
inline constexpr auto kOutflows = std::to_array<Choice<DomainParams::Outflow>>({
    {"remove", DomainParams::Outflow::Remove},
    {"stop", DomainParams::Outflow::Stop},
});
inline constexpr auto kKspTypes = std::to_array<Choice<std::string_view>>({
    {"default", ""},
    {"cg", "cg"},
    {"bcgs", "bcgs"},
    {"gmres", "gmres"},
});
inline constexpr auto kSmoothers = std::to_array<Choice<std::string_view>>({
    {"symmetric", "symmetric"},
    {"forward_backward", "forward_backward"},
});
inline constexpr auto kPcTypes = std::to_array<Choice<std::string_view>>({
    {"hypre", "hypre"},
    {"gamg", "gamg"},
    {"jacobi", "jacobi"},
    {"none", "none"},
});
inline constexpr auto kWallTypes = std::to_array<Choice<WallSpec::Type>>({
    {"box", WallSpec::Type::Box},
    {"tank", WallSpec::Type::Tank},
    {"cylinder", WallSpec::Type::Cylinder},
});
inline constexpr auto kMotionTypes = std::to_array<Choice<WallMotion::Type>>({
    {"fixed", WallMotion::Type::Fixed},
    {"velocity", WallMotion::Type::Velocity},
    {"table", WallMotion::Type::Table},
    {"free_fall", WallMotion::Type::FreeFall},
});
inline constexpr auto kShiftScalings = std::to_array<Choice<ShiftingParams::Scaling>>({
    {"fixed", ShiftingParams::Scaling::Fixed},
    {"velocity", ShiftingParams::Scaling::Velocity},
});
inline constexpr auto kInterpolations = std::to_array<Choice<MarkerInterpolation>>({
    {"linear", MarkerInterpolation::Linear},
    {"shepard", MarkerInterpolation::Shepard},
});
inline constexpr auto kBodyShapes = std::to_array<Choice<BodySpec::Shape>>({
    {"box", BodySpec::Shape::Box},
    {"cylinder", BodySpec::Shape::Cylinder},
    {"union", BodySpec::Shape::Union},
    {"sphere", BodySpec::Shape::Sphere},
});
inline constexpr auto kBodyMotions = std::to_array<Choice<BodySpec::Motion>>({
    {"free", BodySpec::Motion::Free},
    {"fixed", BodySpec::Motion::Fixed},
    {"planar", BodySpec::Motion::Planar},
});
inline constexpr auto kProbeTypes = std::to_array<Choice<ProbeSpec::Type>>({
    {"pressure", ProbeSpec::Type::Pressure},
    {"front", ProbeSpec::Type::Front},
    {"height", ProbeSpec::Type::Height},
    {"velocity", ProbeSpec::Type::Velocity},
});
inline constexpr auto kComponents = std::to_array<Choice<int>>({
    {"x", 0},
    {"y", 1},
    {"z", 2},
});

template <class E, std::size_t N>
std::string_view name_of(const std::array<Choice<E>, N>& table, const E& value) {
  for (const auto& c : table)
    if (c.value == value) return c.name;
  return "?";
}

}  // namespace sisph::config
