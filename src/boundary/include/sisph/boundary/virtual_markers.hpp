#pragma once
/// Virtual-marker wall boundary (Asai, Fujimoto, Tanabe & Beppu 2013; docs/method.md): every wall
/// particle w near the fluid has a marker m, its mirror across the wall surface into the fluid.
/// Fluid values are interpolated at the marker, f_m = sum_j a_wj f_j over fluid particles j (owned
/// or ghost) within the kernel support of x_m, with first-order consistent (moving least squares)
/// weights, Shepard weights where the fluid around the marker is too sparse for them. From f_m:
///   velocity  u_w = V_r + R (u_m - V_r),  R = -n n^T + (2 s - 1)(I - n n^T)
///             (normal component mirrored: impermeable; tangential: s = 1 free slip, s = 0 no slip;
///             V_r = V_w, or for the predicted velocity V_w + dt ((g - A_w) . n) n)
///   pressure  p_w = p_m + rho0 (g - A_w) . (x_w - x_m)
/// with V_w, A_w the wall's velocity and acceleration and n the surface normal into the fluid.
/// The pressure relation was tried as a row of the PPE and is unstable (docs/method.md, step 6):
/// the wall pressure is extrapolated instead (boundary/wall_pressure.hpp).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "sisph/boundary/wall_geometry.hpp"
#include "sisph/core/particles.hpp"
#include "sisph/neighbours/neighbour_list.hpp"
#include "sisph/scene/marker_interpolation.hpp"
#include "sisph/sph/operators.hpp"

namespace sisph {

/// Markers of the owned particles (rows [0, n_owned)); fluid rows are empty.
template <int D>
struct MarkerStencil {
  std::vector<std::uint32_t> offsets{0};  ///< CSR over owned particles
  std::vector<std::uint32_t> index;       ///< fluid particles around the marker
  std::vector<double> weight;             ///< a_wj, summing to 1 over a row
  std::vector<Vec<D>> marker;             ///< x_m (x_w itself where the wall has no marker)
  std::vector<Vec<D>> normal;             ///< n (zero where there is no marker)
  std::vector<std::uint8_t> active;       ///< a wall row whose marker is wet (in the fluid)
  /// A wall row out of the water (above the water line, beside a splash): its marker is not
  /// covered and its support holds more air than fluid, V sum_f W(x_m - x_f) < V n0 - V sum_f W -
  /// V sum_s W(x_m - x_s) (s every non-fluid particle; V n0 the full support). Unlike the absolute
  /// wetness this does not take the wall particles behind an edge or a corner, whose markers share
  /// their support with the walls, for dry. Such a wall particle does not stand in for fluid in
  /// the free-surface test (sph/operators.hpp, free_surface). Computed in 3D only (all 0 in 2D,
  /// where the solver does not use it).
  std::vector<std::uint8_t> dry;
  std::size_t markers_in_solid = 0;  ///< markers inside another wall (covered: inactive)
  std::size_t n_walls = 0;  ///< surfaces [0, n_walls) are walls, the rest bodies (state_index)

  /// Index of particle i's wall or body among the surfaces (walls first, then bodies).
  [[nodiscard]] std::size_t state_index(Kind kind, std::int32_t tag) const {
    return kind == Kind::Body ? n_walls + static_cast<std::size_t>(tag)
                              : static_cast<std::size_t>(tag);
  }

  [[nodiscard]] std::size_t n_rows() const { return offsets.size() - 1; }

