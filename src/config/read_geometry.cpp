// geometry: fluid blocks and walls (box, tank, cylinder) with their prescribed motion.
#include <cmath>

#include "sections.hpp"

namespace sisph::config {
namespace {

/// A wall's prescribed motion (scene/wall_motion.hpp); the free fall defaults to |g| against
/// gravity.
WallMotion read_motion(const Reader& r, const MapView& wall, const Scene& s) {
  WallMotion mo;
  const auto it = wall.get("motion");
  if (!it) return mo;
  const MapView m(r, *it);
  m.allow_schema("geometry.walls.#.motion");
  const int dim = s.dimension;
  mo.type = r.choice(m.need("type"), kMotionTypes);
  const std::string variant = "a '" + std::string(name_of(kMotionTypes, mo.type)) + "' motion";
  switch (mo.type) {
    case WallMotion::Type::Fixed: {
      constexpr auto keys = std::to_array<std::string_view>({"type"});
      m.restrict_to(keys, variant);
      break;
    }
    case WallMotion::Type::Velocity: {
      constexpr auto keys = std::to_array<std::string_view>({"type", "velocity"});
      m.restrict_to(keys, variant);
      mo.velocity = r.vector(m.need("velocity"), dim);
      break;
    }
    case WallMotion::Type::Table: {
      constexpr auto keys = std::to_array<std::string_view>({"type", "table"});
      m.restrict_to(keys, variant);
      const Item table = m.need("table");
      for (const Item& row : r.list(table)) {
        const auto cells = r.list(row);
        if (cells.size() != static_cast<std::size_t>(dim + 1))
          r.fail(row, "expected a row of " + std::to_string(dim + 1) +
                          " numbers [t, displacement...], got " + std::to_string(cells.size()));
        std::array<double, 4> v{0, 0, 0, 0};
        for (std::size_t c = 0; c < cells.size(); ++c) v[c] = r.number(cells[c]);
        if (!mo.table.empty() && !(v[0] > mo.table.back()[0]))
          r.fail(cells[0], "table times must increase (" + fmt(v[0]) + " after " +
                               fmt(mo.table.back()[0]) + ")");
        mo.table.push_back(v);
      }
      if (mo.table.empty()) r.fail(table, "a motion table needs at least one row");
      break;
    }
    case WallMotion::Type::FreeFall: {
      constexpr auto keys =
          std::to_array<std::string_view>({"type", "start", "direction", "acceleration"});
      m.restrict_to(keys, variant);
      mo.start = m.number("start", mo.start, kNonNegative);
      double g = 0.0;
      for (int d = 0; d < dim; ++d) g += s.fluid.gravity[d] * s.fluid.gravity[d];
      g = std::sqrt(g);
      mo.acceleration = m.number("acceleration", g, kPositive);
      Vec3 dir{0, 0, 0};
      if (const auto di = m.get("direction")) {
        dir = r.vector(*di, dim);
      } else {
        for (int d = 0; d < dim; ++d) dir[d] = g > 0.0 ? -s.fluid.gravity[d] : (d == dim - 1);
      }
      double n = 0.0;
      for (int d = 0; d < dim; ++d) n += dir[d] * dir[d];
      n = std::sqrt(n);
      if (!(n > 0.0))
        r.fail(m.get("direction") ? *m.get("direction") : m.item(),
               "the free-fall direction must be a non-zero vector");
      for (int d = 0; d < dim; ++d) dir[d] /= n;
      mo.direction = dir;
      break;
    }
  }
  return mo;
}

/// A cylinder wall: a disc of `radius` about `centre` in 2D; in 3D a solid cylinder along `axis`
/// (default z, the vertical) spanning `extent` [lo, hi] along it, `centre` a point on the axis.
WallSpec read_cylinder_wall(const Reader& r, const MapView& m, const Scene& s) {
  const int dim = s.dimension;
  WallSpec wall;
  wall.type = WallSpec::Type::Cylinder;
  if (dim == 2) {
    constexpr auto keys =
        std::to_array<std::string_view>({"type", "centre", "radius", "slip", "material", "motion"});
    m.restrict_to(keys, "a 'cylinder' wall in 2D");
  } else {
    constexpr auto keys = std::to_array<std::string_view>(
        {"type", "centre", "radius", "axis", "extent", "slip", "material", "motion"});
    m.restrict_to(keys, "a 'cylinder' wall");
  }
  const Item centre = m.need("centre");
  wall.centre = r.vector(centre, dim);
  const Item radius = m.need("radius");
  wall.radius = r.number(radius, kPositive);
  const double d0 = s.particles.spacing;
  if (wall.radius < d0)
    r.fail(radius, "a cylinder's radius must be at least the particle spacing " + fmt(d0) +
                       ", got " + fmt(wall.radius));
  const int axis =
      dim == 3 ? m.choice("axis", kComponents, wall.cylinder_axis) : wall.cylinder_axis;
  wall.cylinder_axis = axis;
  std::optional<Item> extent;
  if (dim == 3) {
    extent = m.need("extent");
    if (!extent->node.IsSequence())
      r.fail(*extent, "expected a list of 2 numbers [lo, hi] (the span along the axis), got " +
                          describe(extent->node));
    const auto ends = r.list(*extent);
    if (ends.size() != 2)
      r.fail(*extent, "expected 2 numbers [lo, hi] (the span along the axis), got " +
                          std::to_string(ends.size()));
    wall.extent = {r.number(ends[0]), r.number(ends[1])};
    if (!(wall.extent[0] < wall.extent[1]))
      r.fail(*extent, "hi = " + fmt(wall.extent[1]) + " is not greater than lo = " +
                          fmt(wall.extent[0]) + " (a cylinder needs lo < hi)");
    const double c = wall.centre[axis];
    if (c < wall.extent[0] || c > wall.extent[1])
      r.fail(centre, std::string(kAxis[axis]) + " = " + fmt(c) +
                         " lies outside the cylinder's extent [" + fmt(wall.extent[0]) + ", " +
                         fmt(wall.extent[1]) + "] (the centre is a point on its axis)");
  }
  // The whole solid in the domain: centre +- radius across the axis, the extent along it.
  for (int d = 0; d < dim; ++d) {
    const bool along = dim == 3 && d == axis;
    const double lo = along ? wall.extent[0] : wall.centre[d] - wall.radius;
    const double hi = along ? wall.extent[1] : wall.centre[d] + wall.radius;
    const char* what = along ? "extent" : "centre +- radius";
    for (const double v : {lo, hi})
      if (v < s.domain.lo[d] || v > s.domain.hi[d])
        r.fail(along ? *extent : radius,
               "the cylinder reaches " + std::string(kAxis[d]) + " = " + fmt(v) + " (" + what +
                   "), outside the domain, whose " + kAxis[d] + " range is [" +
                   fmt(s.domain.lo[d]) + ", " + fmt(s.domain.hi[d]) + "]");
  }
  wall.slip = m.number("slip", wall.slip, kUnit);
  wall.material = read_material(r, m, s);
  wall.motion = read_motion(r, m, s);
  return wall;
}

/// The particles of a fluid block: none where it is narrower than half the spacing along an axis
/// (its lattice rounds the extent to whole spacings), and none where another block overlaps it,
/// since both would put particles at the same places (blocks may touch; docs/scene-reference.md).
void check_fluid_block(const Reader& r, const Item& b, const std::vector<Item>& items,
                       const Scene& s) {
  const int dim = s.dimension;
  const double d0 = s.particles.spacing;
  const FluidBlock& fb = s.fluid_blocks.back();
  for (int d = 0; d < dim; ++d) {
    const double extent = fb.max[d] - fb.min[d];
    if (extent / d0 < 0.5)  // the lattice's llround(extent / d0) points: none
      r.fail(b, "the block is " + fmt_coordinate(extent) + " wide along " + kAxis[d] +
                    ", less than half of particles.spacing = " + fmt(d0) +
                    ": it would hold no particle");
  }
  const double eps = 1e-9 * d0;
  for (std::size_t o = 0; o + 1 < s.fluid_blocks.size(); ++o) {
    const FluidBlock& other = s.fluid_blocks[o];
    bool overlap = true;
    for (int d = 0; d < dim; ++d)
      overlap =
          overlap && std::min(fb.max[d], other.max[d]) - std::max(fb.min[d], other.min[d]) > eps;
    if (overlap)
      r.fail(b, "overlaps " + items[o].path + " (" + vec(other.min, dim) + " to " +
                    vec(other.max, dim) +
                    "): both would put particles at the same places; let the blocks touch "
                    "instead");
  }
}

/// A fluid block must not reach into a tank's layers (the shell of `layers` spacings outside its
/// min/max, open at the top when open_top): its particles there would sit inside the wall.
void check_fluid_in_tanks(const Reader& r, const std::vector<Item>& items, const Scene& s) {
  const int dim = s.dimension;
  const double d0 = s.particles.spacing, eps = 1e-9 * d0;
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const WallSpec& ws = s.walls[w];
    if (ws.type != WallSpec::Type::Tank) continue;
    const double t = ws.layers * d0;
    for (std::size_t b = 0; b < s.fluid_blocks.size(); ++b) {
      const FluidBlock& fb = s.fluid_blocks[b];
      bool meets = true, in_layers = false;
      for (int d = 0; d < dim; ++d) {
        const bool open = ws.open_top && d == dim - 1;
        const double lo = std::max(fb.min[d], ws.min[d] - t);
        const double hi = std::min(fb.max[d], open ? ws.max[d] : ws.max[d] + t);
        meets = meets && hi - lo > eps;
        in_layers = in_layers || lo < ws.min[d] - eps || (!open && hi > ws.max[d] + eps);
      }
      if (meets && in_layers)
        r.fail(items[b], "reaches into the layers of geometry.walls." + std::to_string(w) +
                             " (a tank with inner faces " + vec(ws.min, dim) + " to " +
                             vec(ws.max, dim) +
                             " and layers * particles.spacing = " + fmt_coordinate(t) +
                             " outside them): its particles there would sit inside the "
                             "wall");
    }
  }
}

}  // namespace

