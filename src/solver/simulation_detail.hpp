// Private to the solver module: the pieces of the time loop that do not depend on the dimension,
// shared by the 2D and 3D instantiations of Simulation (simulation_2d.cpp, simulation_3d.cpp).
#pragma once

#include <petscsys.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "sisph/core/error.hpp"

namespace sisph::detail {

/// Accumulates wall time into a phase and brackets it with a PETSc log event (-log_view).
class PhaseTimer {
 public:
  PhaseTimer(double& acc, PetscLogEvent ev) : acc_(acc), ev_(ev), t0_(MPI_Wtime()) {
    PetscLogEventBegin(ev_, 0, 0, 0, 0);
  }
  ~PhaseTimer() {
    PetscLogEventEnd(ev_, 0, 0, 0, 0);
    acc_ += MPI_Wtime() - t0_;
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& acc_;
  PetscLogEvent ev_;
  double t0_;
};

/// The PETSc log events of the step's phases (-log_view), registered once.
struct StepEvents {
  PetscLogEvent neighbours = 0, halo = 0, ppe_rows = 0, bodies = 0, probes = 0, output = 0;
  StepEvents();
};
const StepEvents& step_events();
/// The PETSc log event of a stage of the step, registered at its first use under `name`.
PetscLogEvent step_event(const char* name);

/// `git describe --always --dirty` of the source tree the binary was built from (generated at
/// build time by cmake/GitCommit.cmake; "unknown" outside a git checkout).
const char* git_commit();

/// Peak resident set size of this process, bytes.
double peak_rss_bytes();

/// A run-time guard's stop: every rank throws it together, so the failing state can be written
/// collectively before the run ends (a RunError that may be local to one rank is not one).
struct StopError : RunError {
  using RunError::RunError;
};

/// True once after a checkpoint was asked for (SIGUSR1 or request_checkpoint); clears the request.
bool take_checkpoint_request();
/// The stop signal (SIGTERM, SIGINT, SIGHUP) this process received, 0 if none (it stays set).
int pending_stop_signal();

template <class T>
void permute(std::vector<T>& a, const std::vector<std::size_t>& perm) {
  std::vector<T> b(perm.size());
  for (std::size_t i = 0; i < perm.size(); ++i) b[i] = a[perm[i]];
  std::copy(b.begin(), b.end(), a.begin());
}

}  // namespace sisph::detail
