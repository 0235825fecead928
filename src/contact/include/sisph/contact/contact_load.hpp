#pragma once
/// Contact between rigid bodies and walls as a StateLoad (rigid/state_load.hpp): Hertz–Mindlin
/// forces at the bodies' surface probes (probes.hpp) from the exact signed distance of the walls
/// (wall_distance.hpp) and of the other bodies (nearest_surface in their frame), with the law of
/// law.hpp.
///
/// Pairs: every body's probes against every wall; for two bodies (not both fixed) a sphere's (or
/// disc's) probe against the other body, or both bodies' probes against each other when neither
/// is a sphere (a face pressed on a face is then seen from both sides and carries twice the
/// stiffness of one face).
///
/// A contact point: penetration delta = rho - d(x) > 0 with d the other solid's signed distance
/// at the probe x (for a cylinder's spine rho |n_perp|, probes.hpp), n its outward normal there;
/// the force acts at c, midway across the overlap, on the body along +n and on the other body (if
/// any) opposite.
///
/// Effective mass: the points of one body against one solid form a patch; its effective mass m_p
/// is 1/m_p = sum over the two bodies of n . (M^-1 n) (translation and rotation, restricted to the
/// free degrees of freedom) at the patch's stiffness-weighted centre along its mean normal, and
/// each point takes the share K_i / sum_j K_j of it (K = weight * 4/3 E* sqrt(R*)). A face with its
/// edges and corners landing flat then damps as one contact of the summed stiffness on the body's
/// mass, a corner alone with the mass at the corner (rotation included), a sphere with its mass
/// (tests: e within 0.1 % face-down, 2 % corner-down). Where the mean normal is ill-defined (|sum K
/// n| < sum K / 2, a body in a tank's corner) each point uses the effective mass at itself.
///
/// Tangential history: the elastic tangential displacement xi of each active contact point, keyed
/// by (body, other solid, probe) in a std::map (deterministic order), created at zero when the
/// point enters contact and erased when it leaves. Each evaluation: xi is turned onto the current
/// tangent plane keeping its length; when the stiffness k_t has grown since the last evaluation
/// xi is scaled by k_old/k_t (the spring's force is kept, its energy F^2/(2 k_t) cannot grow
/// without work), when it has dropped xi is kept (the force follows k_t down); then
/// xi += v_t h with v_t the tangential relative velocity at c. F_t = -k_t xi - eta_t v_t; if
/// |F_t| > mu F_n the contact slips: F_t = mu F_n F_t/|F_t| and xi = -F_t / k_t (the spring at the
/// Coulomb limit, |k_t xi| = mu F_n). Static friction is a spring, not a regularised velocity law,
/// so a body held by friction does not creep.
///
/// Sub-step (substep()): h = substep_fraction / omega, omega^2 the largest over free bodies of
/// sum_i S_i / m and sum_i S_i |r_i x n_i|^2 / I_min (S_i = S_n + S_t of every active point, r_i
/// from the centre of mass, I_min the smallest principal moment: the rocking of a face resting on
/// many points) and over points of S_i / m_i (m_i the point's mass share); and, for every probe
/// closing on a solid and due to reach it within the rest of the step, h <= max(t_c /
/// steps_per_contact, gap / (2 v)) with t_c = 2.94 delta_max / v the Hertz contact time at its
/// approach speed v (effective mass at the point). A girder resting on a pier at the paper's PLA
/// takes 4 sub-steps per fluid step of 0.5 ms (tests/contact/test_resting.cpp).
///
/// In the fluid coupling (for the lead): the coupling iterates on the bodies' fluid load, held
/// constant over the step; every trial integrates the bodies with this load evaluated at every
/// sub-step from the committed history (begin_trial), so a trial is a function of the fluid load
/// alone and the quasi-Newton secants see contact as part of the body response. When the set of
/// active points changes between iterations the response is not smooth there; the secants stay
/// valid as long as the iteration converges, and resetting them when active_points() of a body
/// changes between two iterations is the safe choice. Only the converged trial is committed.
/// Walls with periodic axes have no faces along them. The velocity the damping sees is the one
/// after the first half kick of advance_bodies (velocity Verlet); the restitution error that
/// leaves is below 1.6 % at the default sub-step (test_hertz.cpp).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "sisph/boundary/wall_geometry.hpp"
#include "sisph/contact/law.hpp"
#include "sisph/contact/probes.hpp"
#include "sisph/rigid/state_load.hpp"

namespace sisph::contact {

/// Plain data filled from the scene.
struct ContactParams {
  std::vector<Material> materials;
  std::vector<PairProperties> pairs;
  double default_friction = 0.0;
  double default_restitution = 1.0;
  std::vector<std::string> body_material;  ///< one per body, in the bodies' order
  std::vector<std::string> wall_material;  ///< one per wall, in the walls' order
  double probe_spacing = 0.0;     ///< spacing of the probes on flat faces and edges (m), > 0
  double edge_radius = 0.0;       ///< rounding radius of edges and corners (m); <= 0: probes.hpp
  double substep_fraction = 0.1;  ///< omega h
  int steps_per_contact = 50;     ///< sub-steps per Hertz contact time of an impact
};

template <int D>
class ContactLoad final : public rigid::StateLoad<D> {
 public:
  using StateLoad = rigid::StateLoad<D>;
  ContactLoad(const ContactParams& params, std::vector<WallShape<D>> walls,
              std::span<const rigid::RigidBody<D>> bodies);

