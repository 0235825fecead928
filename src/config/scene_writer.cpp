// scene_to_yaml: the resolved scene in the same schema, every key with its value. The top level and
// the sections of single values are written from the key table (keys.cpp), in its order; the
// lists of entries of several types (contact, geometry, bodies, probes) by hand below.
#include <algorithm>
#include <ostream>
#include <sstream>

#include "choices.hpp"
#include "keys.hpp"
#include "sisph/config/scene_loader.hpp"
#include "text.hpp"

namespace sisph::config {
namespace {

/// "key: value", or the comment a key's writer gives in its place.
void write_key(std::ostream& o, std::string_view indent, const KeyEntry& e, const Scene& s) {
  const std::string v = e.write(s);
  o << indent;
  if (v.starts_with('#'))
    o << v << "\n";
  else
    o << last_of(e.path) << ": " << v << "\n";
}

/// A body's or a wall's contact material, when it names one.
void write_material(std::ostream& o, std::string_view indent, const std::string& material) {
  if (!material.empty()) o << indent << "material: " << quote(material) << "\n";
}

}  // namespace

/// Nothing without contact, so that such a scene is written as before contact existed.
void write_contact(std::ostream& o, const Scene& s) {
  const ContactSpec& c = s.contact;
  if (!c.enabled) return;
  o << "contact:\n";
  o << "  materials:\n";
  for (const auto& m : c.materials) {
    o << "    - name: " << quote(m.name) << "\n";
    o << "      youngs_modulus: " << fmt(m.youngs_modulus) << "\n";
    o << "      poisson_ratio: " << fmt(m.poisson_ratio) << "\n";
  }
  o << "  pairs:" << (c.pairs.empty() ? " []" : "") << "\n";
  for (const auto& p : c.pairs) {
    o << "    - materials: [" << quote(p.materials[0]) << ", " << quote(p.materials[1]) << "]\n";
    o << "      friction: " << fmt(p.friction) << "\n";
    o << "      restitution: " << fmt(p.restitution) << "\n";
  }
  for (const auto& k : keys())
    if (k.write != nullptr && parent_of(k.path) == "contact") write_key(o, "  ", k, s);
}

void write_geometry(std::ostream& o, const Scene& s) {
  const int dim = s.dimension;
  o << "geometry:\n";
  o << "  fluid:" << (s.fluid_blocks.empty() ? " []" : "") << "\n";
  for (const auto& b : s.fluid_blocks) {
    o << "    - min: " << vec(b.min, dim) << "\n";
    o << "      max: " << vec(b.max, dim) << "\n";
    o << "      velocity: " << vec(b.velocity, dim) << "\n";
  }
  o << "  walls:" << (s.walls.empty() ? " []" : "") << "\n";
  for (const auto& w : s.walls) {
    o << "    - type: " << name_of(kWallTypes, w.type) << "\n";
    if (w.type == WallSpec::Type::Cylinder) {
      o << "      centre: " << vec(w.centre, dim) << "\n";
      o << "      radius: " << fmt(w.radius) << "\n";
      if (dim == 3) {
        o << "      axis: " << name_of(kComponents, w.cylinder_axis) << "\n";
        o << "      extent: [" << fmt(w.extent[0]) << ", " << fmt(w.extent[1]) << "]\n";
      }
    } else {
      o << "      min: " << vec(w.min, dim) << "\n";
      o << "      max: " << vec(w.max, dim) << "\n";
    }
    if (w.type == WallSpec::Type::Tank) {
      o << "      layers: " << w.layers << "\n";
      o << "      open_top: " << yes_no(w.open_top) << "\n";
    }
    o << "      slip: " << fmt(w.slip) << "\n";
    write_material(o, "      ", w.material);
    const auto& mo = w.motion;
    o << "      motion:\n";
    o << "        type: " << name_of(kMotionTypes, mo.type) << "\n";
    switch (mo.type) {
      case WallMotion::Type::Fixed:
        break;
      case WallMotion::Type::Velocity:
        o << "        velocity: " << vec(mo.velocity, dim) << "\n";
        break;
      case WallMotion::Type::Table:
        o << "        table:\n";
        for (const auto& row : mo.table) {
          o << "          - [" << fmt(row[0]);
          for (int d = 0; d < dim; ++d) o << ", " << fmt(row[static_cast<std::size_t>(d) + 1]);
          o << "]\n";
        }
        break;
      case WallMotion::Type::FreeFall:
        o << "        start: " << fmt(mo.start) << "\n";
        o << "        direction: " << vec(mo.direction, dim) << "\n";
        o << "        acceleration: " << fmt(mo.acceleration) << "\n";
        break;
    }
  }
}

void write_bodies(std::ostream& o, const Scene& s) {
  const int dim = s.dimension;
  o << "bodies:" << (s.bodies.empty() ? " []" : "") << "\n";
  for (const auto& b : s.bodies) {
    o << "  - name: " << quote(b.name) << "\n";
    o << "    shape:\n";
    o << "      type: " << name_of(kBodyShapes, b.shape) << "\n";
    switch (b.shape) {
      case BodySpec::Shape::Box:
        o << "      size: " << vec(b.size, dim) << "\n";
        break;
      case BodySpec::Shape::Cylinder:
        o << "      radius: " << fmt(b.radius) << "\n";
        if (dim == 3) {
          o << "      length: " << fmt(b.length) << "\n";
          o << "      axis: " << name_of(kComponents, b.cylinder_axis) << "\n";
        }
        break;
      case BodySpec::Shape::Sphere:
        o << "      radius: " << fmt(b.radius) << "\n";
        break;
      case BodySpec::Shape::Union:
        o << "      parts:\n";
        for (const auto& pt : b.parts)
          o << "        - {min: " << vec(pt[0], dim) << ", max: " << vec(pt[1], dim) << "}\n";
        break;
    }
    if (b.mass > 0.0)
      o << "    mass: " << fmt(b.mass) << "\n";
    else
      o << "    density: " << fmt(b.density) << "\n";
    o << "    position: " << vec(b.position, dim) << "\n";
    o << "    angle: " << fmt(b.angle * 180.0 / 3.14159265358979323846) << "\n";
    if (dim == 3) o << "    axis: " << vec(b.axis, 3) << "\n";
    o << "    velocity: " << vec(b.velocity, dim) << "\n";
    if (dim == 2)
      o << "    angular_velocity: " << fmt(b.angular_velocity[2]) << "\n";
    else
      o << "    angular_velocity: " << vec(b.angular_velocity, 3) << "\n";
    o << "    motion: " << name_of(kBodyMotions, b.motion) << "\n";
    o << "    layers: " << b.layers << "\n";
    o << "    slip: " << fmt(b.slip) << "\n";
    write_material(o, "    ", b.material);
  }
}

void write_probes(std::ostream& o, const Scene& s) {
  const int dim = s.dimension;
  o << "probes:" << (s.probes.empty() ? " []" : "") << "\n";
  for (const auto& p : s.probes) {
    o << "  - name: " << quote(p.name) << "\n";
    o << "    type: " << name_of(kProbeTypes, p.type) << "\n";
    switch (p.type) {
      case ProbeSpec::Type::Pressure:
        o << "    at: " << vec(p.at, dim) << "\n";
        break;
      case ProbeSpec::Type::Velocity:
        o << "    at: " << vec(p.at, dim) << "\n";
        o << "    component: " << name_of(kComponents, p.component) << "\n";
        break;
      case ProbeSpec::Type::Front:
        o << "    origin: " << fmt(p.origin) << "\n";
        break;
      case ProbeSpec::Type::Height:
        o << "    x: " << fmt(p.x) << "\n";
        break;
    }
  }
}

}  // namespace sisph::config

namespace sisph {

std::string scene_to_yaml(const Scene& s) {
  using namespace config;
  std::ostringstream o;
  o << "# sisph scene, resolved: every key with its value";
  if (!s.source_file.empty()) {
    // A control character (a newline) in the path would end the comment and corrupt the YAML.
    std::string from = s.source_file;
    std::replace_if(
        from.begin(), from.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }, '?');
    o << " (from " << from << ")";
  }
  o << "\n";
  const auto table = keys();
  for (const auto& e : table) {
    if (e.path.empty() || !parent_of(e.path).empty()) continue;  // top-level keys only
    if (e.write_block != nullptr) {
      e.write_block(o, s);
    } else if (e.write != nullptr) {
      write_key(o, "", e, s);
    } else {
      o << e.path << ":\n";
      for (const auto& k : table)
        if (k.write != nullptr && parent_of(k.path) == e.path) write_key(o, "  ", k, s);
    }
  }
  return o.str();
}

}  // namespace sisph
