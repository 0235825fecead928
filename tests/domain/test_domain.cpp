// Tests of the domain module: Zoltan RCB partitioning, migration, halos and periodic images, in 2D
// and 3D, at 1, 2 and 4 ranks. Every particle's data is a function of its gid only, so a test can
// check what arrived anywhere without knowing where it came from. The brute-force references
// gather all positions on every rank: allowed here only because the test sets are small.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "sisph/core/error.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/domain/domain.hpp"

namespace sisph {
namespace {

// ---- Deterministic data keyed by gid ----

std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
/// Uniform in [0, 1), a pure function of (gid, stream).
double uniform(std::int64_t gid, int stream) {
  const auto key =
      static_cast<std::uint64_t>(gid) * 1000003ULL + static_cast<std::uint64_t>(stream);
  return static_cast<double>(splitmix(key) >> 11) * 0x1.0p-53;
}

template <int D>
Vec<D> velocity_of(std::int64_t gid) {
  Vec<D> v;
  for (int k = 0; k < D; ++k) v[k] = 0.5 * static_cast<double>(gid) + k;
  return v;
}
double pressure_of(std::int64_t gid) { return 3.0 * static_cast<double>(gid) + 0.25; }
Kind kind_of(std::int64_t gid) { return static_cast<Kind>(gid % 3); }
std::int32_t tag_of(std::int64_t gid) { return static_cast<std::int32_t>(gid % 11) - 5; }

/// An elongated box (RCB cuts the long axis first, so at 4 ranks the sub-domains are slabs and a
/// wide halo reaches non-adjacent ranks), not anchored at the origin.
DomainParams make_params(std::array<bool, 3> periodic) {
  DomainParams p;
  p.lo = {-1.0, 0.25, 1.0};
  p.hi = {1.0, 0.85, 1.5};
  p.periodic = periodic;
  p.imbalance_tolerance = 1.1;
  return p;
}

/// Builds this rank's share of gids [0, n): a contiguous block, whatever the positions, so that
/// the first migrate() moves most particles. Positions come from pos(gid).
template <int D, class F>
Particles<D> make_particles(MPI_Comm comm, std::int64_t n, F&& pos) {
  const std::int64_t size = comm_size(comm);
  const std::int64_t rank = comm_rank(comm);
  Particles<D> ps;
  for (std::int64_t g = rank * n / size; g < (rank + 1) * n / size; ++g)
    ps.push_back(pos(g), velocity_of<D>(g), pressure_of(g), g, kind_of(g), tag_of(g));
  ps.n_owned = ps.size();
  return ps;
}

template <int D>
Vec<D> random_in_box(std::int64_t gid, const Box<D>& box, int stream) {
  Vec<D> x;
  for (int k = 0; k < D; ++k)
    x[k] = box.lo[k] + (box.hi[k] - box.lo[k]) * uniform(gid, stream * 8 + k);
  return x;
}

// ---- Distributed checks ----

/// The owned gids over all ranks are exactly {0, ..., n-1}, each once: every gid is sent to rank
/// gid % size, which checks its residue class (no rank sees more than its share).
void expect_gid_set(MPI_Comm comm, const std::vector<std::int64_t>& owned, std::int64_t n) {
  const int size = comm_size(comm);
  const int rank = comm_rank(comm);
  std::vector<std::vector<std::int64_t>> out(static_cast<std::size_t>(size));
  int bad = 0;
  for (std::int64_t g : owned) {
    if (g < 0 || g >= n) {
      ++bad;
      continue;
    }
    out[static_cast<std::size_t>(g % size)].push_back(g);
  }
  EXPECT_EQ(bad, 0) << "gids outside [0, n)";
  std::vector<int> scount(static_cast<std::size_t>(size));
  std::vector<int> sdispl(static_cast<std::size_t>(size));
  std::vector<std::int64_t> sbuf;
  for (int r = 0; r < size; ++r) {
    sdispl[static_cast<std::size_t>(r)] = static_cast<int>(sbuf.size());
    scount[static_cast<std::size_t>(r)] = static_cast<int>(out[static_cast<std::size_t>(r)].size());
    sbuf.insert(sbuf.end(), out[static_cast<std::size_t>(r)].begin(),
                out[static_cast<std::size_t>(r)].end());
  }
  std::vector<int> rcount(static_cast<std::size_t>(size));
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, comm);
  std::vector<int> rdispl(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r)
    rdispl[static_cast<std::size_t>(r)] =
        rdispl[static_cast<std::size_t>(r - 1)] + rcount[static_cast<std::size_t>(r - 1)];
  std::vector<std::int64_t> rbuf(static_cast<std::size_t>(rdispl.back() + rcount.back()));
  MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPI_INT64_T, rbuf.data(), rcount.data(),
                rdispl.data(), MPI_INT64_T, comm);
  std::sort(rbuf.begin(), rbuf.end());
  std::vector<std::int64_t> expected;
  for (std::int64_t g = rank; g < n; g += size) expected.push_back(g);
  EXPECT_EQ(rbuf, expected) << "gids lost or duplicated";
}

