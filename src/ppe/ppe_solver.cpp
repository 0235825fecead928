#include "sisph/ppe/ppe_solver.hpp"

#include <petscksp.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "sisph/core/error.hpp"

namespace sisph {
namespace {

void check(PetscErrorCode ierr, const char* what) {
  if (ierr != 0)
    throw RunError(std::string("PETSc error in ") + what + " (code " +
                   std::to_string(static_cast<int>(ierr)) + ")");
}

/// Sets an option under the `ppe_` prefix unless the user gave it.
void default_option(const char* name, const char* value) {
  PetscBool set = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, "ppe_", name, &set), "PetscOptionsHasName");
  if (!set) {
    const std::string full = std::string("-ppe_") + (name + 1);
    check(PetscOptionsSetValue(nullptr, full.c_str(), value), "PetscOptionsSetValue");
  }
}

struct Events {
  PetscLogEvent assembly = 0, setup = 0, solve = 0;
  Events() {
    PetscClassId cls = 0;
    PetscClassIdRegister("sisph PPE", &cls);
    PetscLogEventRegister("PPE assembly", cls, &assembly);
    PetscLogEventRegister("PPE setup", cls, &setup);
    PetscLogEventRegister("PPE solve", cls, &solve);
  }
};

const Events& events() {
  static const Events e;
  return e;
}

}  // namespace

struct PpeSolver::Impl {
  MPI_Comm comm;
  PpeParams params;
  KSP ksp = nullptr;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr;
  PetscInt n_local = -1;
  PetscInt n_global = -1;
  bool last_symmetric = false;
  bool last_singular = false;
  /// KSPSolve on b from the guess in x with the operator and preconditioner in place; the
  /// solution goes to xsol.
  void run_ksp(SolveStats& st, std::span<double> xsol);
  bool configured = false;
  int solves_since_setup = 0;  ///< solves with the current preconditioner (0: none set up)
  std::uint64_t row_key = 0;   ///< LinearSystem::row_key of the current preconditioner's setup

  ~Impl() {
    if (A) MatDestroy(&A);
    if (b) VecDestroy(&b);
    if (x) VecDestroy(&x);
    if (ksp) KSPDestroy(&ksp);
  }

  /// Default Krylov method: CG for a symmetric matrix, BiCGStab otherwise, GMRES for a singular
  /// nonsymmetric one (BiCGStab diverges on it: its right-hand side is not orthogonal to the
  /// constants, the left null vector of a nonsymmetric matrix differs).
  void configure(bool symmetric, bool singular) {
    const std::string ksp_type = !params.ksp_type.empty() ? params.ksp_type
                                 : symmetric              ? "cg"
                                 : singular               ? "gmres"
                                                          : "bcgs";
    check(KSPSetType(ksp, ksp_type.c_str()), "KSPSetType");
    PC pc = nullptr;
    check(KSPGetPC(ksp, &pc), "KSPGetPC");
    check(PCSetType(pc, params.pc_type.c_str()), "PCSetType");
    if (params.pc_type == "hypre") {
      // Tuned on SPH Laplacians (docs/performance.md, measured-baselines): HMIS coarsening,
      // ext+i interpolation, Pmax 4, one level of aggressive coarsening.
      default_option("-pc_hypre_type", "boomeramg");
      default_option("-pc_hypre_boomeramg_coarsen_type", "HMIS");
      default_option("-pc_hypre_boomeramg_interp_type", "ext+i");
      default_option("-pc_hypre_boomeramg_P_max", "4");
      default_option("-pc_hypre_boomeramg_agg_nl", "1");
      // 0.25 measured best in 2D and in 3D (0.5 took 11 iterations against 10 in 3D).
      default_option("-pc_hypre_boomeramg_strong_threshold", "0.25");
    }
    check(KSPSetTolerances(ksp, params.rtol, params.atol, PETSC_DEFAULT, params.max_iterations),
          "KSPSetTolerances");
    check(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    check(KSPSetFromOptions(ksp), "KSPSetFromOptions");
    last_symmetric = symmetric;
    last_singular = singular;
    configured = true;
  }
};

PpeSolver::PpeSolver(MPI_Comm comm, const PpeParams& params) : impl_(std::make_unique<Impl>()) {
  impl_->comm = comm;
  impl_->params = params;
  check(KSPCreate(comm, &impl_->ksp), "KSPCreate");
  check(KSPSetOptionsPrefix(impl_->ksp, "ppe_"), "KSPSetOptionsPrefix");
}

PpeSolver::~PpeSolver() = default;

namespace {
std::string fmt_g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
}  // namespace

/// KSPSolve of the last operator on m.b from the initial guess m.x; the solution goes to xsol.
/// Fills the iteration count, residual, reason, types and solve time of st; throws RunError when
/// KSP failed.
void PpeSolver::Impl::run_ksp(SolveStats& st, std::span<double> xsol) {
  auto& m = *this;
  const auto n = static_cast<PetscInt>(xsol.size());
  const double t2 = MPI_Wtime();
  PetscLogEventBegin(events().solve, 0, 0, 0, 0);
  check(KSPSolve(m.ksp, m.b, m.x), "KSPSolve");
  PetscLogEventEnd(events().solve, 0, 0, 0, 0);
  st.solve_seconds = MPI_Wtime() - t2;

  PetscInt its = 0;
  check(KSPGetIterationNumber(m.ksp, &its), "KSPGetIterationNumber");
  PetscReal rn = 0;
  check(KSPGetResidualNorm(m.ksp, &rn), "KSPGetResidualNorm");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(m.ksp, &reason), "KSPGetConvergedReason");
  KSPType kt = nullptr;
  check(KSPGetType(m.ksp, &kt), "KSPGetType");
  PC pc = nullptr;
  check(KSPGetPC(m.ksp, &pc), "KSPGetPC");
  PCType pt = nullptr;
  check(PCGetType(pc, &pt), "PCGetType");
  st.iterations = static_cast<int>(its);
  st.residual_norm = static_cast<double>(rn);
  st.reason = static_cast<int>(reason);
  st.ksp_type = kt ? kt : "";
  st.pc_type = pt ? pt : "";

