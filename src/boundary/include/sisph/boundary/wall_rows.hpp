#pragma once
/// The PPE rows of wall particles (made by boundary/wall_pressure.hpp): for each owned particle w
/// that is a wall unknown (scale_w > 0),
///   scale_w (p_w - sum_j a_wj p_j) = scale_w rhs_w
/// over fluid particles j (CSR over the owned particles; the a_wj sum to 1).
#include <cstdint>
#include <vector>

namespace sisph {

struct WallRows {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> fluid;
  std::vector<double> weight;
  std::vector<double> scale;  ///< per owned particle; 0 = not a wall unknown
  std::vector<double> rhs;    ///< per owned particle
  [[nodiscard]] bool unknown(std::size_t i) const { return scale[i] > 0.0; }
};

}  // namespace sisph
