// The free-surface test next to walls (sph/operators.hpp free_surface, the dry wall particles of
// boundary/virtual_markers.hpp): still water on a lattice in a 3D tank whose walls rise above the
// water. Exactly the top layer is free surface, also at the vertical edges where two walls meet
// the surface; the wall particles above the water line are dry, those below it (behind the
// bottom corners and the vertical edges too) are not. Counting every wall particle, the top
// particle at a vertical edge looks interior (the failure of the 3D tank, docs/method.md).
#include <gtest/gtest.h>

#include <cmath>

#include "sisph/boundary/virtual_markers.hpp"
#include "sisph/neighbours/neighbour_list.hpp"
#include "sisph/sph/kernel.hpp"
#include "sisph/sph/operators.hpp"

using namespace sisph;

namespace {

struct StillTank {
  static constexpr int kWidth = 8, kDepth = 8, kWallTop = 12, kLayers = 3;
  double d0 = 0.01;
  std::vector<Vec<3>> x;
  std::vector<Kind> kind;
  std::vector<std::int32_t> tag;
  std::vector<std::array<int, 3>> cell;  ///< lattice index of each particle
  WallSet<3> walls;

  StillTank() {
    for (int i = -kLayers; i < kWidth + kLayers; ++i)
      for (int j = -kLayers; j < kWidth + kLayers; ++j)
        for (int l = -kLayers; l < kWallTop; ++l) {
          const bool inner = i >= 0 && i < kWidth && j >= 0 && j < kWidth && l >= 0;
          if (inner && l >= kDepth) continue;  // air
          x.emplace_back((i + 0.5) * d0, (j + 0.5) * d0, (l + 0.5) * d0);
          kind.push_back(inner ? Kind::Fluid : Kind::Wall);
          tag.push_back(inner ? -1 : 0);
          cell.push_back({i, j, l});
        }
    WallShape<3> s;
    s.type = WallShape<3>::Type::Tank;
    s.lo = Vec<3>::Zero();
    s.hi = Vec<3>(kWidth * d0, kWidth * d0, kWallTop * d0);
    s.thickness = kLayers * d0;
    walls.shapes.push_back(s);
  }
};

}  // namespace

TEST(FreeSurface, TopLayerOfA3DTankIncludingItsVerticalEdges) {
  const StillTank t;
  const auto kernel = make_kernel<3>(KernelType::WendlandC2, 1.3 * t.d0);
  const auto& k = std::get<WendlandC2<3>>(kernel);
  const double V = std::pow(t.d0, 3);
  const auto xs = std::span<const Vec<3>>(t.x);
  const auto st = build_marker_stencil<3>(xs, t.kind, t.tag, t.x.size(), t.walls, k, V, k.support(),
                                          MarkerInterpolation::Linear);
  // Dry: the wall particles above the water line, and only those.
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    if (t.kind[i] != Kind::Wall || (st.marker[i] - t.x[i]).norm() == 0.0) continue;
    EXPECT_EQ(st.dry[i], t.cell[i][2] >= StillTank::kDepth ? 1 : 0)
        << "wall particle at " << t.x[i].transpose();
  }
  const auto nl = build_neighbour_list<3>(xs, t.x.size(), k.support());
  const double n0 = lattice_number_density<3>(k, t.d0);
  std::vector<std::uint8_t> fluid(t.x.size()), none(t.x.size(), 0);
  for (std::size_t i = 0; i < t.x.size(); ++i) fluid[i] = t.kind[i] == Kind::Fluid ? 1 : 0;
  const auto surface = free_surface<3>(nl, xs, k, V, n0, 0.95, 2.4, fluid, st.dry);
  const auto all_walls = free_surface<3>(nl, xs, k, V, n0, 0.95, 2.4, fluid, none);
  int top = 0;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    if (t.kind[i] != Kind::Fluid) continue;
    const bool is_top = t.cell[i][2] == StillTank::kDepth - 1;
    top += is_top ? 1 : 0;
    EXPECT_EQ(surface[i], is_top ? 1 : 0) << "fluid particle at " << t.x[i].transpose();
    const bool edge = (t.cell[i][0] == 0 || t.cell[i][0] == StillTank::kWidth - 1) &&
                      (t.cell[i][1] == 0 || t.cell[i][1] == StillTank::kWidth - 1);
    // Counting the walls above the water, the top particles at the four vertical edges (and only
    // they) are taken for interior.
    if (is_top) {
      EXPECT_EQ(all_walls[i], edge ? 0 : 1) << "at " << t.x[i].transpose();
    }
  }
  EXPECT_EQ(top, StillTank::kWidth * StillTank::kWidth);
}
