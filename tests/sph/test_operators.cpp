// SPH operators on a jitter-free lattice: interior particles reproduce gradients and Laplacians
// of linear and quadratic fields, and the kernel gradient is antisymmetric.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "sisph/sph/operators.hpp"

using namespace sisph;

namespace {

template <int D>
struct LatticeCase {
  double d0 = 0.1;
  double h = 1.3 * 0.1;
  std::vector<Vec<D>> x;
  std::vector<std::size_t> interior;
  NeighbourList nl;

  explicit LatticeCase(int n, double jitter = 0.0) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::array<int, 3> c{0, 0, 0};
    const int n2 = D == 3 ? n : 1;
    for (c[0] = 0; c[0] < n; ++c[0])
      for (c[1] = 0; c[1] < n; ++c[1])
        for (c[2] = 0; c[2] < n2; ++c[2]) {
          Vec<D> p;
          bool inner = true;
          for (int k = 0; k < D; ++k) {
            p[k] = (c[k] + 0.5) * d0 + u(rng) * d0;
            inner = inner && c[k] >= 4 && c[k] < n - 4;
          }
          if (inner) interior.push_back(x.size());
          x.push_back(p);
        }
    nl = build_neighbour_list<D>(std::span<const Vec<D>>(x), x.size(), 2.0 * h);
  }
};

template <int D>
void check_linear_and_quadratic(double jitter, double tol_grad, double tol_lap) {
  LatticeCase<D> c(D == 2 ? 16 : 11, jitter);
  const WendlandC2<D> k(c.h);
  const double V = std::pow(c.d0, D);
  const auto xs = std::span<const Vec<D>>(c.x);
  Vec<D> a;
  for (int i = 0; i < D; ++i) a[i] = 1.0 + i;
  std::vector<double> lin(c.x.size()), quad(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    lin[i] = 3.0 + a.dot(c.x[i]);
    quad[i] = c.x[i].squaredNorm();  // lap = 2 D
  }
  const auto L = gradient_correction<D>(c.nl, xs, k, V);
  const auto g =
      gradient<D>(c.nl, xs, k, V, std::span<const double>(lin), std::span<const Mat<D>>(L));
  const auto gq =
      gradient<D>(c.nl, xs, k, V, std::span<const double>(quad), std::span<const Mat<D>>(L));
  const double VL = V * lattice_laplacian_scale<D>(k, c.d0);
  const auto lap =
      laplacian<D, WendlandC2<D>, double>(c.nl, xs, k, VL, std::span<const double>(quad));
  const auto lapl =
      laplacian<D, WendlandC2<D>, double>(c.nl, xs, k, VL, std::span<const double>(lin));
  std::vector<Vec<D>> ulin(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i) ulin[i] = c.x[i] * 2.0;  // div = 2 D
  const auto div =
      divergence<D>(c.nl, xs, k, V, std::span<const Vec<D>>(ulin), std::span<const Mat<D>>(L));
  double lap_mean = 0.0;
  for (std::size_t i : c.interior) lap_mean += lap[i] / static_cast<double>(c.interior.size());
  // The Morris Laplacian is not consistent on disordered particles (pointwise errors of tens of
  // per cent at 5 % jitter) but is on average: check its mean there, pointwise on the lattice.
  EXPECT_NEAR(lap_mean, 2.0 * D, 0.05 * 2.0 * D);
  for (std::size_t i : c.interior) {
    EXPECT_LT((g[i] - a).norm(), 1e-10 * a.norm()) << "corrected gradient of a linear field";
    EXPECT_LT((gq[i] - 2.0 * c.x[i]).norm(), tol_grad * (2.0 * c.x[i]).norm());
    if (jitter == 0.0) {
      EXPECT_NEAR(lap[i], 2.0 * D, tol_lap * 2.0 * D) << "Laplacian of |x|^2";
      EXPECT_NEAR(lapl[i], 0.0, tol_lap * a.norm() / c.d0) << "Laplacian of a linear field";
    }
    EXPECT_NEAR(div[i], 2.0 * D, 1e-10) << "corrected divergence of a linear field";
  }
}

