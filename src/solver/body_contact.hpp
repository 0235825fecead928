// Private to the solver module: contact between the scene's bodies and walls (scene `contact:`)
// as the state load of the fluid coupling, with its time and sub-steps counted for summary.json.
#pragma once

#include <memory>

#include "sisph/contact/contact_load.hpp"
#include "step_state.hpp"

namespace sisph {

/// The contact model of a scene (contact/contact_load.hpp): every body against every wall that
/// does not move (a moving wall, a gate, is not a contact solid: a body reaching it stops the run
/// as without contact) and against every other body. Forwards to ContactLoad and adds its wall
/// time to PhaseTimes::contact.
template <int D>
class BodyContact final : public rigid::StateLoad<D> {
 public:
  /// The scene's contact block, walls at t = 0 and bodies at the start; `times` gets the time.
  BodyContact(const Scene& scene, const WallSet<D>& walls0,
              std::span<const rigid::RigidBody<D>> bodies, PhaseTimes& times);

  void begin_trial(double t, double dt) override;
  [[nodiscard]] double substep(std::span<const rigid::RigidBody<D>> bodies, double t,
                               double remaining) override;
  void add(std::span<const rigid::RigidBody<D>> bodies, double t, double h,
           std::span<double> load) override;
  void commit() override;
  [[nodiscard]] std::vector<double> pack() const override { return load_->pack(); }
  void unpack(std::span<const double> state) override { load_->unpack(state); }

  [[nodiscard]] const contact::ContactLoad<D>& load() const { return *load_; }
  /// Whether solid s (a wall index, or walls + body index) is a contact solid.
  [[nodiscard]] bool handles(std::size_t s) const {
    return s >= wall_index_.size() || wall_index_[s] >= 0;
  }
  /// The scene's name of contact solid s (ContactLoad's numbering).
  [[nodiscard]] std::string solid_name(int s) const;

 private:
  const Scene& scene_;
  std::unique_ptr<contact::ContactLoad<D>> load_;
  std::vector<int> wall_index_;  ///< scene wall -> contact wall (-1: not a contact solid)
  std::vector<int> scene_wall_;  ///< contact wall -> scene wall
  PhaseTimes& times_;
};

/// The columns contact adds to bodies.csv (contact force, torque, active points) and their values.
template <int D>
std::vector<std::string> contact_csv_columns();
template <int D>
void append_contact_csv(const contact::ContactLoad<D>& c, std::size_t b, std::vector<double>& row);

}  // namespace sisph
