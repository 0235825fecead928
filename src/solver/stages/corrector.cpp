// The end of the step (docs/method.md, steps 9-10): the work each particle cost, the corrector,
// particle shifting, and the guards on the fluid.
#include <limits>

#include "../surfaces.hpp"
#include "sisph/core/box.hpp"
#include "sisph/sph/operators.hpp"
#include "stages.hpp"

namespace sisph::stages {

/// Each owned particle's share of the step's work, for the next partition (Particles::load), in
/// units of an interior fluid particle's: a fixed part per particle (migration, sort, halo,
/// per-particle loops), half of the rest its pair loops and half its row of the PPE (the solve
/// and the AMG set-up were about half of a 3D step). Pair loops: a fluid particle's neighbour
/// row; a wall or body particle's fluid row (its pressure row) and its marker's stencil, each
/// visited by fewer loops. A wall unknown's PPE row weighs a full fluid row: with the fluid
/// balanced, hypre's share of the step stayed larger on the rank with more wall rows
/// (docs/performance.md).
template <int D>
void WorkLoads<D>::run(StepState<D>& s) {
  constexpr double per_particle = 0.02, ppe_share = 0.5, wall_pairs = 0.2, stencil_pairs = 0.4;
  auto& P = s.P;
  const double full_row = s.c.full_row;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const bool fluid = P.kind[i] == Kind::Fluid;
    const auto pairs = static_cast<double>(s.nl.row(i).size());
    const double loops = fluid ? pairs
                               : wall_pairs * pairs + stencil_pairs * (s.markers.offsets[i + 1] -
                                                                       s.markers.offsets[i]);
    const double ppe = !s.rows.unknown(i) ? 0.0 : fluid ? pairs : full_row;
    P.load[i] =
        static_cast<float>(per_particle + ((1.0 - ppe_share) * loops + ppe_share * ppe) / full_row);
  }
}

template <int D>
void Corrector<D>::run(StepState<D>& s) {
  auto& P = s.P;
  const double dt = s.dt, rho0 = s.c.rho0;
  with_kernel<D>(s.kernel, [&](const auto& k) {
    const auto gp = gradient<D>(s.nl, std::span<const Vec<D>>(s.xs), k, s.gvol,
                                std::span<const double>(P.p), std::span<const Mat<D>>(s.corr));
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      if (P.kind[i] == Kind::Wall) {
        P.x[i] += s.wall_shift(i);
        P.v[i] = s.next.velocity[i];
        continue;
      }
      if (P.kind[i] == Kind::Body) continue;  // placed by their body (BodyEnd)
      P.v[i] = s.us[i] - (dt / rho0) * gp[i];
      P.x[i] += dt * P.v[i];
    }
  });
}

/// Particle shifting (sph/operators.hpp) of the owned fluid at x*, off on the free surface, at
/// most 0.1 d0 a step; D = C h^2, or C h |u_i| dt with the corrected velocity u_i (velocity
/// scaling).
template <int D>
void Shifting<D>::run(StepState<D>& s) {
  auto& P = s.P;
  const double c = s.scene.shifting.coefficient, h = s.c.h;
  std::vector<double> coeff(s.nl.n_rows(), c * h * h);
  if (s.scene.shifting.scaling == ShiftingParams::Scaling::Velocity)
    for (std::size_t i = 0; i < coeff.size(); ++i) coeff[i] = c * h * P.v[i].norm() * s.dt;
  with_kernel<D>(s.kernel, [&](const auto& k) {
    auto dr = shifting_displacement<D>(s.nl, std::span<const Vec<D>>(s.xs), k, s.c.volume, s.c.d0,
                                       std::span<const double>(coeff), 0.1 * s.c.d0);
    for (std::size_t i = 0; i < dr.size(); ++i)
      if (P.kind[i] != Kind::Fluid || s.surface[i]) dr[i].setZero();
    for (std::size_t i = 0; i < P.n_owned; ++i) P.x[i] += dr[i];
  });
}

