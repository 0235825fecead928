#pragma once
// `--set KEY=VALUE` overrides: parsed and checked against the key table first, then grafted onto
// the YAML tree before the scene is read, so an override is checked exactly like the file's own
// value. Private to src/config.
#include <string>

#include "reader.hpp"

namespace sisph::config {

/// Parses "KEY=VALUE"; throws InputError naming the override when KEY is not a key of the table
/// or VALUE is not YAML.
Override parse_override(const std::string& text);

/// Sets the node at ov.segments to ov.value, creating or replacing what is in the way: an override
/// states what the value is, whatever the file had there.
void apply_override(YAML::Node root, const Override& ov, const Reader& r);

}  // namespace sisph::config
