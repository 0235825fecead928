#include "sisph/contact/contact_load.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sisph/contact/wall_distance.hpp"
#include "sisph/core/error.hpp"

namespace sisph::contact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int material_index(const std::vector<Material>& m, const std::string& name) {
  for (std::size_t i = 0; i < m.size(); ++i)
    if (m[i].name == name) return static_cast<int>(i);
  throw InputError("contact: unknown material '" + name + "'");
}

template <int D>
bool is_fixed(const rigid::RigidBody<D>& b) {
  for (bool f : b.dofs().translate)
    if (f) return false;
  for (bool f : b.dofs().rotate)
    if (f) return false;
  return true;
}

/// Velocity of the point at world offset o from the centre of mass.
template <int D>
Vec<D> point_velocity(const rigid::RigidBody<D>& b, const Vec<D>& o) {
  if constexpr (D == 2) {
    return b.state().velocity + b.angular_velocity() * Vec<2>(-o[1], o[0]);
  } else {
    return b.state().velocity + b.angular_velocity().cross(o);
  }
}

/// |o x n|^2
template <int D>
double lever2(const Vec<D>& o, const Vec<D>& n) {
  if constexpr (D == 2) {
    const double c = o[0] * n[1] - o[1] * n[0];
    return c * c;
  } else {
    return o.cross(n).squaredNorm();
  }
}

/// A bound on the speed of the points of a body within r of its centre.
template <int D>
double spin_speed(const rigid::RigidBody<D>& b, double r) {
  if constexpr (D == 2) {
    return b.state().velocity.norm() + std::abs(b.angular_velocity()) * r;
  } else {
    return b.state().velocity.norm() + b.angular_velocity().norm() * r;
  }
}

}  // namespace

template <int D>
ContactLoad<D>::ContactLoad(const ContactParams& params, std::vector<WallShape<D>> walls,
                            std::span<const rigid::RigidBody<D>> bodies)
    : walls_(std::move(walls)),
      fraction_(params.substep_fraction),
      steps_per_contact_(params.steps_per_contact) {
  if (params.body_material.size() != bodies.size())
    throw InputError("contact: one material per body is needed");
  if (params.wall_material.size() != walls_.size())
    throw InputError("contact: one material per wall is needed");
  if (!(fraction_ > 0.0) || !(steps_per_contact_ >= 1.0))
    throw InputError("contact: the sub-step fraction and steps per contact must be positive");
  for (const auto& n : params.wall_material)
    wall_material_.push_back(material_index(params.materials, n));
  for (const auto& n : params.body_material)
    body_material_.push_back(material_index(params.materials, n));
  const std::size_t nm = params.materials.size();
  laws_.assign(nm, std::vector<PairLaw>(nm));
  for (std::size_t i = 0; i < nm; ++i)
    for (std::size_t j = i; j < nm; ++j) {
      double mu = params.default_friction, e = params.default_restitution;
      const auto& a = params.materials[i].name;
      const auto& b = params.materials[j].name;
      for (const auto& p : params.pairs)
        if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) {
          mu = p.friction;
          e = p.restitution;
        }
      laws_[i][j] = laws_[j][i] = pair_law(params.materials[i], params.materials[j], mu, e);
    }
  for (const auto& b : bodies) {
    probes_.push_back(make_probes<D>(b.shape(), params.probe_spacing, params.edge_radius));
    body_radius_.push_back(surface_radius<D>(b.shape()));
    const auto box = rigid::bounds<D>(b.shape());
    bound_radius_.push_back(box[0].cwiseAbs().cwiseMax(box[1].cwiseAbs()).norm());
    curved_.push_back(probes_.back().size() == 1 && probes_.back()[0].rho > 0.0);
    if constexpr (D == 2) {
      min_inertia_.push_back(b.inertia_body());
    } else {
      min_inertia_.push_back(
          Eigen::SelfAdjointEigenSolver<Mat<3>>(b.inertia_body()).eigenvalues().minCoeff());
    }
  }
  report_.assign(bodies.size(), Report{});
  max_pen_.assign(bodies.size(), 0.0);
  trial_pen_ = max_pen_;
}