  /// f_m of row w (zero of T where inactive).
  template <class T>
  [[nodiscard]] T interpolate(std::size_t w, std::span<const T> f) const {
    T s = zero_of<T>();
    for (auto e = offsets[w]; e < offsets[w + 1]; ++e) s += weight[e] * f[index[e]];
    return s;
  }
};

/// Builds the markers of the owned wall particles within `reach` of their wall's surface (deeper
/// ones never meet fluid) and their interpolation weights from the fluid among x (owned and
/// ghosts; the halo must reach 2 reach + support beyond the sub-domain). A marker is wet when the
/// fluid's kernel sum there, V sum_j W(x_m - x_j), is at least `min_wetness` (a marker on a lattice
/// next to a plane wall has about 0.7, one a spacing above the free surface about 0.3): a dry
/// marker (in the air above the water line, under a splash) would extrapolate, so its wall
/// particle takes the wall's own velocity and p = 0.
template <int D, class K>
MarkerStencil<D> build_marker_stencil(std::span<const Vec<D>> x, std::span<const Kind> kind,
                                      std::span<const std::int32_t> tag, std::size_t n_owned,
                                      const WallSet<D>& walls, const K& k, double volume,
                                      double reach, MarkerInterpolation interp,
                                      double min_wetness = 0.5) {
  MarkerStencil<D> st;
  st.n_walls = walls.shapes.size();
  st.offsets.reserve(n_owned + 1);
  st.marker.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n_owned));
  st.normal.assign(n_owned, Vec<D>::Zero());
  st.active.assign(n_owned, 0);
  st.dry.assign(n_owned, 0);
  const double support = k.support(), s2 = support * support;
  const double eps = 1e-9 * k.h;

  std::vector<std::uint32_t> fluid;
  std::vector<Vec<D>> xf;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (kind[j] == Kind::Fluid) {
      fluid.push_back(static_cast<std::uint32_t>(j));
      xf.push_back(x[j]);
    }
  const CellGrid<D> grid(std::span<const Vec<D>>(xf), support);
  std::vector<Vec<D>> xsolid;
  if constexpr (D == 3)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (kind[j] != Kind::Fluid) xsolid.push_back(x[j]);
  const CellGrid<D> solid_grid(std::span<const Vec<D>>(xsolid), support);
  const double full = volume * lattice_number_density<D>(k, std::pow(volume, 1.0 / D));
  // V sum_j W(x_m - x_j) over the points of one grid.
  auto kernel_sum = [&](const CellGrid<D>& g, const std::vector<Vec<D>>& pts, const Vec<D>& xm) {
    double sum = 0.0;
    g.for_each_candidate(xm, [&](std::uint32_t c) {
      const double r2 = (pts[c] - xm).squaredNorm();
      if (r2 < s2) sum += volume * k.w(std::sqrt(r2));
    });
    return sum;
  };

  using Moment = Eigen::Matrix<double, D + 1, D + 1>;
  using Basis = Eigen::Matrix<double, D + 1, 1>;
  std::vector<std::uint32_t> near;
  std::vector<double> w;
  for (std::size_t i = 0; i < n_owned; ++i) {
    // Walls' tags index walls.shapes, bodies' tags walls.bodies.
    const std::size_t surface = st.state_index(kind[i], tag[i]);
    if (kind[i] != Kind::Fluid && tag[i] >= 0 && surface < walls.size()) {
      // The nearest surface point whose marker is wet (a box's face towards the fluid).
      bool found = false;
      double wet = 0.0, kept_wet = 0.0;  // the kept marker's fluid kernel sum
      for (const auto& sp : walls.surface_candidates(surface, x[i], eps)) {
        if ((sp.point - x[i]).norm() >= reach) break;
        const Vec<D> xm = 2.0 * sp.point - x[i];
        near.clear();
        w.clear();
        wet = 0.0;
        grid.for_each_candidate(xm, [&](std::uint32_t c) {
          const double r2 = (xf[c] - xm).squaredNorm();
          if (r2 < s2) {
            near.push_back(fluid[c]);
            w.push_back(k.w(std::sqrt(r2)));
            wet += volume * w.back();
          }
        });
        if (!found || wet >= min_wetness) {
          st.marker[i] = xm;
          st.normal[i] = sp.normal;
          kept_wet = wet;
        }
        found = true;
        if (wet >= min_wetness) break;
      }
      if (found) {
        const Vec<D> xm = st.marker[i];
        // A marker inside another wall (a tank's floor under a gate or a pier) is covered: no
        // fluid reaches that wall particle, its stencil would only catch fluid at the other
        // wall's edges.
        const int in = walls.solid_at(xm, eps);
        const bool covered = in >= 0 && static_cast<std::size_t>(in) != surface;
        if (covered) ++st.markers_in_solid;
        if (D == 3 && !covered) {
          // The kept marker's sum, not `wet`: that belongs to the last candidate tried.
          const double fluid_sum = kept_wet;
          // Dry: fluid_sum < full - fluid_sum - solid_sum; the solid sum only where it decides.
          if (fluid_sum == 0.0)
            st.dry[i] = 1;
          else if (2.0 * fluid_sum < full)
            st.dry[i] = 2.0 * fluid_sum + kernel_sum(solid_grid, xsolid, xm) < full ? 1 : 0;
        }
        if (!covered && !near.empty() && wet >= min_wetness) {
          // Moment matrix of the linear basis (1, (x_j - x_m) / h); its weights reproduce
          // constant and linear fields exactly. Shepard where it is near singular.
          Moment m = Moment::Zero();
          for (std::size_t e = 0; e < near.size(); ++e) {
            Basis b;
            b[0] = 1.0;
            b.template tail<D>() = (x[near[e]] - xm) / k.h;
            m += w[e] * b * b.transpose();
          }
          bool linear = interp == MarkerInterpolation::Linear && near.size() > D + 1;
          Basis c = Basis::Zero();
          if (linear) {
            const Eigen::SelfAdjointEigenSolver<Moment> es(m, Eigen::EigenvaluesOnly);
            const auto ev = es.eigenvalues();
            linear = ev[0] > 1e-3 * ev[D];
            if (linear) c = m.ldlt().solve(Basis::Unit(0));
          }
          double sum = 0.0;
          for (std::size_t e = 0; e < near.size(); ++e) {
            if (linear) {
              Basis b;
              b[0] = 1.0;
              b.template tail<D>() = (x[near[e]] - xm) / k.h;
              w[e] *= c.dot(b);
            }
            sum += w[e];
          }
          for (std::size_t e = 0; e < near.size(); ++e) {
            st.index.push_back(near[e]);
            st.weight.push_back(w[e] / sum);
          }
          st.active[i] = 1;
        }
      }
    }
    st.offsets.push_back(static_cast<std::uint32_t>(st.index.size()));
  }
  return st;
}

