#pragma once
/// A load on rigid bodies that depends on their state (contact between solids), integrated with
/// the bodies in sub-steps of the fluid step. The fluid coupling (solver/body_coupling.hpp) holds
/// one per scene that needs it and iterates on the bodies' fluid load as before; each trial motion
/// of a step integrates the bodies over the step under that fluid load (held constant) plus this
/// load, evaluated at every sub-step. The trial may be repeated (coupling iterations): every
/// trial starts from the committed history, and only the converged trial is committed.
#include <span>
#include <vector>

#include "sisph/rigid/body.hpp"

namespace sisph::rigid {

template <int D>
class StateLoad {
 public:
  static constexpr int nq = D + rotation_dofs<D>;  ///< load components of a body: force, torque

  StateLoad() = default;
  StateLoad(const StateLoad&) = default;
  StateLoad& operator=(const StateLoad&) = default;
  virtual ~StateLoad() = default;

  /// Starts a trial of the step [t, t + dt] from the committed history.
  virtual void begin_trial(double t, double dt) = 0;
  /// The longest stable sub-step at the bodies' state (at most `remaining`, the rest of the step).
  [[nodiscard]] virtual double substep(std::span<const RigidBody<D>> bodies, double t,
                                       double remaining) = 0;
  /// Adds to `load` (nq per body: force, then torque about the centre of mass, world frame) this
  /// load at the bodies' state at time t, and advances its history by h (the sub-step that ends
  /// at this state; 0 at the step's first evaluation).
  virtual void add(std::span<const RigidBody<D>> bodies, double t, double h,
                   std::span<double> load) = 0;
  /// The trial becomes the committed history (the end of a fluid step).
  virtual void commit() = 0;

  /// The committed history, for checkpoints (deterministic order, the same on every rank).
  [[nodiscard]] virtual std::vector<double> pack() const = 0;
  virtual void unpack(std::span<const double> state) = 0;
};

/// Advances `bodies` over [t, t + dt] under the constant load `held` (nq per body) plus `extra`
/// (velocity Verlet in its sub-steps: kick by half a sub-step with the load at its start, drift,
/// kick with the load at its end). Without `extra` this is one RigidBody::step per body. Returns
/// the number of sub-steps taken.
template <int D>
int advance_bodies(std::span<RigidBody<D>> bodies, std::span<const double> held,
                   StateLoad<D>* extra, double t, double dt);

}  // namespace sisph::rigid
