#include "body_contact.hpp"

#include "sisph/core/error.hpp"

namespace sisph {
namespace {

contact::ContactParams contact_params(const Scene& s, const std::vector<int>& scene_wall) {
  const auto& c = s.contact;
  contact::ContactParams p;
  for (const auto& m : c.materials)
    p.materials.push_back({m.name, m.youngs_modulus, m.poisson_ratio});
  for (const auto& pr : c.pairs)
    p.pairs.push_back({pr.materials[0], pr.materials[1], pr.friction, pr.restitution});
  p.default_friction = c.friction;
  p.default_restitution = c.restitution;
  const std::string fallback = !c.default_material.empty() ? c.default_material
                               : c.materials.empty()       ? std::string()
                                                           : c.materials.front().name;
  for (const auto& b : s.bodies)
    p.body_material.push_back(b.material.empty() ? fallback : b.material);
  for (int w : scene_wall) {
    const auto& wall = s.walls[static_cast<std::size_t>(w)];
    p.wall_material.push_back(wall.material.empty() ? fallback : wall.material);
  }
  p.probe_spacing = c.probe_spacing > 0.0 ? c.probe_spacing : 0.5 * s.particles.spacing;
  p.edge_radius = c.edge_radius;
  p.substep_fraction = c.substep_fraction;
  return p;
}

}  // namespace

template <int D>
BodyContact<D>::BodyContact(const Scene& scene, const WallSet<D>& walls0,
                            std::span<const rigid::RigidBody<D>> bodies, PhaseTimes& times)
    : scene_(scene), times_(times) {
  std::vector<WallShape<D>> walls;
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    const bool fixed = scene.walls[w].motion.type == WallMotion::Type::Fixed;
    wall_index_.push_back(fixed ? static_cast<int>(walls.size()) : -1);
    if (!fixed) continue;
    scene_wall_.push_back(static_cast<int>(w));
    walls.push_back(walls0.shapes[w]);
  }
  load_ = std::make_unique<contact::ContactLoad<D>>(contact_params(scene, scene_wall_),
                                                    std::move(walls), bodies);
}

template <int D>
void BodyContact<D>::begin_trial(double t, double dt) {
  detail::PhaseTimer timer(times_.contact, detail::step_event("Contact"));
  load_->begin_trial(t, dt);
}

template <int D>
double BodyContact<D>::substep(std::span<const rigid::RigidBody<D>> bodies, double t,
                               double remaining) {
  detail::PhaseTimer timer(times_.contact, detail::step_event("Contact"));
  return load_->substep(bodies, t, remaining);
}

template <int D>
void BodyContact<D>::add(std::span<const rigid::RigidBody<D>> bodies, double t, double h,
                         std::span<double> load) {
  detail::PhaseTimer timer(times_.contact, detail::step_event("Contact"));
  load_->add(bodies, t, h, load);
}

template <int D>
void BodyContact<D>::commit() {
  load_->commit();
}

template <int D>
std::string BodyContact<D>::solid_name(int s) const {
  const auto nw = static_cast<int>(scene_wall_.size());
  if (s < 0) return "nothing";
  if (s < nw) return "wall " + std::to_string(scene_wall_[static_cast<std::size_t>(s)]);
  return "body '" + scene_.bodies[static_cast<std::size_t>(s - nw)].name + "'";
}

template <int D>
std::vector<std::string> contact_csv_columns() {
  std::vector<std::string> cols;
  const char* axes[] = {"x", "y", "z"};
  for (int c = 0; c < D; ++c) cols.push_back(std::string("contact_f") + axes[c]);
  for (int c = 3 - rigid::rotation_dofs<D>; c < 3; ++c)
    cols.push_back(std::string("contact_t") + axes[c]);
  cols.push_back("contact_points");
  return cols;
}

template <int D>
void append_contact_csv(const contact::ContactLoad<D>& c, std::size_t b, std::vector<double>& row) {
  for (int k = 0; k < D; ++k) row.push_back(c.force(b)[k]);
  if constexpr (D == 2) {
    row.push_back(c.torque(b));
  } else {
    for (int k = 0; k < 3; ++k) row.push_back(c.torque(b)[k]);
  }
  row.push_back(c.active_points(b));
}

template class BodyContact<2>;
template class BodyContact<3>;
template std::vector<std::string> contact_csv_columns<2>();
template std::vector<std::string> contact_csv_columns<3>();
template void append_contact_csv(const contact::ContactLoad<2>&, std::size_t, std::vector<double>&);
template void append_contact_csv(const contact::ContactLoad<3>&, std::size_t, std::vector<double>&);

}  // namespace sisph