  const PetscScalar* ra = nullptr;
  check(VecGetArrayRead(m.x, &ra), "VecGetArrayRead");
  for (PetscInt i = 0; i < n; ++i) xsol[static_cast<std::size_t>(i)] = ra[i];
  check(VecRestoreArrayRead(m.x, &ra), "VecRestoreArrayRead");
  // GMRES and BiCGStab report a breakdown when the residual vanishes exactly (a zero right-hand
  // side): that is convergence.
  PetscReal bnorm = 0;  // only needed when KSP failed (the reason is the same on every rank)
  if (reason < 0) check(VecNorm(m.b, NORM_2, &bnorm), "VecNorm");
  if (reason == KSP_DIVERGED_BREAKDOWN && rn <= std::max(m.params.rtol * bnorm, m.params.atol))
    st.reason = static_cast<int>(KSP_CONVERGED_ATOL);
  else if (reason < 0)
    throw RunError("PPE did not converge: KSP reason " + std::to_string(static_cast<int>(reason)) +
                   " (" + KSPConvergedReasons[reason] + ") after " + std::to_string(its) +
                   " iterations, residual norm " + fmt_g(rn) + " (right-hand side norm " +
                   fmt_g(bnorm) + ")");
}

SolveStats PpeSolver::solve_again(std::span<const double> rhs, std::span<double> xsol) {
  auto& m = *impl_;
  if (!m.A || static_cast<PetscInt>(rhs.size()) != m.n_local ||
      static_cast<PetscInt>(xsol.size()) != m.n_local)
    throw RunError("PPE: solve_again without a matching previous solve");
  SolveStats st;
  const double t0 = MPI_Wtime();
  PetscScalar* a = nullptr;
  check(VecGetArray(m.b, &a), "VecGetArray");
  for (std::size_t i = 0; i < rhs.size(); ++i) a[i] = rhs[i];
  check(VecRestoreArray(m.b, &a), "VecRestoreArray");
  check(VecGetArray(m.x, &a), "VecGetArray");
  for (std::size_t i = 0; i < xsol.size(); ++i) a[i] = xsol[i];
  check(VecRestoreArray(m.x, &a), "VecRestoreArray");
  st.assembly_seconds = MPI_Wtime() - t0;
  m.run_ksp(st, xsol);
  return st;
}

