// Fluid in the gap between two solids closing on each other (scene `contact:`; docs/method.md,
// "Fluid between two solids"): too narrow to resolve its flow, it is carried by the solids, and
// its pressure is the surrounding fluid's (a PPE row without source).
#include "../surfaces.hpp"
#include "sisph/contact/wall_distance.hpp"
#include "stages.hpp"

namespace sisph::stages {

namespace {

/// A solid's surface as seen from a point: the distance (negative inside), the unit direction
/// from the nearest surface point to the point (the surface's outward normal where the point is
/// on or inside it) and the solid's velocity at the point.
template <int D>
struct SolidSide {
  double distance = 0.0;
  Vec<D> normal = Vec<D>::Zero();
  Vec<D> velocity = Vec<D>::Zero();
};

template <int D>
Vec<D> direction(const Vec<D>& x, const Vec<D>& point, const Vec<D>& normal, double distance) {
  const Vec<D> r = x - point;
  const double len = r.norm();
  return distance > 0.0 && len > 0.0 ? Vec<D>(r / len) : normal;
}

/// The two nearest solids (walls and bodies of `w`, at the poses `w` holds) as seen from x, the
/// nearer first; `count` of them found (a scene may have one solid only).
template <int D>
int nearest_two(const StepState<D>& s, const WallSet<D>& w, double tt, const Vec<D>& x,
                std::array<SolidSide<D>, 2>& out) {
  int count = 0;
  auto offer = [&](const SolidSide<D>& side) {
    if (count < 2) {
      out[static_cast<std::size_t>(count++)] = side;
    } else if (side.distance < out[1].distance) {
      out[1] = side;
    }
    if (count == 2 && out[1].distance < out[0].distance) std::swap(out[0], out[1]);
  };
  for (std::size_t k = 0; k < w.shapes.size(); ++k) {
    const auto d = contact::wall_distance(w.shapes[k], x);
    offer({d.distance, direction<D>(x, d.point, d.normal, d.distance),
           to_vec<D>(s.scene.walls[k].motion.at(tt).velocity)});
  }
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    const auto& bs = w.bodies[b];
    const Vec<D> r = bs.rotation.transpose() * (x - bs.centre);
    const SurfacePoint<D> q = bs.nearest(r);
    const double d = (r - q.point).dot(q.normal);
    const Vec<D> n = bs.rotation * direction<D>(r, q.point, q.normal, d);
    offer({d, n, s.coupling.body(b).velocity_of(r)});
  }
  return count;
}

/// The velocity of the fluid in the gap: the mean of the two sides' velocities (the gap's middle
/// moves with it).
template <int D>
Vec<D> carried_velocity(const std::array<SolidSide<D>, 2>& side) {
  return 0.5 * (side[0].velocity + side[1].velocity);
}

/// The displacement that brings a point of the gap to its middle, equally far from both sides:
/// along the difference of the two normals (the bisector of a wedge, the normal of a flat gap).
template <int D>
Vec<D> to_middle(const std::array<SolidSide<D>, 2>& side) {
  const Vec<D> u = side[0].normal - side[1].normal;
  const double len = u.norm();
  if (len <= 0.0) return Vec<D>::Zero();
  // Moving by delta along u / len changes each distance by delta (1 - n0 . n1) / len.
  const double c = 0.5 * len;  // (1 - n0 . n1) / len, as |u|^2 = 2 (1 - n0 . n1)
  const double delta = 0.5 * (side[1].distance - side[0].distance) / c;
  return (delta / len) * u;
}

}  // namespace

template <int D>
void GapFluid<D>::run(StepState<D>& s) {
  auto& P = s.P;
  s.gap.clear();
  s.gap_x0.clear();
  s.no_source.assign(P.n_owned, 0);
  const double width = s.scene.contact.gap_width * s.c.d0;
  const double tt = s.t + s.dt;
  const WallSet<D> w = walls_at(s, tt);  // walls at t + dt, bodies at the start of the step
  std::array<SolidSide<D>, 2> side;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    // Only fluid with a wall or body neighbour can be within a gap narrower than the support.
    bool near = false;
    for (const auto j : s.nl.row(i))
      if (P.kind[j] != Kind::Fluid) {
        near = true;
        break;
      }
    if (!near) continue;
    if (nearest_two<D>(s, w, tt, s.xs[i], side) < 2) continue;
    const double gap = std::max(0.0, side[0].distance) + std::max(0.0, side[1].distance);
    if (gap >= width || side[0].normal.dot(side[1].normal) >= 0.0) continue;
    s.gap.push_back(i);
    s.gap_x0.push_back(P.x[i]);
    s.surface[i] = 0;  // an unknown, even where the free-surface test flagged it
    s.no_source[i] = 1;
    s.us[i] = carried_velocity<D>(side);
  }
  // A pocket of the gap's fluid with no other fluid within reach (the film trapped under a body
  // resting on a floor) would have rows without source that refer only to each other and to the
  // walls' rows extrapolated from them: singular. It is on the free surface instead (p = 0): no
  // pressure under a body sealed onto a floor.
  std::vector<std::uint8_t> in_gap(P.size(), 0);
  for (const auto i : s.gap) in_gap[i] = 1;
  s.halo.gather(in_gap);
  for (const auto i : s.gap) {
    bool anchored = false;
    for (const auto j : s.nl.row(i))
      if (P.kind[j] == Kind::Fluid && !in_gap[j]) {
        anchored = true;
        break;
      }
    if (anchored) continue;
    s.surface[i] = 1;
    s.no_source[i] = 0;
  }
  auto& cc = *s.contact_counters;
  const long here = static_cast<long>(s.gap.size());
  long all = 0;
  MPI_Allreduce(&here, &all, 1, MPI_LONG, MPI_SUM, s.comm);
  cc.gap_fluid_max = std::max(cc.gap_fluid_max, all);
  if (all > 0) ++cc.gap_fluid_steps;
}

template <int D>
void GapMotion<D>::run(StepState<D>& s) {
  if (s.gap.empty()) return;  // this rank's, and nothing collective below
  auto& P = s.P;
  const double tt = s.t + s.dt, limit = 0.5 * s.c.d0;
  const WallSet<D> w = walls_at(s, tt);  // walls and bodies at t + dt
  std::array<SolidSide<D>, 2> side;
  for (std::size_t k = 0; k < s.gap.size(); ++k) {
    const std::size_t i = s.gap[k];
    if (nearest_two<D>(s, w, tt, s.xs[i], side) < 2) continue;
    P.v[i] = carried_velocity<D>(side);
    P.x[i] = s.gap_x0[k] + s.dt * P.v[i];
    // At the gap's middle, so that the gap's fluid is at least half its width from either side
    // when it opens: released at d0 / 2 from a wall, outside the wall repulsion's range.
    if (nearest_two<D>(s, w, tt, P.x[i], side) < 2) continue;
    Vec<D> shift = to_middle<D>(side);
    if (shift.norm() > limit) shift *= limit / shift.norm();
    P.x[i] += shift;
  }
}

template struct GapFluid<2>;
template struct GapFluid<3>;
template struct GapMotion<2>;
template struct GapMotion<3>;

}  // namespace sisph::stages