/// A slab of fluid (lattice, 16 wide along each horizontal axis, 8 deep) with a flat free surface:
/// the corrected gradient of a linear field is exact on the surface layer too (its support is cut
/// in half), in 2D and in 3D alike.
template <int D>
void check_corrected_gradient_on_free_surface() {
  const double d0 = 0.1;
  const WendlandC2<D> k(1.3 * d0);
  const int n = 16, depth = 8;
  std::vector<Vec<D>> x;
  std::vector<std::size_t> top;
  std::array<int, 3> c{0, 0, 0};
  std::array<int, 3> hi{n, D == 3 ? n : depth, D == 3 ? depth : 1};
  for (c[0] = 0; c[0] < hi[0]; ++c[0])
    for (c[1] = 0; c[1] < hi[1]; ++c[1])
      for (c[2] = 0; c[2] < hi[2]; ++c[2]) {
        Vec<D> p;
        bool centre = true;
        for (int a = 0; a < D; ++a) {
          p[a] = (c[a] + 0.5) * d0;
          if (a < D - 1) centre = centre && c[a] >= 4 && c[a] < n - 4;
        }
        if (centre && c[D - 1] == depth - 1) top.push_back(x.size());
        x.push_back(p);
      }
  const auto nl = build_neighbour_list<D>(std::span<const Vec<D>>(x), x.size(), k.support());
  const auto xs = std::span<const Vec<D>>(x);
  Vec<D> a;
  for (int i = 0; i < D; ++i) a[i] = 1.0 + i;
  std::vector<double> lin(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) lin[i] = 3.0 + a.dot(x[i]);
  const double V = std::pow(d0, D);
  const auto L = gradient_correction<D>(nl, xs, k, V);
  const auto g =
      gradient<D>(nl, xs, k, V, std::span<const double>(lin), std::span<const Mat<D>>(L));
  ASSERT_FALSE(top.empty());
  for (std::size_t i : top)
    EXPECT_LT((g[i] - a).norm(), 1e-10 * a.norm()) << "surface particle at " << x[i].transpose();
}

}  // namespace

TEST(Operators, CorrectedGradientOnAFreeSurface2D) {
  check_corrected_gradient_on_free_surface<2>();
}
TEST(Operators, CorrectedGradientOnAFreeSurface3D) {
  check_corrected_gradient_on_free_surface<3>();
}
TEST(Operators, LatticeGradientAndLaplacian2D) { check_linear_and_quadratic<2>(0.0, 1e-3, 1e-6); }
TEST(Operators, LatticeGradientAndLaplacian3D) { check_linear_and_quadratic<3>(0.0, 1e-3, 1e-6); }
TEST(Operators, JitteredCorrectedGradient2D) { check_linear_and_quadratic<2>(0.05, 0.02, 0.1); }

TEST(Operators, KernelGradientAntisymmetric) {
  LatticeCase<3> c(6, 0.1);
  const WendlandC2<3> k(c.h);
  const auto xs = std::span<const Vec<3>>(c.x);
  std::map<std::pair<std::size_t, std::size_t>, Vec<3>> g;
  for_each_pair<3>(c.nl, xs, k, [&](const Pair<3>& p) { g[{p.i, p.j}] = p.gradw; });
  for (const auto& [ij, v] : g) {
    const auto it = g.find({ij.second, ij.first});
    ASSERT_NE(it, g.end());
    EXPECT_LT((v + it->second).norm(), 1e-12 * (1.0 + v.norm()));
  }
}

