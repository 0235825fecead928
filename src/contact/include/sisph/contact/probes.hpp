#pragma once
/// Contact probes: the points of a body's surface (body frame) whose penetration into another
/// solid is measured against that solid's exact signed distance. No particle lattice is involved:
/// the spacing is a contact parameter and the stiffness of a contact does not depend on it.
///
/// Curved bodies (a sphere; a disc, which is the 2D sphere and the 2D cylinder) have one probe at
/// the centre with an offset rho equal to the radius: its gap from a solid is the solid's signed
/// distance at the centre minus the radius, exact for a plane, a box, a cylinder wall or another
/// sphere, and the contact is one Hertz contact of R* from the two radii.
///
/// Boxes and unions of boxes have probes of three kinds, each a Hertz point contact carrying a
/// share (weight) of one feature, so that a feature as a whole is one Hertz contact whatever the
/// spacing:
///   - faces: coplanar exposed faces of the same orientation form one face of area A (length in
///     2D); it is cut into cells of side at most `spacing` and a probe sits at each cell centre
///     with weight (cell area)/A and the equivalent radius R_f = sqrt(A/pi) (3D) or A/2 (2D, half
///     the face's length). A face pressed flat on a plane to a depth delta thus carries
///     4/3 E* sqrt(R_f) delta^1.5 in total, and the weights of its probes sum to one.
///   - edges (3D): each straight edge (collinear pieces joined) is cut into segments of length at
///     most `spacing`, a probe at each segment's midpoint with weight (segment)/(edge length) and
///     the radius `edge_radius` (the rounding of a real edge): a box tipped onto an edge rests on
///     one Hertz contact of that radius.
///   - corners (vertices: the ends of edges in 3D where edges of two directions meet, the ends of
///     faces in 2D): one probe of weight one and radius `edge_radius`.
/// A 3D cylinder has spine probes along its axis (segment midpoints, at most `spacing` apart,
/// weight (segment)/(length), offset and radius its radius: lying on a plane it is one Hertz
/// contact of R = radius spread along its length, exact for the plane's distance at any tilt),
/// its two end discs as faces (the cells of a square grid of side `spacing` whose centres fall in
/// the disc, weights normalised to one, R_f = radius) and its two rims as edges (points at most
/// `spacing` apart round the circle, weight 1/count, radius `edge_radius`).
/// A box resting face-down touches with its face and, at the same depth, the edges and corners
/// around it; the total stiffness is that of the face plus those features, fixed by the geometry
/// and the two radii, not by the spacing (the spacing sets how smoothly the pressure under a
/// rocking face is resolved). How the points share the effective mass is in contact_load.hpp.
///
/// 2D: forces are per unit depth and the law is the same point law (a disc is one Hertz contact
/// of its radius, a face one of half its length, the force read as per unit depth). It is softer
/// than a line contact: the 2D PLA girder set down on a concrete pier goes 90 um deep
/// (test_resting.cpp), 0.9 % of d0 = 1 cm.
#include <vector>

#include "sisph/core/vec.hpp"
#include "sisph/rigid/shape.hpp"

namespace sisph::contact {

template <int D>
struct Probe {
  Vec<D> r = Vec<D>::Zero();  ///< body frame, relative to the centre of mass
  double rho = 0.0;           ///< offset: the surface is rho from r along the contact normal
  double radius = 0.0;        ///< curvature radius for R*
  double weight = 1.0;        ///< share of the feature
  /// A cylinder's spine (3D): the unit axis in the body frame, zero otherwise. The surface is then
  /// the circle of radius rho about r across the axis: its point nearest a solid of normal n is
  /// rho |n_perp| from r, n_perp the part of n across the axis.
  Vec<D> axis = Vec<D>::Zero();
};

/// The probes of a shape (centred on its mass, as RigidBody::shape()). `edge_radius` <= 0 takes a
/// tenth of the smallest half extent of the box or of the union's parts (of the radius and half
/// length of a cylinder). Throws InputError for a non-positive spacing on a box or a 3D cylinder.
template <int D>
std::vector<Probe<D>> make_probes(const rigid::Shape<D>& shape, double spacing, double edge_radius);

/// The radius of a body for Hertz contacts against its surface: a sphere's or disc's radius,
/// infinity for a flat-faced solid.
template <int D>
double surface_radius(const rigid::Shape<D>& shape);

}  // namespace sisph::contact
