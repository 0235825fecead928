#pragma once
/// Exact wall geometry: where a wall's wetted surface is, which side is solid, and the mirror of a
/// wall particle across the surface into the fluid (its virtual marker, Asai et al. 2013).
///   box:      a solid block [lo, hi]; the surface is its boundary.
///   tank:     a container whose fluid side is the inner box [lo, hi] (open at the top along the
///             last axis unless closed); the solid is the shell `thickness` thick outside it.
///   cylinder: a solid circular cylinder (a disc in 2D) of `radius` about `centre`, along `axis`
///             in 3D, spanning `half_length` either side of `centre` along it (infinite by
///             default); its surface is the curved side and, when finite, the two flat ends.
/// Along periodic axes boxes and tanks have no extent (they span the periodic box).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "sisph/core/vec.hpp"

namespace sisph {

/// The point of a wall's surface nearest to a wall particle and the unit normal there pointing
/// into the fluid.
template <int D>
struct SurfacePoint {
  Vec<D> point;
  Vec<D> normal;
};

template <int D>
struct WallShape {
  enum class Type { Box, Tank, Cylinder };
  Type type = Type::Box;
  Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();  ///< box / tank inner faces
  double thickness = 0.0;                           ///< tank shell thickness
  bool open_top = true;                             ///< tank
  Vec<D> centre = Vec<D>::Zero();                   ///< cylinder
  Vec<D> axis = Vec<D>::UnitX();                    ///< cylinder (3D), unit
  double radius = 0.0;                              ///< cylinder
  /// Cylinder (3D): half its length along `axis`, about `centre` (the middle of the solid).
  double half_length = std::numeric_limits<double>::infinity();
  std::array<bool, 3> periodic{false, false, false};

  [[nodiscard]] WallShape translated(const Vec<D>& d) const {
    WallShape s = *this;
    s.lo += d;
    s.hi += d;
    s.centre += d;
    return s;
  }

  [[nodiscard]] bool bounded(int k) const { return !periodic[static_cast<std::size_t>(k)]; }

  /// Is x inside the solid (strictly, by more than `eps`)?
  [[nodiscard]] bool inside_solid(const Vec<D>& x, double eps = 0.0) const {
    switch (type) {
      case Type::Box:
        for (int k = 0; k < D; ++k)
          if (bounded(k) && (x[k] <= lo[k] + eps || x[k] >= hi[k] - eps)) return false;
        return true;
      case Type::Tank: {
        bool in_shell = true, behind_face = false;
        for (int k = 0; k < D; ++k) {
          if (!bounded(k)) continue;
          const bool open = open_top && k == D - 1;
          const double outer_lo = lo[k] - thickness;
          const double outer_hi =
              open ? std::numeric_limits<double>::infinity() : hi[k] + thickness;
          if (x[k] <= outer_lo || x[k] >= outer_hi) in_shell = false;
          if (x[k] < lo[k] - eps || (!open && x[k] > hi[k] + eps)) behind_face = true;
        }
        return in_shell && behind_face;
      }
      case Type::Cylinder:
        return radial(x).norm() < radius - eps && std::abs(axial(x)) < half_length - eps;
    }
    return false;
  }

  /// Surface points of the solid near a point x inside it (a wall particle), nearest first, with
  /// the normals into the fluid: for a box the foot on each face, for a tank the nearest point,
  /// for a cylinder the nearest point of its side and (finite in 3D) the foot on each end. The
  /// caller picks the first whose mirror lies in the fluid.
  [[nodiscard]] std::vector<SurfacePoint<D>> surface_candidates(const Vec<D>& x) const {
    std::vector<SurfacePoint<D>> out;
    switch (type) {
      case Type::Box: {
        std::vector<std::pair<double, int>> faces;
        for (int k = 0; k < D; ++k) {
          if (!bounded(k)) continue;
          faces.emplace_back(x[k] - lo[k], 2 * k);
          faces.emplace_back(hi[k] - x[k], 2 * k + 1);
        }
        std::sort(faces.begin(), faces.end());
        for (const auto& [dist, f] : faces) {
          const int k = f / 2;
          const bool upper = f % 2 == 1;
          SurfacePoint<D> s{x, Vec<D>::Zero()};
          s.point[k] = upper ? hi[k] : lo[k];
          s.normal[k] = upper ? 1.0 : -1.0;
          out.push_back(s);
        }
        break;
      }
      case Type::Tank: {
        // The nearest point of the (open-topped) inner box: the clamp of x. Behind an edge or a
        // corner it is the edge or corner itself, so the marker is the point reflection through it
        // and lies inside the fluid region, not behind the adjacent face.
        SurfacePoint<D> s{x, Vec<D>::Zero()};
        for (int k = 0; k < D; ++k) {
          if (!bounded(k)) continue;
          const bool open = open_top && k == D - 1;
          s.point[k] = open ? std::max(x[k], lo[k]) : std::clamp(x[k], lo[k], hi[k]);
        }
        const Vec<D> d = s.point - x;
        const double n = d.norm();
        if (n > 0.0) {
          s.normal = d / n;
          out.push_back(s);
        }
        break;
      }
      case Type::Cylinder: {
        // (distance, candidate): the side, then the ends of a finite cylinder.
        std::vector<std::pair<double, SurfacePoint<D>>> c;
        const Vec<D> r = radial(x);
        const double n = r.norm();
        if (n > 0.0) {
          SurfacePoint<D> s{x, r / n};
          s.point = x + (radius - n) * s.normal;
          c.emplace_back(std::abs(radius - n), s);
        }
        if constexpr (D == 3) {
          if (std::isfinite(half_length)) {
            const double a = axial(x);
            c.emplace_back(std::abs(half_length - a),
                           SurfacePoint<D>{x + (half_length - a) * axis, axis});
            c.emplace_back(std::abs(half_length + a),
                           SurfacePoint<D>{x - (half_length + a) * axis, -axis});
          }
        }
        std::stable_sort(c.begin(), c.end(),
                         [](const auto& p, const auto& q) { return p.first < q.first; });
        for (const auto& e : c) out.push_back(e.second);
        break;
      }
    }
    return out;
  }

