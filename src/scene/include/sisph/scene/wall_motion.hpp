#pragma once
/// Prescribed wall kinematics: displacement d(t), velocity d'(t) and acceleration d''(t) of a wall
/// from its initial position (three components; a 2D scene uses two).
///   fixed:      d = 0
///   velocity:   d = V t
///   table:      d piecewise linear through (t_k, d_k) (constant before the first and after the
///               last row), velocity the slope, acceleration 0
///   free_fall:  d = 0 before `start`, then a (t - start)^2 / 2 along `direction` (the gate of a
///               dam break lifted at free-fall speed: a = |g|, direction against gravity)
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace sisph {

struct WallMotion {
  enum class Type { Fixed, Velocity, Table, FreeFall };
  Type type = Type::Fixed;
  std::array<double, 3> velocity{0, 0, 0};   ///< velocity
  std::vector<std::array<double, 4>> table;  ///< table rows (t, dx, dy, dz)
  double start = 0.0;                        ///< free_fall: opening time [s]
  std::array<double, 3> direction{0, 1, 0};  ///< free_fall: unit direction
  double acceleration = 9.81;                ///< free_fall: |a| [m/s^2]

  struct State {
    std::array<double, 3> displacement{0, 0, 0}, velocity{0, 0, 0}, acceleration{0, 0, 0};
  };

  [[nodiscard]] State at(double t) const {
    State s;
    switch (type) {
      case Type::Fixed:
        break;
      case Type::Velocity:
        for (std::size_t k = 0; k < 3; ++k) {
          s.displacement[k] = velocity[k] * t;
          s.velocity[k] = velocity[k];
        }
        break;
      case Type::Table: {
        if (table.empty()) break;
        if (t <= table.front()[0] || table.size() == 1) {
          for (std::size_t k = 0; k < 3; ++k) s.displacement[k] = table.front()[k + 1];
          break;
        }
        if (t >= table.back()[0]) {
          for (std::size_t k = 0; k < 3; ++k) s.displacement[k] = table.back()[k + 1];
          break;
        }
        const auto it = std::upper_bound(table.begin(), table.end(), t,
                                         [](double v, const auto& row) { return v < row[0]; });
        const auto& b = *it;
        const auto& a = *(it - 1);
        const double span = b[0] - a[0], f = (t - a[0]) / span;
        for (std::size_t k = 0; k < 3; ++k) {
          s.displacement[k] = a[k + 1] + f * (b[k + 1] - a[k + 1]);
          s.velocity[k] = (b[k + 1] - a[k + 1]) / span;
        }
        break;
      }
      case Type::FreeFall: {
        const double tau = std::max(0.0, t - start);
        if (tau <= 0.0) break;
        for (std::size_t k = 0; k < 3; ++k) {
          s.displacement[k] = 0.5 * acceleration * tau * tau * direction[k];
          s.velocity[k] = acceleration * tau * direction[k];
          s.acceleration[k] = acceleration * direction[k];
        }
        break;
      }
    }
    return s;
  }
};

}  // namespace sisph
