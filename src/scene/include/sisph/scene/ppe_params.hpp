#pragma once
#include <string>

namespace sisph {

/// Linear-solver settings of the pressure Poisson equation; PETSc options under the prefix `ppe_`
/// given on the command line override these.
struct PpeParams {
  double rtol = 1e-8;         ///< relative residual tolerance
  double atol = 1e-50;        ///< absolute residual tolerance
  int max_iterations = 1000;  ///< KSP iteration limit; not converging is a run error
  std::string ksp_type;       ///< empty: cg for a symmetric matrix, bcgs otherwise
  std::string pc_type = "hypre";
  /// BoomerAMG's smoother: "symmetric" (PETSc's default: a forward and a backward hybrid
  /// Gauss-Seidel sweep on both legs of the V-cycle) or "forward_backward" (one forward sweep
  /// down, one backward sweep up: half the smoothing, the same iterations on the dam breaks;
  /// docs/performance.md). Both make a symmetric cycle.
  std::string smoother = "symmetric";
  /// Solves that share one preconditioner setup (the BoomerAMG hierarchy): 1 builds it anew for
  /// every solve; k > 1 keeps it for up to k solves while the matrix changes under it (KSP still
  /// solves the current matrix to rtol). A change in the number of unknowns rebuilds it early.
  int amg_reuse_steps = 1;
};

}  // namespace sisph