 private:
  /// Component of x - centre across the axis (all of it in 2D).
  [[nodiscard]] Vec<D> radial(const Vec<D>& x) const {
    Vec<D> r = x - centre;
    if constexpr (D == 3) r -= r.dot(axis) * axis;
    return r;
  }
  /// Coordinate of x - centre along the axis (0 in 2D).
  [[nodiscard]] double axial(const Vec<D>& x) const {
    if constexpr (D == 3) return (x - centre).dot(axis);
    return 0.0;
  }
};

/// A rigid body's surface for the markers: its geometry in its own frame (given as functions, so
/// that this module does not depend on the rigid-body one) and its pose x = X + R r.
template <int D>
struct BodySurface {
  /// Nearest surface point and outward normal in the body frame.
  std::function<SurfacePoint<D>(const Vec<D>&)> nearest;
  /// Strictly inside by more than eps, body frame.
  std::function<bool(const Vec<D>&, double)> inside;
  Vec<D> centre = Vec<D>::Zero();
  Mat<D> rotation = Mat<D>::Identity();

  [[nodiscard]] bool inside_solid(const Vec<D>& x, double eps = 0.0) const {
    return inside(rotation.transpose() * (x - centre), eps);
  }
  /// Distance of x from the surface, negative inside.
  [[nodiscard]] double signed_distance(const Vec<D>& x) const {
    const Vec<D> r = rotation.transpose() * (x - centre);
    const SurfacePoint<D> b = nearest(r);
    return (r - b.point).dot(b.normal);
  }
  [[nodiscard]] std::vector<SurfacePoint<D>> surface_candidates(const Vec<D>& x) const {
    const SurfacePoint<D> b = nearest(rotation.transpose() * (x - centre));
    return {SurfacePoint<D>{centre + rotation * b.point, rotation * b.normal}};
  }
};

/// The walls of a scene, indexed by the tag of their particles, and the rigid bodies' surfaces,
/// indexed by the tag of theirs.
template <int D>
struct WallSet {
  std::vector<WallShape<D>> shapes;
  std::vector<BodySurface<D>> bodies;

  /// Index of a wall whose solid holds x (by more than eps), -1 if none; bodies count from
  /// shapes.size().
  [[nodiscard]] int solid_at(const Vec<D>& x, double eps = 0.0) const {
    for (std::size_t w = 0; w < shapes.size(); ++w)
      if (shapes[w].inside_solid(x, eps)) return static_cast<int>(w);
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].inside_solid(x, eps)) return static_cast<int>(shapes.size() + b);
    return -1;
  }

  /// Candidate surface points of a particle of wall w at x whose mirror does not fall inside
  /// another wall's solid (all of them if every mirror does), nearest first.
  /// Index `w` counts walls first, then bodies (as solid_at).
  [[nodiscard]] std::vector<SurfacePoint<D>> surface_candidates(std::size_t w, const Vec<D>& x,
                                                                double eps) const {
    auto all = w < shapes.size() ? shapes[w].surface_candidates(x)
                                 : bodies[w - shapes.size()].surface_candidates(x);
    std::vector<SurfacePoint<D>> ok;
    for (const auto& s : all) {
      const Vec<D> m = 2.0 * s.point - x;
      const int in = solid_at(m, eps);
      if (in < 0 || static_cast<std::size_t>(in) == w) ok.push_back(s);
    }
    return ok.empty() ? all : ok;
  }
  [[nodiscard]] std::size_t size() const { return shapes.size() + bodies.size(); }
};

}  // namespace sisph
