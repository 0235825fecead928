#pragma once
#include "sisph/core/vec.hpp"

namespace sisph {

/// Axis-aligned box [lo, hi] in metres.
template <int D>
struct Box {
  Vec<D> lo = Vec<D>::Zero();
  Vec<D> hi = Vec<D>::Zero();

  [[nodiscard]] Vec<D> extent() const { return hi - lo; }
  [[nodiscard]] bool contains(const Vec<D>& x) const {
    return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
  }
  [[nodiscard]] Box grown(double margin) const {
    return Box{lo.array() - margin, hi.array() + margin};
  }
  /// Grown by margin[k] along each axis k.
  [[nodiscard]] Box grown(const Vec<D>& margin) const { return Box{lo - margin, hi + margin}; }
};

}  // namespace sisph
