#pragma once
// The key table: every key path a scene may hold, in the order scene_to_yaml writes them. It is
// the one source of truth for which keys a mapping may hold (an unknown key is an error), which
// `--set` keys exist, how scene_to_yaml writes the sections and what the defaults are (read from
// a default-constructed Scene and its parts, whose initialisers are the defaults the readers
// start from). `#` stands for a list index. Private to src/config.
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sisph/config/scene_keys.hpp"
#include "sisph/scene/scene.hpp"

namespace sisph::config {

enum class Shape { Scalar, Vector, Map, List };

struct KeyEntry {
  std::string_view path;
  Shape shape;
  SceneKey::Default def = SceneKey::Default::None;
  /// A top-level key or a key of a top-level section: its value as scene_to_yaml writes it (text
  /// starting with '#' is written as a comment in its place). Of a default-constructed Scene it
  /// gives the default of a Default::Value key.
  std::string (*write)(const Scene&) = nullptr;
  /// A key of a list entry with Default::Value: its default, from a default-constructed entry.
  std::string (*entry_default)() = nullptr;
  /// A top-level key whose whole subtree scene_to_yaml writes by hand (contact, geometry, bodies,
  /// probes: lists of entries of several types; contact only when the scene has it).
  void (*write_block)(std::ostream&, const Scene&) = nullptr;
};

/// The table, a mapping before its keys.
std::span<const KeyEntry> keys();

/// The shape of the value at a path pattern (`geometry.walls.#.min`), if the schema has it.
std::optional<Shape> shape_of(std::string_view pattern);

/// The keys a mapping at `pattern` may hold, in table order.
std::vector<std::string_view> keys_of(std::string_view pattern);

/// The blocks scene_to_yaml writes by hand (scene_writer.cpp).
void write_contact(std::ostream& o, const Scene& s);
void write_geometry(std::ostream& o, const Scene& s);
void write_bodies(std::ostream& o, const Scene& s);
void write_probes(std::ostream& o, const Scene& s);

}  // namespace sisph::config
