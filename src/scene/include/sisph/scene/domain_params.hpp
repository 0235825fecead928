#pragma once
#include <array>

namespace sisph {

struct DomainParams {
  /// What happens to a fluid particle found outside a non-periodic side (at a migration):
  /// Remove drops it and counts it, Stop stops the run with an error. A wall or body particle
  /// outside, or a non-finite position, is always an error.
  enum class Outflow { Remove, Stop };

  /// Domain box [m].
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  /// Re-partition when the largest rank's load (the sum of its particles' `load`) exceeds this
  /// times the mean; otherwise particles go to the rank whose sub-domain (the current cuts)
  /// contains them.
  double imbalance_tolerance = 1.1;
  Outflow outflow = Outflow::Remove;
};

}  // namespace sisph
