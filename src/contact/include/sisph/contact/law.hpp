#pragma once
/// Contact materials, pair properties and the Hertz–Mindlin law of one contact point.
///
/// Materials are named (Young's modulus E, Poisson's ratio nu); a pair of materials has a friction
/// coefficient mu and a coefficient of normal restitution e, looked up in the pair table (order of
/// the two names does not matter) with the defaults when the pair is not listed. Combination:
///   1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2,  1/G* = (2 - nu1)/G1 + (2 - nu2)/G2, G = E/(2(1+nu)),
///   1/R* = 1/R1 + 1/R2 (a flat surface has R = infinity).
///
/// Normal force on a contact point of penetration delta >= 0 and approach rate ddelta/dt:
///   F_n = max(0, K delta^1.5 + alpha(e) sqrt(m* K) delta^(1/4) ddelta/dt),  K = 4/3 E* sqrt(R*),
/// (Tsuji, Tanaka & Ishida 1992). In the variable delta/delta_ref, t/t_ref with m* v^2 = K
/// delta_ref^2.5 it is x'' = -x^1.5 - alpha x^(1/4) x', x(0) = 0, x'(0) = 1: the restitution is a
/// function of alpha alone, independent of the impact speed. alpha(e) is calibrated by integrating
/// that equation (with the force clipped at zero, the contact ending when the force vanishes) and
/// solving e(alpha) = e by bisection (hertz_damping_alpha). The linear-dashpot relation
/// zeta = -ln e / sqrt(ln^2 e + pi^2) does not apply to Hertz's nonlinear spring.
///
/// Tangential (Mindlin, no-slip stiffness): k_t = 8 G* sqrt(R* delta); damping
/// eta = alpha / sqrt(1.5) sqrt(m* S) for both directions with S the contact's stiffness
/// (S_n = dF_n/ddelta = 2 E* sqrt(R* delta), S_t = k_t), as the normal law has; Coulomb limit
/// |F_t| <= mu F_n. The history handling is in contact_load.hpp.
#include <string>
#include <vector>

namespace sisph::contact {

struct Material {
  std::string name;
  double youngs = 0.0;   ///< E, Pa
  double poisson = 0.0;  ///< nu
};

struct PairProperties {
  std::string a, b;          ///< material names
  double friction = 0.0;     ///< mu
  double restitution = 1.0;  ///< e, in (0, 1]
};

/// The resolved law of a pair of materials.
struct PairLaw {
  double e_star = 0.0;  ///< E*
  double g_star = 0.0;  ///< G*
  double friction = 0.0;
  double restitution = 1.0;
  double alpha = 0.0;  ///< damping coefficient reproducing `restitution`
};

/// E*, G*, mu, e and the calibrated alpha; throws InputError on E <= 0, nu outside (-1, 0.5],
/// mu < 0, e outside (0, 1].
PairLaw pair_law(const Material& a, const Material& b, double friction, double restitution);

/// Restitution of the dimensionless damped Hertz impact with damping coefficient alpha >= 0
/// (RK4 on x'' = -x^1.5 - alpha x^(1/4) x', the force clipped at zero).
double hertz_restitution(double alpha);
/// alpha such that hertz_restitution(alpha) = e (bisection to 1e-10 in alpha; e(alpha) itself is
/// integrated to 1e-6), 0 for e = 1; e in (0, 1]. Each value is calibrated once.
double hertz_damping_alpha(double e);

/// Normal force and stiffness of one contact point: K = weight * 4/3 E* sqrt(R*), m = weight * m*.
struct NormalForce {
  double force = 0.0;      ///< clipped at zero
  double elastic = 0.0;    ///< K delta^1.5
  double stiffness = 0.0;  ///< dF/ddelta of the spring, 1.5 K delta^0.5
  double damping = 0.0;    ///< the coefficient multiplying ddelta/dt
};
NormalForce hertz_normal(const PairLaw& law, double r_star, double weight, double m_star,
                         double delta, double delta_rate);

}  // namespace sisph::contact