struct GlobalParticle {
  Vec<3> x;
  int owner;
};

/// Every owned particle of every rank by gid (test-only brute force).
template <int D>
std::map<std::int64_t, GlobalParticle> gather_all(MPI_Comm comm, const Particles<D>& ps) {
  const int size = comm_size(comm);
  const int n = static_cast<int>(ps.n_owned);
  std::vector<int> counts(static_cast<std::size_t>(size));
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  std::vector<int> displ(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r)
    displ[static_cast<std::size_t>(r)] =
        displ[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
  const int total = displ.back() + counts.back();
  std::vector<std::int64_t> gids(static_cast<std::size_t>(total));
  MPI_Allgatherv(ps.gid.data(), n, MPI_INT64_T, gids.data(), counts.data(), displ.data(),
                 MPI_INT64_T, comm);
  std::vector<double> xs(static_cast<std::size_t>(total) * D);
  std::vector<double> mine;
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    for (int k = 0; k < D; ++k) mine.push_back(ps.x[i][k]);
  for (auto& c : counts) c *= D;
  for (auto& d : displ) d *= D;
  MPI_Allgatherv(mine.data(), n * D, MPI_DOUBLE, xs.data(), counts.data(), displ.data(), MPI_DOUBLE,
                 comm);
  std::map<std::int64_t, GlobalParticle> all;
  for (int r = 0, j = 0; r < size; ++r)
    for (int c = 0; c < counts[static_cast<std::size_t>(r)] / D; ++c, ++j) {
      GlobalParticle q{Vec<3>::Zero(), r};
      for (int k = 0; k < D; ++k) q.x[k] = xs[static_cast<std::size_t>(j * D + k)];
      all.emplace(gids[static_cast<std::size_t>(j)], q);
    }
  return all;
}

template <int D>
std::vector<Box<D>> gather_boxes(MPI_Comm comm, const Box<D>& mine) {
  const int size = comm_size(comm);
  std::vector<double> local(2 * D);
  for (int k = 0; k < D; ++k) {
    local[static_cast<std::size_t>(k)] = mine.lo[k];
    local[static_cast<std::size_t>(D + k)] = mine.hi[k];
  }
  std::vector<double> all(static_cast<std::size_t>(2 * D * size));
  MPI_Allgather(local.data(), 2 * D, MPI_DOUBLE, all.data(), 2 * D, MPI_DOUBLE, comm);
  std::vector<Box<D>> boxes(static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r)
    for (int k = 0; k < D; ++k) {
      boxes[static_cast<std::size_t>(r)].lo[k] = all[static_cast<std::size_t>(2 * D * r + k)];
      boxes[static_cast<std::size_t>(r)].hi[k] = all[static_cast<std::size_t>(2 * D * r + D + k)];
    }
  return boxes;
}

template <int D>
Vec<D> head(const Vec<3>& x) {
  return x.template head<D>();
}

/// Checks the state migrate() promises, on this rank.
template <int D>
void expect_migrated(const Domain<D>& domain, const Particles<D>& ps, std::int64_t n,
                     const DomainParams& params) {
  MPI_Comm comm = domain.comm();
  EXPECT_EQ(ps.size(), ps.n_owned) << "ghosts left after migrate";
  EXPECT_EQ(all_sum(comm, static_cast<std::int64_t>(ps.n_owned)), n);
  std::int64_t s1 = 0;
  std::int64_t s2 = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    s1 += ps.gid[i];
    s2 += ps.gid[i] * ps.gid[i];
  }
  EXPECT_EQ(all_sum(comm, s1), n * (n - 1) / 2);
  EXPECT_EQ(all_sum(comm, s2), (n - 1) * n * (2 * n - 1) / 6);
  expect_gid_set(comm, ps.gid, n);
  for (std::size_t i = 1; i < ps.n_owned; ++i)
    EXPECT_LT(ps.gid[i - 1], ps.gid[i]) << "owned particles not ordered by gid";
  const Box<D>& sub = domain.subdomain();
  int outside_sub = 0;
  int outside_box = 0;
  int wrong_field = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    if (!sub.contains(ps.x[i])) ++outside_sub;
    for (int k = 0; k < D; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const bool in = params.periodic[ku]
                          ? (ps.x[i][k] >= params.lo[ku] && ps.x[i][k] < params.hi[ku])
                          : (ps.x[i][k] >= params.lo[ku] && ps.x[i][k] <= params.hi[ku]);
      if (!in) ++outside_box;
    }
    const std::int64_t g = ps.gid[i];
    if (ps.v[i] != velocity_of<D>(g) || ps.p[i] != pressure_of(g) || ps.kind[i] != kind_of(g) ||
        ps.tag[i] != tag_of(g))
      ++wrong_field;
  }
  EXPECT_EQ(outside_sub, 0) << "owned particles outside the rank's sub-domain";
  EXPECT_EQ(outside_box, 0) << "owned particles outside the (wrapped) domain box";
  EXPECT_EQ(wrong_field, 0) << "fields did not travel with their particle";
}

