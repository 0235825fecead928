#pragma once
/// The numbering of the PPE's rows over the ranks (docs/method.md, step 7): the owned unknowns
/// are numbered contiguously per rank (a prefix sum of the local counts gives each rank's first
/// global row); ghosts take their owner's numbers by halo (the caller gathers `row` and `fixed`).
/// With stable rows (pressure.amg_reuse_steps > 1) every owned particle has a row, those that are
/// not unknowns fixed at p = 0, so the rows stay the same particles from step to step.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

#include "sisph/core/mpi.hpp"
#include "sisph/ppe/ppe_assembly.hpp"

namespace sisph {

struct PpeRows {
  std::vector<std::int64_t> row;    ///< global row of every particle (owned, ghosts), -1 none
  std::vector<std::uint8_t> fixed;  ///< stable rows: 1 where the row is the identity p = 0
  std::int64_t first = 0;           ///< this rank's first global row
  std::int64_t local = 0;           ///< this rank's rows
  std::int64_t global = 0;          ///< all ranks' rows
  bool closed = false;  ///< no free surface on any rank: nothing fixes the pressure level
  bool stable = false;  ///< every owned particle has a row
  /// The particles of the rows, in order (FNV-1a over their ids): the PPE solver reuses a
  /// preconditioner only for the same rows.
  std::uint64_t key = 0;

  [[nodiscard]] std::span<const std::int64_t> rows() const { return row; }
  [[nodiscard]] std::span<const std::uint8_t> fixed_rows() const { return fixed; }
  /// Whether particle i's pressure is an unknown (a row that is not fixed).
  [[nodiscard]] bool unknown(std::size_t i) const { return ppe_unknown(rows(), fixed_rows(), i); }
  /// The index of owned particle i's row among this rank's rows.
  [[nodiscard]] std::size_t local_index(std::size_t i) const {
    return static_cast<std::size_t>(row[i] - first);
  }
};

/// Numbers the rows of the n_owned owned particles (n_all with the ghosts). `is_unknown(i)`: the
/// owned particle's pressure is an unknown; `on_surface` counts the free-surface fluid (no rank
/// with any: a closed domain). `stable_allowed`: the scene asks for stable rows; a closed domain
/// numbers without them (its pinned, mean-free solve has no fixed rows). Collective.
template <class Unknown>
PpeRows number_ppe_rows(MPI_Comm comm, std::size_t n_owned, std::size_t n_all,
                        std::int64_t surface_count, bool stable_allowed,
                        std::span<const std::int64_t> gid, Unknown&& is_unknown) {
  PpeRows r;
  r.row.assign(n_all, -1);
  r.closed = all_sum(comm, surface_count) == 0;
  r.stable = stable_allowed && !r.closed;
  if (r.stable) r.fixed.assign(n_all, 0);
  for (std::size_t i = 0; i < n_owned; ++i) {
    const bool unknown = is_unknown(i);
    if (unknown || r.stable) r.row[i] = r.local++;
    if (r.stable) r.fixed[i] = unknown ? 0 : 1;
  }
  r.first = exclusive_scan(comm, r.local);
  for (std::size_t i = 0; i < n_owned; ++i)
    if (r.row[i] >= 0) r.row[i] += r.first;
  std::uint64_t key = 1469598103934665603ULL;
  for (std::size_t i = 0; i < n_owned; ++i)
    if (r.row[i] >= 0) key = (key ^ static_cast<std::uint64_t>(gid[i])) * 1099511628211ULL;
  r.key = key;
  r.global = all_sum(comm, r.local);
  return r;
}

}  // namespace sisph
