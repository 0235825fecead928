// The distributed PPE solve of a singular system: a symmetric one with a compatible right-hand
// side (the constants to PETSc's null space), and a nonsymmetric one (wall rows) whose
// right-hand side is not compatible, which the solver makes compatible by a uniform source over
// the Poisson rows (PpeSolver::solve). Rows are spread over the ranks in contiguous blocks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sisph/ppe/ppe_solver.hpp"

using namespace sisph;

namespace {

struct Row {
  std::vector<std::pair<std::int64_t, double>> entries;
  bool poisson = true;
};

/// A ring of nf Poisson rows (nearest and next-nearest neighbours), and, when `walls`, four wall
/// rows p_w = 0.6 p_a + 0.4 p_(a+1) whose wall unknowns the Poisson rows a also couple to. Every
/// row sums to zero: the constants are the null space.
std::vector<Row> rows(int nf, bool walls) {
  std::vector<Row> r(static_cast<std::size_t>(nf + (walls ? 4 : 0)));
  auto couple = [&](std::int64_t i, std::int64_t j, double c) {
    auto& e = r[static_cast<std::size_t>(i)].entries;
    e.push_back({i, c});
    e.push_back({j, -c});
  };
  for (int i = 0; i < nf; ++i) {
    couple(i, (i + 1) % nf, 1.0);
    couple(i, (i + nf - 1) % nf, 1.0);
    couple(i, (i + 2) % nf, 0.25);
    couple(i, (i + nf - 2) % nf, 0.25);
  }
  if (walls)
    for (int k = 0; k < 4; ++k) {
      const std::int64_t w = nf + k, a = (k * nf) / 4;
      auto& e = r[static_cast<std::size_t>(w)].entries;
      e = {{w, 1.0}, {a, -0.6}, {a + 1, -0.4}};
      r[static_cast<std::size_t>(w)].poisson = false;
      couple(a, w, 0.5);
    }
  return r;
}

/// This rank's block of the global rows.
std::pair<std::int64_t, std::int64_t> block(std::int64_t n) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return {n * rank / size, n * (rank + 1) / size};
}

LinearSystem system_of(const std::vector<Row>& r, const std::vector<double>& b, bool symmetric) {
  const auto [lo, hi] = block(static_cast<std::int64_t>(r.size()));
  LinearSystem sys;
  sys.first_row = lo;
  sys.global_rows = static_cast<std::int64_t>(r.size());
  for (auto i = lo; i < hi; ++i) {
    for (const auto& [c, v] : r[static_cast<std::size_t>(i)].entries) sys.add(c, v);
    sys.end_row(b[static_cast<std::size_t>(i)], r[static_cast<std::size_t>(i)].poisson);
  }
  sys.symmetric = symmetric;
  sys.constant_null_space = true;
  return sys;
}

/// The whole solution on every rank.
std::vector<double> gather(const std::vector<double>& local, std::int64_t n) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<int> counts(static_cast<std::size_t>(size)), displs(static_cast<std::size_t>(size));
  const int mine = static_cast<int>(local.size());
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int k = 1; k < size; ++k)
    displs[static_cast<std::size_t>(k)] =
        displs[static_cast<std::size_t>(k - 1)] + counts[static_cast<std::size_t>(k - 1)];
  std::vector<double> all(static_cast<std::size_t>(n));
  MPI_Allgatherv(local.data(), mine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

std::vector<double> residual(const std::vector<Row>& r, const std::vector<double>& b,
                             const std::vector<double>& p) {
  std::vector<double> res(b);
  for (std::size_t i = 0; i < r.size(); ++i)
    for (const auto& [c, v] : r[i].entries) res[i] -= v * p[static_cast<std::size_t>(c)];
  return res;
}

/// Solves with the given right-hand side and checks: A p = b - beta s, s = 1 on the Poisson rows
/// and 0 on the wall rows, one beta for all rows, and p of zero mean. Returns beta.
double solve_and_check(PpeSolver& solver, const std::vector<Row>& r, const std::vector<double>& b,
                       bool again) {
  const auto n = static_cast<std::int64_t>(r.size());
  const auto [lo, hi] = block(n);
  std::vector<double> x(static_cast<std::size_t>(hi - lo), 0.3);  // a guess off the pin
  if (again) {
    std::vector<double> local(b.begin() + lo, b.begin() + hi);
    solver.solve_again(local, x);
  } else {
    solver.solve(system_of(r, b, false), x);
  }
  const auto p = gather(x, n);
  const auto res = residual(r, b, p);
  double bnorm = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    bnorm = std::max(bnorm, std::abs(b[i]));
    mean += p[i];
  }
  const double beta = res[0];  // row 0 is a Poisson row
  for (std::size_t i = 0; i < r.size(); ++i)
    EXPECT_NEAR(res[i], r[i].poisson ? beta : 0.0, 1e-9 * bnorm) << "row " << i;
  EXPECT_NEAR(mean / static_cast<double>(n), 0.0, 1e-12 * bnorm);
  return beta;
}

}  // namespace