namespace {

/// Stops the run at the first particle (lowest gid over the ranks) with a non-finite position,
/// velocity or pressure, naming the particle, the quantities, its position and rank.
template <int D>
void check_finite(const StepState<D>& s) {
  const auto& P = s.P;
  std::int64_t bad = std::numeric_limits<std::int64_t>::max();
  std::size_t at = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if ((!P.x[i].allFinite() || !P.v[i].allFinite() || !std::isfinite(P.p[i])) && P.gid[i] < bad) {
      bad = P.gid[i];
      at = i;
    }
  const std::string what = first_offender(s.comm, bad, [&] {
    std::ostringstream os;
    os << (std::isfinite(P.p[at]) ? "" : "pressure ") << (P.v[at].allFinite() ? "" : "velocity ")
       << (P.x[at].allFinite() ? "" : "position ") << "of "
       << (P.kind[at] == Kind::Fluid ? "fluid" : "wall/body") << " particle " << P.gid[at]
       << " (on rank " << comm_rank(s.comm) << ", at x = [";
    for (int a = 0; a < D; ++a) os << (a ? ", " : "") << P.x[at][a];
    os << "], p = " << P.p[at] << " Pa)";
    return os.str();
  });
  if (what.empty()) return;
  throw detail::StopError("non-finite " + what + " " + s.where());
}

/// Counts the owned fluid particles behind a wall surface (inside a wall's solid, by the exact
/// geometry w at the end of the step) or outside a non-periodic side of the domain.
template <int D>
void count_boundary_violations(StepState<D>& s, const WallSet<D>& w, const Box<D>& box) {
  const auto& P = s.P;
  // Fluid in walls, fluid outside the domain, markers inside another wall: one reduction.
  std::array<long, 3> c{0, 0, static_cast<long>(s.markers.markers_in_solid)}, g{0, 0, 0};
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    if (w.solid_at(P.x[i]) >= 0) ++c[0];
    for (int a = 0; a < D; ++a)
      if (!s.scene.domain.periodic[static_cast<std::size_t>(a)] &&
          (P.x[i][a] < box.lo[a] || P.x[i][a] > box.hi[a])) {
        ++c[1];
        break;
      }
  }
  MPI_Allreduce(c.data(), g.data(), 3, MPI_LONG, MPI_SUM, s.comm);
  auto& bc = s.boundary_counts;
  const long in_walls = g[0], outside = g[1];
  bc.fluid_in_walls_max = std::max(bc.fluid_in_walls_max, in_walls);
  bc.fluid_outside_domain_max = std::max(bc.fluid_outside_domain_max, outside);
  if (in_walls > 0) ++bc.steps_with_fluid_in_walls;
  bc.last_fluid_in_walls = in_walls;
  bc.markers_in_solid_max = std::max(bc.markers_in_solid_max, g[2]);
}

}  // namespace

template <int D>
void FluidGuards<D>::run(StepState<D>& s) {
  check_finite(s);
  Box<D> box;
  for (int a = 0; a < D; ++a) {
    box.lo[a] = s.scene.domain.lo[static_cast<std::size_t>(a)];
    box.hi[a] = s.scene.domain.hi[static_cast<std::size_t>(a)];
  }
  s.solids_next = walls_at(s, s.t + s.dt);
  count_boundary_violations(s, s.solids_next, box);
}

std::string first_offender(MPI_Comm comm, std::int64_t mine,
                           const std::function<std::string()>& describe) {
  const std::int64_t first = all_min(comm, mine);
  if (first == std::numeric_limits<std::int64_t>::max()) return {};
  const int rank = comm_rank(comm);
  const int owner = all_min(comm, mine == first ? rank : comm_size(comm));
  std::string what = rank == owner ? describe() : std::string();
  long long len = static_cast<long long>(what.size());
  MPI_Bcast(&len, 1, MPI_LONG_LONG, owner, comm);
  what.resize(static_cast<std::size_t>(len));
  MPI_Bcast(what.data(), static_cast<int>(len), MPI_CHAR, owner, comm);
  return what;
}

template struct WorkLoads<2>;
template struct WorkLoads<3>;
template struct Corrector<2>;
template struct Corrector<3>;
template struct Shifting<2>;
template struct Shifting<3>;
template struct FluidGuards<2>;
template struct FluidGuards<3>;

}  // namespace sisph::stages
