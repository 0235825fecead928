#pragma once
/// Particles of a scene's geometry, generated in parallel: the lattice points of every primitive
/// are numbered, each rank makes a contiguous range of those numbers, and the global id is the
/// primitive's offset plus the point's number, so ids do not depend on the rank count. Migration
/// then sends each particle to its owner.
#include <mpi.h>

#include <cstdint>

#include "sisph/boundary/wall_geometry.hpp"
#include "sisph/core/particles.hpp"
#include "sisph/rigid/body.hpp"
#include "sisph/rigid/shape.hpp"
#include "sisph/scene/scene.hpp"

namespace sisph {

template <int D>
Particles<D> generate_particles(MPI_Comm comm, const Scene& scene);

/// The exact geometry of the scene's walls at t = 0, in the order of scene.walls (the tag of their
/// particles), periodic axes from the domain.
template <int D>
WallSet<D> wall_set(const Scene& scene);

/// A body's geometry in its shape frame (src/rigid) and its initial rotation (shape to world).
template <int D>
rigid::Shape<D> body_shape(const BodySpec& b);
template <int D>
Mat<D> body_rotation(const BodySpec& b);
/// The rigid body of a scene body: mass properties exactly from its shape and density (or mass),
/// degrees of freedom from its motion (fixed: none; planar, 3D: x, z and the rotation about y),
/// the initial pose (`position` places the shape frame's origin) and velocities (`velocity` is the
/// centre of mass's).
template <int D>
rigid::RigidBody<D> make_body(const BodySpec& b);
/// A body's surface for the virtual markers at the pose (X, R) of its centre of mass.
template <int D>
BodySurface<D> body_surface(const rigid::RigidBody<D>& body, const Vec<D>& X, const Mat<D>& R);
/// A world point in a body's shape frame at its initial pose.
template <int D>
Vec<D> body_frame(const BodySpec& b, const Vec<D>& x) {
  return body_rotation<D>(b).transpose() * (x - to_vec<D>(b.position));
}

/// Global particle counts per kind, as generate_particles would make them (collective).
struct ParticleCounts {
  std::int64_t fluid = 0, wall = 0, body = 0;
  [[nodiscard]] std::int64_t total() const { return fluid + wall + body; }
};

template <int D>
ParticleCounts count_particles(MPI_Comm comm, const Particles<D>& p);

}  // namespace sisph
