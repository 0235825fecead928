#pragma once
/// Rigid bodies coupled to the fluid (docs/rigid-bodies.md, "Coupling"): every rank holds the same
/// body states, forces and torques come from the body particles' pressure (one reduction for all
/// bodies), and a step's body motion and fluid pressure are made to agree by sub-iteration.
///
/// Within a step the pressure depends on the body's acceleration (through the wall pressure rows
/// and the body velocity in the divergence): with an incompressible fluid, a body lighter than
/// the fluid it displaces would be unstable under a force-then-move scheme. The coupling iterates
/// on each free body's total load Q = (F, tau) instead: the body is advanced on trial by Q, the
/// PPE is solved again (same operator, new right-hand side) with the trial body velocity and
/// acceleration, and Q is updated from the new hydrodynamic load by a quasi-Newton step (Anderson
/// mixing on secants kept over steps; Aitken's dynamic relaxation before the first secant) until
/// the two agree (the residual, in accelerations, below the tolerance).
#include <mpi.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sisph/boundary/virtual_markers.hpp"
#include "sisph/core/particles.hpp"
#include "sisph/rigid/angle.hpp"
#include "sisph/rigid/body.hpp"
#include "sisph/rigid/state_load.hpp"
#include "sisph/scene/scene.hpp"
#include "sisph/solver/load_update.hpp"

namespace sisph {

template <int D>
class BodyCoupling {
 public:
  static constexpr int nt = rigid::rotation_dofs<D>;  ///< torque components
  static constexpr int nq = D + nt;                   ///< load components of a body

  BodyCoupling(const Scene& scene, const Vec<D>& gravity, double rho0, double d0);

  [[nodiscard]] std::size_t size() const { return bodies_.size(); }
  [[nodiscard]] bool any_free() const { return any_free_; }
  [[nodiscard]] const rigid::RigidBody<D>& body(std::size_t b) const { return bodies_[b]; }
  [[nodiscard]] std::span<const rigid::RigidBody<D>> bodies() const { return bodies_; }

  /// A load that depends on the bodies' state (contact), integrated with them in sub-steps of
  /// every trial motion (rigid/state_load.hpp); nullptr: none. Not owned.
  void set_state_load(rigid::StateLoad<D>* load) { state_load_ = load; }
  /// Sub-steps of the last trial motion (1 without a state load).
  [[nodiscard]] int last_substeps() const { return substeps_; }

  /// Starts the step [t, t + dt]: every body is advanced on trial by its load guess (the last
  /// step's converged load), plus the state load where there is one.
  void begin_step(double t, double dt);
  /// Position of a body particle at the end of the step on trial (the PPE's x*).
  [[nodiscard]] Vec<D> trial_position(std::size_t b, const Vec<D>& xb) const;
  /// Sets the velocity and acceleration of the body particles in `motion` (slip from the scene):
  /// `next` false: the bodies' state at the start of the step (particle positions x); `next`
  /// true: the trial state at its end.
  void fill_motion(SurfaceMotion<D>& motion, std::span<const Kind> kind,
                   std::span<const std::int32_t> tag, std::span<const Vec<D>> x, bool next) const;

  /// Hydrodynamic force and torque (about the trial centre of mass) on every body from the
  /// pressure p of the owned body particles at the trial pose, summed over their exposed lattice
  /// faces (docs/rigid-bodies.md), one reduction over comm for all bodies; stored as the last
  /// load (hydrodynamic_load()). A body none of whose particles is wet (wet[i]: a PPE unknown,
  /// with fluid in reach) is in the air: no load.
  void compute_loads(MPI_Comm comm, std::span<const Kind> kind, std::span<const std::int32_t> tag,
                     std::span<const Vec<D>> xb, std::span<const double> p,
                     std::span<const std::uint8_t> wet, const SurfaceMotion<D>& motion,
                     std::size_t n_owned);
  /// After compute_loads: updates the free bodies' load guess and trial motion; returns true when
  /// the guess agrees with the hydrodynamic load plus gravity within the tolerance (or there is
  /// no free body), false when another PPE solve is needed.
  bool converged_or_update();
  /// Ends the step: advances every body by its (converged) load and places the owned body
  /// particles (positions and velocities).
  void end_step(Particles<D>& P);

  /// Force (D) then torque (nt) of body b from the last compute_loads, world frame.
  [[nodiscard]] std::span<const double> hydrodynamic_load(std::size_t b) const {
    return std::span<const double>(hydro_).subspan(b * nq, nq);
  }
  /// Rotation angle of body b about the axis across the flume, unwrapped (rigid/angle.hpp).
  [[nodiscard]] double flume_angle(std::size_t b) const { return angle_[b].value(); }
  /// Coupling iterations (PPE solves) of the last step, and the most in any step so far.
  [[nodiscard]] int last_iterations() const { return last_iterations_; }
  [[nodiscard]] int max_iterations_seen() const { return max_iterations_seen_; }
  /// Steps whose iterations hit the limit without agreement.
  [[nodiscard]] long unconverged_steps() const { return unconverged_steps_; }

  /// Everything a bitwise continuation needs (body states, load guesses, relaxation), as doubles.
  [[nodiscard]] std::vector<double> pack() const;
  void unpack(const std::vector<double>& state);

 private:
  void make_trials();
  /// Residual R = H + m g - Q of every free body, scaled to accelerations.
  [[nodiscard]] std::vector<double> scaled_residual() const;

  std::vector<rigid::RigidBody<D>> bodies_, trial_;
  std::vector<double> slip_;
  std::vector<rigid::AngleUnwrapper> angle_;
  Vec<D> gravity_;
  double rho0_, d0_, dt_ = 0.0;
  double tolerance_;  ///< [m/s^2]
  int max_iterations_;
  bool any_free_ = false;
  std::vector<double> load_;   ///< Q: the total load guess of each body (force, torque)
  std::vector<double> hydro_;  ///< the last hydrodynamic load of each body
  std::vector<double> scale_;  ///< per component: 1/m, 1/sqrt(I m)
  LoadUpdate update_;          ///< the quasi-Newton update of the scaled load guess
  rigid::StateLoad<D>* state_load_ = nullptr;  ///< contact: integrated with the bodies
  double t_ = 0.0;                             ///< the start of the step
  int substeps_ = 1;                           ///< of the last trial motion
  int iteration_ = 0;
  int last_iterations_ = 0, max_iterations_seen_ = 0;
  long unconverged_steps_ = 0;
};

/// Header of bodies.csv: time, body index, centre of mass, quaternion (w, x, y, z; 2D: about
/// z), flume angle in degrees, velocity, angular velocity (2D: about z), hydrodynamic force and
/// torque about the centre of mass, coupling iterations of the step.
template <int D>
std::vector<std::string> body_csv_columns();
/// Body b's row of bodies.csv at time t.
template <int D>
std::vector<double> body_csv_row(const BodyCoupling<D>& coupling, std::size_t b, double t);

}  // namespace sisph
