#pragma once
/// Wall pressure by extrapolation from the wall particle's own fluid neighbours f (Adami, Hu &
/// Adams 2012), with the hydrostatic correction of the wall's acceleration a_w and gravity g:
///   p_w sum_f W_wf = sum_f p_f W_wf + rho0 (g - a_w) . sum_f (x_w - x_f) W_wf
/// (the last term kept only where positive when the scene asks for no tension), as PPE rows
/// (boundary/wall_rows.hpp) with scale_w = sum_f W_wf. The alternative to the virtual-marker
/// pressure (boundary/virtual_markers.hpp); docs/method.md says when each applies.
#include <algorithm>
#include <span>
#include <vector>

#include "sisph/boundary/virtual_markers.hpp"
#include "sisph/boundary/wall_rows.hpp"
#include "sisph/core/particles.hpp"
#include "sisph/sph/pair_loop.hpp"

namespace sisph {

template <int D, class K>
WallRows extrapolated_pressure_rows(const NeighbourList& nl, std::span<const Vec<D>> x, const K& k,
                                    std::span<const Kind> kind, const SurfaceMotion<D>& motion,
                                    const Vec<D>& gravity, double rho0, bool no_tension) {
  WallRows rows;
  const std::size_t n = nl.n_rows();
  rows.scale.assign(n, 0.0);
  rows.rhs.assign(n, 0.0);
  rows.offsets.reserve(n + 1);
  const double support = k.support();
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != Kind::Fluid) {
      Vec<D> moment = Vec<D>::Zero();
      const auto first = rows.weight.size();
      double sum = 0.0;
      for (std::uint32_t j : nl.row(i)) {
        if (kind[j] != Kind::Fluid) continue;
        const Vec<D> rij = x[i] - x[j];
        const double r = rij.norm();
        if (r >= support) continue;
        const double w = k.w(r);
        rows.fluid.push_back(j);
        rows.weight.push_back(w);
        sum += w;
        moment += w * rij;
      }
      if (sum > 0.0) {
        for (auto e = first; e < rows.weight.size(); ++e) rows.weight[e] /= sum;
        const Vec<D>& a = motion.acceleration[i];
        // Without tension a wall pushes but never pulls: above the fluid (its weight pointing
        // away from the wall) the hydrostatic term would make the wall's pressure lower.
        const double hydro = rho0 * (gravity - a).dot(moment) / sum;
        rows.rhs[i] = no_tension ? std::max(0.0, hydro) : hydro;
        rows.scale[i] = sum;
      }
    }
    rows.offsets.push_back(static_cast<std::uint32_t>(rows.fluid.size()));
  }
  return rows;
}

}  // namespace sisph