/// Periodic image shifts of a box: all combinations of {0, -L, +L} on periodic axes.
template <int D>
std::vector<Vec<D>> image_shifts(const Box<D>& box, const std::array<bool, 3>& periodic) {
  std::vector<Vec<D>> out;
  int combos = 1;
  for (int k = 0; k < D; ++k) combos *= 3;
  const Vec<D> L = box.extent();
  for (int c = 0; c < combos; ++c) {
    Vec<D> s = Vec<D>::Zero();
    bool ok = true;
    for (int k = 0, code = c; k < D; ++k, code /= 3) {
      const int digit = code % 3;
      if (digit == 0) continue;
      if (!periodic[static_cast<std::size_t>(k)]) ok = false;
      s[k] = digit == 1 ? -L[k] : L[k];
    }
    if (ok) out.push_back(s);
  }
  return out;
}

/// (owner rank, gid, shift code per axis in {-1, 0, 1}) of one ghost.
using GhostKey = std::tuple<int, std::int64_t, std::array<int, 3>>;

template <class T>
class DomainTest : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(DomainTest, Dims);

TYPED_TEST(DomainTest, MigrationConservesParticlesAndFields) {
  constexpr int D = TypeParam::value;
  const DomainParams params = make_params({true, false, false});
  Domain<D> domain(MPI_COMM_WORLD, params);
  const Box<D>& box = domain.box();
  const Vec<D> L = box.extent();
  const std::int64_t n = 3000;
  // Base positions: anywhere along the periodic x, away from the walls along the other axes so
  // that the moves below never leave the box there.
  auto base = [&](std::int64_t g) {
    Vec<D> x = random_in_box<D>(g, box, 0);
    for (int k = 1; k < D; ++k) x[k] = box.lo[k] + L[k] * (0.1 + 0.8 * uniform(g, 100 + k));
    return x;
  };
  Particles<D> ps = make_particles<D>(MPI_COMM_WORLD, n, base);
  domain.migrate(ps);
  EXPECT_EQ(domain.repartition_count(), 1);
  expect_migrated(domain, ps, n, params);

  for (int round = 1; round <= 6; ++round) {
    // Random moves of up to 10% of the box, plus whole periods along x on odd rounds, which
    // migrate() must wrap back.
    auto moved = [&](std::int64_t g) {
      Vec<D> x = base(g);
      for (int k = 0; k < D; ++k) x[k] += 0.1 * L[k] * (2 * uniform(g, 1000 * round + k) - 1);
      if (round % 2 == 1) x[0] += static_cast<double>((g + round) % 5 - 2) * L[0];
      return x;
    };
    for (std::size_t i = 0; i < ps.n_owned; ++i) ps.x[i] = moved(ps.gid[i]);
    domain.migrate(ps);
    expect_migrated(domain, ps, n, params);
    int wrong_x = 0;
    for (std::size_t i = 0; i < ps.n_owned; ++i) {
      const Vec<D> want = moved(ps.gid[i]);
      for (int k = 0; k < D; ++k) {
        double d = ps.x[i][k] - want[k];
        if (k == 0) d -= L[0] * std::round(d / L[0]);  // equal modulo the period
        if (std::abs(d) > 1e-12) ++wrong_x;
      }
    }
    EXPECT_EQ(wrong_x, 0) << "positions not preserved (modulo periods) in round " << round;
  }
  EXPECT_GE(domain.repartition_count(), 1);
}

