#include "sisph/contact/law.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include "sisph/core/error.hpp"

namespace sisph::contact {
namespace {

double shear_modulus(const Material& m) { return m.youngs / (2.0 * (1.0 + m.poisson)); }

void check(const Material& m) {
  if (!(m.youngs > 0.0))
    throw InputError("contact: material '" + m.name + "' needs a positive Young's modulus");
  if (!(m.poisson > -1.0 && m.poisson <= 0.5))
    throw InputError("contact: material '" + m.name + "' needs a Poisson ratio in (-1, 0.5]");
}

/// x'' of the dimensionless impact, the force clipped at zero.
double accel(double x, double v, double alpha) {
  if (x <= 0.0) return 0.0;
  const double f = x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * v;
  return f > 0.0 ? -f : 0.0;
}

}  // namespace

double hertz_restitution(double alpha) {
  // The undamped contact time in these units is 2.94 (5/4)^(2/5) = 3.22; steps of 1e-4 give e to
  // 1e-6 (the end of the contact is found to within a step).
  const double dt = 1e-4;
  double x = 0.0, v = 1.0;
  for (int i = 0; i < 10000000; ++i) {
    const double k1x = v, k1v = accel(x, v, alpha);
    const double k2x = v + 0.5 * dt * k1v, k2v = accel(x + 0.5 * dt * k1x, k2x, alpha);
    const double k3x = v + 0.5 * dt * k2v, k3v = accel(x + 0.5 * dt * k2x, k3x, alpha);
    const double k4x = v + dt * k3v, k4v = accel(x + dt * k3x, k4x, alpha);
    const double xn = x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double vn = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    // Rebounding and out of contact (x <= 0) or the force has vanished: the speed is kept.
    if (vn < 0.0 && (xn <= 0.0 || accel(xn, vn, alpha) == 0.0)) return -vn;
    x = xn;
    v = vn;
  }
  throw RunError("contact: the damped Hertz impact did not end");
}

double hertz_damping_alpha(double e) {
  if (!(e > 0.0 && e <= 1.0)) throw InputError("contact: restitution must be in (0, 1]");
  if (e == 1.0) return 0.0;
  // Calibrated once per value (a bisection of ~40 integrations).
  static std::mutex mutex;
  static std::map<double, double> known;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = known.find(e); it != known.end()) return it->second;
  double lo = 0.0, hi = 1.0;
  while (hertz_restitution(hi) > e) {
    hi *= 2.0;
    if (hi > 1e6) throw InputError("contact: restitution too small to calibrate");
  }
  while (hi - lo > 1e-10 * hi) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > e ? lo : hi) = mid;
  }
  return known[e] = 0.5 * (lo + hi);
}

PairLaw pair_law(const Material& a, const Material& b, double friction, double restitution) {
  check(a);
  check(b);
  if (!(friction >= 0.0)) throw InputError("contact: friction must be >= 0");
  PairLaw law;
  law.e_star =
      1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs + (1.0 - b.poisson * b.poisson) / b.youngs);
  law.g_star = 1.0 / ((2.0 - a.poisson) / shear_modulus(a) + (2.0 - b.poisson) / shear_modulus(b));
  law.friction = friction;
  law.restitution = restitution;
  law.alpha = hertz_damping_alpha(restitution);
  return law;
}

NormalForce hertz_normal(const PairLaw& law, double r_star, double weight, double m_star,
                         double delta, double delta_rate) {
  NormalForce f;
  if (!(delta > 0.0)) return f;
  const double k = weight * 4.0 / 3.0 * law.e_star * std::sqrt(r_star);
  const double root = std::sqrt(delta);
  f.elastic = k * delta * root;
  f.stiffness = 1.5 * k * root;
  f.damping = law.alpha * std::sqrt(weight * m_star * k) * std::sqrt(root);
  f.force = std::max(0.0, f.elastic + f.damping * delta_rate);
  return f;
}

}  // namespace sisph::contact