TEST(Operators, NumberDensityAndPositionDivergenceInterior) {
  LatticeCase<2> c(16);
  const WendlandC2<2> k(c.h);
  const auto xs = std::span<const Vec<2>>(c.x);
  const auto n = number_density<2>(c.nl, xs, k);
  const auto dr = position_divergence<2>(c.nl, xs, k, c.d0 * c.d0);
  const double n0 = lattice_number_density<2>(k, c.d0);
  for (std::size_t i : c.interior) {
    EXPECT_NEAR(n[i], n0, 1e-10 * n0);
    EXPECT_NEAR(dr[i], 2.0, 0.06);  // 1.948 on the lattice at h = 1.3 d0
  }
  EXPECT_NEAR(n0 * c.d0 * c.d0, 1.0, 0.02);  // kernel sum on a lattice ~ 1 / d0^D
  EXPECT_LT(n[0], 0.7 * n0);                 // a corner has a truncated support
  EXPECT_LT(dr[0], 1.5);                     // and is found by the free-surface criterion
}

TEST(Operators, SmagorinskyViscosityOfSimpleShear) {
  // u = (gamma y, 0): S:S = gamma^2 / 2, so nu_t = (Cs d0)^2 gamma, with the lattice-normalised
  // velocity gradient of the solver.
  LatticeCase<2> c(16);
  const WendlandC2<2> k(c.h);
  const auto xs = std::span<const Vec<2>>(c.x);
  const double gamma = 3.0, cs_d0 = 0.12 * c.d0;
  std::vector<Vec<2>> u(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i) u[i] = Vec<2>(gamma * c.x[i][1], 0.0);
  const double vg = c.d0 * c.d0 * lattice_gradient_scale<2>(k, c.d0);
  const auto g = velocity_gradient<2>(c.nl, xs, k, vg, std::span<const Vec<2>>(u));
  for (std::size_t i : c.interior) {
    EXPECT_NEAR(g[i](0, 1), gamma, 1e-9 * gamma);
    EXPECT_NEAR(smagorinsky_viscosity<2>(g[i], cs_d0), cs_d0 * cs_d0 * gamma,
                1e-9 * cs_d0 * cs_d0 * gamma);
  }
  EXPECT_EQ(smagorinsky_viscosity<2>(Mat<2>::Zero(), cs_d0), 0.0);
}

TEST(Operators, ShiftingIsZeroOnLatticeAndRestoresADisplacedParticle) {
  LatticeCase<2> c(16);
  const WendlandC2<2> k(c.h);
  const double V = c.d0 * c.d0, coeff = 0.5 * c.h * c.h;
  const auto dr0 =
      shifting_displacement<2>(c.nl, std::span<const Vec<2>>(c.x), k, V, c.d0, coeff, 0.1 * c.d0);
  for (std::size_t i : c.interior) EXPECT_LT(dr0[i].norm(), 1e-12 * c.d0);
  // Push one interior particle 0.2 d0 towards a neighbour: the shift points back.
  const std::size_t i = c.interior[c.interior.size() / 2];
  const Vec<2> home = c.x[i];
  c.x[i] += Vec<2>(0.2 * c.d0, 0.0);
  const auto dr =
      shifting_displacement<2>(c.nl, std::span<const Vec<2>>(c.x), k, V, c.d0, coeff, 0.1 * c.d0);
  EXPECT_LT(dr[i][0], 0.0);
  EXPECT_LE(dr[i].norm(), 0.1 * c.d0 + 1e-15);
  EXPECT_LT((c.x[i] + dr[i] - home).norm(), 0.2 * c.d0);
}