TYPED_TEST(DomainTest, ImbalanceTriggersRepartition) {
  constexpr int D = TypeParam::value;
  const DomainParams params = make_params({false, false, false});
  Domain<D> domain(MPI_COMM_WORLD, params);
  const Box<D>& box = domain.box();
  const std::int64_t n = 2000;
  Particles<D> ps = make_particles<D>(MPI_COMM_WORLD, n,
                                      [&](std::int64_t g) { return random_in_box<D>(g, box, 1); });
  domain.migrate(ps);
  EXPECT_EQ(domain.repartition_count(), 1);
  domain.migrate(ps);  // nothing moved: the cuts stay
  EXPECT_EQ(domain.repartition_count(), 1);

  // Crowd everything into a corner: the old cuts would leave most ranks empty.
  Box<D> corner{box.lo, box.lo + 0.3 * box.extent()};
  for (std::size_t i = 0; i < ps.n_owned; ++i) ps.x[i] = random_in_box<D>(ps.gid[i], corner, 2);
  domain.migrate(ps);
  const int size = comm_size(MPI_COMM_WORLD);
  EXPECT_EQ(domain.repartition_count(), size > 1 ? 2 : 1);
  expect_migrated(domain, ps, n, params);
  const double mean = static_cast<double>(n) / size;
  EXPECT_LE(std::abs(static_cast<double>(ps.n_owned) - mean), 0.2 * mean);
  domain.migrate(ps);
  EXPECT_EQ(domain.repartition_count(), size > 1 ? 2 : 1);
}

// The partition balances the particles' loads (Particles::load), not the count: particles of load
// 1 in one half of the box, as many of load 0.2 in the other, and the heavy half is cut among
// more ranks; the re-partition test weighs the same loads.
TYPED_TEST(DomainTest, PartitionBalancesTheWeightedLoad) {
  constexpr int D = TypeParam::value;
  const DomainParams params = make_params({false, false, false});
  Domain<D> domain(MPI_COMM_WORLD, params);
  const Box<D>& box = domain.box();
  const std::int64_t n = 4000;
  Particles<D> ps = make_particles<D>(MPI_COMM_WORLD, n,
                                      [&](std::int64_t g) { return random_in_box<D>(g, box, 3); });
  for (std::size_t i = 0; i < ps.n_owned; ++i) ps.load[i] = ps.x[i][0] < 0.0 ? 1.0f : 0.2f;
  const int size = comm_size(MPI_COMM_WORLD);
  auto check_balance = [&] {
    double load = 0.0;
    for (std::size_t i = 0; i < ps.n_owned; ++i) load += ps.load[i];
    const double mean = all_sum(MPI_COMM_WORLD, load) / size;
    EXPECT_LE(std::abs(load - mean), 0.15 * mean);
    const auto count = static_cast<double>(ps.n_owned);
    const double most = all_max(MPI_COMM_WORLD, count), least = all_min(MPI_COMM_WORLD, count);
    if (size > 1) {
      EXPECT_GT(most, 2.0 * least) << "the counts are not what is balanced";
    }
    EXPECT_EQ(all_sum(MPI_COMM_WORLD, static_cast<std::int64_t>(ps.n_owned)), n);
  };
  domain.migrate(ps);
  check_balance();
  // The loads change (the work moved to the other half): the next migrate() re-partitions.
  for (std::size_t i = 0; i < ps.n_owned; ++i) ps.load[i] = ps.x[i][0] < 0.0 ? 0.2f : 1.0f;
  domain.migrate(ps);
  EXPECT_EQ(domain.repartition_count(), size > 1 ? 2 : 1);
  check_balance();
}

