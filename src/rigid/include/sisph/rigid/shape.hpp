#pragma once
/// Rigid-body geometry as value types (box, cylinder, union of boxes, sphere) with exact mass
/// properties, point-inside tests, nearest surface points and the body's particles. All coordinates
/// are in the body frame; docs/rigid-bodies.md has the formulas.
#include <array>
#include <type_traits>
#include <variant>
#include <vector>

#include "sisph/core/vec.hpp"

namespace sisph::rigid {

/// Box centred at the body-frame origin, aligned with the body axes.
template <int D>
struct BoxShape {
  Vec<D> half;  ///< half extents, all > 0
};

/// Cylinder centred at the origin. In 3D its axis is body axis `axis` (0, 1 or 2) and `length` is
/// the full length along it; in 2D it is a disc and `length` and `axis` are not used.
template <int D>
struct CylinderShape {
  double radius = 0.0;
  double length = 0.0;
  int axis = 2;
};

/// Sphere of `radius` centred at the origin (the contact validation cases). In 2D it is a disc, the
/// same solid as a 2D CylinderShape.
template <int D>
struct SphereShape {
  double radius = 0.0;
};

/// One box of a union: centre `offset` and half extents `half` in the body frame.
template <int D>
struct BoxPart {
  Vec<D> offset;
  Vec<D> half;
};

/// A face of an axis-aligned solid: the rectangle (segment in 2D) [lo, hi] with lo[axis] ==
/// hi[axis] and outward normal `sign` * e_axis.
template <int D>
struct Face {
  Vec<D> lo, hi;
  int axis = 0;
  int sign = 1;
};

/// Union of non-overlapping boxes (a girder section: deck plus webs). Construct it with
/// make_box_union(), which also records the exposed faces (faces shared by touching parts are
/// interior and excluded) for the nearest-surface query.
template <int D>
struct BoxUnion {
  std::vector<BoxPart<D>> parts;
  std::vector<Face<D>> faces;
};

/// Builds a union and its exposed faces; throws InputError when the list is empty, a half extent
/// is not positive, or two parts overlap (share volume).
template <int D>
BoxUnion<D> make_box_union(std::vector<BoxPart<D>> parts);

template <int D>
using Shape = std::variant<BoxShape<D>, CylinderShape<D>, BoxUnion<D>, SphereShape<D>>;

/// Moment of inertia: the scalar about the out-of-plane axis in 2D, the full 3x3 tensor in 3D.
template <int D>
using Inertia = std::conditional_t<D == 2, double, Mat<3>>;

template <int D>
Inertia<D> zero_inertia() {
  if constexpr (D == 2) {
    return 0.0;
  } else {
    return Mat<3>::Zero();
  }
}

/// Mass, centre of mass (body frame) and inertia tensor about the centre of mass (body frame).
/// In 2D mass and inertia are per unit depth.
template <int D>
struct MassProperties {
  double mass = 0.0;
  Vec<D> com = Vec<D>::Zero();
  Inertia<D> inertia = zero_inertia<D>();
};

/// Uniform density, or a total mass (density = mass / volume).
struct Density {
  double value;
};
struct TotalMass {
  double value;
};

/// Volume (area per unit depth in 2D).
template <int D>
double volume(const Shape<D>& s);

/// Throws InputError unless every extent is positive and a 3D cylinder's axis is 0, 1 or 2 (the
/// mass properties and the body constructor check this).
template <int D>
void check_shape(const Shape<D>& s);

template <int D>
MassProperties<D> mass_properties(const Shape<D>& s, Density rho);
template <int D>
MassProperties<D> mass_properties(const Shape<D>& s, TotalMass m);

/// The same solid translated by -com, so that its centre of mass is the body-frame origin (boxes
/// and cylinders are returned unchanged).
template <int D>
Shape<D> centred_on_mass(const Shape<D>& s);

/// Axis-aligned bounding box of the solid in the body frame.
template <int D>
std::array<Vec<D>, 2> bounds(const Shape<D>& s);

/// True when p is inside the solid or on its surface.
template <int D>
bool inside(const Shape<D>& s, const Vec<D>& p);

/// Nearest point on the surface, outward unit normal and signed distance (negative inside).
/// The normal is the face normal at the nearest point; when p is outside and the nearest point is
/// on an edge or a corner it is (p - point) / |p - point| (the normal of the rounded offset
/// surface), which coincides with the face normal away from edges.
template <int D>
struct SurfacePoint {
  Vec<D> point;
  Vec<D> normal;
  double distance = 0.0;
};
template <int D>
SurfacePoint<D> nearest_surface(const Shape<D>& s, const Vec<D>& p);

/// Body-frame positions of the body's particles: the lattice lo + (i + 1/2) d0 anchored at the
/// lower corner of the bounding box, keeping the points inside the solid at a depth below the
/// surface less than layers * d0 (layers <= 0: all interior points, a solid fill). A box whose
/// extents are multiples of d0 gets its outer particles d0/2 inside each face, like the walls.
template <int D>
std::vector<Vec<D>> body_particles(const Shape<D>& s, double d0, int layers);

}  // namespace sisph::rigid
