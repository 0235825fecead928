#include "sisph/contact/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <variant>

#include "sisph/core/error.hpp"

namespace sisph::contact {
namespace {

using Key = std::vector<long long>;

/// Integer key of coordinates on a grid of `tol` (features of the union lie on the same planes).
struct Quantiser {
  double tol;
  [[nodiscard]] long long operator()(double x) const { return std::llround(x / tol); }
};

/// Cuts [a, b] into pieces of at most `spacing`: their number.
int pieces(double a, double b, double spacing) {
  return std::max(1, static_cast<int>(std::ceil((b - a) / spacing - 1e-9)));
}

/// A straight edge piece along axis `dir` from `lo` to `hi` (3D).
struct Segment {
  int dir = 0;
  Vec<3> lo, hi;
};

template <int D>
rigid::BoxUnion<D> as_union(const rigid::Shape<D>& shape) {
  if (const auto* b = std::get_if<rigid::BoxShape<D>>(&shape))
    return rigid::make_box_union<D>({{Vec<D>::Zero(), b->half}});
  return std::get<rigid::BoxUnion<D>>(shape);
}

/// Face probes of one group of coplanar faces; returns its area (length in 2D).
template <int D>
void face_probes(const std::vector<const rigid::Face<D>*>& group, double spacing,
                 std::vector<Probe<D>>& out) {
  const int axis = group.front()->axis;
  double area = 0.0;
  for (const auto* f : group) {
    double a = 1.0;
    for (int j = 0; j < D; ++j)
      if (j != axis) a *= f->hi[j] - f->lo[j];
    area += a;
  }
  const double radius = D == 3 ? std::sqrt(area / std::numbers::pi) : 0.5 * area;
  for (const auto* f : group) {
    std::array<int, 3> n{1, 1, 1};
    for (int j = 0; j < D; ++j)
      if (j != axis) n[static_cast<std::size_t>(j)] = pieces(f->lo[j], f->hi[j], spacing);
    const int total = n[0] * n[1] * n[2];
    for (int idx = 0; idx < total; ++idx) {
      Probe<D> p;
      p.r = f->lo;
      double cell = 1.0;
      int rest = idx;
      for (int j = 0; j < D; ++j) {
        const int nj = n[static_cast<std::size_t>(j)];
        const int i = rest % nj;
        rest /= nj;
        if (j == axis) continue;
        const double w = (f->hi[j] - f->lo[j]) / nj;
        p.r[j] = f->lo[j] + (i + 0.5) * w;
        cell *= w;
      }
      p.radius = radius;
      p.weight = cell / area;
      out.push_back(p);
    }
  }
}

/// Corners of a 2D union: face ends not shared with a collinear face of the same group.
void corner_probes_2d(const std::map<Key, std::vector<const rigid::Face<2>*>>& groups,
                      const Quantiser& q, double edge_radius, std::vector<Probe<2>>& out) {
  std::map<Key, Vec<2>> corners;
  for (const auto& [gk, group] : groups) {
    std::map<Key, std::pair<int, Vec<2>>> ends;
    for (const auto* f : group)
      for (const Vec<2>& e : {f->lo, f->hi}) {
        auto& entry = ends[Key{q(e[0]), q(e[1])}];
        entry.first += 1;
        entry.second = e;
      }
    for (const auto& [k, entry] : ends)
      if (entry.first == 1) corners[k] = entry.second;
  }
  for (const auto& [k, x] : corners) out.push_back(Probe<2>{x, 0.0, edge_radius, 1.0});
}

/// Edges and vertices of a 3D union.
void edge_probes_3d(const std::map<Key, std::vector<const rigid::Face<3>*>>& groups,
                    const Quantiser& q, double spacing, double edge_radius,
                    std::vector<Probe<3>>& out) {
  auto seg_key = [&](const Segment& s) {
    return Key{s.dir, q(s.lo[0]), q(s.lo[1]), q(s.lo[2]), q(s.hi[0]), q(s.hi[1]), q(s.hi[2])};
  };
  std::map<Key, Segment> edges;  // deduplicated across groups
  for (const auto& [gk, group] : groups) {
    std::map<Key, std::pair<int, Segment>> count;
    for (const auto* f : group) {
      for (int d = 0; d < 3; ++d) {
        if (d == f->axis) continue;
        const int o = 3 - f->axis - d;  // the other in-plane axis
        for (const double at : {f->lo[o], f->hi[o]}) {
          Segment s{d, f->lo, f->lo};
          s.lo[o] = s.hi[o] = at;
          s.hi[d] = f->hi[d];
          auto& c = count[seg_key(s)];
          c.first += 1;
          c.second = s;
        }
      }
    }
    for (const auto& [k, c] : count)
      if (c.first == 1) edges[k] = c.second;
  }
  // Lines: collinear pieces, for the weights; vertices: ends where two directions meet.
  std::map<Key, double> line_length;
  std::map<Key, std::pair<std::set<int>, Vec<3>>> ends;
  auto line_key = [&](const Segment& s) {
    Key k{s.dir};
    for (int j = 0; j < 3; ++j)
      if (j != s.dir) k.push_back(q(s.lo[j]));
    return k;
  };
  for (const auto& [k, s] : edges) {
    line_length[line_key(s)] += s.hi[s.dir] - s.lo[s.dir];
    for (const Vec<3>& e : {s.lo, s.hi}) {
      auto& entry = ends[Key{q(e[0]), q(e[1]), q(e[2])}];
      entry.first.insert(s.dir);
      entry.second = e;
    }
  }
  for (const auto& [k, s] : edges) {
    const double len = line_length[line_key(s)];
    const int n = pieces(s.lo[s.dir], s.hi[s.dir], spacing);
    const double w = (s.hi[s.dir] - s.lo[s.dir]) / n;
    for (int i = 0; i < n; ++i) {
      Probe<3> p{s.lo, 0.0, edge_radius, w / len};
      p.r[s.dir] += (i + 0.5) * w;
      out.push_back(p);
    }
  }
  for (const auto& [k, entry] : ends)
    if (entry.first.size() >= 2) out.push_back(Probe<3>{entry.second, 0.0, edge_radius, 1.0});
}

template <int D>
std::vector<Probe<D>> box_probes(const rigid::BoxUnion<D>& u, double spacing, double edge_radius) {
  if (!(spacing > 0.0)) throw InputError("contact: the probe spacing must be positive");
  double scale = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (const auto& p : u.parts) {
    scale = std::max(scale, p.offset.cwiseAbs().maxCoeff() + p.half.maxCoeff());
    smallest = std::min(smallest, p.half.minCoeff());
  }
  if (!(edge_radius > 0.0)) edge_radius = 0.1 * smallest;
  const Quantiser q{1e-9 * scale};
  // Groups of coplanar faces of one orientation, in a deterministic order.
  std::map<Key, std::vector<const rigid::Face<D>*>> groups;
  for (const auto& f : u.faces) groups[Key{f.axis, f.sign, q(f.lo[f.axis])}].push_back(&f);
  std::vector<Probe<D>> out;
  for (const auto& [k, group] : groups) face_probes<D>(group, spacing, out);
  if constexpr (D == 2) {
    corner_probes_2d(groups, q, edge_radius, out);
  } else {
    edge_probes_3d(groups, q, spacing, edge_radius, out);
  }
  return out;
}

std::vector<Probe<3>> cylinder_probes(const rigid::CylinderShape<3>& c, double spacing,
                                      double edge_radius) {
  if (!(spacing > 0.0)) throw InputError("contact: the probe spacing must be positive");
  const double r = c.radius, half = 0.5 * c.length;
  if (!(edge_radius > 0.0)) edge_radius = 0.1 * std::min(r, half);
  const Vec<3> e = Vec<3>::Unit(c.axis), u = Vec<3>::Unit((c.axis + 1) % 3),
               w = Vec<3>::Unit((c.axis + 2) % 3);
  std::vector<Probe<3>> out;
  const int ns = pieces(-half, half, spacing);
  for (int i = 0; i < ns; ++i) {
    Probe<3> p{(-half + (i + 0.5) * c.length / ns) * e, r, r, 1.0 / ns};
    p.axis = e;
    out.push_back(p);
  }
  const int ng = pieces(-r, r, spacing);
  const double cell = 2.0 * r / ng;
  std::vector<Vec<2>> disc;
  for (int i = 0; i < ng; ++i)
    for (int j = 0; j < ng; ++j) {
      const Vec<2> q(-r + (i + 0.5) * cell, -r + (j + 0.5) * cell);
      if (q.norm() <= r) disc.push_back(q);
    }
  const int nr = std::max(3, pieces(0.0, 2.0 * std::numbers::pi * r, spacing));
  for (const double end : {-half, half}) {
    for (const auto& q : disc)
      out.push_back(
          Probe<3>{end * e + q[0] * u + q[1] * w, 0.0, r, 1.0 / static_cast<double>(disc.size())});
    for (int k = 0; k < nr; ++k) {
      const double phi = 2.0 * std::numbers::pi * (k + 0.5) / nr;
      out.push_back(Probe<3>{end * e + r * (std::cos(phi) * u + std::sin(phi) * w), 0.0,
                             edge_radius, 1.0 / nr});
    }
  }
  return out;
}

}  // namespace

template <int D>
std::vector<Probe<D>> make_probes(const rigid::Shape<D>& shape, double spacing,
                                  double edge_radius) {
  if (const auto* s = std::get_if<rigid::SphereShape<D>>(&shape))
    return {Probe<D>{Vec<D>::Zero(), s->radius, s->radius, 1.0}};
  if (const auto* c = std::get_if<rigid::CylinderShape<D>>(&shape)) {
    if constexpr (D == 2) {
      return {Probe<D>{Vec<D>::Zero(), c->radius, c->radius, 1.0}};
    } else {
      return cylinder_probes(*c, spacing, edge_radius);
    }
  }
  return box_probes<D>(as_union<D>(shape), spacing, edge_radius);
}

template <int D>
double surface_radius(const rigid::Shape<D>& shape) {
  if (const auto* s = std::get_if<rigid::SphereShape<D>>(&shape)) return s->radius;
  if (const auto* c = std::get_if<rigid::CylinderShape<D>>(&shape); c != nullptr && D == 2)
    return c->radius;
  return std::numeric_limits<double>::infinity();
}

template std::vector<Probe<2>> make_probes<2>(const rigid::Shape<2>&, double, double);
template std::vector<Probe<3>> make_probes<3>(const rigid::Shape<3>&, double, double);
template double surface_radius<2>(const rigid::Shape<2>&);
template double surface_radius<3>(const rigid::Shape<3>&);

}  // namespace sisph::contact
