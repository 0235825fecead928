#include "sisph/rigid/body.hpp"

#include <cmath>

#include "sisph/core/error.hpp"

namespace sisph::rigid {
namespace {

Mat<3> skew(const Vec<3>& a) {
  Mat<3> s;
  s << 0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0;
  return s;
}

/// Implicit midpoint for Euler's equations dL/dt = L x (I^-1 L) in the body frame, solved by
/// Newton's method; returns L at the end of the step.
Vec<3> midpoint_momentum(const Vec<3>& L0, const Mat<3>& Iinv, double h) {
  const double scale = L0.norm();
  if (scale == 0.0) return L0;
  Vec<3> L1 = L0 + h * L0.cross(Iinv * L0);
  for (int it = 0; it < 50; ++it) {
    const Vec<3> m = 0.5 * (L0 + L1);
    const Vec<3> w = Iinv * m;
    const Vec<3> f = L1 - L0 - h * m.cross(w);
    // d(m x w)/dL1 = (skew(m) Iinv - skew(w)) / 2.
    const Mat<3> J = Mat<3>::Identity() - 0.5 * h * (skew(m) * Iinv - skew(w));
    const Vec<3> dL = J.partialPivLu().solve(f);
    L1 -= dL;
    if (dL.norm() <= 1e-16 * scale) return L1;
  }
  const Vec<3> m = 0.5 * (L0 + L1);
  if ((L1 - L0 - h * m.cross(Iinv * m)).norm() > 1e-13 * scale)
    throw RunError(
        "rigid body: the implicit midpoint rotation step did not converge (|omega| dt "
        "too large?)");
  return L1;
}

}  // namespace

template <int D>
RigidBody<D>::RigidBody(const Shape<D>& shape, Density rho, const Dofs<D>& dofs)
    : RigidBody(shape, mass_properties<D>(shape, rho), dofs) {}

template <int D>
RigidBody<D>::RigidBody(const Shape<D>& shape, TotalMass m, const Dofs<D>& dofs)
    : RigidBody(shape, mass_properties<D>(shape, m), dofs) {}

template <int D>
RigidBody<D>::RigidBody(const Shape<D>& shape, const MassProperties<D>& mp, const Dofs<D>& dofs)
    : shape_(centred_on_mass<D>(shape)),
      com_(mp.com),
      mass_(mp.mass),
      inertia_(mp.inertia),
      dofs_(dofs) {
  if constexpr (D == 2) {
    inertia_inv_ = 1.0 / inertia_;
  } else {
    inertia_inv_ = inertia_.inverse();
    if (free_rotations() == 2)
      throw InputError("rigid body: rotation may be free about zero, one or three axes, not two");
  }
}

template <int D>
int RigidBody<D>::free_rotations() const {
  int n = 0;
  for (bool r : dofs_.rotate) n += r ? 1 : 0;
  return n;
}

template <int D>
void RigidBody<D>::set_state(const RigidState<D>& s) {
  state_.position = s.position;
  if constexpr (D == 2) {
    state_.orientation = s.orientation;
  } else {
    state_.orientation = s.orientation.normalized();
  }
  for (int k = 0; k < D; ++k) state_.velocity[k] = dofs_.translate[k] ? s.velocity[k] : 0.0;
  if constexpr (D == 2) {
    state_.angular_momentum = dofs_.rotate[0] ? s.angular_momentum : 0.0;
  } else {
    // Kept bit for bit when the rotation is free, so that a restored body repeats its motion.
    state_.angular_momentum = s.angular_momentum;
    if (free_rotations() != 3) set_velocity(state_.velocity, angular_velocity());
  }
}

template <int D>
void RigidBody<D>::set_pose(const Vec<D>& position, const Orientation<D>& orientation) {
  state_.position = position;
  if constexpr (D == 2) {
    state_.orientation = orientation;
  } else {
    // Keep the world angular velocity: the body-frame momentum follows the new orientation.
    const Vec<3> omega = angular_velocity();
    state_.orientation = orientation.normalized();
    state_.angular_momentum = inertia_ * (rotation().transpose() * omega);
  }
}

template <int D>
void RigidBody<D>::set_velocity(const Vec<D>& v, const AngularVec<D>& omega) {
  for (int k = 0; k < D; ++k) state_.velocity[k] = dofs_.translate[k] ? v[k] : 0.0;
  if constexpr (D == 2) {
    state_.angular_momentum = dofs_.rotate[0] ? inertia_ * omega : 0.0;
  } else {
    Vec<3> w = omega;
    for (int k = 0; k < 3; ++k)
      if (!dofs_.rotate[k]) w[k] = 0.0;
    state_.angular_momentum = inertia_ * (rotation().transpose() * w);
  }
}

template <int D>
Mat<D> RigidBody<D>::rotation() const {
  if constexpr (D == 2) {
    const double c = std::cos(state_.orientation), s = std::sin(state_.orientation);
    Mat<2> R;
    R << c, -s, s, c;
    return R;
  } else {
    return state_.orientation.toRotationMatrix();
  }
}

template <int D>
AngularVec<D> RigidBody<D>::angular_velocity() const {
  if constexpr (D == 2) {
    return inertia_inv_ * state_.angular_momentum;
  } else {
    return rotation() * (inertia_inv_ * state_.angular_momentum);
  }
}

template <int D>
AngularVec<D> RigidBody<D>::angular_momentum_world() const {
  if constexpr (D == 2) {
    return state_.angular_momentum;
  } else {
    return rotation() * state_.angular_momentum;
  }
}

template <int D>
Inertia<D> RigidBody<D>::inertia_world() const {
  if constexpr (D == 2) {
    return inertia_;
  } else {
    const Mat<3> R = rotation();
    return R * inertia_ * R.transpose();
  }
}

template <int D>
double RigidBody<D>::kinetic_energy() const {
  double rot;
  if constexpr (D == 2) {
    rot = 0.5 * state_.angular_momentum * state_.angular_momentum * inertia_inv_;
  } else {
    rot = 0.5 * state_.angular_momentum.dot(inertia_inv_ * state_.angular_momentum);
  }
  return 0.5 * mass_ * state_.velocity.squaredNorm() + rot;
}

template <int D>
void RigidBody<D>::kick(const Vec<D>& force, const AngularVec<D>& torque, double h) {
  for (int k = 0; k < D; ++k)
    if (dofs_.translate[k]) state_.velocity[k] += h * force[k] / mass_;
  if constexpr (D == 2) {
    if (dofs_.rotate[0]) state_.angular_momentum += h * torque;
  } else {
    const int n = free_rotations();
    if (n == 3) {
      state_.angular_momentum += h * (rotation().transpose() * torque);
    } else if (n == 1) {
      // Rotation about the fixed world axis e: I_ee domega/dt = tau . e, where I_ee = e . I_w e
      // does not change under rotations about e; the constraint torque takes the rest.
      int k = 0;
      while (!dofs_.rotate[k]) ++k;
      const Vec<3> e = Vec<3>::Unit(k);
      const double Iee = e.dot(inertia_world() * e);
      const double w = angular_velocity().dot(e) + h * torque[k] / Iee;
      state_.angular_momentum = inertia_ * (rotation().transpose() * (w * e));
    }
  }
}

template <int D>
void RigidBody<D>::drift(double h) {
  state_.position += h * state_.velocity;
  if constexpr (D == 2) {
    state_.orientation += h * inertia_inv_ * state_.angular_momentum;
  } else {
    const int n = free_rotations();
    if (n == 3) {
      const Vec<3> L0 = state_.angular_momentum;
      const Vec<3> L1 = midpoint_momentum(L0, inertia_inv_, h);
      // Body-frame rotation by the Cayley map of h omega_mid: R_{n+1} L1 = R_n L0 exactly.
      const Vec<3> half = 0.5 * h * (inertia_inv_ * (0.5 * (L0 + L1)));
      const Eigen::Quaterniond dq(1.0, half[0], half[1], half[2]);
      state_.orientation = (state_.orientation * dq.normalized()).normalized();
      state_.angular_momentum = L1;
    } else if (n == 1) {
      // Exact rotation about the fixed world axis; the body-frame momentum does not change.
      const Vec<3> omega = angular_velocity();
      const double angle = omega.norm() * h;
      if (angle != 0.0) {
        const Eigen::Quaterniond dq(Eigen::AngleAxisd(angle, omega.normalized()));
        state_.orientation = (dq * state_.orientation).normalized();
      }
    }
  }
}

template <int D>
void RigidBody<D>::step(const Vec<D>& force, const AngularVec<D>& torque, double h) {
  kick(force, torque, 0.5 * h);
  drift(h);
  kick(force, torque, 0.5 * h);
}

template <int D>
Vec<D> RigidBody<D>::position_of(const Vec<D>& r) const {
  return state_.position + rotation() * r;
}

template <int D>
Vec<D> RigidBody<D>::velocity_of(const Vec<D>& r) const {
  const Vec<D> Rr = rotation() * r;
  if constexpr (D == 2) {
    const double w = angular_velocity();
    return state_.velocity + w * Vec<2>(-Rr[1], Rr[0]);
  } else {
    return state_.velocity + angular_velocity().cross(Rr);
  }
}

template <int D>
void RigidBody<D>::place(const std::vector<Vec<D>>& r, std::vector<Vec<D>>& x,
                         std::vector<Vec<D>>& v) const {
  const Mat<D> R = rotation();
  x.resize(r.size());
  v.resize(r.size());
  const AngularVec<D> w = angular_velocity();
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec<D> Rr = R * r[i];
    x[i] = state_.position + Rr;
    if constexpr (D == 2) {
      v[i] = state_.velocity + w * Vec<2>(-Rr[1], Rr[0]);
    } else {
      v[i] = state_.velocity + w.cross(Rr);
    }
  }
}

template class RigidBody<2>;
template class RigidBody<3>;

}  // namespace sisph::rigid
