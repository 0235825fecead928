#include "sisph/rigid/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "sisph/core/error.hpp"

namespace sisph::rigid {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

/// Inertia about the centre of a solid box of mass m and half extents h.
template <int D>
Inertia<D> box_inertia(double m, const Vec<D>& h) {
  if constexpr (D == 2) {
    return m * (h[0] * h[0] + h[1] * h[1]) / 3.0;
  } else {
    Mat<3> I = Mat<3>::Zero();
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      I(k, k) = m * (h[a] * h[a] + h[b] * h[b]) / 3.0;
    }
    return I;
  }
}

/// Parallel-axis shift: inertia about a point at offset d from the centre of mass.
template <int D>
Inertia<D> shifted(const Inertia<D>& Icm, double m, const Vec<D>& d) {
  if constexpr (D == 2) {
    return Icm + m * d.squaredNorm();
  } else {
    return Icm + m * (d.squaredNorm() * Mat<3>::Identity() - d * d.transpose());
  }
}

/// Nearest point on the surface of the box (centre c, half extents h).
template <int D>
SurfacePoint<D> box_surface(const Vec<D>& c, const Vec<D>& h, const Vec<D>& p) {
  const Vec<D> q = p - c;
  bool outside = false;
  for (int k = 0; k < D; ++k) outside = outside || std::abs(q[k]) > h[k];
  SurfacePoint<D> s;
  if (outside) {
    const Vec<D> cp = q.cwiseMax(-h).cwiseMin(h);
    const Vec<D> gap = q - cp;
    s.distance = gap.norm();
    s.point = c + cp;
    s.normal = gap / s.distance;
    return s;
  }
  int best = 0;
  for (int k = 1; k < D; ++k)
    if (h[k] - std::abs(q[k]) < h[best] - std::abs(q[best])) best = k;
  const double sign = q[best] < 0.0 ? -1.0 : 1.0;
  s.point = p;
  s.point[best] = c[best] + sign * h[best];
  s.normal = Vec<D>::Zero();
  s.normal[best] = sign;
  s.distance = -(h[best] - std::abs(q[best]));
  return s;
}

template <int D>
SurfacePoint<D> cylinder_surface(const CylinderShape<D>& cyl, const Vec<D>& p) {
  SurfacePoint<D> s;
  if constexpr (D == 2) {
    const double r = p.norm();
    s.normal = r > 0.0 ? Vec<D>(p / r) : Vec<D>(Vec<D>::UnitX());
    s.point = cyl.radius * s.normal;
    s.distance = r - cyl.radius;
  } else {
    const Vec<3> e = Vec<3>::Unit(cyl.axis);
    const double z = p.dot(e);
    const Vec<3> radial = p - z * e;
    const double r = radial.norm();
    const Vec<3> u = r > 0.0 ? Vec<3>(radial / r) : Vec<3>(Vec<3>::Unit((cyl.axis + 1) % 3));
    // The problem reduces to a rectangle in the half plane (r >= 0, z).
    const SurfacePoint<2> s2 =
        box_surface<2>(Vec<2>::Zero(), Vec<2>(cyl.radius, 0.5 * cyl.length), Vec<2>(r, z));
    s.point = s2.point[0] * u + s2.point[1] * e;
    s.normal = s2.normal[0] * u + s2.normal[1] * e;
    s.distance = s2.distance;
  }
  return s;
}

/// Nearest point on a sphere (a disc in 2D) of radius r centred at the origin.
template <int D>
SurfacePoint<D> sphere_surface(double r, const Vec<D>& p) {
  SurfacePoint<D> s;
  const double n = p.norm();
  s.normal = n > 0.0 ? Vec<D>(p / n) : Vec<D>(Vec<D>::UnitX());
  s.point = r * s.normal;
  s.distance = n - r;
  return s;
}

template <int D>
bool union_inside(const BoxUnion<D>& u, const Vec<D>& p) {
  for (const auto& part : u.parts)
    if (((p - part.offset).cwiseAbs().array() <= part.half.array()).all()) return true;
  return false;
}

template <int D>
SurfacePoint<D> union_surface(const BoxUnion<D>& u, const Vec<D>& p) {
  SurfacePoint<D> s;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : u.faces) {
    const Vec<D> cp = p.cwiseMax(f.lo).cwiseMin(f.hi);
    const double d = (p - cp).norm();
    if (d < best) {
      best = d;
      s.point = cp;
      s.normal = Vec<D>::Zero();
      s.normal[f.axis] = f.sign;
    }
  }
  if (union_inside<D>(u, p)) {
    s.distance = -best;
  } else {
    s.distance = best;
    if (best > 0.0) s.normal = (p - s.point) / best;
  }
  return s;
}

}  // namespace