SolveStats PpeSolver::solve(const LinearSystem& sys, std::span<double> xsol) {
  auto& m = *impl_;
  SolveStats st;
  const auto n = static_cast<PetscInt>(sys.local_rows());
  const auto N = static_cast<PetscInt>(sys.global_rows);
  const auto first = static_cast<PetscInt>(sys.first_row);
  if (static_cast<PetscInt>(xsol.size()) != n) throw RunError("PPE: solution size mismatch");

  double t0 = MPI_Wtime();
  PetscLogEventBegin(events().assembly, 0, 0, 0, 0);
  // The sparsity changes every step (particles move), so the matrix is built anew, with exact
  // preallocation from the row lists.
  if (m.A) check(MatDestroy(&m.A), "MatDestroy");
  std::vector<PetscInt> d_nnz(static_cast<std::size_t>(n), 0),
      o_nnz(static_cast<std::size_t>(n), 0);
  for (PetscInt i = 0; i < n; ++i)
    for (auto e = sys.offsets[i]; e < sys.offsets[i + 1]; ++e) {
      const auto c = static_cast<PetscInt>(sys.cols[e]);
      if (c >= first && c < first + n)
        ++d_nnz[i];
      else
        ++o_nnz[i];
    }
  check(MatCreate(m.comm, &m.A), "MatCreate");
  check(MatSetSizes(m.A, n, n, N, N), "MatSetSizes");
  check(MatSetType(m.A, MATAIJ), "MatSetType");
  check(MatSeqAIJSetPreallocation(m.A, 0, d_nnz.data()), "MatSeqAIJSetPreallocation");
  check(MatMPIAIJSetPreallocation(m.A, 0, d_nnz.data(), 0, o_nnz.data()),
        "MatMPIAIJSetPreallocation");
  check(MatSetOption(m.A, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
  std::vector<PetscInt> cols;
  for (PetscInt i = 0; i < n; ++i) {
    const auto b = sys.offsets[i], e = sys.offsets[i + 1];
    cols.assign(sys.cols.begin() + b, sys.cols.begin() + e);
    const PetscInt row = first + i;
    check(MatSetValues(m.A, 1, &row, static_cast<PetscInt>(e - b), cols.data(), sys.vals.data() + b,
                       ADD_VALUES),
          "MatSetValues");
  }
  check(MatAssemblyBegin(m.A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(m.A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  if (sys.symmetric) check(MatSetOption(m.A, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
  if (sys.constant_null_space) {
    MatNullSpace ns = nullptr;
    check(MatNullSpaceCreate(m.comm, PETSC_TRUE, 0, nullptr, &ns), "MatNullSpaceCreate");
    check(MatSetNullSpace(m.A, ns), "MatSetNullSpace");
    check(MatNullSpaceDestroy(&ns), "MatNullSpaceDestroy");
  }

  // Collective decision: a rank whose own row count did not change must still take part.
  int changed = (m.n_local != n || m.n_global != N) ? 1 : 0, any_changed = 0;
  MPI_Allreduce(&changed, &any_changed, 1, MPI_INT, MPI_MAX, m.comm);
  if (any_changed) {
    // The number of unknowns changed (free-surface particles come and go): the KSP and its
    // preconditioner must forget the old sizes.
    check(KSPReset(m.ksp), "KSPReset");
    m.configured = false;
    m.solves_since_setup = 0;
    if (m.b) VecDestroy(&m.b);
    if (m.x) VecDestroy(&m.x);
    check(MatCreateVecs(m.A, &m.x, &m.b), "MatCreateVecs");
    m.n_local = n;
    m.n_global = N;
  }
  PetscScalar* a = nullptr;
  check(VecGetArray(m.b, &a), "VecGetArray");
  for (PetscInt i = 0; i < n; ++i) a[i] = sys.rhs[static_cast<std::size_t>(i)];
  check(VecRestoreArray(m.b, &a), "VecRestoreArray");
  check(VecGetArray(m.x, &a), "VecGetArray");
  for (PetscInt i = 0; i < n; ++i) a[i] = xsol[static_cast<std::size_t>(i)];
  check(VecRestoreArray(m.x, &a), "VecRestoreArray");
  PetscLogEventEnd(events().assembly, 0, 0, 0, 0);
  double t1 = MPI_Wtime();
  st.assembly_seconds = t1 - t0;

  if (!m.configured || m.last_symmetric != sys.symmetric ||
      m.last_singular != sys.constant_null_space) {
    m.configure(sys.symmetric, sys.constant_null_space);
    m.solves_since_setup = 0;
  }
  // A hierarchy is only reused for the rows it was built on (the same unknowns in the same order
  // on every rank; a stale hierarchy on shifted rows stalls the Krylov method). Collective, so
  // every rank decides the same.
  bool rebuild =
      m.solves_since_setup == 0 || m.solves_since_setup >= std::max(1, m.params.amg_reuse_steps);
  if (!rebuild) {
    int other_rows = sys.row_key != m.row_key ? 1 : 0, any_other = 0;
    MPI_Allreduce(&other_rows, &any_other, 1, MPI_INT, MPI_MAX, m.comm);
    rebuild = any_other != 0;
  }
  PetscLogEventBegin(events().setup, 0, 0, 0, 0);
  check(KSPSetReusePreconditioner(m.ksp, rebuild ? PETSC_FALSE : PETSC_TRUE),
        "KSPSetReusePreconditioner");
  check(KSPSetOperators(m.ksp, m.A, m.A), "KSPSetOperators");
  check(KSPSetUp(m.ksp), "KSPSetUp");
  PetscLogEventEnd(events().setup, 0, 0, 0, 0);
  double t2 = MPI_Wtime();
  st.setup_seconds = t2 - t1;
  st.preconditioner_rebuilt = rebuild;
  m.solves_since_setup = rebuild ? 1 : m.solves_since_setup + 1;
  if (rebuild) m.row_key = sys.row_key;

  m.run_ksp(st, xsol);
  return st;
}

PetscSession::PetscSession(int* argc, char*** argv) {
  check(PetscInitialize(argc, argv, nullptr, nullptr), "PetscInitialize");
}
PetscSession::~PetscSession() { PetscFinalize(); }

std::string petsc_options_in_effect() {
  char* s = nullptr;
  if (PetscOptionsGetAll(nullptr, &s) != 0 || !s) return {};
  std::string out(s);
  PetscFree(s);
  return out;
}

}  // namespace sisph
