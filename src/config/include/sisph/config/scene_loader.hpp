#pragma once
/// Reading a scene: YAML file (+ `--set KEY=VALUE` overrides) -> a resolved, checked Scene, and
/// back. The schema is documented in docs/scene-reference.md. Every problem with the input is
/// reported as one sisph::InputError whose message reads `FILE:LINE: KEY: what is wrong` (or
/// `--set KEY=VALUE: KEY: what is wrong` when the offending value came from an override), so the
/// application can print it as is and exit with status 2.
#include <filesystem>
#include <string>
#include <vector>

#include "sisph/scene/scene.hpp"

namespace sisph {

/// Reads and checks the scene in `file`. `overrides` are "KEY=VALUE" strings from `--set`: KEY is a
/// dotted path into the scene (`particles.spacing`, `geometry.fluid.0.max`, `domain.max.1`; list
/// entries by index, an index one past the end appends), VALUE is parsed as YAML (`[1, 2]` is a
/// list, `~` is empty). They are applied in order to the YAML tree before validation, so an
/// override is checked exactly like the file's own value. Scene::name defaults to the file's stem.
/// Throws InputError.
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// As load_scene, from YAML text; `source_name` stands for the file name in messages, in
/// Scene::source_file and (its stem) as the default Scene::name.
Scene parse_scene(const std::string& yaml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});

/// The resolved scene as YAML in the same schema, every key with its value (defaults written out);
/// numbers are written in the shortest form that reads back to the same double, so
/// parse_scene(scene_to_yaml(s), s.source_file) reproduces s exactly. The one key without a value
/// is an adaptive time step (time.dt = 0), written as a comment because `dt` is then absent.
std::string scene_to_yaml(const Scene& scene);

}  // namespace sisph