template <int D>
BoxUnion<D> make_box_union(std::vector<BoxPart<D>> parts) {
  if (parts.empty()) throw InputError("box union: no parts");
  double scale = 0.0;
  for (const auto& p : parts) {
    for (int k = 0; k < D; ++k)
      if (!(p.half[k] > 0.0)) throw InputError("box union: a half extent is not positive");
    scale = std::max(scale, p.offset.cwiseAbs().maxCoeff() + p.half.maxCoeff());
  }
  const double tol = 1e-9 * scale;
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t j = i + 1; j < parts.size(); ++j) {
      bool overlap = true;
      for (int k = 0; k < D; ++k)
        overlap = overlap && std::abs(parts[i].offset[k] - parts[j].offset[k]) <
                                 parts[i].half[k] + parts[j].half[k] - tol;
      if (overlap)
        throw InputError("box union: parts " + std::to_string(i) + " and " + std::to_string(j) +
                         " overlap");
    }

  // Grid of all part planes: every cell is entirely inside or outside the union, and the surface
  // is made of the cell faces between an inside and an outside cell.
  std::array<std::vector<double>, D> planes;
  for (int k = 0; k < D; ++k) {
    std::vector<double> x;
    for (const auto& p : parts) {
      x.push_back(p.offset[k] - p.half[k]);
      x.push_back(p.offset[k] + p.half[k]);
    }
    std::sort(x.begin(), x.end());
    for (double v : x)
      if (planes[k].empty() || v - planes[k].back() > tol) planes[k].push_back(v);
  }
  std::array<int, D> n;
  int cells = 1;
  for (int k = 0; k < D; ++k) {
    n[k] = static_cast<int>(planes[k].size()) - 1;
    cells *= n[k];
  }
  auto index_of = [&](const std::array<int, D>& c) {
    int idx = 0;
    for (int k = D - 1; k >= 0; --k) idx = idx * n[k] + c[k];
    return idx;
  };
  std::vector<char> in(static_cast<std::size_t>(cells), 0);
  std::vector<std::array<int, D>> cell(static_cast<std::size_t>(cells));
  for (int idx = 0; idx < cells; ++idx) {
    std::array<int, D> c;
    int rest = idx;
    Vec<D> centre;
    for (int k = 0; k < D; ++k) {
      c[k] = rest % n[k];
      rest /= n[k];
      centre[k] = 0.5 * (planes[k][c[k]] + planes[k][c[k] + 1]);
    }
    cell[idx] = c;
    for (const auto& p : parts)
      if (((centre - p.offset).cwiseAbs().array() < p.half.array()).all()) in[idx] = 1;
  }
  BoxUnion<D> u;
  for (int idx = 0; idx < cells; ++idx) {
    if (!in[idx]) continue;
    const auto& c = cell[idx];
    for (int k = 0; k < D; ++k)
      for (int sign : {-1, 1}) {
        std::array<int, D> nb = c;
        nb[k] += sign;
        if (nb[k] >= 0 && nb[k] < n[k] && in[index_of(nb)]) continue;
        Face<D> f;
        for (int j = 0; j < D; ++j) {
          f.lo[j] = planes[j][c[j]];
          f.hi[j] = planes[j][c[j] + 1];
        }
        f.lo[k] = f.hi[k] = sign < 0 ? planes[k][c[k]] : planes[k][c[k] + 1];
        f.axis = k;
        f.sign = sign;
        u.faces.push_back(f);
      }
  }
  u.parts = std::move(parts);
  return u;
}

template <int D>
double volume(const Shape<D>& s) {
  return std::visit(
      Overloaded{[](const BoxShape<D>& b) { return std::pow(2.0, D) * b.half.prod(); },
                 [](const CylinderShape<D>& c) {
                   const double area = std::numbers::pi * c.radius * c.radius;
                   return D == 2 ? area : area * c.length;
                 },
                 [](const BoxUnion<D>& u) {
                   double v = 0.0;
                   for (const auto& p : u.parts) v += std::pow(2.0, D) * p.half.prod();
                   return v;
                 },
                 [](const SphereShape<D>& b) {
                   const double r = b.radius;
                   return D == 2 ? std::numbers::pi * r * r
                                 : 4.0 / 3.0 * std::numbers::pi * r * r * r;
                 }},
      s);
}

