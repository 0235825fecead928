#include "sisph/solver/body_coupling.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sisph/core/error.hpp"
#include "sisph/solver/setup.hpp"

namespace sisph {
namespace {

/// w x r: in 2D w is the angular velocity about +z.
template <int D>
Vec<D> cross(const rigid::AngularVec<D>& w, const Vec<D>& r) {
  if constexpr (D == 2) {
    return w * Vec<2>(-r[1], r[0]);
  } else {
    return w.cross(r);
  }
}

template <int D>
void put_angular(std::vector<double>& out, const rigid::AngularVec<D>& w) {
  if constexpr (D == 2) {
    out.push_back(w);
  } else {
    for (int c = 0; c < 3; ++c) out.push_back(w[c]);
  }
}

}  // namespace

template <int D>
BodyCoupling<D>::BodyCoupling(const Scene& scene, const Vec<D>& gravity, double rho0, double d0)
    : gravity_(gravity),
      rho0_(rho0),
      d0_(d0),
      tolerance_(scene.coupling.tolerance),
      max_iterations_(scene.coupling.max_iterations) {
  for (const auto& b : scene.bodies) {
    bodies_.push_back(make_body<D>(b));
    slip_.push_back(b.slip);
    any_free_ = any_free_ || b.motion != BodySpec::Motion::Fixed;
    const auto& body = bodies_.back();
    rigid::AngleUnwrapper u;
    u(rigid::flume_angle(body.state().orientation));
    angle_.push_back(u);
    double inertia = 0.0;
    if constexpr (D == 2) {
      inertia = body.inertia_body();
    } else {
      inertia = body.inertia_body().trace() / 3.0;
    }
    for (int c = 0; c < D; ++c) scale_.push_back(1.0 / body.mass());
    for (int c = 0; c < nt; ++c) scale_.push_back(1.0 / std::sqrt(inertia * body.mass()));
  }
  load_.assign(bodies_.size() * nq, 0.0);
  hydro_.assign(bodies_.size() * nq, 0.0);
  trial_ = bodies_;
}

template <int D>
void BodyCoupling<D>::make_trials() {
  trial_ = bodies_;
  substeps_ = rigid::advance_bodies<D>(std::span<rigid::RigidBody<D>>(trial_),
                                       std::span<const double>(load_), state_load_, t_, dt_);
}

template <int D>
void BodyCoupling<D>::begin_step(double t, double dt) {
  t_ = t;
  dt_ = dt;
  iteration_ = 0;
  update_.begin_step();
  make_trials();
}

template <int D>
Vec<D> BodyCoupling<D>::trial_position(std::size_t b, const Vec<D>& xb) const {
  return trial_[b].position_of(xb);
}

template <int D>
void BodyCoupling<D>::fill_motion(SurfaceMotion<D>& motion, std::span<const Kind> kind,
                                  std::span<const std::int32_t> tag, std::span<const Vec<D>> x,
                                  bool next) const {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] != Kind::Body) continue;
    const auto b = static_cast<std::size_t>(tag[i]);
    const auto& s0 = bodies_[b];
    const auto& s1 = trial_[b];
    const auto& body = next ? s1 : s0;
    const Vec<D> r = x[i] - body.state().position;
    const auto w = body.angular_velocity();
    motion.velocity[i] = body.state().velocity + cross<D>(w, r);
    if (dt_ > 0.0) {
      const Vec<D> a = (s1.state().velocity - s0.state().velocity) / dt_;
      const rigid::AngularVec<D> alpha = (s1.angular_velocity() - s0.angular_velocity()) / dt_;
      motion.acceleration[i] = a + cross<D>(alpha, r) + cross<D>(w, cross<D>(w, r));
    } else {
      motion.acceleration[i].setZero();
    }
    motion.slip[i] = slip_[b];
  }
}

