#pragma once
/// The distributed solve of the pressure Poisson equation: a PETSc AIJ matrix made from a
/// LinearSystem on arrays PETSc does not copy, and a KSP under the options prefix `ppe_` (CG for a
/// symmetric matrix, BiCGStab otherwise; BoomerAMG with defaults tuned for SPH matrices). Every
/// PETSc option given on the command line (`-ppe_ksp_type`, `-ppe_pc_hypre_boomeramg_*`, ...)
/// overrides them.
#include <mpi.h>

#include <memory>
#include <span>
#include <string>

#include "sisph/ppe/linear_system.hpp"
#include "sisph/scene/ppe_params.hpp"

namespace sisph {

struct SolveStats {
  int iterations = 0;
  double residual_norm = 0.0;
  int reason = 0;        ///< KSPConvergedReason (> 0 converged)
  std::string ksp_type;  ///< the solver in effect
  std::string pc_type;   ///< the preconditioner in effect
  double assembly_seconds = 0.0;
  double setup_seconds = 0.0;
  double solve_seconds = 0.0;
  bool preconditioner_rebuilt = false;  ///< the preconditioner was set up for this solve
  /// The kept preconditioner failed (KSP did not converge with it) and was set up anew for a
  /// second try (PpeParams::amg_reuse_steps).
  bool stale_preconditioner = false;
};

class PpeSolver {
 public:
  /// PETSc must be initialised. The AMG defaults (measured on SPH Laplacians) are the same in 2D
  /// and 3D.
  PpeSolver(MPI_Comm comm, const PpeParams& params);
  ~PpeSolver();
  PpeSolver(const PpeSolver&) = delete;
  PpeSolver& operator=(const PpeSolver&) = delete;

  /// Solves the system; x holds the initial guess of the local rows on entry and the solution on
  /// return. Throws RunError when KSP diverges or hits its iteration limit.
  SolveStats solve(const LinearSystem& sys, std::span<double> x);
  /// solve(), releasing sys's entries (LinearSystem::release_entries) once the matrix holds them,
  /// before the preconditioner's setup: they are a step's largest arrays, and the setup is its
  /// peak of memory (docs/performance.md, "Peak memory"). sys keeps its rows and right-hand side
  /// (solve_again).
  SolveStats solve_releasing(LinearSystem& sys, std::span<double> x);
  /// Solves again with the operator and preconditioner of the last solve() and a new right-hand
  /// side (the same local rows), x the initial guess on entry: a rigid-body coupling iteration
  /// changes only the right-hand side. Throws RunError as solve().
  SolveStats solve_again(std::span<const double> rhs, std::span<double> x);
  /// The next solve() sets the preconditioner up anew, as a new solver would (a kept AMG
  /// hierarchy is not in a checkpoint: the run that wrote one continues as its restart does).
  void discard_preconditioner();

 private:
  SolveStats solve(const LinearSystem& sys, std::span<double> x, LinearSystem* release);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// RAII PETSc initialisation for applications (tests use the shared test main instead).
class PetscSession {
 public:
  PetscSession(int* argc, char*** argv);
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;
};

/// The value of a PETSc command-line option, or an empty string (for provenance in summaries).
std::string petsc_options_in_effect();

}  // namespace sisph