// Per-row coefficients (velocity scaling: D_i = C h |u_i| dt): a row with D = 0 (fluid at rest)
// does not move, and below the clamp the shift is proportional to D.
TEST(Operators, ShiftingScalesWithEachRowsCoefficient) {
  LatticeCase<2> c(16);
  const WendlandC2<2> k(c.h);
  const double V = c.d0 * c.d0, coeff = 0.05 * c.h * c.h;
  for (std::size_t i : c.interior)
    c.x[i] += Vec<2>(0.05 * c.d0 * std::sin(3.0 * c.x[i][1] / c.d0),
                     0.05 * c.d0 * std::cos(2.0 * c.x[i][0] / c.d0));
  const auto xs = std::span<const Vec<2>>(c.x);
  const auto one = shifting_displacement<2>(c.nl, xs, k, V, c.d0, coeff, c.d0);
  std::vector<double> per_row(c.nl.n_rows(), 0.0);
  for (std::size_t i = 0; i < per_row.size(); ++i) per_row[i] = (i % 3) * coeff;
  const auto dr =
      shifting_displacement<2>(c.nl, xs, k, V, c.d0, std::span<const double>(per_row), c.d0);
  int moved = 0;
  for (std::size_t i : c.interior) {
    EXPECT_LT((dr[i] - static_cast<double>(i % 3) * one[i]).norm(), 1e-12 * c.d0);
    if (i % 3 == 0) {
      EXPECT_EQ(dr[i].norm(), 0.0);
    }
    if (one[i].norm() > 1e-6 * c.d0) ++moved;
  }
  EXPECT_GT(moved, static_cast<int>(c.interior.size()) / 2);
}

// The shift as an iteration x <- x + dr(x) on a lattice with a tiny random perturbation (the
// outer rows held fixed, as walls would): at the default C = 0.1 (scene/scene.hpp) the
// perturbation decays; at C = 0.5, the default until it was measured, it overshoots and grows
// (docs/method.md, step 10).
TEST(Operators, ShiftingIteratedOnAPerturbedLatticeDecaysAtTheDefaultCoefficient) {
  auto growth_per_step = [](double c_coeff) {
    LatticeCase<2> c(24);
    const WendlandC2<2> k(c.h);
    const double V = c.d0 * c.d0;
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 1e-6 * c.d0);
    const std::vector<Vec<2>> home = c.x;
    for (std::size_t i : c.interior) c.x[i] += Vec<2>(noise(rng), noise(rng));
    auto deviation = [&] {
      double s = 0.0;
      for (std::size_t i : c.interior) s += (c.x[i] - home[i]).squaredNorm();
      return std::sqrt(s);
    };
    const double start = deviation();
    const int steps = 30;
    for (int s = 0; s < steps; ++s) {
      const auto dr = shifting_displacement<2>(c.nl, std::span<const Vec<2>>(c.x), k, V, c.d0,
                                               c_coeff * c.h * c.h, 0.1 * c.d0);
      for (std::size_t i : c.interior) c.x[i] += dr[i];
    }
    return std::pow(deviation() / start, 1.0 / steps);
  };
  const double at_default = growth_per_step(0.1), at_half = growth_per_step(0.5);
  std::printf("shift iteration: growth per step %.4f at C = 0.1, %.4f at C = 0.5\n", at_default,
              at_half);
  EXPECT_LT(at_default, 1.0);
  EXPECT_GT(at_half, 1.0);
}

namespace {

/// The jittered block both pass tests below run on: its lattice, kernel, volume and positions.
template <int D>
struct PassCase {
  LatticeCase<D> c{D == 2 ? 16 : 9, 0.2};
  WendlandC2<D> k{c.h};
  double V = std::pow(c.d0, D);
  std::span<const Vec<D>> xs{c.x};
};

/// The solver's one pass for number density, gradient correction and the free-surface test
/// (for_each_pair with several sums) gives each result bit for bit as its own operator.
template <int D>
void check_one_pass_equals_separate_loops() {
  PassCase<D> pc;
  auto& c = pc.c;
  const auto& k = pc.k;
  const double V = pc.V;
  const auto xs = pc.xs;
  std::vector<std::uint8_t> candidate(c.x.size()), ignored(c.x.size(), 0);
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    candidate[i] = i % 3 != 0 ? 1 : 0;
    ignored[i] = i % 7 == 0 ? 1 : 0;
  }
  const double n0 = lattice_number_density<D>(k, c.d0), beta = 0.97, divr_min = D - 0.4;
  const auto cand = std::span<const std::uint8_t>(candidate);
  const auto ign = std::span<const std::uint8_t>(ignored);
  NumberDensitySum<D> nds(c.nl.n_rows(), k);
  CorrectionSum<D> cs(c.nl.n_rows(), V);
  FreeSurfaceSum<D> fss(c.nl.n_rows(), V, cand, ign);
  for_each_pair<D>(c.nl, xs, k, nds, cs, fss);
  const auto corr = cs.finish();
  const auto surface = fss.finish(std::span<const double>(nds.n), n0, beta, divr_min);

