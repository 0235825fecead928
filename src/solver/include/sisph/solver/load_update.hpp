#pragma once
/// The quasi-Newton update of the bodies' load guess in the fluid coupling (body_coupling.hpp):
/// the fixed point y <- g(y) = y + R(y) on the load scaled to accelerations, solved by Anderson
/// mixing (IQN-ILS) on secants kept over steps, with Aitken's dynamic relaxation before the first
/// secant. R is the residual of the guess (the hydrodynamic load plus the weight, less the
/// guess); where R depends linearly on y, as the added mass of an incompressible fluid makes it,
/// the update is Newton's method on the secants of one step: exact after as many secants as
/// unknowns.
#include <span>
#include <vector>

namespace sisph {

class LoadUpdate {
 public:
  /// Starts a step: the iterates of the last step go, its secants stay (the fluid's response to
  /// the load changes little from one step to the next); the relaxation factor is kept below 1.
  void begin_step();
  /// The next guess from the guess y and its residual r (both scaled). Records the secant of this
  /// and the last iterate of the step.
  [[nodiscard]] std::vector<double> next(std::span<const double> y, std::span<const double> r);

  [[nodiscard]] std::size_t secants() const { return secant_r_.size(); }
  [[nodiscard]] double relaxation() const { return omega_; }

  /// Appends the state a continuation needs (relaxation, secants) to out.
  void pack(std::vector<double>& out) const;
  /// Reads what pack wrote for n unknowns from s (advanced past it, to what follows); throws
  /// InputError when the secant count is not a whole number of at most 2 n or the data is short
  /// (`end` bounds s).
  void unpack(const double*& s, const double* end, std::size_t n);

 private:
  double omega_ = 0.5;  ///< Aitken relaxation factor (the first update, no secants yet)
  std::vector<double> last_residual_, last_g_;
  /// Differences of consecutive iterates (R and g) as secant columns, newest last, up to 2 per
  /// unknown.
  std::vector<std::vector<double>> secant_r_, secant_g_;
};

}  // namespace sisph
