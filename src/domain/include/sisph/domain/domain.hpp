#pragma once
/// Domain decomposition: Zoltan recursive coordinate bisection (RCB) of the particles, migration of
/// particles that leave a rank's sub-domain, and the halo (ghost particles within a given width of
/// every sub-domain, periodic images included).
#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sisph/core/box.hpp"
#include "sisph/core/particles.hpp"
#include "sisph/domain/halo.hpp"
#include "sisph/scene/domain_params.hpp"

namespace sisph {

template <int D>
class Domain {
 public:
  Domain(MPI_Comm comm, const DomainParams& params);
  ~Domain();
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  /// Drops ghosts, wraps periodic coordinates into the box, and moves every owned particle to the
  /// rank that owns its position (re-partitioning first when the load has drifted or on the first
  /// call). A fluid particle outside a non-periodic side is removed (DomainParams::Outflow::Remove,
  /// counted in last_removed()); otherwise, and for a wall or body particle or a non-finite
  /// position, throws RunError naming the particle on every rank.
  void migrate(Particles<D>& particles);

  /// The fluid particles the last migrate() removed, summed over the ranks (the same on every
  /// rank): entry 2 k counts those below the lower side of axis k, 2 k + 1 those above the upper
  /// (a particle outside along several axes counts at the first).
  [[nodiscard]] const std::array<std::int64_t, 2 * D>& last_removed() const;

  /// Appends ghosts: a copy of every particle (owned by any rank) within `width` of this rank's
  /// sub-domain, and periodic images within `width` of the box; returns the plan that refreshes any
  /// field of those ghosts. Call after migrate(), once per neighbour rebuild.
  Halo<D> build_halo(Particles<D>& particles, double width) {
    return build_halo(particles, Vec<D>::Constant(width));
  }
  /// As above with a width of its own along each axis (width[k] along axis k).
  Halo<D> build_halo(Particles<D>& particles, const Vec<D>& width);

  /// Number of times the particles were re-partitioned (Zoltan LB_Partition calls).
  [[nodiscard]] int repartition_count() const;
  [[nodiscard]] const Box<D>& box() const;
  /// This rank's sub-domain [m]: its RCB box clipped to the domain box (the whole box before the
  /// first partition and at one rank). Every owned particle lies in it (closed) after migrate();
  /// the halo holds exactly the particles within `width` of it (per axis).
  [[nodiscard]] const Box<D>& subdomain() const;
  [[nodiscard]] MPI_Comm comm() const;

  /// This rank's partition state (Zoltan's serialised RCB cuts, empty before the first partition)
  /// for a checkpoint: restoring it at the same rank count makes the next migrate() assign every
  /// particle to the same rank as an uninterrupted run would.
  [[nodiscard]] std::vector<char> partition_state() const;
  /// Restores what partition_state() returned on this rank (at the same rank count) and the
  /// repartition count. Collective. An empty state leaves the domain unpartitioned.
  void restore_partition_state(const std::vector<char>& state, int repartitions);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sisph
