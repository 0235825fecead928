#include "sisph/contact/wall_distance.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace sisph::contact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Signed distance from the box [lo, hi] (bounds of infinity allowed, `skip` axes unbounded).
template <int D>
WallDistance<D> box_distance(const Vec<D>& lo, const Vec<D>& hi, const std::array<bool, 3>& skip,
                             const Vec<D>& x) {
  WallDistance<D> w;
  w.radius = kInf;
  Vec<D> clamp = x;
  bool outside = false;
  for (int k = 0; k < D; ++k) {
    if (skip[static_cast<std::size_t>(k)]) continue;
    clamp[k] = std::clamp(x[k], lo[k], hi[k]);
    outside = outside || clamp[k] != x[k];
  }
  if (outside) {
    const Vec<D> gap = x - clamp;
    w.distance = gap.norm();
    w.point = clamp;
    w.normal = gap / w.distance;
    return w;
  }
  // Inside: the nearest face.
  double best = kInf;
  for (int k = 0; k < D; ++k) {
    if (skip[static_cast<std::size_t>(k)]) continue;
    for (int side = 0; side < 2; ++side) {
      const double bound = side == 0 ? lo[k] : hi[k];
      const double d = side == 0 ? x[k] - lo[k] : hi[k] - x[k];
      if (d < best) {
        best = d;
        w.point = x;
        w.point[k] = bound;
        w.normal = Vec<D>::Zero();
        w.normal[k] = side == 0 ? -1.0 : 1.0;
      }
    }
  }
  w.distance = -best;
  return w;
}

template <int D>
WallDistance<D> tank_distance(const WallShape<D>& t, const Vec<D>& x) {
  Vec<D> inner_hi = t.hi, outer_lo = t.lo, outer_hi = t.hi;
  for (int k = 0; k < D; ++k) {
    outer_lo[k] -= t.thickness;
    outer_hi[k] += t.thickness;
  }
  if (t.open_top) inner_hi[D - 1] = outer_hi[D - 1] = kInf;
  const WallDistance<D> in = box_distance<D>(t.lo, inner_hi, t.periodic, x);
  const WallDistance<D> out = box_distance<D>(outer_lo, outer_hi, t.periodic, x);
  if (in.distance < 0.0) {  // in the cavity: its faces are the solid's surface, normals inward
    WallDistance<D> w = in;
    w.distance = -in.distance;
    w.normal = -in.normal;
    return w;
  }
  if (out.distance > 0.0) return out;  // outside the outer box
  // In the shell: the nearer of the inner boundary (outside `in`) and the outer one.
  if (in.distance <= -out.distance) {
    WallDistance<D> w = in;
    w.distance = -in.distance;
    w.normal = -in.normal;
    return w;
  }
  return out;
}

template <int D>
WallDistance<D> cylinder_distance(const WallShape<D>& c, const Vec<D>& x) {
  WallDistance<D> w;
  Vec<D> r = x - c.centre;
  double a = 0.0;
  if constexpr (D == 3) {
    a = r.dot(c.axis);
    r -= a * c.axis;
  }
  const double n = r.norm();
  Vec<D> u = Vec<D>::UnitX(), e = Vec<D>::Zero();
  if constexpr (D == 3) {
    e = c.axis;
    u = c.axis.unitOrthogonal();  // any radial direction on the axis itself
  }
  if (n > 0.0) u = r / n;
  // The rectangle (radial, axial) = [-inf, radius] x [-half_length, half_length] in the half plane.
  const std::array<bool, 3> none{false, false, false};
  const double hl = D == 3 ? c.half_length : kInf;
  const WallDistance<2> s =
      box_distance<2>(Vec<2>(-kInf, -hl), Vec<2>(c.radius, hl), none, Vec<2>(n, a));
  w.distance = s.distance;
  w.point = c.centre + s.point[0] * u + s.point[1] * e;
  w.normal = s.normal[0] * u + s.normal[1] * e;
  w.normal.normalize();
  // On the curved side (normal radial) the surface has the cylinder's radius.
  w.radius = std::abs(s.normal[1]) < 1e-12 ? c.radius : kInf;
  return w;
}

}  // namespace

template <int D>
WallDistance<D> wall_distance(const WallShape<D>& wall, const Vec<D>& x) {
  switch (wall.type) {
    case WallShape<D>::Type::Box:
      return box_distance<D>(wall.lo, wall.hi, wall.periodic, x);
    case WallShape<D>::Type::Tank:
      return tank_distance<D>(wall, x);
    case WallShape<D>::Type::Cylinder:
      return cylinder_distance<D>(wall, x);
  }
  return {};
}

template WallDistance<2> wall_distance<2>(const WallShape<2>&, const Vec<2>&);
template WallDistance<3> wall_distance<3>(const WallShape<3>&, const Vec<3>&);

}  // namespace sisph::contact