void read_geometry(const Reader& r, const MapView& root, Scene& s) {
  const int dim = s.dimension;
  const MapView g(r, root.need("geometry"));
  g.allow_schema("geometry");

  const Item fluid = g.need("fluid");
  const auto blocks = r.list(fluid);
  if (blocks.empty()) r.fail(fluid, "at least one fluid block is required");
  std::vector<Item> block_items;
  for (const Item& b : blocks) {
    const MapView m(r, b);
    m.allow_schema("geometry.fluid.#");
    FluidBlock block;
    const Item min_item = m.need("min");
    const Item max_item = m.need("max");
    block.min = r.vector(min_item, dim);
    block.max = r.vector(max_item, dim);
    check_box(r, max_item, block.min, block.max, dim);
    check_inside(r, min_item, block.min, s.domain, dim);
    check_inside(r, max_item, block.max, s.domain, dim);
    if (const auto v = m.get("velocity")) block.velocity = r.vector(*v, dim);
    s.fluid_blocks.push_back(block);
    block_items.push_back(b);
    check_fluid_block(r, b, block_items, s);
  }

  if (const auto walls = g.get("walls")) {
    for (const Item& w : r.list(*walls)) {
      const MapView m(r, w);
      m.allow_schema("geometry.walls.#");
      WallSpec wall;
      wall.type = r.choice(m.need("type"), kWallTypes);
      if (wall.type == WallSpec::Type::Cylinder) {
        s.walls.push_back(read_cylinder_wall(r, m, s));
        continue;
      }
      if (wall.type == WallSpec::Type::Box) {
        constexpr auto keys =
            std::to_array<std::string_view>({"type", "min", "max", "slip", "material", "motion"});
        m.restrict_to(keys, "a 'box' wall");
      } else {
        constexpr auto keys = std::to_array<std::string_view>(
            {"type", "min", "max", "layers", "open_top", "slip", "material", "motion"});
        m.restrict_to(keys, "a 'tank' wall");
      }
      const Item min_item = m.need("min");
      wall.min = r.vector(min_item, dim);
      const Item max_item = m.need("max");
      wall.max = r.vector(max_item, dim);
      check_box(r, max_item, wall.min, wall.max, dim);
      wall.layers = m.integer("layers", wall.layers, 1);
      wall.open_top = m.boolean("open_top", wall.open_top);
      wall.slip = m.number("slip", wall.slip, kUnit);
      wall.material = read_material(r, m, s);
      wall.motion = read_motion(r, m, s);
      // Every wall particle must lie in the domain: a tank's layers stand outside [min, max].
      Vec3 outer_lo = wall.min, outer_hi = wall.max;
      if (wall.type == WallSpec::Type::Tank) {
        const double t = wall.layers * s.particles.spacing;
        for (int d = 0; d < dim; ++d) {
          outer_lo[d] -= t;
          if (!(wall.open_top && d == dim - 1)) outer_hi[d] += t;
        }
      }
      try {
        check_inside(r, min_item, outer_lo, s.domain, dim);
        check_inside(r, max_item, outer_hi, s.domain, dim);
      } catch (const InputError& e) {
        throw InputError(std::string(e.what()) +
                         (wall.type == WallSpec::Type::Tank
                              ? " (the tank's outer face, its layers * spacing outside min/max)"
                              : ""));
      }
      s.walls.push_back(wall);
    }
  }
  check_fluid_in_tanks(r, block_items, s);
}
}  // namespace sisph::config
