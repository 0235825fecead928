#pragma once
/// Exact signed distance of a point from a wall's solid (boundary/wall_geometry.hpp), with the
/// nearest point of the solid's surface and the unit normal there pointing out of the solid (into
/// the fluid side). Box: the solid block [lo, hi]. Tank: the shell between the inner box [lo, hi]
/// (open along the last axis when open_top) and the outer box `thickness` further out (its top
/// open too); a point in the cavity is at the distance of the nearest inner face, a point outside
/// at that of the outer box, a point in the shell at minus the nearer of the two. Cylinder: the
/// solid circular cylinder (disc in 2D), finite when half_length is. Periodic axes have no faces.
/// Where the nearest point is an edge or corner outside the solid the normal is the direction from
/// it to the point (the gradient of the distance).
#include "sisph/boundary/wall_geometry.hpp"
#include "sisph/core/vec.hpp"

namespace sisph::contact {

template <int D>
struct WallDistance {
  Vec<D> point = Vec<D>::Zero();   ///< nearest point of the solid's surface
  Vec<D> normal = Vec<D>::Zero();  ///< unit, out of the solid
  double distance = 0.0;           ///< positive outside the solid, negative inside
  /// Principal radius of the surface at the point for a Hertz contact: infinity on flat faces,
  /// the radius on a cylinder's curved side.
  double radius = 0.0;
};

template <int D>
WallDistance<D> wall_distance(const WallShape<D>& wall, const Vec<D>& x);

}  // namespace sisph::contact