template <int D>
void check_shape(const Shape<D>& s) {
  std::visit(Overloaded{[](const BoxShape<D>& b) {
                          for (int k = 0; k < D; ++k)
                            if (!(b.half[k] > 0.0))
                              throw InputError("rigid body: box half extents must be positive");
                        },
                        [](const CylinderShape<D>& c) {
                          if (!(c.radius > 0.0))
                            throw InputError("rigid body: cylinder radius must be positive");
                          if (D == 3 && !(c.length > 0.0))
                            throw InputError("rigid body: cylinder length must be positive");
                          if (D == 3 && (c.axis < 0 || c.axis > 2))
                            throw InputError("rigid body: cylinder axis must be 0, 1 or 2");
                        },
                        [](const BoxUnion<D>& u) {
                          if (u.parts.empty() || u.faces.empty())
                            throw InputError("rigid body: box union not built by make_box_union");
                        },
                        [](const SphereShape<D>& b) {
                          if (!(b.radius > 0.0))
                            throw InputError("rigid body: sphere radius must be positive");
                        }},
             s);
}

template <int D>
MassProperties<D> mass_properties(const Shape<D>& s, Density rho) {
  check_shape<D>(s);
  if (!(rho.value > 0.0)) throw InputError("rigid body: density must be positive");
  MassProperties<D> mp;
  std::visit(Overloaded{[&](const BoxShape<D>& b) {
                          mp.mass = rho.value * volume<D>(s);
                          mp.inertia = box_inertia<D>(mp.mass, b.half);
                        },
                        [&](const CylinderShape<D>& c) {
                          const double m = rho.value * volume<D>(s), r2 = c.radius * c.radius;
                          mp.mass = m;
                          if constexpr (D == 2) {
                            mp.inertia = 0.5 * m * r2;
                          } else {
                            const double perp = m * (3.0 * r2 + c.length * c.length) / 12.0;
                            mp.inertia = perp * Mat<3>::Identity();
                            mp.inertia(c.axis, c.axis) = 0.5 * m * r2;
                          }
                        },
                        [&](const BoxUnion<D>& u) {
                          Vec<D> first = Vec<D>::Zero();
                          for (const auto& p : u.parts) {
                            const double m = rho.value * std::pow(2.0, D) * p.half.prod();
                            mp.mass += m;
                            first += m * p.offset;
                          }
                          mp.com = first / mp.mass;
                          if constexpr (D == 2) {
                            mp.inertia = 0.0;
                          } else {
                            mp.inertia = Mat<3>::Zero();
                          }
                          for (const auto& p : u.parts) {
                            const double m = rho.value * std::pow(2.0, D) * p.half.prod();
                            mp.inertia +=
                                shifted<D>(box_inertia<D>(m, p.half), m, p.offset - mp.com);
                          }
                        },
                        [&](const SphereShape<D>& b) {
                          const double m = rho.value * volume<D>(s), r2 = b.radius * b.radius;
                          mp.mass = m;
                          if constexpr (D == 2) {
                            mp.inertia = 0.5 * m * r2;
                          } else {
                            mp.inertia = 0.4 * m * r2 * Mat<3>::Identity();
                          }
                        }},
             s);
  return mp;
}

template <int D>
MassProperties<D> mass_properties(const Shape<D>& s, TotalMass m) {
  if (!(m.value > 0.0)) throw InputError("rigid body: mass must be positive");
  return mass_properties<D>(s, Density{m.value / volume<D>(s)});
}

template <int D>
Shape<D> centred_on_mass(const Shape<D>& s) {
  if (const auto* u = std::get_if<BoxUnion<D>>(&s)) {
    const Vec<D> com = mass_properties<D>(s, Density{1.0}).com;
    BoxUnion<D> c = *u;
    for (auto& p : c.parts) p.offset -= com;
    for (auto& f : c.faces) {
      f.lo -= com;
      f.hi -= com;
    }
    return c;
  }
  return s;
}