template <int D>
void ContactLoad<D>::begin_trial(double /*t*/, double dt) {
  trial_ = committed_;
  trial_pen_ = max_pen_;
  dt_ = dt;
}

template <int D>
void ContactLoad<D>::commit() {
  committed_ = trial_;
  max_pen_ = trial_pen_;
}

template <int D>
double ContactLoad<D>::inverse_mass(const rigid::RigidBody<D>& b, int index, const Vec<D>& o,
                                    const Vec<D>& n) const {
  double s = 0.0;
  for (int k = 0; k < D; ++k)
    if (b.dofs().translate[static_cast<std::size_t>(k)]) s += n[k] * n[k] / b.mass();
  const auto& inv = inv_inertia_[static_cast<std::size_t>(index)];
  if constexpr (D == 2) {
    if (b.dofs().rotate[0]) s += lever2<2>(o, n) * inv;
  } else {
    const Vec<3> u = o.cross(n);
    int free = 0, axis = 0;
    for (int k = 0; k < 3; ++k)
      if (b.dofs().rotate[static_cast<std::size_t>(k)]) {
        ++free;
        axis = k;
      }
    if (free == 3) s += u.dot(inv * u);
    if (free == 1) s += u[axis] * u[axis] / b.inertia_world()(axis, axis);
  }
  return s;
}

template <int D>
void ContactLoad<D>::apply(std::span<const rigid::RigidBody<D>> bodies, int b, const Vec<D>& c,
                           const Vec<D>& f, double stiffness, const Vec<D>& n,
                           std::span<double> load) {
  constexpr auto nq = static_cast<std::size_t>(StateLoad::nq);
  const auto ub = static_cast<std::size_t>(b);
  const Vec<D> o = c - bodies[ub].state().position;
  Report& r = report_[ub];
  for (int k = 0; k < D; ++k) load[ub * nq + static_cast<std::size_t>(k)] += f[k];
  if constexpr (D == 2) {
    const double tq = o[0] * f[1] - o[1] * f[0];
    load[ub * nq + 2] += tq;
    r.torque += tq;
  } else {
    const Vec<3> tq = o.cross(f);
    for (int k = 0; k < 3; ++k) load[ub * nq + 3 + static_cast<std::size_t>(k)] += tq[k];
    r.torque += tq;
  }
  r.force += f;
  r.active += 1;
  r.stiffness += stiffness;
  r.rot_stiffness += stiffness * lever2<D>(o, n);
}

