#pragma once
/// SPH smoothing kernels as small value types: W(r), dW/dr and (dW/dr) / r for a smoothing length
/// h, normalised so that the integral over R^D is 1. Support radius = support_factor * h = 2h for
/// both.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "sisph/scene/kernel_type.hpp"

namespace sisph {

/// Wendland C2, q = r/h in [0, 2]: W = a_D (1 - q/2)^4 (2q + 1).
/// a_2 = 7 / (4 pi h^2), a_3 = 21 / (16 pi h^3).
template <int D>
struct WendlandC2 {
  double h;
  double a;
  double inv_h;  ///< 1 / h: the pair loops multiply rather than divide
  double g;      ///< -5 a / h^2, the factor of (dW/dr) / r
  explicit WendlandC2(double h_) : h(h_), inv_h(1.0 / h_) {
    if constexpr (D == 2)
      a = 7.0 / (4.0 * std::numbers::pi * h * h);
    else
      a = 21.0 / (16.0 * std::numbers::pi * h * h * h);
    g = -5.0 * a * inv_h * inv_h;
  }
  [[nodiscard]] double support() const { return 2.0 * h; }
  [[nodiscard]] double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return a * t * t * t * t * (2.0 * q + 1.0);
  }
  /// dW/dr (<= 0).
  [[nodiscard]] double dw(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return a * (-5.0 * q * t * t * t) * inv_h;
  }
  /// (dW/dr) / r = -5 a (1 - q/2)^3 / h^2 (<= 0; finite at r = 0): grad W = this times r_ij,
  /// without a division.
  [[nodiscard]] double gradient_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return g * t * t * t;
  }
};

/// Cubic B-spline (Monaghan & Lattanzio 1985), q = r/h in [0, 2]:
/// W = s_D [1 - 1.5 q^2 + 0.75 q^3] for q < 1, s_D 0.25 (2 - q)^3 for 1 <= q < 2;
/// s_2 = 10 / (7 pi h^2), s_3 = 1 / (pi h^3).
template <int D>
struct CubicSpline {
  double h;
  double s;
  double inv_h;  ///< 1 / h
  explicit CubicSpline(double h_) : h(h_), inv_h(1.0 / h_) {
    if constexpr (D == 2)
      s = 10.0 / (7.0 * std::numbers::pi * h * h);
    else
      s = 1.0 / (std::numbers::pi * h * h * h);
  }
  [[nodiscard]] double support() const { return 2.0 * h; }
  [[nodiscard]] double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return s * 0.25 * t * t * t;
  }
  [[nodiscard]] double dw(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return s * (-3.0 * q + 2.25 * q * q) * inv_h;
    const double t = 2.0 - q;
    return -s * 0.75 * t * t * inv_h;
  }
  /// (dW/dr) / r (<= 0; finite at r = 0): grad W = this times r_ij.
  [[nodiscard]] double gradient_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return s * (-3.0 + 2.25 * q) * inv_h * inv_h;
    const double t = 2.0 - q;
    return -s * 0.75 * t * t * inv_h / r;
  }
};

/// The closed set of kernels a scene can choose.
template <int D>
using Kernel = std::variant<WendlandC2<D>, CubicSpline<D>>;

template <int D>
Kernel<D> make_kernel(KernelType type, double h) {
  switch (type) {
    case KernelType::WendlandC2:
      return WendlandC2<D>(h);
    case KernelType::CubicSpline:
      return CubicSpline<D>(h);
  }
  throw std::invalid_argument("unknown kernel type");
}

}  // namespace sisph
