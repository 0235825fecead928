// Pockets of the PPE (ppe/pockets.hpp) on a 2D lattice, d0 = 1, support 2.6: a pool 8 x 4 on a
// wall 3 layers deep, its top row on the free surface; apart from it, two fluid particles in a
// corner of walls (the dam break's pocket), and two more in a corner whose top wall row is dry.
// The first pair refers only to itself and to walls extrapolated from it: a pocket. The second is
// anchored by the dry walls (p = 0 in its rows), the pool by its free surface. With no anchor
// anywhere (a closed domain) nothing is a pocket.
#include <gtest/gtest.h>

#include "sisph/neighbours/neighbour_list.hpp"
#include "sisph/ppe/pockets.hpp"

using namespace sisph;

namespace {

struct Lattice {
  std::vector<Vec<2>> x;
  std::vector<Kind> kind;
  std::vector<std::uint8_t> unknown;
  void add(double px, double py, Kind k, bool u) {
    x.emplace_back(px, py);
    kind.push_back(k);
    unknown.push_back(u ? 1 : 0);
  }
  /// A corner 3 layers thick round two fluid particles at (x0, 0) and (x0 + 1, 0): walls below
  /// and on both sides; its top wall row (y = 1) dry (no unknown) if `dry_top`.
  void corner(double x0, bool dry_top) {
    add(x0, 0.0, Kind::Fluid, true);
    add(x0 + 1.0, 0.0, Kind::Fluid, true);
    for (int i = -3; i <= 4; ++i)
      for (int j = -3; j <= 3; ++j) {
        const bool inside = i >= 0 && i <= 1 && j >= 0;
        if (inside) continue;
        const bool top = j >= 1;
        add(x0 + i, j, Kind::Wall, !(top && dry_top));
      }
  }
};

std::vector<std::uint8_t> pockets(const Lattice& t) {
  const auto xs = std::span<const Vec<2>>(t.x);
  const double support = 2.6;
  const auto nl = build_neighbour_list<2>(xs, t.x.size(), support);
  return ppe_pockets<2>(
      nl, std::span<const Kind>(t.kind), xs, std::span<const std::uint8_t>(t.unknown), support,
      [](std::vector<std::uint8_t>&) {}, [](bool b) { return b; });
}

Lattice scene() {
  Lattice t;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 4; ++j) t.add(i, j, Kind::Fluid, j < 3);  // top row: free surface
    for (int j = -3; j < 0; ++j) t.add(i, j, Kind::Wall, true);
  }
  t.corner(30.0, false);
  t.corner(60.0, true);
  return t;
}

}  // namespace

TEST(Pockets, SealedCornerIsAPocketAndAnchoredWaterIsNot) {
  const Lattice t = scene();
  const auto p = pockets(t);
  ASSERT_EQ(p.size(), t.x.size());
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    const bool sealed = t.kind[i] == Kind::Fluid && t.x[i][0] >= 29.0 && t.x[i][0] <= 32.0;
    EXPECT_EQ(p[i], sealed ? 1 : 0) << "particle at (" << t.x[i][0] << ", " << t.x[i][1] << ")";
  }
}

TEST(Pockets, NoAnchorAnywhereIsNoPocket) {
  Lattice t = scene();
  for (auto& u : t.unknown) u = 1;  // closed: every row an unknown
  for (const auto v : pockets(t)) EXPECT_EQ(v, 0);
}
