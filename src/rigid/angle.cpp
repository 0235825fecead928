#include "sisph/rigid/angle.hpp"

#include <cmath>
#include <numbers>

namespace sisph::rigid {

double wrap_angle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  double w = std::remainder(a, two_pi);  // in [-pi, pi]
  if (w <= -std::numbers::pi) w += two_pi;
  return w;
}

double angle_about(const Mat<3>& R, const Vec<3>& axis, const Vec<3>& reference) {
  const Vec<3> e = axis.normalized();
  const Vec<3> u = reference - reference.dot(e) * e;
  const Vec<3> v0 = R * reference;
  const Vec<3> v = v0 - v0.dot(e) * e;
  return wrap_angle(std::atan2(e.dot(u.cross(v)), u.dot(v)));
}

double flume_angle(double orientation_2d) { return wrap_angle(-orientation_2d); }

double flume_angle(const Eigen::Quaterniond& orientation_3d) {
  return angle_about(orientation_3d.toRotationMatrix(), Vec<3>::UnitY(), Vec<3>::UnitX());
}

double AngleUnwrapper::operator()(double wrapped) {
  if (!started_) {
    started_ = true;
    value_ = wrapped;
  } else {
    value_ += wrap_angle(wrapped - last_);
  }
  last_ = wrapped;
  return value_;
}

}  // namespace sisph::rigid
