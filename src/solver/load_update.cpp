#include "sisph/solver/load_update.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "sisph/core/error.hpp"

namespace sisph {

void LoadUpdate::begin_step() {
  last_residual_.clear();
  last_g_.clear();
  omega_ = std::min(omega_, 1.0);
}

std::vector<double> LoadUpdate::next(std::span<const double> y0, std::span<const double> r) {
  const std::size_t n = r.size();
  std::vector<double> g(n);
  for (std::size_t j = 0; j < n; ++j) g[j] = y0[j] + r[j];
  if (!last_residual_.empty()) {
    // Aitken's dynamic relaxation factor (Irons & Tuck; Kuettler & Wall 2008), for a first
    // update without secants.
    double num = 0.0, den = 0.0;
    std::vector<double> dr(n), dg(n);
    for (std::size_t j = 0; j < n; ++j) {
      dr[j] = r[j] - last_residual_[j];
      dg[j] = g[j] - last_g_[j];
      num += last_residual_[j] * dr[j];
      den += dr[j] * dr[j];
    }
    if (den > 0.0) {
      omega_ = std::clamp(-omega_ * num / den, 1e-3, 1.5);
      secant_r_.push_back(std::move(dr));
      secant_g_.push_back(std::move(dg));
      if (secant_r_.size() > 2 * n) {
        secant_r_.erase(secant_r_.begin());
        secant_g_.erase(secant_g_.begin());
      }
    }
  }
  last_residual_.assign(r.begin(), r.end());
  last_g_ = g;
  std::vector<double> y(n);
  if (secant_r_.empty()) {
    for (std::size_t j = 0; j < n; ++j) y[j] = y0[j] + omega_ * r[j];
    return y;
  }
  // Anderson mixing (Walker & Ni 2011; IQN-ILS, Degroote et al. 2009): the combination gamma of
  // the secants that best cancels R, y = g - dG gamma. The columns of earlier steps approximate
  // the same added-mass response. Least squares by a complete orthogonal decomposition: a secant
  // that depends on the others (a fixed degree of freedom, an old column the new ones repeat)
  // drops out.
  const auto m = static_cast<Eigen::Index>(secant_r_.size());
  Eigen::MatrixXd dR(static_cast<Eigen::Index>(n), m), dG(static_cast<Eigen::Index>(n), m);
  for (Eigen::Index c = 0; c < m; ++c)
    for (std::size_t j = 0; j < n; ++j) {
      dR(static_cast<Eigen::Index>(j), c) = secant_r_[static_cast<std::size_t>(c)][j];
      dG(static_cast<Eigen::Index>(j), c) = secant_g_[static_cast<std::size_t>(c)][j];
    }
  const Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<Eigen::Index>(n));
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(dR);
  cod.setThreshold(1e-10);
  const Eigen::VectorXd gamma = cod.solve(rv);
  const Eigen::VectorXd step = dG * gamma;
  for (std::size_t j = 0; j < n; ++j) y[j] = g[j] - step[static_cast<Eigen::Index>(j)];
  return y;
}

void LoadUpdate::pack(std::vector<double>& out) const {
  out.push_back(omega_);
  // The secants the next step starts from.
  out.push_back(static_cast<double>(secant_r_.size()));
  for (std::size_t c = 0; c < secant_r_.size(); ++c) {
    out.insert(out.end(), secant_r_[c].begin(), secant_r_[c].end());
    out.insert(out.end(), secant_g_[c].begin(), secant_g_[c].end());
  }
}

void LoadUpdate::unpack(const double*& s, const double* end, std::size_t n) {
  // The secant count: a whole number of at most 2 per unknown (as next() keeps).
  const double count = end - s >= 2 ? s[1] : -1.0;
  const bool whole =
      count >= 0.0 && count <= 2.0 * static_cast<double>(n) && count == std::floor(count);
  const auto columns = whole ? static_cast<std::size_t>(count) : std::size_t{0};
  if (!whole || static_cast<std::size_t>(end - s) < 2 + 2 * n * columns)
    throw InputError("checkpoint: its rigid-body state does not match the scene's bodies");
  omega_ = *s++;
  ++s;  // the number of secants
  secant_r_.assign(columns, std::vector<double>(n));
  secant_g_.assign(columns, std::vector<double>(n));
  for (std::size_t c = 0; c < columns; ++c) {
    std::copy(s, s + n, secant_r_[c].begin());
    std::copy(s + n, s + 2 * n, secant_g_[c].begin());
    s += 2 * n;
  }
}

}  // namespace sisph
