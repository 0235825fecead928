#pragma once
/// Every key a scene file may hold, from the loader's key table (src/config/keys.cpp), with its
/// default as docs/scene-reference.md states it: for tools and for the test that keeps the
/// reference and the loader in step.
#include <string>
#include <vector>

namespace sisph {

struct SceneKey {
  enum class Default {
    None,       ///< optional, no single default value (an optional section, a list)
    Required,   ///< required (where it applies: a key of one type of wall is required there)
    Value,      ///< optional, default `value`
    Described,  ///< optional, its default depends on other keys (the reference says how)
  };
  std::string path;  ///< dotted key path; `#` stands for a list index (`geometry.walls.#.slip`)
  Default def = Default::None;
  std::string value;  ///< Default::Value: the default as the resolved scene writes it
};

/// The key table in its order (a mapping before its keys). List entries themselves (paths ending
/// in `#`) are included.
std::vector<SceneKey> scene_keys();

}  // namespace sisph
