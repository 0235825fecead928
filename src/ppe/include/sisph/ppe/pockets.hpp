#pragma once
/// Pockets of the PPE: sets of unknowns that refer only to each other. A fluid row couples to its
/// neighbours within the kernel support, fluid or wall, and a wall row to the fluid of its
/// extrapolation (ppe_assembly.hpp); a row that refers to a particle whose pressure is no unknown
/// (a free-surface particle, a dry wall: p = 0) is anchored by it. A set of unknowns with no such
/// reference anywhere, where the domain has a free surface elsewhere, is singular: any constant
/// added to it solves its rows. Two fluid particles left in a tank's bottom corner by the 2D
/// dam break behind a gate (inputs/dambreak_gate_2d.yaml at 2 ranks), each the other's only fluid
/// neighbour among the walls extrapolated from them, were solved to p = 4.5e20 Pa, and the next
/// step's PPE diverged from that guess. The caller puts a pocket's fluid on the free surface
/// (docs/method.md, step 5).
#include <cstdint>
#include <span>
#include <vector>

#include "sisph/core/particles.hpp"
#include "sisph/neighbours/neighbour_list.hpp"

namespace sisph {

/// The owned fluid unknowns in pockets (1), over the rows [0, nl.n_rows()) of the owned
/// particles. `unknown` is a flag per particle, owned and ghost; `x` the positions the rows are
/// made at; `support` the kernel's. `gather(v)` fills the ghosts of a per-particle vector from
/// their owners, `any(b)` is true on every rank when b is on some rank. A domain without any
/// anchor (closed, its pressure fixed up to a constant by the solver) has no pocket. Collective.
template <int D, class Gather, class Any>
std::vector<std::uint8_t> ppe_pockets(const NeighbourList& nl, std::span<const Kind> kind,
                                      std::span<const Vec<D>> x,
                                      std::span<const std::uint8_t> unknown, double support,
                                      Gather&& gather, Any&& any) {
  const std::size_t n = nl.n_rows();
  const double s2 = support * support;
  // A pair enters a row: fluid with fluid, or fluid with a wall or body (a wall row refers to
  // fluid only), within the support.
  auto coupled = [&](std::size_t i, std::size_t j) {
    if (kind[i] != Kind::Fluid && kind[j] != Kind::Fluid) return false;
    return (x[i] - x[j]).squaredNorm() < s2;
  };
  std::vector<std::uint8_t> anchored(kind.size(), 0);
  std::vector<std::size_t> queue;
  bool any_anchor = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!unknown[i]) continue;
    for (const auto j : nl.row(i))
      if (j != i && !unknown[j] && coupled(i, j)) {
        anchored[i] = 1;
        queue.push_back(i);
        any_anchor = true;
        break;
      }
  }
  if (!any(any_anchor)) return std::vector<std::uint8_t>(n, 0);
  // Spread over this rank's rows, then over the ranks through the ghosts, until no rank changes.
  for (;;) {
    while (!queue.empty()) {
      const std::size_t i = queue.back();
      queue.pop_back();
      for (const auto j : nl.row(i))
        if (j < n && unknown[j] && !anchored[j] && coupled(i, j)) {
          anchored[j] = 1;
          queue.push_back(j);
        }
    }
    gather(anchored);
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!unknown[i] || anchored[i]) continue;
      for (const auto j : nl.row(i))
        if (j >= n && anchored[j] && coupled(i, j)) {
          anchored[i] = 1;
          queue.push_back(i);
          changed = true;
          break;
        }
    }
    if (!any(changed)) break;
  }
  std::vector<std::uint8_t> pocket(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    pocket[i] = kind[i] == Kind::Fluid && unknown[i] && !anchored[i] ? 1 : 0;
  return pocket;
}

}  // namespace sisph