template <int D>
void BodyCoupling<D>::compute_loads(MPI_Comm comm, std::span<const Kind> kind,
                                    std::span<const std::int32_t> tag, std::span<const Vec<D>> xb,
                                    std::span<const double> p, std::span<const std::uint8_t> wet,
                                    const SurfaceMotion<D>& motion, std::size_t n_owned) {
  // Per body its force and torque, then the number of its wet particles.
  constexpr std::size_t per = nq + 1;
  std::vector<double> local(bodies_.size() * per, 0.0);
  const double area = std::pow(d0_, D - 1);
  for (std::size_t i = 0; i < n_owned; ++i) {
    if (kind[i] != Kind::Body) continue;
    const auto b = static_cast<std::size_t>(tag[i]);
    if (wet[i]) local[b * per + nq] += 1.0;
    const auto& body = trial_[b];
    const Mat<D> R = body.rotation();
    const Vec<D> xw = body.position_of(xb[i]);
    const Vec<D> g_a = gravity_ - motion.acceleration[i];
    double* out = local.data() + b * per;
    for (int k = 0; k < D; ++k)
      for (int sgn : {-1, 1}) {
        Vec<D> e = Vec<D>::Zero();
        e[k] = sgn;
        if (rigid::inside(body.shape(), Vec<D>(xb[i] + d0_ * e))) continue;
        // An exposed face: area d0^(D-1), outward normal n, the pressure carried from the
        // particle to the face centre along the hydrostatic gradient.
        const Vec<D> n = R * e;
        const Vec<D> xf = xw + 0.5 * d0_ * n;
        const double pf = p[i] + rho0_ * g_a.dot(xf - xw);
        const Vec<D> f = -pf * area * n;
        const Vec<D> arm = xf - body.state().position;
        for (int c = 0; c < D; ++c) out[c] += f[c];
        if constexpr (D == 2) {
          out[2] += arm[0] * f[1] - arm[1] * f[0];
        } else {
          const Vec<3> tq = arm.cross(f);
          for (int c = 0; c < 3; ++c) out[3 + c] += tq[c];
        }
      }
  }
  std::vector<double> all(local.size(), 0.0);
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM,
                comm);
  // A body with no wet particle is in the air and carries no water load. Its particles' p = 0,
  // carried to their faces along the hydrostatic gradient, would lift it: rho0 |g| d0 / 2 on its
  // top and bottom faces alike, rho0 |g| d0 per metre of width (docs/rigid-bodies.md).
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    for (std::size_t c = 0; c < nq; ++c)
      hydro_[b * nq + c] = all[b * per + nq] > 0.0 ? all[b * per + c] : 0.0;
}

template <int D>
std::vector<double> BodyCoupling<D>::scaled_residual() const {
  std::vector<double> r(load_.size(), 0.0);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const auto& body = bodies_[b];
    const auto& dofs = body.dofs();
    for (int c = 0; c < nq; ++c) {
      const bool free = c < D ? dofs.translate[static_cast<std::size_t>(c)]
                              : dofs.rotate[static_cast<std::size_t>(c - D)];
      if (!free) continue;
      const std::size_t j = b * nq + static_cast<std::size_t>(c);
      const double weight = c < D ? body.mass() * gravity_[c] : 0.0;
      r[j] = (hydro_[j] + weight - load_[j]) * scale_[j];
    }
  }
  return r;
}

template <int D>
bool BodyCoupling<D>::converged_or_update() {
  ++iteration_;
  auto finish = [&] {
    last_iterations_ = iteration_;
    max_iterations_seen_ = std::max(max_iterations_seen_, iteration_);
    return true;
  };
  if (!any_free_) return finish();
  const auto r = scaled_residual();
  double norm = 0.0;
  for (double v : r) norm = std::max(norm, std::abs(v));
  if (norm <= tolerance_) return finish();
  if (iteration_ >= max_iterations_) {
    ++unconverged_steps_;
    return finish();
  }
  // The fixed point y <- g(y) = y + R(y) on the load scaled to accelerations, y = Q scale.
  const std::size_t n = r.size();
  std::vector<double> y0(n);
  for (std::size_t j = 0; j < n; ++j) y0[j] = load_[j] * scale_[j];
  const std::vector<double> y =
      update_.next(std::span<const double>(y0), std::span<const double>(r));
  for (std::size_t j = 0; j < n; ++j) load_[j] = y[j] / scale_[j];
  make_trials();
  return false;
}

template <int D>
void BodyCoupling<D>::end_step(Particles<D>& P) {
  bodies_ = trial_;
  if (state_load_ != nullptr) state_load_->commit();
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    angle_[b](rigid::flume_angle(bodies_[b].state().orientation));
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != Kind::Body) continue;
    const auto& body = bodies_[static_cast<std::size_t>(P.tag[i])];
    P.x[i] = body.position_of(P.xb[i]);
    P.v[i] = body.velocity_of(P.xb[i]);
  }
}

