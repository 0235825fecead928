#pragma once
#include <array>

namespace sisph {

struct DomainParams {
  /// Domain box [m]; a particle outside a non-periodic side is an error.
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  /// Re-partition when max(owned)/mean(owned) exceeds this; otherwise particles go to the rank
  /// whose sub-domain (the current cuts) contains them.
  double imbalance_tolerance = 1.1;
  /// The load of a wall or body particle relative to a fluid particle's, in the partition's
  /// balance: their neighbour rows hold only fluid, so a dry wall costs little (measured on the
  /// 3D dam break, docs/performance.md).
  double solid_weight = 0.2;
};

}  // namespace sisph