template <int D>
bool ContactLoad<D>::locate(std::span<const rigid::RigidBody<D>> bodies, int a, const Target& other,
                            int p, double reach, Hit& hit) {
  const auto& body = bodies[static_cast<std::size_t>(a)];
  const Probe<D>& probe = probes_[static_cast<std::size_t>(a)][static_cast<std::size_t>(p)];
  const Vec<D> x = body.position_of(probe.r);
  double d = 0.0, r_other = kInf;
  const rigid::RigidBody<D>* ob = nullptr;
  if (other.body < 0) {
    const auto w = wall_distance<D>(walls_[static_cast<std::size_t>(other.solid)], x);
    d = w.distance;
    hit.n = w.normal;
    r_other = w.radius;
  } else {
    ob = &bodies[static_cast<std::size_t>(other.body)];
    const Mat<D> R = ob->rotation();
    const auto s =
        rigid::nearest_surface<D>(ob->shape(), R.transpose() * (x - ob->state().position));
    d = s.distance;
    hit.n = R * s.normal;
    r_other = body_radius_[static_cast<std::size_t>(other.body)];
  }
  // The probe's surface point nearest the solid: rho along -n, or on a spine's circle across
  // the axis.
  Vec<D> toward = hit.n;
  double rho = probe.rho;
  if (probe.axis.squaredNorm() > 0.0) {
    const Vec<D> axis = body.rotation() * probe.axis;
    toward = hit.n - hit.n.dot(axis) * axis;
    const double across = toward.norm();
    if (across < 1e-9) return false;  // along the axis: the end discs and rims take it
    toward /= across;
    rho *= across;
  }
  hit.delta = rho - d;
  if (-hit.delta > reach) return false;  // cannot reach the solid within the step
  hit.p = p;
  hit.c = x - probe.rho * toward + 0.5 * hit.delta * hit.n;  // midway across the overlap
  hit.v = point_velocity<D>(body, hit.c - body.state().position);
  if (ob != nullptr) hit.v -= point_velocity<D>(*ob, hit.c - ob->state().position);
  const double inv = pair_inverse_mass(bodies, a, other, hit.c, hit.n);
  if (inv <= 0.0) return false;
  const PairLaw& law = law_of(a, other);
  hit.r_star = 1.0 / (1.0 / probe.radius + 1.0 / r_other);
  const double k0 = 4.0 / 3.0 * law.e_star * std::sqrt(hit.r_star);
  hit.k = probe.weight * k0;
  const double vn = hit.v.dot(hit.n);
  if (vn < 0.0) approach_.push_back(Approach{std::max(0.0, -hit.delta), -vn, 1.0 / inv, k0});
  return hit.delta > 0.0;
}

template <int D>
double ContactLoad<D>::pair_inverse_mass(std::span<const rigid::RigidBody<D>> bodies, int a,
                                         const Target& other, const Vec<D>& c,
                                         const Vec<D>& n) const {
  const auto& body = bodies[static_cast<std::size_t>(a)];
  double inv = inverse_mass(body, a, c - body.state().position, n);
  if (other.body >= 0) {
    const auto& ob = bodies[static_cast<std::size_t>(other.body)];
    inv += inverse_mass(ob, other.body, c - ob.state().position, n);
  }
  return inv;
}

template <int D>
void ContactLoad<D>::pair_contact(std::span<const rigid::RigidBody<D>> bodies, int a,
                                  const Target& other, double h, double reach,
                                  std::span<double> load) {
  hits_.clear();
  const auto np = static_cast<int>(probes_[static_cast<std::size_t>(a)].size());
  for (int p = 0; p < np; ++p) {
    Hit hit;
    if (locate(bodies, a, other, p, reach, hit)) hits_.push_back(hit);
  }
  if (hits_.empty()) return;
  // The patch's effective mass: at the stiffness-weighted centre of its points along their mean
  // normal; each point gets the share K_i / sum K of it.
  double ksum = 0.0;
  Vec<D> centre = Vec<D>::Zero(), normal = Vec<D>::Zero();
  for (const Hit& hit : hits_) {
    ksum += hit.k;
    centre += hit.k * hit.c;
    normal += hit.k * hit.n;
  }
  centre /= ksum;
  const double nn = normal.norm();
  for (const Hit& hit : hits_) {
    double inv = nn > 0.5 * ksum ? pair_inverse_mass(bodies, a, other, centre, normal / nn) : 0.0;
    if (!(inv > 0.0)) inv = pair_inverse_mass(bodies, a, other, hit.c, hit.n);
    hit_force(bodies, a, other, hit, hit.k / (ksum * inv), h, load);
  }
}

