#pragma once
/// Rigid-body state and Newton–Euler time integration (docs/rigid-bodies.md). A body is a solid
/// shape with its centre of mass at the body-frame origin; its state is the centre's position and
/// velocity, the orientation (body to world) and the angular momentum. Forces and torques (about
/// the centre of mass) are given in the world frame.
#include <Eigen/Geometry>
#include <array>
#include <type_traits>
#include <vector>

#include "sisph/core/vec.hpp"
#include "sisph/rigid/shape.hpp"

namespace sisph::rigid {

/// Number of rotational degrees of freedom: 1 in 2D (about the out-of-plane axis), 3 in 3D.
template <int D>
inline constexpr int rotation_dofs = D == 2 ? 1 : 3;

/// Angular quantities (angular velocity, momentum, torque): a scalar about +z in 2D, a vector in
/// 3D.
template <int D>
using AngularVec = std::conditional_t<D == 2, double, Vec<3>>;

/// Orientation (body frame to world frame): in 2D the counter-clockwise angle about +z in radians
/// (kept continuous, never wrapped), in 3D a unit quaternion (Eigen's Hamilton convention, active
/// rotation: x_world = X + R(q) r_body).
template <int D>
using Orientation = std::conditional_t<D == 2, double, Eigen::Quaterniond>;

template <int D>
Orientation<D> identity_orientation() {
  if constexpr (D == 2) {
    return 0.0;
  } else {
    return Eigen::Quaterniond::Identity();
  }
}
template <int D>
AngularVec<D> zero_angular() {
  if constexpr (D == 2) {
    return 0.0;
  } else {
    return Vec<3>::Zero();
  }
}

/// Degrees of freedom along / about the world axes: true = free. In 3D the rotation mask must have
/// zero, one or three free axes (a rotation constrained to two axes is not defined here).
template <int D>
struct Dofs {
  std::array<bool, D> translate{};
  std::array<bool, rotation_dofs<D>> rotate{};

  static Dofs all_free() {
    Dofs d;
    d.translate.fill(true);
    d.rotate.fill(true);
    return d;
  }
  static Dofs all_fixed() { return Dofs{}; }
};

/// 2D-like motion of a 3D body in the x-z plane: translation along x and z, rotation about y.
inline Dofs<3> planar_xz() { return Dofs<3>{{true, false, true}, {false, true, false}}; }

template <int D>
struct RigidState {
  Vec<D> position = Vec<D>::Zero();                        ///< centre of mass, world frame
  Orientation<D> orientation = identity_orientation<D>();  ///< body to world
  Vec<D> velocity = Vec<D>::Zero();                        ///< centre of mass, world frame
  /// Angular momentum about the centre of mass: body frame in 3D, about +z in 2D.
  AngularVec<D> angular_momentum = zero_angular<D>();
};

template <int D>
class RigidBody {
 public:
  /// The shape in its own frame; the body frame is that frame translated to the centre of mass
  /// (com_offset()). The body starts at rest at the origin with the identity orientation.
  RigidBody(const Shape<D>& shape, Density rho, const Dofs<D>& dofs);
  RigidBody(const Shape<D>& shape, TotalMass m, const Dofs<D>& dofs);

  [[nodiscard]] const Shape<D>& shape() const { return shape_; }   ///< centred on the mass
  [[nodiscard]] const Vec<D>& com_offset() const { return com_; }  ///< com in the shape's frame
  [[nodiscard]] double mass() const { return mass_; }
  [[nodiscard]] const Inertia<D>& inertia_body() const { return inertia_; }
  [[nodiscard]] const Dofs<D>& dofs() const { return dofs_; }
  [[nodiscard]] const RigidState<D>& state() const { return state_; }

  /// Restores a saved state (a coupling sub-iteration, a checkpoint): the quaternion is
  /// normalised and the velocities are restricted to the free degrees of freedom; an
  /// unconstrained state comes back bit for bit, so the restored body repeats its motion.
  void set_state(const RigidState<D>& s);
  /// Sets position and orientation (3D: normalised). Constrained components are not checked:
  /// the constraints act on the motion from here on.
  void set_pose(const Vec<D>& position, const Orientation<D>& orientation);
  /// Sets the velocities (world frame); components along constrained axes are zeroed.
  void set_velocity(const Vec<D>& v, const AngularVec<D>& omega);

  [[nodiscard]] Mat<D> rotation() const;
  [[nodiscard]] AngularVec<D> angular_velocity() const;        ///< world frame
  [[nodiscard]] AngularVec<D> angular_momentum_world() const;  ///< about the centre of mass
  [[nodiscard]] Inertia<D> inertia_world() const;              ///< R I R^T in 3D
  [[nodiscard]] double kinetic_energy() const;                 ///< translation + rotation
  [[nodiscard]] Vec<D> linear_momentum() const { return mass_ * state_.velocity; }

  /// Momentum update by force F and torque tau (world frame, about the centre of mass) over h:
  /// V += h F / m, L += h tau, restricted to the free degrees of freedom.
  void kick(const Vec<D>& force, const AngularVec<D>& torque, double h);
  /// Torque-free motion over h: X += h V and the free rotor (3D: implicit midpoint on the
  /// body-frame angular momentum with the matching Cayley rotation of the quaternion; conserves
  /// the world angular momentum and the rotational energy to round-off).
  void drift(double h);
  /// One second-order step with a force and torque held over the step: kick(h/2), drift(h),
  /// kick(h/2). With state-dependent forces use kick(F_n, h/2), drift(h), kick(F_{n+1}, h/2).
  void step(const Vec<D>& force, const AngularVec<D>& torque, double h);

  /// World position and velocity of a body-frame point r (eqs. 9-10: x = X + R r,
  /// v = V + omega x (R r)).
  [[nodiscard]] Vec<D> position_of(const Vec<D>& r) const;
  [[nodiscard]] Vec<D> velocity_of(const Vec<D>& r) const;
  /// Both for a list of body-frame points (x and v are resized).
  void place(const std::vector<Vec<D>>& r, std::vector<Vec<D>>& x, std::vector<Vec<D>>& v) const;

 private:
  RigidBody(const Shape<D>& shape, const MassProperties<D>& mp, const Dofs<D>& dofs);
  [[nodiscard]] int free_rotations() const;

  Shape<D> shape_;
  Vec<D> com_;
  double mass_;
  Inertia<D> inertia_, inertia_inv_;
  Dofs<D> dofs_;
  RigidState<D> state_;
};

}  // namespace sisph::rigid