TYPED_TEST(DomainTest, BalanceAndGhostVolumeOnLattice) {
  constexpr int D = TypeParam::value;
  DomainParams params;
  params.lo = {0, 0, 0};
  params.hi = {1, 1, 1};
  Domain<D> domain(MPI_COMM_WORLD, params);
  const int per_axis = D == 2 ? 141 : 27;  // about 20k particles
  const double dx = 1.0 / per_axis;
  std::int64_t n = 1;
  for (int k = 0; k < D; ++k) n *= per_axis;
  Particles<D> ps = make_particles<D>(MPI_COMM_WORLD, n, [&](std::int64_t g) {
    Vec<D> x;
    for (int k = 0; k < D; ++k, g /= per_axis)
      x[k] = (static_cast<double>(g % per_axis) + 0.5) * dx;
    return x;
  });
  domain.migrate(ps);
  const int size = comm_size(MPI_COMM_WORLD);
  const double mean = static_cast<double>(n) / size;
  EXPECT_LE(std::abs(static_cast<double>(ps.n_owned) - mean), 0.2 * mean)
      << "owned " << ps.n_owned << " of " << n << " on " << size << " ranks";
  const Halo<D> halo = domain.build_halo(ps, 3 * dx);
  EXPECT_LT(halo.n_ghost(), ps.n_owned);
  EXPECT_EQ(halo.n_owned(), ps.n_owned);
  EXPECT_EQ(ps.size(), ps.n_owned + halo.n_ghost());
}

