// Private to the solver module: the state of a run between steps (what the recorder writes and
// a checkpoint saves), held by Simulation<D>::Impl.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "body_contact.hpp"
#include "sisph/domain/domain.hpp"
#include "step_state.hpp"

namespace sisph {

template <int D>
struct RunState {
  MPI_Comm comm;
  const Scene& scene;
  const RunOptions& options;
  int rank = 0, nranks = 1;
  Domain<D>& domain;
  const Kernel<D>& kernel;
  const RunConstants<D>& c;
  Particles<D>& P;
  BodyCoupling<D>& coupling;
  std::vector<std::uint8_t>& surface;
  PpeCounters& ppe_counters;
  BoundaryCounts& boundary_counts;
  PhaseTimes& times;
  const BodyContact<D>* contact = nullptr;  ///< scene `contact:`, else none
  ContactCounters contact_counters{};
  double t = 0.0, dt = 0.0;
  long nstep = 0;
  long cfl_violations = 0;
  double cfl_worst_ratio = 0.0;  ///< largest fixed dt / CFL limit seen
  ParticleCounts initial_counts{};
  double wall_start = MPI_Wtime();
};

}  // namespace sisph