TEST(PpeSolver, SingularSymmetricSystemWithCompatibleRightHandSide) {
  const auto r = rows(40, false);
  std::vector<double> b(r.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) sum += (b[i] = std::sin(1.7 * static_cast<double>(i)));
  for (auto& v : b) v -= sum / static_cast<double>(b.size());  // compatible: zero sum
  PpeParams params;
  params.rtol = 1e-12;
  PpeSolver solver(MPI_COMM_WORLD, params);
  const auto [lo, hi] = block(static_cast<std::int64_t>(r.size()));
  std::vector<double> x(static_cast<std::size_t>(hi - lo), 0.0);
  const auto st = solver.solve(system_of(r, b, true), x);
  EXPECT_EQ(st.ksp_type, "cg");
  const auto p = gather(x, static_cast<std::int64_t>(r.size()));
  for (double v : residual(r, b, p)) EXPECT_NEAR(v, 0.0, 1e-9);
}

TEST(PpeSolver, SingularNonsymmetricSystemIsMadeCompatibleByAUniformSource) {
  const auto r = rows(40, true);
  std::vector<double> b(r.size());
  for (std::size_t i = 0; i < b.size(); ++i)
    b[i] = std::sin(1.7 * static_cast<double>(i)) + 0.3;  // not compatible
  PpeParams params;
  params.rtol = 1e-12;
  PpeSolver solver(MPI_COMM_WORLD, params);
  const double beta = solve_and_check(solver, r, b, false);
  // Incompatible, so some source is taken out; a compatible b (the residual added back) needs
  // none.
  EXPECT_GT(std::abs(beta), 1e-3);
  // A coupling iteration: a new right-hand side on the same operator.
  std::vector<double> b2(b);
  for (std::size_t i = 0; i < b2.size(); ++i) b2[i] += std::cos(0.9 * static_cast<double>(i));
  solve_and_check(solver, r, b2, true);
}

// The simulation's solve: the entries go once the matrix holds them (the step's peak of memory
// is the preconditioner's setup), and the solution is that of solve(), on the pinned path too
// (its second matrix is taken from the entries as well).
TEST(PpeSolver, SolveReleasingFreesTheEntriesAndSolvesTheSame) {
  const auto r = rows(40, true);
  std::vector<double> b(r.size()), b2(r.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    b[i] = std::sin(1.7 * static_cast<double>(i)) + 0.3;
    b2[i] = b[i] + std::cos(0.9 * static_cast<double>(i));
  }
  PpeParams params;
  params.rtol = 1e-12;
  const auto [lo, hi] = block(static_cast<std::int64_t>(r.size()));
  const auto nloc = static_cast<std::size_t>(hi - lo);
  PpeSolver kept(MPI_COMM_WORLD, params), released(MPI_COMM_WORLD, params);
  std::vector<double> xk(nloc, 0.3), xr(nloc, 0.3);
  const LinearSystem whole = system_of(r, b, false);
  LinearSystem sys = whole;
  kept.solve(whole, xk);
  released.solve_releasing(sys, xr);
  EXPECT_EQ(sys.cols.capacity(), 0U);
  EXPECT_EQ(sys.vals.capacity(), 0U);
  EXPECT_EQ(sys.local_rows(), whole.local_rows());
  EXPECT_EQ(sys.rhs, whole.rhs);
  for (std::size_t i = 0; i < nloc; ++i) EXPECT_NEAR(xr[i], xk[i], 1e-12) << "row " << lo + i;
  // A coupling iteration after it: the matrix is the solver's own.
  std::vector<double> local(b2.begin() + lo, b2.begin() + hi);
  kept.solve_again(local, xk);
  released.solve_again(local, xr);
  for (std::size_t i = 0; i < nloc; ++i) EXPECT_NEAR(xr[i], xk[i], 1e-12) << "row " << lo + i;
}

// The entries are sized to the step's rows: allocated anew only when too small or more than a
// quarter too large (growing entry by entry left up to twice the room).
TEST(LinearSystem, ClearForSizesTheEntriesToTheRows) {
  LinearSystem sys;
  for (int i = 0; i < 1000; ++i) sys.add(i, 1.0);
  sys.end_row(0.0);
  sys.clear_for(10, 100);
  EXPECT_EQ(sys.local_rows(), 0);
  EXPECT_TRUE(sys.cols.empty());
  EXPECT_GE(sys.cols.capacity(), 100U);
  EXPECT_LE(sys.cols.capacity(), 125U);
  EXPECT_GE(sys.vals.capacity(), 100U);
  EXPECT_LE(sys.vals.capacity(), 125U);
  const auto* before = sys.cols.data();
  sys.clear_for(10, 90);  // within a quarter: kept
  EXPECT_EQ(sys.cols.data(), before);
  sys.clear_for(10, 200);  // too small: sized anew
  EXPECT_GE(sys.cols.capacity(), 200U);
  EXPECT_LE(sys.cols.capacity(), 250U);
  sys.release_entries();
  EXPECT_EQ(sys.cols.capacity(), 0U);
  EXPECT_EQ(sys.local_rows(), 0);
}