/// Builds a halo and compares it with the brute-force set: for every particle of every rank and
/// every image shift, a ghost exactly when the shifted position is within `width` of this rank's
/// sub-domain (and it is not the particle itself).
template <int D>
void check_halo_against_brute_force(const std::array<bool, 3>& periodic, const Vec<D>& width,
                                    std::int64_t n) {
  SCOPED_TRACE("periodic " + std::to_string(periodic[0]) + std::to_string(periodic[1]) +
               std::to_string(periodic[2]) + ", width " + std::to_string(width[0]) + " ... " +
               std::to_string(width[D - 1]));
  const DomainParams params = make_params(periodic);
  Domain<D> domain(MPI_COMM_WORLD, params);
  const Box<D>& box = domain.box();
  Particles<D> ps = make_particles<D>(MPI_COMM_WORLD, n,
                                      [&](std::int64_t g) { return random_in_box<D>(g, box, 3); });
  domain.migrate(ps);
  const Halo<D> halo = domain.build_halo(ps, width);
  const std::size_t n_owned = ps.n_owned;
  ASSERT_EQ(halo.n_owned(), n_owned);
  ASSERT_EQ(ps.size(), n_owned + halo.n_ghost());
  ASSERT_EQ(halo.ghost_shift.size(), halo.n_ghost());

  const int rank = comm_rank(MPI_COMM_WORLD);
  const auto all = gather_all<D>(MPI_COMM_WORLD, ps);
  const auto boxes = gather_boxes<D>(MPI_COMM_WORLD, domain.subdomain());
  const Box<D> reach = boxes[static_cast<std::size_t>(rank)].grown(width);
  const auto shifts = image_shifts<D>(box, periodic);
  const Vec<D> L = box.extent();
  auto code_of = [&](const Vec<D>& s) {
    std::array<int, 3> c{0, 0, 0};
    for (int k = 0; k < D; ++k)
      c[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(s[k] / L[k]));
    return c;
  };

  std::vector<GhostKey> expected;
  for (const auto& [g, q] : all)
    for (std::size_t si = 0; si < shifts.size(); ++si) {
      if (si == 0 && q.owner == rank) continue;
      const Vec<D> y = head<D>(q.x) + shifts[si];
      if (reach.contains(y)) expected.emplace_back(q.owner, g, code_of(shifts[si]));
    }

  std::vector<GhostKey> actual;
  int wrong = 0;
  for (std::size_t gi = 0; gi < halo.n_ghost(); ++gi) {
    const std::size_t i = n_owned + gi;
    const std::int64_t g = ps.gid[i];
    const auto it = all.find(g);
    if (it == all.end()) {
      ++wrong;
      continue;
    }
    const Vec<D>& s = halo.ghost_shift[gi];
    // The ghost is its owner's position plus the shift, bit for bit.
    if (ps.x[i] != head<D>(it->second.x) + s) ++wrong;
    if (ps.v[i] != velocity_of<D>(g) || ps.p[i] != pressure_of(g) || ps.kind[i] != kind_of(g) ||
        ps.tag[i] != tag_of(g))
      ++wrong;
    actual.emplace_back(it->second.owner, g, code_of(s));
  }
  EXPECT_EQ(wrong, 0) << "ghosts with wrong position or fields";
  // Ghosts come by source rank, and within a source by owned index (that is, by gid).
  for (std::size_t j = 1; j < actual.size(); ++j) {
    const auto a = std::make_pair(std::get<0>(actual[j - 1]), std::get<1>(actual[j - 1]));
    const auto b = std::make_pair(std::get<0>(actual[j]), std::get<1>(actual[j]));
    EXPECT_LE(a, b) << "ghost order at " << j;
  }
  EXPECT_EQ(actual.size(), expected.size());
  std::sort(actual.begin(), actual.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_TRUE(actual == expected) << "ghost set differs from the brute force";
  EXPECT_TRUE(std::adjacent_find(actual.begin(), actual.end()) == actual.end())
      << "duplicate ghost";
}

TYPED_TEST(DomainTest, HaloMatchesBruteForce) {
  constexpr int D = TypeParam::value;
  const std::int64_t n = D == 2 ? 1500 : 2500;
  check_halo_against_brute_force<D>({false, false, false}, Vec<D>::Constant(0.07), n);
  // Wider than a 4-rank slab (0.5): ghosts from non-adjacent ranks.
  check_halo_against_brute_force<D>({false, false, false}, Vec<D>::Constant(0.7), n);
  check_halo_against_brute_force<D>({true, false, false}, Vec<D>::Constant(0.07), n);
  check_halo_against_brute_force<D>({true, false, false}, Vec<D>::Constant(0.7), n);
  check_halo_against_brute_force<D>({true, true, true}, Vec<D>::Constant(0.07), n);
  // Nearly the shortest period (0.5 in 3D): a particle can be imaged both ways to one rank.
  check_halo_against_brute_force<D>({true, true, true}, Vec<D>::Constant(0.45), n);
  check_halo_against_brute_force<D>({false, true, true}, Vec<D>::Constant(0.2), n);
}

// A width of its own along each axis (the solver's narrower halo along periodic axes).
TYPED_TEST(DomainTest, HaloWithPerAxisWidthMatchesBruteForce) {
  constexpr int D = TypeParam::value;
  const std::int64_t n = D == 2 ? 1500 : 2500;
  Vec<D> narrow_x = Vec<D>::Constant(0.3);
  narrow_x[0] = 0.07;
  check_halo_against_brute_force<D>({true, false, false}, narrow_x, n);
  check_halo_against_brute_force<D>({false, false, false}, narrow_x, n);
  Vec<D> narrow_last = Vec<D>::Constant(0.07);
  narrow_last[D - 1] = 0.45;
  check_halo_against_brute_force<D>({true, true, true}, narrow_last, n);
}

TYPED_TEST(DomainTest, PeriodicHaloGatherScatter) {
  constexpr int D = TypeParam::value;
  const DomainParams params = make_params({true, true, true});
  Domain<D> domain(MPI_COMM_WORLD, params);
  const Box<D>& box = domain.box();
  const std::int64_t n = 1200;
  Particles<D> ps = make_particles<D>(MPI_COMM_WORLD, n,
                                      [&](std::int64_t g) { return random_in_box<D>(g, box, 4); });
  domain.migrate(ps);
  const Halo<D> halo = domain.build_halo(ps, 0.15);
  const std::size_t no = ps.n_owned;
  const std::size_t ng = halo.n_ghost();
  // At one rank every ghost is a periodic image of an own particle.
  EXPECT_GT(all_sum(MPI_COMM_WORLD, static_cast<std::int64_t>(ng)), 0);

  // gather: a field known only on the owners reaches every ghost.
  auto f = [](std::int64_t g) { return std::sin(static_cast<double>(g)) + 2.0; };
  std::vector<double> w(no);
  std::vector<std::int64_t> wi(no);
  for (std::size_t i = 0; i < no; ++i) {
    w[i] = f(ps.gid[i]);
    wi[i] = 7 * ps.gid[i];
  }
  halo.gather(w);
  halo.gather(wi);
  ASSERT_EQ(w.size(), no + ng);
  int wrong = 0;
  for (std::size_t i = no; i < no + ng; ++i)
    if (w[i] != f(ps.gid[i]) || wi[i] != 7 * ps.gid[i]) ++wrong;
  EXPECT_EQ(wrong, 0) << "gather did not deliver the owners' values";

  // gather_positions: owners move slightly; every ghost follows with its shift.
  auto delta = [](std::int64_t g) {
    Vec<D> d;
    for (int k = 0; k < D; ++k) d[k] = 1e-3 * (2 * uniform(g, 500 + k) - 1);
    return d;
  };
  const std::vector<Vec<D>> before(ps.x.begin(), ps.x.end());
  for (std::size_t i = 0; i < no; ++i) ps.x[i] += delta(ps.gid[i]);
  halo.gather_positions(ps.x);
  wrong = 0;
  for (std::size_t i = no; i < no + ng; ++i) {
    const Vec<D> want = before[i] + delta(ps.gid[i]);
    if ((ps.x[i] - want).cwiseAbs().maxCoeff() > 1e-12) ++wrong;
    // The shift is a whole period along each axis.
    const Vec<D> s = halo.ghost_shift[i - no];
    for (int k = 0; k < D; ++k)
      if (s[k] != 0 && std::abs(std::abs(s[k]) - box.extent()[k]) > 0) ++wrong;
  }
  EXPECT_EQ(wrong, 0) << "gather_positions did not reproduce the shifted positions";

  // scatter_add of ones: each owner gains one per ghost copy of it, on any rank.
  std::vector<double> ones(no + ng, 1.0);
  std::vector<Vec<D>> vones(no + ng, Vec<D>::Ones());
  halo.scatter_add(ones);
  halo.scatter_add(vones);
  std::vector<std::int64_t> ghost_gids(ps.gid.begin() + static_cast<std::ptrdiff_t>(no),
                                       ps.gid.end());
  const int size = comm_size(MPI_COMM_WORLD);
  const int mine = static_cast<int>(ghost_gids.size());
  std::vector<int> counts(static_cast<std::size_t>(size));
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> displ(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r)
    displ[static_cast<std::size_t>(r)] =
        displ[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
  std::vector<std::int64_t> every_ghost(static_cast<std::size_t>(displ.back() + counts.back()));
  MPI_Allgatherv(ghost_gids.data(), mine, MPI_INT64_T, every_ghost.data(), counts.data(),
                 displ.data(), MPI_INT64_T, MPI_COMM_WORLD);
  std::map<std::int64_t, int> copies;
  for (std::int64_t g : every_ghost) ++copies[g];
  wrong = 0;
  for (std::size_t i = 0; i < no; ++i) {
    const auto it = copies.find(ps.gid[i]);
    const double want = 1.0 + (it == copies.end() ? 0 : it->second);
    if (ones[i] != want || vones[i] != Vec<D>::Constant(want)) ++wrong;
  }
  for (std::size_t i = no; i < no + ng; ++i)
    if (ones[i] != 1.0) ++wrong;
  EXPECT_EQ(wrong, 0) << "scatter_add did not add each ghost copy into its owner";
}

TYPED_TEST(DomainTest, EmptyAndTinySets) {
  constexpr int D = TypeParam::value;
  const DomainParams params = make_params({true, true, false});
  Domain<D> domain(MPI_COMM_WORLD, params);
  const Box<D>& box = domain.box();
  // No particle anywhere: nothing to cut, nothing to send, an empty halo.
  Particles<D> none;
  domain.migrate(none);
  EXPECT_EQ(domain.repartition_count(), 0);
  const Halo<D> empty = domain.build_halo(none, 0.1);
  EXPECT_EQ(empty.n_ghost(), 0U);
  EXPECT_EQ(none.size(), 0U);
  // Fewer particles than ranks: some ranks own nothing, the halo still matches the brute force.
  Particles<D> few = make_particles<D>(MPI_COMM_WORLD, 3,
                                       [&](std::int64_t g) { return random_in_box<D>(g, box, 6); });
  domain.migrate(few);
  EXPECT_EQ(domain.repartition_count(), 1);
  expect_migrated(domain, few, 3, params);
  const Halo<D> halo = domain.build_halo(few, 0.3);
  EXPECT_EQ(few.size(), few.n_owned + halo.n_ghost());
  check_halo_against_brute_force<D>({true, true, false}, Vec<D>::Constant(0.3), 3);
}

TYPED_TEST(DomainTest, ParticleOutsideNonPeriodicSideThrowsOnAllRanks) {
  constexpr int D = TypeParam::value;
  DomainParams params = make_params({true, false, false});
  params.outflow = DomainParams::Outflow::Stop;
  for (int variant = 0; variant < 2; ++variant) {
    Domain<D> domain(MPI_COMM_WORLD, params);
    const Box<D>& box = domain.box();
    Particles<D> ps = make_particles<D>(
        MPI_COMM_WORLD, 100, [&](std::int64_t g) { return random_in_box<D>(g, box, 5); });
    const std::int64_t stray = 777777;
    if (comm_rank(MPI_COMM_WORLD) == comm_size(MPI_COMM_WORLD) - 1) {
      Vec<D> x = 0.5 * (box.lo + box.hi);
      x[1] = variant == 0 ? box.hi[1] + 0.1 : std::numeric_limits<double>::quiet_NaN();
      // Far outside along the periodic x too: that alone would only be wrapped.
      x[0] += 3 * box.extent()[0];
      ps.push_back(x, velocity_of<D>(stray), pressure_of(stray), stray, kind_of(stray),
                   tag_of(stray));
      ps.n_owned = ps.size();
    }
    try {
      domain.migrate(ps);
      ADD_FAILURE() << "migrate() accepted a particle outside the domain";
    } catch (const RunError& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(stray)), std::string::npos) << e.what();
    }
  }
}

