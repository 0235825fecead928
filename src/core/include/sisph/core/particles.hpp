#pragma once
/// Particle storage: structure of arrays, owned particles first, ghosts (copies of particles owned
/// by other ranks, or periodic images) after them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sisph/core/vec.hpp"

namespace sisph {

enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Body = 2 };

template <int D>
struct Particles {
  std::vector<Vec<D>> x;          ///< position [m]
  std::vector<Vec<D>> v;          ///< velocity [m/s]
  std::vector<double> p;          ///< pressure [Pa]; also the PPE's initial guess next step
  std::vector<std::int64_t> gid;  ///< global id, unique and independent of the rank count
  std::vector<Kind> kind;         ///< fluid, wall or body
  std::vector<std::int32_t> tag;  ///< index of the scene object the particle came from
  /// Body particles: position in the body frame (centre of mass at the origin), so that the body's
  /// pose places them (x = X + R xb); zero for the others.
  std::vector<Vec<D>> xb;
  /// The particle's share of a step's work, in units of an interior fluid particle's: what the
  /// partition balances. Set by its creator and, each step, from the particle's neighbour rows
  /// (the solver); a field of the state because the next step's partition depends on it.
  std::vector<float> load;

  std::size_t n_owned = 0;  ///< entries [0, n_owned) are owned by this rank, the rest are ghosts

  [[nodiscard]] std::size_t size() const { return x.size(); }
  [[nodiscard]] std::size_t n_ghost() const { return x.size() - n_owned; }

  /// Applies f to every per-particle array that belongs to a particle's state (what migration
  /// moves and what a checkpoint saves). Work arrays of a step live elsewhere.
  template <class F>
  void for_each_field(F&& f) {
    f(x);
    f(v);
    f(p);
    f(gid);
    f(kind);
    f(tag);
    f(xb);
    f(load);
  }

  void resize(std::size_t n) {
    for_each_field([n](auto& a) { a.resize(n); });
  }

  /// Drops ghosts, keeping the owned particles.
  void drop_ghosts() { resize(n_owned); }

  void push_back(const Vec<D>& xi, const Vec<D>& vi, double pi, std::int64_t g, Kind k,
                 std::int32_t t, const Vec<D>& body_frame = Vec<D>::Zero()) {
    x.push_back(xi);
    v.push_back(vi);
    p.push_back(pi);
    gid.push_back(g);
    kind.push_back(k);
    tag.push_back(t);
    xb.push_back(body_frame);
    load.push_back(1.0f);
  }
};

}  // namespace sisph