  void begin_trial(double t, double dt) override;
  [[nodiscard]] double substep(std::span<const rigid::RigidBody<D>> bodies, double t,
                               double remaining) override;
  void add(std::span<const rigid::RigidBody<D>> bodies, double t, double h,
           std::span<double> load) override;
  void commit() override;
  /// The committed history as doubles: the number n of active points, then per point (in key
  /// order) body, other solid, probe, xi (D components), k_t; then the largest penetration of
  /// each body. unpack() throws InputError when the size does not fit the bodies.
  [[nodiscard]] std::vector<double> pack() const override;
  void unpack(std::span<const double> state) override;

  /// At the last evaluation: contact force and torque (about its centre of mass, world frame) on
  /// body b, and its number of active contact points (as the body probing or being probed).
  [[nodiscard]] const Vec<D>& force(std::size_t b) const { return report_[b].force; }
  [[nodiscard]] const rigid::AngularVec<D>& torque(std::size_t b) const {
    return report_[b].torque;
  }
  [[nodiscard]] int active_points(std::size_t b) const { return report_[b].active; }
  /// At the last evaluation: the deepest penetration of body b (m) and the solid it is in (wall
  /// index, or the number of walls + body index; -1 when none).
  [[nodiscard]] double depth(std::size_t b) const { return report_[b].depth; }
  [[nodiscard]] int deepest_solid(std::size_t b) const { return report_[b].solid; }
  [[nodiscard]] std::size_t wall_count() const { return walls_.size(); }
  /// Largest penetration of a contact point of body b seen in the committed steps (m).
  [[nodiscard]] double max_penetration(std::size_t b) const { return max_pen_[b]; }
  [[nodiscard]] const std::vector<Probe<D>>& probes(std::size_t b) const { return probes_[b]; }
  /// Elastic energy stored in the contact springs at the last evaluation (normal 2/5 K delta^2.5
  /// and tangential |k_t xi|^2/(2 k_t)).
  [[nodiscard]] double stored_energy() const { return stored_; }

 private:
  using Key = std::array<int, 3>;  ///< body, other solid (walls, then W + body), probe
  struct History {
    Vec<D> xi = Vec<D>::Zero();
    double kt = 0.0;
  };
  struct Report {
    Vec<D> force = Vec<D>::Zero();
    rigid::AngularVec<D> torque{};
    int active = 0;
    double stiffness = 0.0, rot_stiffness = 0.0;  ///< sums of S and S |r x n|^2
    double depth = 0.0;                           ///< the deepest point's penetration
    int solid = -1;  ///< what it is in: wall index, or walls + body index; -1 none
  };
  /// What the other solid is at a probe.
  struct Target {
    int solid = 0;  ///< wall index, or walls + body index
    int body = -1;  ///< body index or -1 for a wall
    int material = 0;
  };
  /// A probe closing on a solid: its gap (0 in contact), speed, effective mass, 4/3 E* sqrt(R*).
  struct Approach {
    double gap, speed, m_star, k0;
  };

  /// A probe in contact (or closing on a solid): where, how deep, how fast.
  struct Hit {
    int p = 0;
    Vec<D> c, n, v;  ///< contact point, normal (out of the other solid), relative velocity
    double delta = 0.0, r_star = 0.0;
    double k = 0.0;  ///< weight * 4/3 E* sqrt(R*)
  };
  [[nodiscard]] const PairLaw& law_of(int a, const Target& other) const {
    return laws_[static_cast<std::size_t>(body_material_[static_cast<std::size_t>(a)])]
                [static_cast<std::size_t>(other.material)];
  }
  bool locate(std::span<const rigid::RigidBody<D>> bodies, int a, const Target& other, int p,
              double reach, Hit& hit);
  void pair_contact(std::span<const rigid::RigidBody<D>> bodies, int a, const Target& other,
                    double h, double reach, std::span<double> load);
  void hit_force(std::span<const rigid::RigidBody<D>> bodies, int a, const Target& other,
                 const Hit& hit, double m_share, double h, std::span<double> load);
  [[nodiscard]] double pair_inverse_mass(std::span<const rigid::RigidBody<D>> bodies, int a,
                                         const Target& other, const Vec<D>& c,
                                         const Vec<D>& n) const;
  [[nodiscard]] double inverse_mass(const rigid::RigidBody<D>& b, int index, const Vec<D>& r,
                                    const Vec<D>& n) const;
  void apply(std::span<const rigid::RigidBody<D>> bodies, int b, const Vec<D>& c, const Vec<D>& f,
             double stiffness, const Vec<D>& n, std::span<double> load);

  std::vector<WallShape<D>> walls_;
  std::vector<int> wall_material_, body_material_;
  std::vector<std::vector<PairLaw>> laws_;  ///< by material pair
  std::vector<std::vector<Probe<D>>> probes_;
  std::vector<double> body_radius_;   ///< surface radius (sphere, disc) or infinity
  std::vector<double> bound_radius_;  ///< radius of a ball about the centre holding the body
  std::vector<bool> curved_;          ///< sphere or disc: one probe at the centre
  std::vector<double> min_inertia_;
  double fraction_, steps_per_contact_;

  std::map<Key, History> committed_, trial_, next_;
  double dt_ = 0.0;                ///< the step of the trial (the reach of the pair search)
  double max_point_omega2_ = 0.0;  ///< largest S / m* of a point at the last evaluation
  std::vector<Report> report_;
  std::vector<double> max_pen_, trial_pen_;
  std::vector<Approach> approach_;
  std::vector<Hit> hits_;
  std::vector<rigid::Inertia<D>> inv_inertia_;  ///< world frame, at the current evaluation
  double stored_ = 0.0;
};

}  // namespace sisph::contact