/// The motion of the surface each wall or body particle belongs to, at the particle: velocity
/// V_w and acceleration A_w (a wall's translation; on a rigid body V + omega x r and
/// A + alpha x r + omega x (omega x r), r from its centre of mass), and the surface's slip ratio.
/// Indexed like the particles; the entries of fluid particles are not used.
template <int D>
struct SurfaceMotion {
  std::vector<Vec<D>> velocity;
  std::vector<Vec<D>> acceleration;
  std::vector<double> slip;

  void resize(std::size_t n) {
    velocity.assign(n, Vec<D>::Zero());
    acceleration.assign(n, Vec<D>::Zero());
    slip.assign(n, 0.0);
  }
};

/// Velocity field with the wall entries of the owned particles replaced by their marker values:
/// u_w = V_r + R (u_m - V_r) (V_w alone where the wall has no fluid at its marker), mirrored about
/// the reference velocity V_r = V_w + kick ((g - A_w) . n) n. The viscous term at the start of the
/// step passes kick = 0 (V_r = V_w); the divergence of the predicted field u* passes kick = dt: u*
/// carries the body force's dt g, and the wall's pressure rows hold its normal part against the
/// wall (the gradient rho0 (g - A_w) . n), whose correction takes V_r back to V_w. Fluid at rest
/// then has div u* = 0 at the wall as everywhere else (docs/method.md, step 6). The tangential
/// part of the body force is not held by the wall (it drives a channel flow), so the no-slip
/// mirror stays about V_w.
template <int D>
void apply_marker_velocity(const MarkerStencil<D>& st, std::span<const Kind> kind,
                           const SurfaceMotion<D>& motion, std::span<Vec<D>> u,
                           const Vec<D>& gravity = Vec<D>::Zero(), double kick = 0.0) {
  const auto uc = std::span<const Vec<D>>(u.data(), u.size());
  std::vector<Vec<D>> out(st.n_rows());
  for (std::size_t i = 0; i < st.n_rows(); ++i) {
    if (kind[i] == Kind::Fluid) continue;
    const Vec<D>& V = motion.velocity[i];
    if (!st.active[i]) {
      out[i] = V;
      continue;
    }
    const Vec<D>& n = st.normal[i];
    const Vec<D> ref = V + kick * n.dot(gravity - motion.acceleration[i]) * n;
    const Vec<D> rel = st.interpolate(i, uc) - ref;
    const double un = n.dot(rel);
    const Vec<D> tangential = rel - un * n;
    out[i] = ref - un * n + (2.0 * motion.slip[i] - 1.0) * tangential;
  }
  for (std::size_t i = 0; i < st.n_rows(); ++i)
    if (kind[i] != Kind::Fluid) u[i] = out[i];
}

}  // namespace sisph
