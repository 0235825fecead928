#pragma once
/// How a wall's virtual marker interpolates the fluid around it (boundary/virtual_markers.hpp):
/// first-order consistent (MLS) weights, Shepard where near singular, or Shepard weights only.

namespace sisph {

enum class MarkerInterpolation { Linear, Shepard };

}  // namespace sisph