// domain.outflow: remove: fluid outside a non-periodic side is dropped and counted by side on
// every rank; the rest migrate as before; a wall particle outside still stops the run.
TYPED_TEST(DomainTest, FluidOutsideNonPeriodicSideIsRemovedAndCounted) {
  constexpr int D = TypeParam::value;
  const DomainParams params = make_params({true, false, false});
  ASSERT_EQ(params.outflow, DomainParams::Outflow::Remove);
  const int rank = comm_rank(MPI_COMM_WORLD);
  const int size = comm_size(MPI_COMM_WORLD);
  Domain<D> domain(MPI_COMM_WORLD, params);
  const Box<D>& box = domain.box();
  const std::int64_t n = 300;
  Particles<D> ps = make_particles<D>(MPI_COMM_WORLD, n,
                                      [&](std::int64_t g) { return random_in_box<D>(g, box, 9); });
  domain.migrate(ps);
  // Every rank throws one fluid particle above y's upper side and one below its lower side
  // (one also far along the periodic x), after the partition.
  for (int j = 0; j < 2; ++j) {
    const std::int64_t g = 3 * (1000 + 2 * rank + j);  // fluid: gid % 3 == 0
    Vec<D> x = 0.5 * (box.lo + box.hi);
    x[1] = j == 0 ? box.hi[1] + 0.01 : box.lo[1] - 0.5;
    if (j == 1) x[0] += 2.5 * box.extent()[0];
    ps.push_back(x, velocity_of<D>(g), pressure_of(g), g, Kind::Fluid, tag_of(g));
  }
  ps.n_owned = ps.size();
  domain.migrate(ps);
  const auto& removed = domain.last_removed();
  EXPECT_EQ(removed[2], size);
  EXPECT_EQ(removed[3], size);
  EXPECT_EQ(all_sum(MPI_COMM_WORLD, static_cast<std::int64_t>(ps.n_owned)), n);
  for (std::size_t i = 0; i < ps.n_owned; ++i) EXPECT_LT(ps.gid[i], n);
  domain.migrate(ps);
  EXPECT_EQ(domain.last_removed()[3], 0);
  if (rank == size - 1) {
    Vec<D> x = 0.5 * (box.lo + box.hi);
    x[1] = box.hi[1] + 0.01;
    ps.push_back(x, Vec<D>::Zero(), 0.0, 5000, Kind::Wall, 0);
    ps.n_owned = ps.size();
  }
  EXPECT_THROW(domain.migrate(ps), RunError);
}

}  // namespace
}  // namespace sisph
