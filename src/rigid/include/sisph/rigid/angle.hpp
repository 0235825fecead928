#pragma once
/// The body's rotation angle about the axis across the flume, continuous in time.
///
/// Convention (flow along +x, vertical +z in 3D / +y in 2D): the angle is positive when the
/// body's upstream (-x) edge rises. In 3D that is the right-handed angle about +y (the axis
/// across the flume) of the body's x axis; in 2D, where the orientation is the counter-clockwise
/// angle theta about +z, it is -theta (the 2D plane x-y is the 3D plane x-z seen from -y).
#include "sisph/core/vec.hpp"
#include "sisph/rigid/body.hpp"

namespace sisph::rigid {

/// a - 2 pi k in (-pi, pi].
double wrap_angle(double a);

/// Right-handed angle in (-pi, pi] about the unit `axis` from `reference` to R * reference, both
/// projected on the plane normal to the axis (reference must not be parallel to the axis). It is
/// undefined (returns 0) when R * reference is parallel to the axis, e.g. a 3D body whose x axis
/// has turned to point across the flume.
double angle_about(const Mat<3>& R, const Vec<3>& axis, const Vec<3>& reference);

/// The flume angle of an orientation, wrapped to (-pi, pi].
double flume_angle(double orientation_2d);
double flume_angle(const Eigen::Quaterniond& orientation_3d);

/// Unwraps a sequence of wrapped angles: the first sample is returned as is, every later one is
/// the previous result plus the change wrapped to (-pi, pi], so the angle must change by less
/// than pi between samples.
class AngleUnwrapper {
 public:
  double operator()(double wrapped);
  [[nodiscard]] double value() const { return value_; }
  [[nodiscard]] double last_sample() const { return last_; }
  /// Continues a saved sequence (a checkpoint): its unwrapped value and last wrapped sample.
  void resume(double value, double last_sample) {
    started_ = true;
    value_ = value;
    last_ = last_sample;
  }

 private:
  bool started_ = false;
  double last_ = 0.0, value_ = 0.0;
};

}  // namespace sisph::rigid