template <int D>
std::array<Vec<D>, 2> bounds(const Shape<D>& s) {
  return std::visit(Overloaded{[](const BoxShape<D>& b) {
                                 return std::array<Vec<D>, 2>{-b.half, b.half};
                               },
                               [](const CylinderShape<D>& c) {
                                 Vec<D> h = Vec<D>::Constant(c.radius);
                                 if constexpr (D == 3) h[c.axis] = 0.5 * c.length;
                                 return std::array<Vec<D>, 2>{-h, h};
                               },
                               [](const BoxUnion<D>& u) {
                                 Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::max());
                                 Vec<D> hi = -lo;
                                 for (const auto& p : u.parts) {
                                   lo = lo.cwiseMin(p.offset - p.half);
                                   hi = hi.cwiseMax(p.offset + p.half);
                                 }
                                 return std::array<Vec<D>, 2>{lo, hi};
                               },
                               [](const SphereShape<D>& b) {
                                 const Vec<D> h = Vec<D>::Constant(b.radius);
                                 return std::array<Vec<D>, 2>{-h, h};
                               }},
                    s);
}

template <int D>
bool inside(const Shape<D>& s, const Vec<D>& p) {
  return std::visit(Overloaded{[&](const BoxShape<D>& b) {
                                 return (p.cwiseAbs().array() <= b.half.array()).all();
                               },
                               [&](const CylinderShape<D>& c) {
                                 if constexpr (D == 2) {
                                   return p.norm() <= c.radius;
                                 } else {
                                   const double z = p[c.axis];
                                   return std::abs(z) <= 0.5 * c.length &&
                                          (p - z * Vec<3>::Unit(c.axis)).norm() <= c.radius;
                                 }
                               },
                               [&](const BoxUnion<D>& u) { return union_inside<D>(u, p); },
                               [&](const SphereShape<D>& b) { return p.norm() <= b.radius; }},
                    s);
}

template <int D>
SurfacePoint<D> nearest_surface(const Shape<D>& s, const Vec<D>& p) {
  return std::visit(
      Overloaded{[&](const BoxShape<D>& b) { return box_surface<D>(Vec<D>::Zero(), b.half, p); },
                 [&](const CylinderShape<D>& c) { return cylinder_surface<D>(c, p); },
                 [&](const BoxUnion<D>& u) { return union_surface<D>(u, p); },
                 [&](const SphereShape<D>& b) { return sphere_surface<D>(b.radius, p); }},
      s);
}

template <int D>
std::vector<Vec<D>> body_particles(const Shape<D>& s, double d0, int layers) {
  if (!(d0 > 0.0)) throw InputError("rigid body: particle spacing must be positive");
  const auto [lo, hi] = bounds<D>(s);
  std::array<std::int64_t, 3> n{1, 1, 1};
  for (int k = 0; k < D; ++k)
    n[k] = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::ceil((hi[k] - lo[k]) / d0 - 1e-9)));
  std::vector<Vec<D>> out;
  for (std::int64_t idx = 0; idx < n[0] * n[1] * n[2]; ++idx) {
    Vec<D> p;
    std::int64_t rest = idx;
    for (int k = 0; k < D; ++k) {
      p[k] = lo[k] + (static_cast<double>(rest % n[k]) + 0.5) * d0;
      rest /= n[k];
    }
    if (!inside<D>(s, p)) continue;
    if (layers > 0 && -nearest_surface<D>(s, p).distance >= layers * d0) continue;
    out.push_back(p);
  }
  return out;
}

#define SISPH_RIGID_SHAPE(D)                                                   \
  template BoxUnion<D> make_box_union<D>(std::vector<BoxPart<D>>);             \
  template void check_shape<D>(const Shape<D>&);                               \
  template double volume<D>(const Shape<D>&);                                  \
  template MassProperties<D> mass_properties<D>(const Shape<D>&, Density);     \
  template MassProperties<D> mass_properties<D>(const Shape<D>&, TotalMass);   \
  template Shape<D> centred_on_mass<D>(const Shape<D>&);                       \
  template std::array<Vec<D>, 2> bounds<D>(const Shape<D>&);                   \
  template bool inside<D>(const Shape<D>&, const Vec<D>&);                     \
  template SurfacePoint<D> nearest_surface<D>(const Shape<D>&, const Vec<D>&); \
  template std::vector<Vec<D>> body_particles<D>(const Shape<D>&, double, int);
SISPH_RIGID_SHAPE(2)
SISPH_RIGID_SHAPE(3)
#undef SISPH_RIGID_SHAPE

}  // namespace sisph::rigid