template <int D>
void ContactLoad<D>::hit_force(std::span<const rigid::RigidBody<D>> bodies, int a,
                               const Target& other, const Hit& hit, double m_share, double h,
                               std::span<double> load) {
  const Probe<D>& probe = probes_[static_cast<std::size_t>(a)][static_cast<std::size_t>(hit.p)];
  const PairLaw& law = law_of(a, other);
  const Vec<D>& n = hit.n;
  const double vn = hit.v.dot(n), delta = hit.delta;
  // hertz_normal's damping is alpha sqrt(weight m* K): m* = m_share / weight.
  const NormalForce fn =
      hertz_normal(law, hit.r_star, probe.weight, m_share / probe.weight, delta, -vn);
  const Key key{a, other.solid, hit.p};
  History hist;
  if (const auto it = trial_.find(key); it != trial_.end()) hist = it->second;
  const double kt = 8.0 * law.g_star * std::sqrt(hit.r_star * delta) * probe.weight;
  Vec<D> xi = hist.xi;
  const double len = xi.norm();
  xi -= xi.dot(n) * n;
  const double plen = xi.norm();
  if (plen > 0.0) xi *= len / plen;
  if (hist.kt > 0.0 && kt > hist.kt) xi *= hist.kt / kt;
  const Vec<D> vt = hit.v - vn * n;
  xi += h * vt;
  const double eta_t = law.alpha / std::sqrt(1.5) * std::sqrt(m_share * kt);
  Vec<D> ft = -kt * xi - eta_t * vt;
  const double limit = law.friction * fn.force, mag = ft.norm();
  if (mag > limit) {
    ft = mag > 0.0 ? Vec<D>(ft * (limit / mag)) : Vec<D>(Vec<D>::Zero());
    xi = -ft / kt;
  }
  next_[key] = History{xi, kt};
  stored_ += 0.4 * fn.elastic * delta + 0.5 * kt * xi.squaredNorm();
  const double stiffness = fn.stiffness + kt;
  max_point_omega2_ = std::max(max_point_omega2_, stiffness / m_share);

  const Vec<D> f = fn.force * n + ft;
  apply(bodies, a, hit.c, f, stiffness, n, load);
  auto& pen = trial_pen_[static_cast<std::size_t>(a)];
  pen = std::max(pen, delta);
  auto deepest = [&](int b, int solid) {
    Report& r = report_[static_cast<std::size_t>(b)];
    if (delta > r.depth) {
      r.depth = delta;
      r.solid = solid;
    }
  };
  deepest(a, other.solid);
  if (other.body >= 0) {
    apply(bodies, other.body, hit.c, -f, stiffness, n, load);
    auto& pb = trial_pen_[static_cast<std::size_t>(other.body)];
    pb = std::max(pb, delta);
    deepest(other.body, static_cast<int>(walls_.size()) + a);
  }
}

template <int D>
void ContactLoad<D>::add(std::span<const rigid::RigidBody<D>> bodies, double /*t*/, double h,
                         std::span<double> load) {
  const std::size_t nb = bodies.size();
  if (nb != probes_.size() || load.size() != nb * static_cast<std::size_t>(StateLoad::nq))
    throw RunError("contact: the bodies are not those the contact load was built for");
  report_.assign(nb, Report{});
  approach_.clear();
  stored_ = 0.0;
  max_point_omega2_ = 0.0;
  next_.clear();
  inv_inertia_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    if constexpr (D == 2) {
      inv_inertia_[b] = 1.0 / bodies[b].inertia_body();
    } else {
      const Mat<3> R = bodies[b].rotation();
      inv_inertia_[b] = R * bodies[b].inertia_body().inverse() * R.transpose();
    }
  }
  const auto nw = static_cast<int>(walls_.size());
  for (std::size_t a = 0; a < nb; ++a) {
    if (is_fixed<D>(bodies[a])) continue;
    const double margin = 2.0 * dt_ * spin_speed(bodies[a], bound_radius_[a]);
    const double reach = bound_radius_[a] + margin;
    for (int w = 0; w < nw; ++w) {
      const auto wd =
          wall_distance<D>(walls_[static_cast<std::size_t>(w)], bodies[a].state().position);
      if (wd.distance > reach) continue;
      const Target t{w, -1, wall_material_[static_cast<std::size_t>(w)]};
      pair_contact(bodies, static_cast<int>(a), t, h, margin, load);
    }
  }
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = a + 1; b < nb; ++b) {
      if (is_fixed<D>(bodies[a]) && is_fixed<D>(bodies[b])) continue;
      const Vec<D> rel = bodies[a].state().position - bodies[b].state().position;
      const double margin =
          2.0 * dt_ *
          (spin_speed(bodies[a], bound_radius_[a]) + spin_speed(bodies[b], bound_radius_[b]));
      if (rel.norm() > bound_radius_[a] + bound_radius_[b] + margin) continue;
      const bool a_probes = curved_[a] || !curved_[b];
      const bool b_probes = !curved_[a];
      const Target ta{nw + static_cast<int>(b), static_cast<int>(b), body_material_[b]};
      const Target tb{nw + static_cast<int>(a), static_cast<int>(a), body_material_[a]};
      if (a_probes) pair_contact(bodies, static_cast<int>(a), ta, h, margin, load);
      if (b_probes) pair_contact(bodies, static_cast<int>(b), tb, h, margin, load);
    }
  // The history holds exactly the points in contact at this evaluation.
  trial_.swap(next_);
}