template <int D>
std::vector<double> BodyCoupling<D>::pack() const {
  std::vector<double> out;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const auto& s = bodies_[b].state();
    for (int c = 0; c < D; ++c) out.push_back(s.position[c]);
    if constexpr (D == 2) {
      out.push_back(s.orientation);
    } else {
      for (double c : {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()})
        out.push_back(c);
    }
    for (int c = 0; c < D; ++c) out.push_back(s.velocity[c]);
    put_angular<D>(out, s.angular_momentum);
    for (int c = 0; c < nq; ++c) out.push_back(load_[b * nq + static_cast<std::size_t>(c)]);
    out.push_back(angle_[b].value());
    out.push_back(angle_[b].last_sample());
  }
  update_.pack(out);
  if (state_load_ != nullptr) {
    const auto history = state_load_->pack();
    out.insert(out.end(), history.begin(), history.end());
  }
  return out;
}

template <int D>
void BodyCoupling<D>::unpack(const std::vector<double>& state) {
  constexpr std::size_t per = D + (D == 2 ? 1 : 4) + D + nt + nq + 2;
  const std::size_t head = per * bodies_.size();
  if (state.size() < head)
    throw InputError("checkpoint: its rigid-body state does not match the scene's bodies");
  const double* s = state.data();
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    rigid::RigidState<D> st;
    for (int c = 0; c < D; ++c) st.position[c] = *s++;
    if constexpr (D == 2) {
      st.orientation = *s++;
    } else {
      st.orientation = Eigen::Quaterniond(s[0], s[1], s[2], s[3]);
      s += 4;
    }
    for (int c = 0; c < D; ++c) st.velocity[c] = *s++;
    if constexpr (D == 2) {
      st.angular_momentum = *s++;
    } else {
      st.angular_momentum = Vec<3>(s[0], s[1], s[2]);
      s += 3;
    }
    bodies_[b].set_state(st);
    for (int c = 0; c < nq; ++c) load_[b * nq + static_cast<std::size_t>(c)] = *s++;
    angle_[b].resume(s[0], s[1]);
    s += 2;
  }
  const double* end = state.data() + state.size();
  update_.unpack(s, end, load_.size());
  // The state load's history follows (none in a checkpoint written without one: it starts
  // afresh).
  if (state_load_ != nullptr && s != end)
    state_load_->unpack(std::span<const double>(s, static_cast<std::size_t>(end - s)));
  else if (state_load_ == nullptr && s != end)
    throw InputError("checkpoint: its rigid-body state does not match the scene's bodies");
  trial_ = bodies_;
}

template <int D>
std::vector<std::string> body_csv_columns() {
  std::vector<std::string> cols{"time", "body"};
  const char* axes[] = {"x", "y", "z"};
  for (int c = 0; c < D; ++c) cols.push_back(axes[c]);
  for (const char* c : {"qw", "qx", "qy", "qz", "angle_deg"}) cols.push_back(c);
  for (int c = 0; c < D; ++c) cols.push_back(std::string("v") + axes[c]);
  for (int c = 3 - rigid::rotation_dofs<D>; c < 3; ++c) cols.push_back(std::string("w") + axes[c]);
  for (int c = 0; c < D; ++c) cols.push_back(std::string("f") + axes[c]);
  for (int c = 3 - rigid::rotation_dofs<D>; c < 3; ++c) cols.push_back(std::string("t") + axes[c]);
  cols.push_back("iterations");
  return cols;
}

template <int D>
std::vector<double> body_csv_row(const BodyCoupling<D>& coupling, std::size_t b, double t) {
  const auto& body = coupling.body(b);
  const auto& s = body.state();
  std::vector<double> r{t, static_cast<double>(b)};
  for (int c = 0; c < D; ++c) r.push_back(s.position[c]);
  if constexpr (D == 2) {
    for (double c : {std::cos(0.5 * s.orientation), 0.0, 0.0, std::sin(0.5 * s.orientation)})
      r.push_back(c);
  } else {
    for (double c : {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()})
      r.push_back(c);
  }
  r.push_back(coupling.flume_angle(b) * 180.0 / std::numbers::pi);
  for (int c = 0; c < D; ++c) r.push_back(s.velocity[c]);
  if constexpr (D == 2) {
    r.push_back(body.angular_velocity());
  } else {
    for (int c = 0; c < 3; ++c) r.push_back(body.angular_velocity()[c]);
  }
  for (double v : coupling.hydrodynamic_load(b)) r.push_back(v);
  r.push_back(coupling.last_iterations());
  return r;
}

template std::vector<std::string> body_csv_columns<2>();
template std::vector<std::string> body_csv_columns<3>();
template std::vector<double> body_csv_row(const BodyCoupling<2>&, std::size_t, double);
template std::vector<double> body_csv_row(const BodyCoupling<3>&, std::size_t, double);

template class BodyCoupling<2>;
template class BodyCoupling<3>;

}  // namespace sisph
