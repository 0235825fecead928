#pragma once
#include <array>

namespace sisph {

struct DomainParams {
  /// Domain box [m]; a particle outside a non-periodic side is an error.
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  /// Re-partition when the largest rank's load (the sum of its particles' `load`) exceeds this
  /// times the mean; otherwise particles go to the rank whose sub-domain (the current cuts)
  /// contains them.
  double imbalance_tolerance = 1.1;
};

}  // namespace sisph