template <int D>
double ContactLoad<D>::substep(std::span<const rigid::RigidBody<D>> bodies, double /*t*/,
                               double remaining) {
  double omega2 = max_point_omega2_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Report& r = report_[b];
    if (r.active == 0 || is_fixed<D>(bodies[b])) continue;
    omega2 = std::max({omega2, r.stiffness / bodies[b].mass(), r.rot_stiffness / min_inertia_[b]});
  }
  double h = remaining;
  if (omega2 > 0.0) h = std::min(h, fraction_ / std::sqrt(omega2));
  for (const Approach& a : approach_) {
    if (a.gap > a.speed * remaining) continue;
    // Hertz: delta_max = (15 m* v^2 / (16 K))^(2/5), t_c = 2.94 delta_max / v.
    const double dmax = std::pow(15.0 * a.m_star * a.speed * a.speed / (16.0 * a.k0), 0.4);
    const double tc = 2.94392 * dmax / a.speed;
    h = std::min(h, std::max(tc / steps_per_contact_, 0.5 * a.gap / a.speed));
  }
  return h;
}

template <int D>
std::vector<double> ContactLoad<D>::pack() const {
  std::vector<double> out{static_cast<double>(committed_.size())};
  for (const auto& [k, hist] : committed_) {
    for (int i : k) out.push_back(static_cast<double>(i));
    for (int c = 0; c < D; ++c) out.push_back(hist.xi[c]);
    out.push_back(hist.kt);
  }
  out.insert(out.end(), max_pen_.begin(), max_pen_.end());
  return out;
}

template <int D>
void ContactLoad<D>::unpack(std::span<const double> state) {
  constexpr std::size_t per = 3 + D + 1;
  const std::size_t nb = max_pen_.size();
  if (state.empty()) throw InputError("contact: empty contact state");
  const auto n = static_cast<std::size_t>(state[0]);
  if (static_cast<double>(n) != state[0] || state.size() != 1 + n * per + nb)
    throw InputError("contact: the contact state does not match the scene's bodies");
  committed_.clear();
  for (std::size_t e = 0; e < n; ++e) {
    const double* q = state.data() + 1 + e * per;
    const Key k{static_cast<int>(q[0]), static_cast<int>(q[1]), static_cast<int>(q[2])};
    History hist;
    for (int c = 0; c < D; ++c) hist.xi[c] = q[3 + c];
    hist.kt = q[3 + D];
    committed_.emplace(k, hist);
  }
  for (std::size_t b = 0; b < nb; ++b) max_pen_[b] = state[1 + n * per + b];
  trial_ = committed_;
  trial_pen_ = max_pen_;
}

template class ContactLoad<2>;
template class ContactLoad<3>;

}  // namespace sisph::contact