  const auto nd = number_density<D>(c.nl, xs, k);
  const auto corr1 = gradient_correction<D>(c.nl, xs, k, V);
  const auto surface1 = free_surface<D>(c.nl, xs, k, V, n0, beta, divr_min, cand, ign);
  ASSERT_EQ(nds.n.size(), nd.size());
  std::size_t surface_rows = 0;
  for (std::size_t i = 0; i < nd.size(); ++i) {
    EXPECT_EQ(nds.n[i], nd[i]) << i;
    EXPECT_TRUE(corr[i] == corr1[i]) << i;
    EXPECT_EQ(surface[i], surface1[i]) << i;
    surface_rows += surface[i];
  }
  // The edges of the block are surface, its inside is not: the test sees both kinds of rows.
  EXPECT_GT(surface_rows, 0u);
  EXPECT_LT(surface_rows, nd.size() / 2);
}

}  // namespace

TEST(Operators, OnePassEqualsSeparateLoops2D) { check_one_pass_equals_separate_loops<2>(); }
TEST(Operators, OnePassEqualsSeparateLoops3D) { check_one_pass_equals_separate_loops<3>(); }

namespace {

/// A RowSum (the row's total in a register) gives the same sums bit for bit as a function object
/// adding into the array pair by pair, alone and in one pass with a plain function object.
template <int D>
void check_row_sum_equals_sum_in_memory() {
  PassCase<D> pc;
  auto& c = pc.c;
  const auto& k = pc.k;
  const double V = pc.V;
  const auto xs = pc.xs;
  std::vector<double> f(c.x.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = std::sin(7.0 * c.x[i][0]) + c.x[i][D - 1];
  const std::size_t n = c.nl.n_rows();
  std::vector<Vec<D>> in_memory(n, Vec<D>::Zero()), in_register(n, Vec<D>::Zero());
  std::vector<double> w_memory(n, k.w(0.0)), w_register(n, k.w(0.0));
  auto grad_memory = [&](const Pair<D>& p) { in_memory[p.i] += V * (f[p.j] - f[p.i]) * p.gradw; };
  auto w_in_memory = [&](const Pair<D>& p) { w_memory[p.i] += p.w; };
  for_each_pair<D>(c.nl, xs, k, grad_memory, w_in_memory);
  // Both kinds in one pass: a RowSum and a plain function object.
  for_each_pair<D>(
      c.nl, xs, k,
      sum_into(in_register,
               [&](Vec<D>& a, const Pair<D>& p) { a += V * (f[p.j] - f[p.i]) * p.gradw; }),
      [&](const Pair<D>& p) { w_register[p.i] += p.w; });
  const auto g = gradient<D>(c.nl, xs, k, V, std::span<const double>(f));
  const auto nd = number_density<D>(c.nl, xs, k);
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_TRUE(in_register[i] == in_memory[i]) << i;
    EXPECT_TRUE(g[i] == in_memory[i]) << i;
    EXPECT_EQ(w_register[i], w_memory[i]) << i;
    EXPECT_EQ(nd[i], w_memory[i]) << i;  // NumberDensitySum, a RowSum
    nonzero += in_memory[i].norm() > 0.0 ? 1 : 0;
  }
  EXPECT_GT(nonzero, n / 2);
}

}  // namespace

TEST(Operators, RowSumEqualsSumInMemory2D) { check_row_sum_equals_sum_in_memory<2>(); }
TEST(Operators, RowSumEqualsSumInMemory3D) { check_row_sum_equals_sum_in_memory<3>(); }
